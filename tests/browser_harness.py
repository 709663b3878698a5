"""Drive the notebooks in a real JupyterLab in headless Chromium, for the browser tests.

Why a real browser
------------------
nbval runs a notebook's cells in a kernel, but a slider set in a cell (``slider.value = 3``)
calls its observers on the kernel's main thread.  JupyterLab 4.6 sends a widget's comm messages
to a kernel *subshell* (setting ``commsOverSubshells``); ipykernel 7.4 runs each such message
where that comm last sent from, so the first move of a slider runs its callback on the main
thread and, once the kernel's echo of it went out on the subshell, every later move runs on the
subshell's thread — while an OpenGL context belongs to one thread.  Only a browser moving a real
slider shows whether the picture is still right.

What is here
------------
:class:`JupyterLab`   a server on 127.0.0.1 on a port it picks, a known token, a temporary root into
                      which the notebooks are copied (the repository's files are never written),
                      its own kernel spec running *this* Python with *this* checkout on
                      ``PYTHONPATH``, and isolated settings and workspaces.
:class:`Browser`      headless Chromium (Debian's ``/usr/bin/chromium``) driven by Playwright,
                      with a fresh profile.
:class:`Notebook`     one opened notebook: :meth:`~Notebook.run_all`, :meth:`~Notebook.slider`,
                      :meth:`~Notebook.checkbox`, :meth:`~Notebook.picture`,
                      :meth:`~Notebook.kernel_exec`.
:func:`skip_reason`   why the browser tests cannot run here, or None.

Every process started here is stopped by ``close()`` (the pytest fixtures call it, also when a
test fails).
"""
from __future__ import annotations

import base64
import io
import json
import os
import re
import secrets
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import urllib.request
import uuid
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
NOTEBOOKS = REPO / "notebooks"
# Debian's package (what .ci/run installs); TPLIB_CHROMIUM names another binary.
CHROMIUM = (os.environ.get("TPLIB_CHROMIUM") or shutil.which("chromium")
            or shutil.which("chromium-browser") or "/usr/bin/chromium")
# WebGL2 (tplib's live preview) through ANGLE on SwiftShader, the CPU Vulkan that Chromium ships:
# what a machine without a GPU gets (Chromium 150 picks it with --disable-gpu too; newer ones ask
# for --enable-unsafe-swiftshader before they use it for WebGL).
CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
    "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]
# A cell of the lab may render 256³ volumes on a software rasteriser: be generous per cell.
RUN_ALL_TIMEOUT_S = 180
PICTURE_TIMEOUT_S = 30

# JupyterLab settings for the test server, on top of the repository's own (jupyter_config/:
# no news pop-up, no update check), which the server reads as a student's does.  Comms over
# subshells stays ON (JupyterLab 4.6's default, written out so that the hazard the tests exist
# for is always exercised).  All cells are attached to the DOM so the widgets of every cell can
# be found and clicked.
JUPYTER_CONFIG = REPO / "jupyter_config"
LAB_SETTINGS = {
    "@jupyterlab/apputils-extension/kernels-settings.jupyterlab-settings": {
        "commsOverSubshells": "perCommTarget",
    },
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
}


def skip_reason() -> str | None:
    """Why the browser tests cannot run on this machine, or None when they can."""
    if not Path(CHROMIUM).is_file():
        return (f"no Chromium at {CHROMIUM} (Debian/Ubuntu: apt-get install -y chromium; "
                "or set TPLIB_CHROMIUM to its path)")
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "the Python package 'playwright' is not installed (pip install playwright)"
    try:
        import jupyterlab  # noqa: F401
    except ImportError:
        return "JupyterLab is not installed (pip install -e '.[lab]')"
    return None


