"""The two hazards of sharing a kernel with pyvista and with JupyterLab's subshells.

(i) VTK's offscreen EGL window shares the EGL display with moderngl: creating the first
pyvista plotter or closing the last one terminates the display.  A context that is current on
no thread at that moment dies with it and later renders are black or fail.  tplib's context
lives on its own thread and stays current there, so it survives.

(ii) An OpenGL context is current on one thread; widget callbacks arrive on other threads.
:func:`tplib.gl.call` runs every render on the GL thread, so the caller's thread does not
matter.  (The real-browser side of this is ``tests/notebooks/test_browser.py``.)

The control experiment (:func:`test_control_a_plain_context_breaks_after_pyvista`) shows that
(i) is real on this machine: the same steps with a plain moderngl context, made and used on the
main thread as usual, end in ``moderngl.Error: cannot create renderbuffer`` after the plotters
are closed.  It runs in a subprocess so that this process's EGL display is not the one broken.
"""
from __future__ import annotations

import subprocess
import sys
import textwrap
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from plain_context import PLAIN_CONTEXT
from tplib import gl
from tplib.lessons.start_here import first_picture

pytestmark = pytest.mark.gl

SIZE = 96


def _check_picture(image: np.ndarray) -> None:
    """Not black, not one flat colour: the sphere is there."""
    assert image.shape == (SIZE, SIZE, 4) and image.dtype == np.uint8
    assert image[..., :3].max() > 100, "the picture is black"
    assert len(np.unique(image[..., 0])) > 20, "the picture is one flat colour"


def _pyvista_sphere(pv):
    plotter = pv.Plotter(off_screen=True, window_size=(64, 64))
    plotter.add_mesh(pv.Sphere(), color="white")
    return plotter


def test_render_survives_pyvista_plotters_created_and_closed():
    pv = pytest.importorskip("pyvista")
    before = first_picture(30.0, SIZE)
    _check_picture(before)

    shots = []
    for _ in range(3):  # each time the first plotter is created and the last one closed
        plotter = _pyvista_sphere(pv)
        shots.append(plotter.screenshot(return_img=True))
        plotter.close()
        assert np.array_equal(first_picture(30.0, SIZE), before), "a render between plotters changed"
    first, second = _pyvista_sphere(pv), _pyvista_sphere(pv)  # two open at once, closed in turn
    shots.append(second.screenshot(return_img=True))
    first.close()
    second.close()

    after = first_picture(30.0, SIZE)
    assert np.array_equal(after, before), "the render after pyvista differs from the one before"
    assert not np.array_equal(first_picture(120.0, SIZE), before), "renders no longer follow their input"
    for shot in shots:  # and VTK drew its sphere each time
        assert len(np.unique(shot.reshape(-1, shot.shape[-1]), axis=0)) > 10


def test_render_from_other_threads_equals_main_thread():
    angles = [0.0, 45.0, 90.0, 135.0, 200.0, 315.0]
    reference = {a: first_picture(a, SIZE) for a in angles}
    for image in reference.values():
        _check_picture(image)

    result = {}
    worker = threading.Thread(target=lambda: result.setdefault("one", first_picture(45.0, SIZE)))
    worker.start()
    worker.join()
    assert np.array_equal(result["one"], reference[45.0])

    with ThreadPoolExecutor(max_workers=4) as pool:  # several threads asking at once
        images = list(pool.map(lambda a: first_picture(a, SIZE), angles * 2))
    for angle, image in zip(angles * 2, images):
        assert np.array_equal(image, reference[angle]), f"light_angle={angle} differs off the main thread"
    assert not gl.on_gl_thread()


CONTROL = (
    "import os\n"
    "os.environ.setdefault('VTK_DEFAULT_OPENGL_WINDOW', 'vtkEGLRenderWindow')\n"
    + PLAIN_CONTEXT + textwrap.dedent("""
    import pyvista as pv
    before = _plain_render()
    for _ in range(2):
        plotter = pv.Plotter(off_screen=True, window_size=(64, 64))
        plotter.add_mesh(pv.Sphere()); plotter.screenshot(); plotter.close()
    try:
        print("same" if np.array_equal(_plain_render(), before) else "differs")
    except Exception as exc:
        print(f"fails: {exc}")
"""))


def test_control_a_plain_context_breaks_after_pyvista():
    """Without tplib's GL thread the hazard (i) happens here: the test above is not vacuous."""
    pytest.importorskip("pyvista")
    out = subprocess.run([sys.executable, "-c", CONTROL], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    outcome = out.stdout.strip().splitlines()[-1]
    assert outcome != "same", (
        "control experiment: a plain moderngl context survived pyvista's plotters on this machine, "
        "so hazard (i) does not occur here and the interleaving test proves less")
