"""The notebooks in a real JupyterLab in headless Chromium: sliders moved with the keyboard and
the mouse redraw the right picture.

This is the test nbval cannot be: from the second move on, a slider moved in the browser runs
its callback on a kernel *subshell* thread (JupyterLab 4.6 + ipykernel 7.4, see
:mod:`browser_harness`), while an OpenGL context belongs to one thread.  tplib renders every
picture on its own GL thread (:mod:`tplib.gl.context`), so the picture is right whichever thread
the callback runs on.  :func:`test_slider_callbacks_run_on_a_subshell_thread` records the
threads and runs a control experiment beside tplib: a plain moderngl context made on the
kernel's main thread, used from the same callbacks, fails there.

Seen when tplib's GL thread is replaced by "the context lives on the first caller's thread":
both 00_start_here tests fail (the picture after the mouse drag is off by up to 183 levels).

The harness (server, browser, notebook, controls, pictures) is :mod:`browser_harness`; a test of
another notebook's slider is a few lines (see the tests at the end).  Every test skips with the
reason when Chromium or Playwright is missing; ``.ci/run`` installs Chromium first.
"""
from __future__ import annotations

import sys
import time

import numpy as np
import pytest

import browser_harness as bh
from plain_context import PLAIN_CONTEXT

reason = bh.skip_reason()
# GL runs in the notebooks' kernels, not in this process: no in-process leak check
pytestmark = [pytest.mark.gl, pytest.mark.no_leak_check,
              pytest.mark.skipif(reason is not None, reason=reason or "")]


@pytest.fixture(scope="module")
def lab():
    server = bh.JupyterLab()
    yield server
    server.close()


@pytest.fixture(scope="module")
def browser():
    chromium = bh.Browser()
    yield chromium
    chromium.close()


@pytest.fixture
def open_notebook(lab, browser):
    """``open_notebook(name)`` → a :class:`browser_harness.Notebook`, closed (kernel shut
    down) after the test; skips when the notebook does not exist (yet)."""
    opened = []

    def open_(name: str) -> bh.Notebook:
        if not (bh.NOTEBOOKS / name).is_file():
            pytest.skip(f"notebooks/{name} does not exist yet")
        nb = bh.Notebook(lab, browser, name)
        opened.append(nb)
        return nb

    yield open_
    for nb in opened:
        nb.close()


# -- 00_start_here: the picture equals tplib's own render for the slider's value --------------

def test_start_here_slider_follows_keyboard_and_mouse(open_notebook):
    from tplib.lessons.start_here import first_picture

    nb = open_notebook("00_start_here.ipynb")
    nb.run_all()
    # the kernel is this Python importing this checkout's tplib
    kernel = nb.kernel_exec("import sys, tplib; print(sys.executable); print(tplib.__file__)").split()
    assert kernel == [sys.executable, str(bh.REPO / "tplib" / "__init__.py")]

    slider = nb.slider("light_angle")
    shown = slider.picture()
    size = shown.shape[0]
    values = [slider.value]
    nb.wait_for_picture(first_picture(values[0], size), slider, tolerance=0)

    moves = {
        "key ArrowRight": lambda: slider.press("ArrowRight"),
        "mouse drag": lambda: slider.drag_to(0.8 if slider.position < 0.5 else 0.2),
        "mouse click on the track": lambda: slider.click_at(0.3 if slider.position > 0.5 else 0.7),
    }
    for how, move in moves.items():
        values.append(move())
        assert values[-1] != values[-2], f"{how} did not change light_angle ({values})"
        before, shown = shown, nb.wait_for_picture(first_picture(values[-1], size), slider, tolerance=0)
        assert not np.array_equal(shown, before), f"{how}: the picture did not change"


def test_a_drag_redraws_while_moving_and_ends_on_the_lossless_render(open_notebook):
    """Pictures follow the hand: while the mouse drags the slider (button still down) the
    picture is redrawn more than once; after the release the picture is, byte for byte, the
    PNG of tplib's render of the value the slider shows."""
    from tplib.lessons.start_here import first_picture
    from tplib.display.image_view import to_png

    nb = open_notebook("00_start_here.ipynb")
    nb.run_all()
    slider = nb.slider("light_angle")
    img = slider.picture_locator()
    size = nb.picture(img).shape[0]
    nb.record_frames(img)
    pressed, _ = slider.drag_slowly(0.9 if slider.position < 0.5 else 0.1, seconds=2.0,
                                    release=False)
    during = [f for f in nb.frames(img) if f[0] > pressed]
    nb.page.mouse.up()
    value = slider.value
    assert len(during) > 1, f"{len(during)} picture(s) shown during a 2-second drag: {during}"
    assert {fmt for _, fmt in during} <= {"jpeg", "png"}, during
    expected = first_picture(value, size)
    nb.wait_for_picture(expected, img, tolerance=0)
    assert nb.frames(img)[-1][1] == "png"
    assert nb.picture_bytes(img) == to_png(expected)
    # the values were drawn through ImageView.link, the last one the slider's
    assert eval(nb.kernel_exec("print(view._last_key)")) == (value,)


