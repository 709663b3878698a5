"""What a new student meets first: the README's two commands, skip reasons, notebooks
that a save in JupyterLab leaves unchanged, the shipped JupyterLab settings, and verdicts that
keep their colours (the shipped exercises' WAITING is test_notebook_exercises').

The server tests run the README's lab command itself (in a copy of the repository, on a free
port, with a recorder in place of the web browser) and ask the server what it serves and opens.
The browser tests open and save notebooks in that server in headless Chromium (two by default,
every one in CI: ``BROWSER_SAVED_BY_DEFAULT``); they skip, saying why, without Chromium.
"""
from __future__ import annotations

import html
import json
import os
import re
import secrets
import shlex
import shutil
import signal
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import nbformat
import pytest

import browser_harness as bh

REPO = Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted((REPO / "notebooks").glob("*.ipynb"))
sys.path.insert(0, str(REPO / "tools"))
import normalise_notebooks  # noqa: E402


def readme_commands() -> list[str]:
    """The README's first two lines of code (the indented block under the title)."""
    lines = (REPO / "README.md").read_text().splitlines()
    block = [l.strip() for l in lines[1:8] if l.startswith("    ")]
    assert len(block) == 2, f"the README should open with two commands, found {block}"
    return block


# -- the test command --------------------------------------------------------------------------

def test_ci_runs_the_readme_test_command_verbatim():
    test_command = readme_commands()[1]
    assert test_command.endswith("&& pytest")
    assert test_command in (REPO / ".ci" / "run").read_text()