def _stop(proc: subprocess.Popen, timeout: float = 15) -> None:
    """Stop a process started in its own session, then anything left in its group."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(timeout)
    try:  # children (kernels) the server did not reap
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass


class JupyterLab:
    """A JupyterLab server for one test session.

    Parameters
    ----------
    notebooks : path, optional
        Folder whose files are copied into the server's temporary root (default: the
        ``notebooks/`` of ``repo``).
    repo : path
        The checkout the kernels import tplib from (first on their ``PYTHONPATH``): this
        one, or a worktree of another commit (``benchmarks/bench_browser.py --against``).
    """

    def __init__(self, notebooks: Path | None = None, repo: Path = REPO):
        self.repo = Path(repo)
        notebooks = self.repo / "notebooks" if notebooks is None else notebooks
        self.tmp = Path(tempfile.mkdtemp(prefix="tplib-lab-"))
        self.root = self.tmp / "root"
        shutil.copytree(notebooks, self.root)
        self.token = secrets.token_hex(16)
        self.url = ""  # known once the server has chosen its port
        self.log_path = self.tmp / "server.log"
        self._log = open(self.log_path, "wb")
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "jupyterlab",
             "--no-browser", "--ServerApp.open_browser=False", "--allow-root",
             "--ServerApp.ip=127.0.0.1", "--ServerApp.port=0", f"--IdentityProvider.token={self.token}",
             f"--ServerApp.root_dir={self.root}", "--LabApp.expose_app_in_browser=True",
             f"--LabServerApp.user_settings_dir={self._settings_dir()}",
             f"--LabServerApp.workspaces_dir={self.tmp / 'workspaces'}"],
            env=self._environment(), cwd=self.root, stdout=self._log, stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        try:
            self._wait_ready()
        except BaseException:
            self.close()
            raise

    def _settings_dir(self) -> Path:
        settings = self.tmp / "settings"
        for name, values in LAB_SETTINGS.items():
            path = settings / name
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps(values))
        return settings

    def _environment(self) -> dict:
        """This Python as the only ``python3`` kernel, this checkout first on its path."""
        data = self.tmp / "jupyter-data"
        spec = data / "kernels" / "python3"
        spec.mkdir(parents=True)
        (spec / "kernel.json").write_text(json.dumps({
            "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
            "display_name": "Python 3 (tplib test)", "language": "python",
        }))
        env = dict(os.environ)
        env["JUPYTER_PATH"] = os.pathsep.join([str(data), env.get("JUPYTER_PATH", "")]).rstrip(os.pathsep)
        env["JUPYTER_CONFIG_DIR"] = str(self.tmp / "jupyter-config")
        env["JUPYTER_CONFIG_PATH"] = str(JUPYTER_CONFIG)
        env["JUPYTER_RUNTIME_DIR"] = str(self.tmp / "jupyter-runtime")
        env["IPYTHONDIR"] = str(self.tmp / "ipython")
        env["PYTHONPATH"] = os.pathsep.join([str(self.repo), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
        env["PYVISTA_OFF_SCREEN"] = "true"
        return env

    def _wait_ready(self, timeout: float = 60) -> None:
        """Wait for the server's runtime file (it names the free port the server took, port 0
        meaning "choose one"), then for its REST API to answer."""
        info = self.tmp / "jupyter-runtime" / f"jpserver-{self.proc.pid}.json"
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"JupyterLab exited with {self.proc.returncode}:\n{self.log()}")
            if not self.url:
                try:
                    self.url = f"http://127.0.0.1:{json.loads(info.read_text())['port']}"
                except (OSError, ValueError, KeyError):
                    time.sleep(0.25)
                    continue
            try:
                with urllib.request.urlopen(f"{self.url}/api/status?token={self.token}", timeout=2):
                    return
            except OSError:
                time.sleep(0.25)
        raise TimeoutError(f"JupyterLab did not answer within {timeout} s:\n{self.log()}")

    def write_notebook(self, name: str, cells: list[str]) -> None:
        """Write a notebook of these code cells into the server's root (for a test of a
        widget no lab notebook shows yet)."""
        cell = {"cell_type": "code", "execution_count": None, "metadata": {}, "outputs": []}
        notebook = {"cells": [{**cell, "source": source} for source in cells],
                    "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3",
                                                "language": "python"}},
                    "nbformat": 4, "nbformat_minor": 5}
        (self.root / name).write_text(json.dumps(notebook))

    def log(self) -> str:
        """The server's output so far (kernel tracebacks land here too)."""
        self._log.flush()
        return self.log_path.read_text(errors="replace")[-6000:]

    def close(self) -> None:
        _stop(self.proc)
        self._log.close()
        shutil.rmtree(self.tmp, ignore_errors=True)