# The control experiment: `plain` is a moderngl context of the usual kind, made on the thread
# that runs this code (the kernel's main thread).  Every light_angle callback records its
# thread and tries a tiny render with `plain`.
SPY = PLAIN_CONTEXT + '''
import threading
_spy = []
_plain_reference = _plain_render()

def _record(change):
    try:
        ok = np.array_equal(_plain_render(), _plain_reference)
        outcome = "plain context renders right" if ok else "plain context renders garbage"
    except Exception as exc:
        outcome = f"plain context fails: {exc}"
    _spy.append((threading.current_thread().name, change["new"], outcome))

light_slider.observe(_record, names="value")
'''


def test_slider_callbacks_run_on_a_subshell_thread(open_notebook):
    """The hazard, recorded: the callbacks of keyboard moves after the first one run on a
    subshell thread; tplib's picture is right for each, a context owned by the main thread
    fails in the very same callbacks (the control experiment)."""
    from tplib.lessons.start_here import first_picture

    nb = open_notebook("00_start_here.ipynb")
    nb.run_all()
    slider = nb.slider("light_angle")
    size = slider.picture().shape[0]
    assert nb.kernel_exec(SPY) == ""
    for _ in range(3):
        value = slider.press("ArrowRight")
        nb.wait_for_picture(first_picture(value, size), slider, tolerance=0)

    spy = eval(nb.kernel_exec("print(_spy)"))  # [(thread name, value, control outcome)]
    assert len(spy) == 3, spy
    off_main = [entry for entry in spy if entry[0] != "MainThread"]
    assert off_main, (
        f"every callback ran on the kernel's main thread: the hazard this test exists for did "
        f"not occur, so it proves nothing ({spy})")
    assert all(thread.startswith("subshell-") for thread, _, _ in off_main), spy
    assert all(outcome != "plain context renders right" for _, _, outcome in off_main), (
        "control experiment: a moderngl context owned by the main thread worked from a subshell "
        f"thread; the hazard is gone here ({spy})")


# -- the other notebooks: a control moved by keys and mouse changes its picture; moving back
# -- restores it byte for byte; the same value set from the kernel's main thread (as nbval
# -- does) draws the same picture as the callback run from the browser.

def check_slider(nb: bh.Notebook, description: str) -> None:
    slider = nb.slider(description)
    start_value, start = slider.value, slider.picture()
    key = "ArrowRight" if slider.position < 1.0 else "ArrowLeft"
    back = {"ArrowRight": "ArrowLeft", "ArrowLeft": "ArrowRight"}[key]
    assert slider.press(key) != start_value, f"{key} did not move {description!r}"
    nb.wait_for_change(start, slider)
    assert slider.press(back) == start_value
    nb.wait_for_picture(start, slider, tolerance=0)

    slider.drag_to(0.8 if slider.position < 0.5 else 0.2)
    assert slider.value != start_value, f"dragging did not move {description!r}"
    dragged = nb.wait_for_change(start, slider)
    slider.rerender_on_main_thread()
    nb.wait_for_picture(dragged, slider, tolerance=0)


def check_checkbox(nb: bh.Notebook, description: str) -> None:
    box = nb.checkbox(description)
    start_state, start = box.checked, box.picture()
    assert box.click() != start_state, f"clicking did not toggle {description!r}"
    toggled = nb.wait_for_change(start, box)
    box.rerender_on_main_thread()
    nb.wait_for_picture(toggled, box, tolerance=0)
    assert box.press_space() == start_state, f"Space did not toggle {description!r} back"
    nb.wait_for_picture(start, box, tolerance=0)