def test_pytest_prints_skip_reasons(tmp_path):
    """The project's pytest options (pyproject.toml) print each skipped test with its reason."""
    (tmp_path / "test_sample.py").write_text(
        "import pytest\n\n@pytest.mark.skip(reason='needs a thing that is missing')\n"
        "def test_skipped():\n    pass\n")
    # -n 0: the options' test workers (pytest-xdist) stay home for one test; the README's run
    # prints its skip reasons through them the same way
    proc = subprocess.run([sys.executable, "-m", "pytest", "-c", str(REPO / "pyproject.toml"),
                           "--rootdir", str(tmp_path), "-n", "0", str(tmp_path / "test_sample.py")],
                          capture_output=True, text=True, cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert re.search(r"SKIPPED \[1\] test_sample\.py:\d+: needs a thing that is missing", proc.stdout), \
        proc.stdout


def test_readme_names_what_each_skipped_test_needs():
    """Every reason a test of this suite may skip for is named in the README."""
    readme = (REPO / "README.md").read_text()
    assert "apt-get install chromium" in readme and "playwright" in readme
    assert "TPLIB_CHROMIUM" in readme
    assert "Python 3.11" in readme  # test_binder: tomllib
    assert "X11" in readme  # test_vtk_window


# -- the notebooks' normal form ----------------------------------------------------------------

@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_is_in_normal_form(path):
    """As committed, a notebook is what the normaliser writes, which is what nbformat (and so
    the Jupyter server) writes: a round trip changes no byte."""
    text = path.read_text(encoding="utf-8")
    assert normalise_notebooks.normal_form(text) == text, (
        f"{path.name} is not in normal form: run python tools/normalise_notebooks.py")
    assert nbformat.writes(nbformat.reads(text, as_version=4)) + "\n" == text
    nb = json.loads(text)
    assert nb["metadata"]["kernelspec"] == normalise_notebooks.KERNELSPEC
    assert nb["metadata"]["language_info"] == normalise_notebooks.LANGUAGE_INFO
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    assert all(c["outputs"] == [] and c["execution_count"] is None for c in code)


def test_normaliser_keeps_cells_and_fixes_the_rest(tmp_path):
    """What JupyterLab adds on a save and a run (kernel metadata with the Python version,
    outputs, execution counts, unsorted keys) is undone; the cells' sources and ids stay."""
    original = NOTEBOOKS[0].read_text(encoding="utf-8")
    nb = json.loads(original)
    nb["metadata"]["kernelspec"]["display_name"] = "Python 3"
    nb["metadata"]["language_info"]["version"] = "3.99.1"
    cell = next(c for c in nb["cells"] if c["cell_type"] == "code")
    cell["outputs"] = [{"output_type": "stream", "name": "stdout", "text": ["hello\n"]}]
    cell["execution_count"] = 7
    path = tmp_path / "nb.ipynb"
    path.write_text(json.dumps(nb, indent=2), encoding="utf-8")  # other indent, key order kept
    assert normalise_notebooks.main(["--check", str(path)]) == 1
    assert normalise_notebooks.main([str(path)]) == 0
    assert path.read_text(encoding="utf-8") == original
    assert normalise_notebooks.main(["--check", str(path)]) == 0


# -- the lab command ---------------------------------------------------------------------------

class LabCommand:
    """The README's lab command, run in a copy of the repository's tracked files."""

    def __init__(self, root: Path):
        self.root, self.token = root, secrets.token_hex(16)
        lab = readme_commands()[0].split(" && ", 1)[1]
        self.opened = root.parent / "opened-url.txt"
        recorder = root.parent / "record_url.py"
        recorder.write_text(f"import sys; open({str(self.opened)!r}, 'w').write(sys.argv[1])\n")
        browser = f"{shlex.quote(sys.executable)} {shlex.quote(str(recorder))} %s"
        extra = ["--port=0", "--ServerApp.ip=127.0.0.1", f"--IdentityProvider.token={self.token}",
                 f"--ServerApp.browser={browser}",
                 "--LabApp.expose_app_in_browser=True"]  # window.jupyterapp, for the browser test
        # the command's options before its file argument, as a student could add them
        *head, notebook = shlex.split(lab)
        self.command = shlex.join([*head, *extra, notebook])
        runtime = root.parent / "runtime"
        env = {**os.environ, "JUPYTER_RUNTIME_DIR": str(runtime),
               "JUPYTER_CONFIG_DIR": str(root.parent / "user-config"),
               "JUPYTERLAB_WORKSPACES_DIR": str(root.parent / "workspaces"),
               "JUPYTERLAB_SETTINGS_DIR": str(root.parent / "user-settings"),
               "PATH": os.pathsep.join([str(Path(sys.executable).parent), os.environ["PATH"]])}
        env.pop("JUPYTER_CONFIG_PATH", None)
        self.log = open(root.parent / "server.log", "wb")
        self.proc = subprocess.Popen(["bash", "-c", self.command], cwd=root, env=env,
                                     stdout=self.log, stderr=subprocess.STDOUT,
                                     start_new_session=True)
        deadline = time.monotonic() + 90
        while True:
            info = list(runtime.glob("jpserver-*.json"))
            if info and self.opened.is_file():
                self.info = json.loads(info[0].read_text())
                self.url = f"http://127.0.0.1:{self.info['port']}"
                return
            if self.proc.poll() is not None or time.monotonic() > deadline:
                self.close()
                raise RuntimeError(f"{self.command} did not start:\n"
                                   + (root.parent / "server.log").read_text()[-3000:])
            time.sleep(0.25)

    def opened_url(self) -> str:
        """Where the server sent the web browser: the redirect page it opens names the URL."""
        page = Path(self.opened.read_text().removeprefix("file://")).read_text()
        return html.unescape(re.search(r'<a href="([^"]+)"', page).group(1))

    def get(self, path: str):
        with urllib.request.urlopen(f"{self.url}{path}?token={self.token}", timeout=10) as r:
            return json.loads(r.read())

    def put(self, path: str, model: dict):
        request = urllib.request.Request(f"{self.url}{path}?token={self.token}", method="PUT",
                                         data=json.dumps(model).encode(),
                                         headers={"Content-Type": "application/json"})
        with urllib.request.urlopen(request, timeout=10) as r:
            return json.loads(r.read())

    def close(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(15)
            except subprocess.TimeoutExpired:
                self.proc.kill()
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        self.log.close()


def tracked_copy(dest: Path) -> Path:
    """The repository's tracked files (its last commit plus what is staged or changed) in a
    fresh git repository at ``dest``: a clone of the working tree."""
    files = subprocess.run(["git", "ls-files", "-z"], cwd=REPO, capture_output=True,
                           check=True).stdout.decode().split("\0")
    for name in filter(None, files):
        if (REPO / name).is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(REPO / name, dest / name)
    git = ["git", "-c", "user.name=t", "-c", "user.email=t@t"]
    subprocess.run(["git", "init", "-q"], cwd=dest, check=True)
    subprocess.run([*git, "add", "-A"], cwd=dest, check=True)
    subprocess.run([*git, "commit", "-qm", "copy"], cwd=dest, check=True)
    return dest


def git_status(root: Path) -> str:
    return subprocess.run(["git", "status", "--porcelain"], cwd=root, capture_output=True,
                          text=True, check=True).stdout


@pytest.fixture(scope="module")
def lab_command(tmp_path_factory):
    pytest.importorskip("jupyterlab")
    root = tracked_copy(tmp_path_factory.mktemp("first-contact") / "repo")
    server = LabCommand(root)
    yield server
    server.close()


def test_lab_command_serves_the_repository_root_and_opens_start_here(lab_command):
    assert Path(lab_command.info["root_dir"]).resolve() == lab_command.root.resolve()
    names = {item["name"] for item in lab_command.get("/api/contents/")["content"]}
    assert {"shaders", "notebooks", "README.md"} <= names
    opened = lab_command.opened_url()
    assert opened.startswith(f"{lab_command.url}/lab/tree/notebooks/00_start_here.ipynb"), opened


def test_lab_command_uses_the_shipped_settings(lab_command):
    shipped = json.loads((REPO / "jupyter_config" / "labconfig" / "default_setting_overrides.json")
                         .read_text())
    for plugin, values in shipped.items():
        # overrides become the schema's defaults (a student's own settings still win)
        schema = lab_command.get(f"/lab/api/settings/{plugin}")["schema"]["properties"]
        assert {k: schema[k]["default"] for k in values} == values, plugin
    notification = shipped["@jupyterlab/apputils-extension:notification"]
    assert notification == {"fetchNews": "false", "checkForUpdates": False}


def test_binder_start_names_the_same_settings(tmp_path):
    probe = "import os; print(os.environ['JUPYTER_CONFIG_PATH'])"
    out = subprocess.run(["bash", str(REPO / "binder" / "start"), sys.executable, "-c", probe],
                         env={"HOME": str(tmp_path), "PATH": "/usr/bin:/bin"},
                         capture_output=True, text=True, check=True).stdout.strip()
    assert Path(out.split(os.pathsep)[0]) == REPO / "jupyter_config"
    assert "JUPYTER_CONFIG_PATH=jupyter_config " in readme_commands()[0]
    assert bh.JUPYTER_CONFIG == REPO / "jupyter_config"


def test_a_save_through_the_server_writes_the_normal_form(lab_command):
    """A notebook saved through the server's contents API (as JupyterLab saves it) with the
    metadata a running kernel gives it is written back byte for byte as committed: the server's
    pre-save hook drops the Python version, the rest is JupyterLab's own form."""
    for path in NOTEBOOKS:
        api = f"/api/contents/notebooks/{path.name}"
        model = lab_command.get(api)
        model["content"]["metadata"]["language_info"]["version"] = sys.version.split()[0]
        lab_command.put(api, {"type": "notebook", "format": "json", "content": model["content"]})
        assert (lab_command.root / "notebooks" / path.name).read_bytes() == path.read_bytes()
    assert git_status(lab_command.root) == ""


# -- the browser: open, save and close every notebook ------------------------------------------

BROWSER_SAVED_BY_DEFAULT = ("00_start_here.ipynb", "03_marching_cubes_passes.ipynb")
"""The notebooks the default run opens and saves in the browser: the one the lab command opens
and the longest (70 cells); CI does all twelve (about 10 s each on two idle cores: a kernel and
a save each).  Every notebook is still saved through the server's contents API by default
(:func:`test_a_save_through_the_server_writes_the_normal_form`), which is JupyterLab's save
without the page's own model of the notebook."""

needs_browser = pytest.mark.skipif(bh.skip_reason() is not None, reason=bh.skip_reason() or "")


@pytest.fixture(scope="module")
def browser():
    """One headless Chromium for the module's browser tests (a fresh tab each)."""
    browser = bh.Browser()
    yield browser
    browser.close()


@needs_browser
def test_the_opened_page_asks_no_news_question_and_reaches_the_repository_root(lab_command,
                                                                               browser):
    page = browser.context.new_page()
    try:
        page.goto(lab_command.opened_url())
        page.wait_for_selector(".jp-Notebook", timeout=60_000)
        page.wait_for_selector(".jp-BreadCrumbs", timeout=60_000)
        time.sleep(2)  # the news question, when asked, comes as a toast after start-up
        toasts = page.locator(".Toastify__toast").all_inner_texts()
        assert not any("news" in t for t in toasts), toasts
        # the file browser reaches the whole repository: its root lists shaders/
        page.locator(".jp-BreadCrumbs-home").first.click()
        page.wait_for_selector(".jp-DirListing-item[title*='shaders']", timeout=10_000)
    finally:
        page.close()


@needs_browser
@pytest.mark.parametrize("path", [
    pytest.param(path, id=path.name,
                 marks=() if path.name in BROWSER_SAVED_BY_DEFAULT else pytest.mark.full)
    for path in NOTEBOOKS])
def test_opening_and_saving_a_notebook_in_jupyterlab_leaves_git_clean(lab_command, browser,
                                                                      path):
    saved = lab_command.root / "notebooks" / path.name
    before = saved.stat().st_mtime_ns
    page = browser.context.new_page()
    try:
        page.goto(f"{lab_command.url}/lab/tree/notebooks/{path.name}?token={lab_command.token}")
        page.wait_for_function(
            """name => { const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;
                         return w && w.context && w.context.path === 'notebooks/' + name
                                && w.sessionContext.session && w.sessionContext.session.kernel
                                && w.sessionContext.session.kernel.status === 'idle'
                                && w.model.getMetadata('language_info')
                                && w.model.getMetadata('language_info').version; }""",
            arg=path.name, timeout=90_000)
        page.evaluate("async () => { await window.jupyterapp.commands.execute('docmanager:save'); "
                      "await window.jupyterapp.shell.currentWidget.sessionContext.shutdown(); }")
    finally:
        page.close()
    assert saved.stat().st_mtime_ns != before, f"{path.name} was not saved"
    assert saved.read_bytes() == path.read_bytes(), \
        f"JupyterLab's save changed {path.name}: git diff --no-index shows how"
    assert git_status(lab_command.root) == ""


# -- verdicts (the shipped exercises waiting: test_notebook_exercises) ----------------------

def test_verdicts_keep_their_colours():
    from tplib.student.verdicts import CheckResult, waiting

    shown = {r.verdict: r._repr_html_() for r in
             (CheckResult(True, "ok"), CheckResult(False, "wrong"), waiting("write x"))}
    assert "#1b7f3b" in shown["PASS"] and "#b00020" in shown["FAIL"]
    assert "#b00020" not in shown["WAITING"] and "#1b7f3b" not in shown["WAITING"]
    with pytest.raises(ValueError, match="not both"):
        CheckResult(True, "ok", waiting=True)