class Browser:
    """Headless Chromium with a fresh profile, driven by Playwright."""

    def __init__(self, executable: str = CHROMIUM):
        from playwright.sync_api import sync_playwright

        self.profile = Path(tempfile.mkdtemp(prefix="tplib-chromium-"))
        self._playwright = sync_playwright().start()
        try:
            # A persistent context is how Playwright takes a --user-data-dir.
            self.context = self._playwright.chromium.launch_persistent_context(
                str(self.profile), executable_path=executable, headless=True,
                args=CHROMIUM_FLAGS, viewport={"width": 1400, "height": 1000},
            )
        except BaseException:
            self._playwright.stop()
            shutil.rmtree(self.profile, ignore_errors=True)
            raise

    def close(self) -> None:
        try:
            self.context.close()
        finally:
            self._playwright.stop()
            shutil.rmtree(self.profile, ignore_errors=True)


class Notebook:
    """One notebook opened in its own JupyterLab workspace (a fresh browser tab)."""

    def __init__(self, lab: JupyterLab, browser: Browser, name: str):
        if not (lab.root / name).is_file():
            raise FileNotFoundError(f"no notebook {name!r} in {lab.root}")
        self.lab, self.name = lab, name
        self.page = browser.context.new_page()
        self.console: list[str] = []
        self.page.on("console", lambda msg: self.console.append(f"{msg.type}: {msg.text}"))
        self.page.set_default_timeout(60_000)
        workspace = uuid.uuid4().hex
        self.page.goto(f"{lab.url}/lab/workspaces/{workspace}/tree/{name}?reset&token={lab.token}")
        self.page.wait_for_function("window.jupyterapp && window.jupyterapp.shell", timeout=60_000)
        # The notebook panel is open and its kernel is up.
        self.page.wait_for_function(
            """name => { const w = window.jupyterapp.shell.currentWidget;
                         return w && w.context && w.context.path === name
                                && w.sessionContext && w.sessionContext.session
                                && w.sessionContext.session.kernel
                                && w.sessionContext.session.kernel.connectionStatus === 'connected'; }""",
            arg=name, timeout=90_000,
        )

    def close(self) -> None:
        """Shut the notebook's kernel down and close the tab."""
        try:
            self.page.evaluate(
                "async () => { await window.jupyterapp.shell.currentWidget.sessionContext.shutdown(); }")
        except Exception:  # a page that broke: the server's teardown stops its kernels instead
            pass
        finally:
            self.page.close()

    # -- running ---------------------------------------------------------------------------
    def run_all(self, timeout: float = RUN_ALL_TIMEOUT_S) -> None:
        """Run every cell through the command ``notebook:run-all-cells`` and wait until each
        code cell has run; raise with the traceback if one failed."""
        self.page.evaluate(
            """async () => { const w = window.jupyterapp.shell.currentWidget;
                             await w.sessionContext.ready;
                             await window.jupyterapp.commands.execute('notebook:run-all-cells'); }"""
        )
        self.page.wait_for_function(
            """() => { const w = window.jupyterapp.shell.currentWidget;
                       const cells = w.content.widgets.filter(c => c.model.type === 'code');
                       const failed = cells.some(c => c.model.outputs.toJSON()
                                                   .some(o => o.output_type === 'error'));
                       const done = cells.every(c => c.model.executionCount !== null
                                                     && c.model.executionState !== 'running');
                       return failed || (done && w.sessionContext.session.kernel.status === 'idle'); }""",
            timeout=timeout * 1000, polling=250,
        )
        errors = self.page.evaluate(
            """() => window.jupyterapp.shell.currentWidget.content.widgets
                     .filter(c => c.model.type === 'code')
                     .flatMap(c => c.model.outputs.toJSON())
                     .filter(o => o.output_type === 'error')
                     .map(o => o.ename + ': ' + o.evalue + '\\n' + o.traceback.join('\\n'))"""
        )
        if errors:
            raise AssertionError(f"{self.name}: a cell failed in JupyterLab:\n" + "\n".join(errors))

    def kernel_exec(self, code: str) -> str:
        """Run ``code`` in the notebook's kernel (not as a cell, on the kernel's main thread)
        and return what it printed; an exception comes back as a line ``ERROR name: value``."""
        return self.page.evaluate(
            """async code => {
                 const k = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
                 const future = k.requestExecute({code, silent: false, store_history: false});
                 let text = '';
                 future.onIOPub = msg => {
                   if (msg.header.msg_type === 'stream') text += msg.content.text;
                   if (msg.header.msg_type === 'error')
                     text += 'ERROR ' + msg.content.ename + ': ' + msg.content.evalue;
                 };
                 await future.done;
                 return text; }""",
            code,
        )

    # -- controls --------------------------------------------------------------------------
    def slider(self, description: str) -> "Slider":
        """The ipywidgets slider whose description is ``description``."""
        return Slider(self, description)

    def checkbox(self, description: str) -> "Checkbox":
        """The ipywidgets checkbox whose description is ``description``."""
        return Checkbox(self, description)

    def dropdown(self, description: str) -> "Dropdown":
        """The ipywidgets dropdown whose description is ``description``."""
        return Dropdown(self, description)

    def stderr_texts(self) -> list[str]:
        """What the page shows as stderr: in cell outputs and in Output widgets alike
        (warnings, tracebacks of background tasks)."""
        return self.page.locator(
            ".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr']").all_inner_texts()

    # -- pictures --------------------------------------------------------------------------
    def descriptions(self) -> list[str]:
        """The descriptions of the sliders and checkboxes on the page (for error messages)."""
        return self.page.locator(".widget-slider .widget-label, .widget-checkbox .widget-label-basic, "
                                 ".widget-dropdown .widget-label").all_inner_texts()

    def picture_locator(self, which=0):
        """The ``<img>`` of a tplib ImageView: its index among them, a CSS selector or a
        Playwright locator."""
        if isinstance(which, str):
            return self.page.locator(which)
        if isinstance(which, int):
            return self.page.locator("img.tplib-view").nth(which)
        return which

    def picture_bytes(self, which=0) -> bytes:
        """The PNG (or other) bytes the ``<img>`` shows, fetched from its blob/data URL; for a
        live view, the picture at rest (it waits while a JPEG draft or the browser's preview
        is shown)."""
        img = self.picture_locator(which)
        img.wait_for(state="attached")
        # A live view shows JPEG frames while a control moves and the PNG once it rests: read
        # the picture at rest (a draft is never what a test compares).  It revokes a frame's
        # blob URL once the next one is on screen: a fetch that lost that race reads the frame
        # shown now instead.
        data = img.evaluate(
            """async img => { for (let waited = 0; (img.dataset.format === 'jpeg' || img.dataset.preview)
                                                   && waited < 10000; waited += 20)
                                await new Promise(r => setTimeout(r, 20));
                              for (let tries = 0; ; tries++) {
                                try { const r = await fetch(img.src);
                                      const b = new Uint8Array(await r.arrayBuffer());
                                      let s = ''; for (let i = 0; i < b.length; i += 0x8000)
                                        s += String.fromCharCode.apply(null, b.subarray(i, i + 0x8000));
                                      return btoa(s); }
                                catch (e) { if (tries > 20) throw e;
                                            await new Promise(r => setTimeout(r, 20)); } } }"""
        )
        return base64.b64decode(data)

    def picture(self, which=0) -> np.ndarray:
        """The picture shown, decoded as a numpy array (H, W, channels) uint8."""
        from PIL import Image

        return np.asarray(Image.open(io.BytesIO(self.picture_bytes(which))))

    def now_ms(self) -> float:
        """The page's clock (``performance.now()``, ms): the time base of :meth:`frames`."""
        return self.page.evaluate("performance.now()")

    def record_frames(self, which=0) -> None:
        """Start recording every picture the ``<img>`` shows (see :meth:`frames`)."""
        self.picture_locator(which).evaluate(
            """img => { img.__tplibFrames = [];
                        if (!img.__tplibRecording) {
                          img.__tplibRecording = true;
                          img.addEventListener('load', () => img.__tplibFrames.push(
                            [performance.now(), img.dataset.format || '']));
                          // a frame the live preview drew (WebGL2, picture.js) over the <img>
                          img.addEventListener('tplib-frame', (e) => img.__tplibFrames.push(
                            [e.detail.time, e.detail.format]));
                        } }""")

    def frames(self, which=0) -> list[tuple[float, str]]:
        """The pictures shown since :meth:`record_frames`: (page time in ms, format: "jpeg",
        "png", or "preview" for a frame the browser drew itself)."""
        return [tuple(f) for f in self.picture_locator(which).evaluate("img => img.__tplibFrames")]

    def wait_for_frame(self, which=0, after_ms: float = 0.0, fmt: str | None = None,
                       timeout: float = PICTURE_TIMEOUT_S) -> float | None:
        """Page time of the first picture recorded after ``after_ms`` (of format ``fmt``,
        "jpeg" or "png"), waiting for it; None when none came within ``timeout``."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            for t, shown in self.frames(which):
                if t > after_ms and (fmt is None or shown == fmt):
                    return t
            time.sleep(0.01)
        return None

    def wait_at_rest(self, which=0, quiet_s: float = 0.4, timeout: float = PICTURE_TIMEOUT_S) -> None:
        """Wait until no picture was recorded for ``quiet_s`` seconds."""
        deadline = time.monotonic() + timeout
        count, quiet_since = len(self.frames(which)), time.monotonic()
        while time.monotonic() < deadline:
            time.sleep(0.05)
            now = len(self.frames(which))
            if now != count:
                count, quiet_since = now, time.monotonic()
            elif time.monotonic() - quiet_since > quiet_s:
                return
        self._fail("the picture did not come to rest", timeout)

    def _getter(self, which):
        return which.picture if isinstance(which, _Control) else (lambda: self.picture(which))

    def _fail(self, what: str, timeout: float):
        raise AssertionError(
            f"{self.name}: {what} within {timeout} s.\nbrowser console:\n"
            + "\n".join(self.console[-20:]) + f"\nserver log:\n{self.lab.log()}")

    def wait_for_picture(self, expected: np.ndarray, which=0,
                         timeout: float = PICTURE_TIMEOUT_S, tolerance: int = 1) -> np.ndarray:
        """Wait until the picture (``which``: index, CSS, locator or a control, meaning the
        picture in its cell) equals ``expected`` (max abs difference ≤ ``tolerance``); on
        timeout fail, saying how far the last picture was."""
        expected, get = np.asarray(expected), self._getter(which)
        deadline = time.monotonic() + timeout
        while True:
            shown = get()
            if shown.shape == expected.shape:
                diff = int(np.abs(shown.astype(int) - expected.astype(int)).max())
                if diff <= tolerance:
                    return shown
                why = f"max abs difference {diff}"
            else:
                why = f"shape {shown.shape}, expected {expected.shape}"
            if time.monotonic() > deadline:
                self._fail(f"the picture never matched the expected one ({why})", timeout)
            time.sleep(0.2)

    def wait_for_change(self, before: np.ndarray, which=0,
                        timeout: float = PICTURE_TIMEOUT_S) -> np.ndarray:
        """Wait until the picture differs from ``before``, then until it stops changing
        (a slider dragged sends several values); return it."""
        get = self._getter(which)
        deadline = time.monotonic() + timeout
        while True:
            shown = get()
            if shown.shape != before.shape or not np.array_equal(shown, before):
                break
            if time.monotonic() > deadline:
                self._fail("the picture did not change", timeout)
            time.sleep(0.2)
        while time.monotonic() < deadline:
            time.sleep(0.5)
            again = get()
            if again.shape == shown.shape and np.array_equal(again, shown):
                return shown
            shown = again
        self._fail("the picture did not settle", timeout)


class _Control:
    _css = ""    # the widget's box
    _label = ""  # the element inside it that holds the description

    def __init__(self, notebook: Notebook, description: str):
        self.notebook, self.description = notebook, description
        page = notebook.page
        exact = re.compile(rf"^\s*{re.escape(description)}\s*$")
        self.root = page.locator(self._css).filter(has=page.locator(self._label, has_text=exact))
        try:
            self.root.first.wait_for(state="visible", timeout=10_000)
        except Exception:
            raise AssertionError(
                f"no {type(self).__name__.lower()} described {description!r} in {notebook.name}; "
                f"the controls there are described {notebook.descriptions()}") from None
        count = self.root.count()
        if count != 1:
            raise AssertionError(f"{count} controls described {description!r} in {notebook.name}, expected 1")

    def picture_locator(self):
        """The ``<img>`` in the same cell as this control: its tplib ImageView, or else the
        last image of the cell's output (a matplotlib figure redrawn in an Output widget)."""
        cell = self.root.locator("xpath=ancestor::div[contains(@class, 'jp-Cell ')][1]")
        views = cell.locator("img.tplib-view")
        if views.count():
            return views.first
        return cell.locator(".jp-OutputArea-output img").last

    def picture(self) -> np.ndarray:
        """The picture in the same cell as this control (:meth:`picture_locator`)."""
        return self.notebook.picture(self.picture_locator())

    def rerender_on_main_thread(self) -> None:
        """Set the control to another value and back from the kernel's main thread, as a
        cell (or nbval) would, so its picture is rendered again there."""
        out = self.notebook.kernel_exec(
            "from ipywidgets.widgets.widget import _instances as _tplib_widgets\n"
            "_tplib_found = [w for w in list(_tplib_widgets.values())\n"
            f"                if getattr(w, 'description', None) == {self.description!r} and hasattr(w, 'value')]\n"
            "assert len(_tplib_found) == 1, f'{len(_tplib_found)} widgets with this description'\n"
            "_tplib_w = _tplib_found[0]; _tplib_v = _tplib_w.value\n"
            "if isinstance(_tplib_v, bool):\n"
            "    _tplib_w.value = not _tplib_v\n"
            "else:\n"
            "    _tplib_w.value = _tplib_w.max if _tplib_v != _tplib_w.max else _tplib_w.min\n"
            "_tplib_w.value = _tplib_v\n"
        )
        if out:
            raise AssertionError(f"setting {self.description!r} from the kernel failed: {out}")