def test_parallax_height_scale(open_notebook):
    import tplib.parallax as px

    nb = open_notebook("10_parallax_further.ipynb")  # the sliders with every mode
    nb.run_all()
    check_slider(nb, "height_scale")
    # and the picture is tplib's own render of the values the page shows
    slider = nb.slider("height_scale")
    value = slider.press("ArrowRight" if slider.position < 1.0 else "ArrowLeft")
    h, w = slider.picture().shape[:2]
    camera = px.QuadView(camera_pitch=nb.slider("camera pitch").value,
                         camera_yaw=nb.slider("camera yaw").value)
    expected = px.render(view=camera, mode=nb.dropdown("mode").value, height_scale=value,
                         self_shadow=nb.checkbox("self_shadow").checked, size=(w, h))
    nb.wait_for_picture(expected, slider, tolerance=1)


def _drag_held_down(nb, slider_name, view):
    """Wait until the browser drew the scene of ``view`` (a kernel expression), then drag the
    slider ``slider_name`` for 1.5 s with the button held down and release it: the slider, its
    picture's locator and the formats the picture showed during the drag."""
    slider = nb.slider(slider_name)
    img = slider.picture_locator()
    ready = f"print({view}.preview.ready)"
    for _ in range(100):
        if nb.kernel_exec(ready).strip() == "True":
            break
        nb.page.wait_for_timeout(100)
    assert nb.kernel_exec(ready).strip() == "True", (
        f"the browser did not draw {view}'s scene:\n" + "\n".join(nb.console[-10:]))
    nb.kernel_exec(f"{view}.timings.clear()")
    nb.record_frames(img)
    pressed, _ = slider.drag_slowly(0.9 if slider.position < 0.5 else 0.1, seconds=1.5,
                                    release=False)
    during = [fmt for t, fmt in nb.frames(img) if t > pressed]
    nb.page.mouse.up()
    return slider, img, during


def test_the_preview_draws_while_dragging_and_the_exact_picture_follows(open_notebook):
    """02's height_scale dragged (button down): the browser draws the preview (WebGL2, the
    lab's shaders) and the kernel makes no JPEG draft; after the release the picture is, byte for
    byte, the PNG of tplib's render of the values shown, and the preview is hidden."""
    import tplib.parallax as px
    from tplib.display.image_view import to_png

    nb = open_notebook("02_parallax_mapping.ipynb")
    nb.run_all()
    slider, img, during = _drag_held_down(nb, "height_scale", "parallax_view")
    # (exact pictures may come during the drag: when the page takes a move more than
    # HELD_REST_MS late, the browser says the hand rests)
    assert during.count("preview") >= 2 and "jpeg" not in during, during
    value = slider.value
    camera = px.QuadView(camera_pitch=nb.slider("camera pitch").value,
                         camera_yaw=nb.slider("camera yaw").value)
    expected = px.render("parallax", view=camera, height_scale=value,  # 02: Q4's mode only
                         size=400)
    nb.wait_for_picture(expected, img, tolerance=0)
    assert nb.picture_bytes(img) == to_png(expected)
    assert img.evaluate("img => img.dataset.preview === undefined")  # the exact picture shows
    # picture.css, the widget's _css: the preview's canvas over the picture, hidden now
    styles = img.evaluate("""img => { const s = (e) => getComputedStyle(e);
        const c = img.parentElement.querySelector('canvas.tplib-preview');
        return [s(img.parentElement).position, s(img).display, s(c).position,
                s(c).pointerEvents, s(c).display]; }""")
    assert styles == ["relative", "block", "absolute", "none", "none"], styles
    kinds = eval(nb.kernel_exec("print([t[0] for t in parallax_view.timings])"))
    assert "draft" not in kinds and "final" in kinds, kinds
    # every message the page sent is one of the table's, well-formed (none ignored)
    assert nb.kernel_exec("print(dict(parallax_view.channel.ignored))").strip() == "{}"


@pytest.mark.full
def test_a_weight_dragged_in_05_is_drawn_by_the_browser_then_exactly(open_notebook):
    """05's pillars weight dragged (button down): the kernel extracts each surface and the
    browser draws it (WebGL2, the lab's pass 4), no JPEG; after the release the picture is, byte
    for byte, the PNG of the builder's render at the weight shown."""
    from tplib.lessons.part2.density_builder import DensityBuilder
    from tplib.display.image_view import to_png

    nb = open_notebook("05_density_functions.ipynb")
    nb.run_all()
    slider, img, during = _drag_held_down(nb, DENSITY_WEIGHT, "builder.view")
    assert during.count("preview") >= 2 and "jpeg" not in during, during
    nb.wait_at_rest(img)
    values = eval(nb.kernel_exec(
        "print({n: c.value for n, c in builder.named_controls().items()})"))
    assert values[DENSITY_WEIGHT] == pytest.approx(slider.value)  # the weight the page shows
    builder = DensityBuilder(step="pillars", cells=64, size=(320, 320))  # in this process
    expected = builder._draw(builder.vertices(values=values), values)
    nb.wait_for_picture(expected, img, tolerance=0)
    assert nb.picture_bytes(img) == to_png(expected)
    assert img.evaluate("img => img.dataset.preview === undefined")  # the exact picture shows
    kinds = eval(nb.kernel_exec("print([t[0] for t in builder.view.timings])"))
    assert "surface" in kinds and "draft" not in kinds and kinds[-1] == "final", kinds
    assert nb.kernel_exec("print(dict(builder.view.channel.ignored))").strip() == "{}"


def test_marching_cubes_density_slice(open_notebook):
    nb = open_notebook("03_marching_cubes_passes.ipynb")
    nb.run_all()
    check_slider(nb, "slice")
    from tplib.display import pyvista_view as pvv

    if not pvv.missing():   # the same run: 03's pyvista view of the vertex buffer turns too
        _drag_the_pyvista_view(nb)


DENSITY_TERM, DENSITY_WEIGHT = "pillars", "pillars weight"


def test_density_term_and_weight(open_notebook):
    nb = open_notebook("05_density_functions.ipynb")
    nb.run_all()
    check_checkbox(nb, DENSITY_TERM)
    check_slider(nb, DENSITY_WEIGHT)
    # no stderr may reach the page (a background task's traceback once printed pages there)
    page_errors = nb.stderr_texts()
    assert not page_errors, f"stderr on the page of 05: {page_errors[0][:2000]}"


# -- tplib.display.orbit: dragging on the lab's picture turns the camera, its sliders follow ----------

BOX = "0.8 - max(abs(ws.x), max(abs(ws.y), abs(ws.z)))"  # a box: turning it shows
ORBIT = dict(size=(256, 256), yaw=10, pitch=20)  # and the triplanar style


def test_dragging_the_picture_orbits_and_the_sliders_follow(lab, browser):
    """A drag on the picture turns the camera while it moves (more than one picture before
    the release), the yaw and pitch sliders show where it went, the last picture is the
    full-quality render of those values (tolerance 0), and a key on a slider turns it back."""
    from tplib.display import orbit
    from tplib.marching_cubes import Style, extract

    lab.write_notebook("orbit_test.ipynb", [
        "from tplib.display import orbit\nfrom tplib.marching_cubes import Style, extract\n"
        f"mesh = extract({BOX!r}, bounds=((-1.2,) * 3, (1.2,) * 3), cells=24)\n"
        f"orbit_view = orbit.orbit_render(mesh, style=Style(texturing='triplanar'), **{ORBIT!r})\n"
        "orbit_view"])
    nb = bh.Notebook(lab, browser, "orbit_test.ipynb")
    try:
        nb.run_all()
        mesh = extract(BOX, bounds=((-1.2,) * 3, (1.2,) * 3), cells=24)
        here = orbit.orbit_render(mesh, style=Style(texturing="triplanar"),
                                  **ORBIT)  # the same view, rendered by this process
        yaw, pitch = nb.slider("yaw"), nb.slider("pitch")
        img = yaw.picture_locator()
        nb.wait_for_picture(here.view.image, img, tolerance=0)

        nb.record_frames(img)
        pressed, released = bh.drag_picture(nb, img, dx=120, dy=-40, seconds=1.5)
        during = [t for t, _ in nb.frames(img) if pressed < t <= released]
        assert len(during) > 1, f"{len(during)} picture(s) shown while dragging the picture"
        assert nb.wait_for_frame(img, released, fmt="png") is not None
        nb.wait_at_rest(img)
        values = eval(nb.kernel_exec("print(orbit_view.values())"))
        assert values["yaw"] == pytest.approx(10 - 120 * orbit.DEGREES_PER_PIXEL)
        assert values["pitch"] == pytest.approx(20 - 40 * orbit.DEGREES_PER_PIXEL)
        assert (yaw.value, pitch.value) == (round(values["yaw"]), round(values["pitch"]))
        nb.wait_for_picture(here.picture(values=values), img, tolerance=0)

        value = yaw.press("ArrowRight")
        nb.wait_for_picture(here.picture(values={**values, "yaw": value}), img, tolerance=0)
        ignored = nb.kernel_exec("print(dict(orbit_view.view.channel.ignored))").strip()
        assert ignored == "{}", f"messages of the page ignored as malformed: {ignored}"
    finally:
        nb.close()