class Slider(_Control):
    """An ipywidgets IntSlider/FloatSlider (noUiSlider in ipywidgets 8)."""

    _css = ".widget-slider"
    _label = ".widget-label"

    @property
    def handle(self):
        return self.root.locator(".noUi-handle").first

    @property
    def value(self) -> float:
        """The value the page shows (the readout next to the slider)."""
        text = self.root.locator(".widget-readout").inner_text().strip()
        return float(text.replace("\u2212", "-"))  # d3-format writes a minus sign, not '-'

    @property
    def position(self) -> float:
        """Where the handle stands along the track, 0..1 (from its aria attributes)."""
        lo, hi, now = (float(self.handle.get_attribute(a))
                       for a in ("aria-valuemin", "aria-valuemax", "aria-valuenow"))
        return (now - lo) / (hi - lo) if hi > lo else 0.0

    def press(self, key: str = "ArrowRight", times: int = 1) -> float:
        """Focus the handle and press ``key``; return the new value shown."""
        self.handle.focus()
        for _ in range(times):
            self.notebook.page.keyboard.press(key)
        return self.value

    def drag_to(self, fraction: float) -> float:
        """Drag the handle with the mouse to ``fraction`` (0..1) of the track; return the
        new value shown."""
        page, x0, y0, x1 = self._grab(fraction)
        page.mouse.move(x1, y0, steps=8)
        page.mouse.up()
        return self.value

    def _grab(self, fraction: float):
        """Press the mouse on the handle; the page, the press point and the x of
        ``fraction`` (0..1) of the track."""
        page = self.notebook.page
        self.handle.scroll_into_view_if_needed()
        track = self.root.locator(".noUi-base").first.bounding_box()
        box = self.handle.bounding_box()
        x0, y0 = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        page.mouse.move(x0, y0)
        page.mouse.down()
        return page, x0, y0, track["x"] + fraction * track["width"]

    def drag_slowly(self, fraction: float, seconds: float = 2.0, release: bool = True) -> tuple:
        """Drag the handle to ``fraction`` (0..1) of the track over ``seconds``, a mouse move
        about every 16 ms as a hand would; return the page times (ms) of the press and of the
        release (None with ``release=False``: the button stays down)."""
        page, x0, y0, x1 = self._grab(fraction)
        pressed = self.notebook.now_ms()
        start = time.monotonic()
        while (elapsed := time.monotonic() - start) < seconds:
            page.mouse.move(x0 + (x1 - x0) * elapsed / seconds, y0)
            time.sleep(0.016)
        page.mouse.move(x1, y0)
        if not release:
            return pressed, None
        page.mouse.up()
        return pressed, self.notebook.now_ms()

    def drag_steps(self, fraction: float, steps: int = 150) -> float:
        """Drag the handle to ``fraction`` (0..1) of the track in ``steps`` mouse moves sent
        as fast as the page takes them (Playwright waits for the page to handle each); return
        how long the moves took in ms (the page keeping up with the hand, or not)."""
        page, _, y0, x1 = self._grab(fraction)
        start = time.perf_counter()
        page.mouse.move(x1, y0, steps=steps)
        took = time.perf_counter() - start
        page.mouse.up()
        return 1e3 * took

    def click_at(self, fraction: float) -> float:
        """Click the track at ``fraction`` (0..1) of its width; return the new value shown."""
        self.handle.scroll_into_view_if_needed()
        track = self.root.locator(".noUi-base").first.bounding_box()
        self.notebook.page.mouse.click(track["x"] + fraction * track["width"],
                                       track["y"] + track["height"] / 2)
        return self.value


def drag_picture(notebook: Notebook, img, dx: float, dy: float, seconds: float = 1.0) -> tuple:
    """Drag the mouse over the picture ``img`` (a locator) by ``dx``, ``dy`` CSS pixels from
    its centre over ``seconds``; return the page times (ms) of the press and the release."""
    page = notebook.page
    img.scroll_into_view_if_needed()
    box = img.bounding_box()
    x0, y0 = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x0, y0)
    page.mouse.down()
    pressed = notebook.now_ms()
    start = time.monotonic()
    while (elapsed := time.monotonic() - start) < seconds:
        f = elapsed / seconds
        page.mouse.move(round(x0 + dx * f), round(y0 + dy * f))
        time.sleep(0.016)
    page.mouse.move(x0 + dx, y0 + dy)
    page.mouse.up()
    return pressed, notebook.now_ms()


class Checkbox(_Control):
    """An ipywidgets Checkbox."""

    _css = ".widget-checkbox"
    _label = ".widget-label-basic"

    @property
    def checked(self) -> bool:
        return self.root.locator("input[type=checkbox]").is_checked()

    def click(self) -> bool:
        """Toggle it with the mouse; return the new state shown."""
        self.root.locator("input[type=checkbox]").click()
        return self.checked

    def press_space(self) -> bool:
        """Toggle it with the keyboard; return the new state shown."""
        self.root.locator("input[type=checkbox]").focus()
        self.notebook.page.keyboard.press("Space")
        return self.checked


class Dropdown(_Control):
    """An ipywidgets Dropdown (a ``<select>``)."""

    _css = ".widget-dropdown"
    _label = ".widget-label"

    @property
    def value(self) -> str:
        """The label of the option shown."""
        select = self.root.locator("select")
        return select.evaluate("s => s.options[s.selectedIndex].text")