# -- tplib.display.pyvista_view: a pyvista mesh drawn by vtk.js, turned by the hand, offline ---

PYVISTA_CELL = ("from tplib.display import pyvista_view as pvv\nfrom tplib.display.view3d import sphere\n"
                "ball = sphere(resolution=24)\nball['position'][:, 0] *= 1.6   # not round: turning it shows\n")


def _canvas_picture(canvas) -> np.ndarray:
    import io

    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(canvas.screenshot())).convert("RGB")).astype(int)


def _drag_the_pyvista_view(nb) -> None:
    """The first pyvista view's canvas shows a mesh, and a drag across it changes its pixels."""
    nb.page.locator(".tplib-pyvista-view iframe").first.scroll_into_view_if_needed()
    canvas = nb.page.frame_locator(".tplib-pyvista-view iframe >> nth=0").locator("canvas")
    canvas.wait_for(state="visible", timeout=60_000)
    deadline = time.monotonic() + bh.PICTURE_TIMEOUT_S
    while (before := _canvas_picture(canvas)).std() < 5:  # the mesh is drawn
        assert time.monotonic() < deadline, "the pyvista view drew nothing"
        time.sleep(0.5)
    box = canvas.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    nb.page.mouse.move(x, y)
    nb.page.mouse.down()
    for step in range(1, 21):
        nb.page.mouse.move(x + 6 * step, y + 2 * step)
        time.sleep(0.02)
    nb.page.mouse.up()
    time.sleep(0.5)
    after = _canvas_picture(canvas)
    changed = np.abs(after - before).max(axis=2) > 16
    assert changed.mean() > 0.01, f"{changed.mean():.2%} of the canvas changed after a drag"
    assert "vtk.js" in nb.page.locator(".tplib-pyvista-view").first.inner_text()


def test_the_pyvista_view_turns_when_dragged_and_fetches_nothing(lab, browser):
    """The view's canvas (vtk.js, in the cell's iframe) shows the mesh, and a drag across it
    changes its pixels; the page asks nothing of any address but the lab's own server."""
    from tplib.display import pyvista_view as pvv

    if pvv.missing():
        pytest.skip(f"not installed: {pvv.missing()}")
    lab.write_notebook("pyvista_test.ipynb", [PYVISTA_CELL + "pvv.pyvista_view(ball, scalars='normal')"])
    nb = bh.Notebook(lab, browser, "pyvista_test.ipynb")
    asked = []
    nb.page.context.on("request", lambda request: asked.append(request.url))
    try:
        nb.run_all()
        _drag_the_pyvista_view(nb)
        away = [url for url in asked if not url.startswith((lab.url, "data:", "blob:", "about:"))]
        assert not away, f"the page asked past the lab's server: {away[:5]}"
    finally:
        nb.close()


def test_without_trame_vtk_the_lab_orbit_view_says_why_and_turns(lab, browser):
    """Where trame-vtk cannot be imported, the cell shows why, and the lab's orbit view of the
    same mesh instead (the picture of tplib.display.view3d.show, exactly): dragging on it
    changes the picture."""
    from tplib.display.view3d import show, sphere

    ball = sphere(resolution=24)
    ball["position"][:, 0] *= 1.6
    here = show(ball, window_size=(256, 192), smooth_shading=True)   # rendered by this process
    lab.write_notebook("pyvista_missing_test.ipynb", [
        PYVISTA_CELL + "pvv.REQUIRED = (*pvv.REQUIRED, 'tplib_no_such_package')\n"
        "view = pvv.pyvista_view(ball, size=(256, 192))\nview"])
    nb = bh.Notebook(lab, browser, "pyvista_missing_test.ipynb")
    try:
        nb.run_all()
        note = nb.page.locator(".tplib-pyvista-fallback")
        assert "tplib_no_such_package" in note.inner_text() and "orbit" in note.inner_text()
        img = nb.picture_locator(0)
        before = nb.wait_for_picture(here.view.image, img, tolerance=0)
        bh.drag_picture(nb, img, dx=80, dy=-20, seconds=1.0)
        nb.wait_for_change(before, img)
    finally:
        nb.close()
