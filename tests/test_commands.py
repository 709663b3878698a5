"""The two commands: doctor and figures, and the notebook display helpers."""
import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

import tplib.gl as gl
from tplib.display import image_view as widgets
from tplib.lessons.figure_book import write_figures

pytestmark = pytest.mark.gl

# EGL with no driver to load (glvnd finds no vendor, as on a machine without Mesa's EGL),
# here because a variable says so: the advice names it (test_gl_advice: each cause its own)
NO_CONTEXT = {**{k: v for k, v in os.environ.items() if k != "TPLIB_GL_BACKEND"},
              "__EGL_VENDOR_LIBRARY_FILENAMES": "/nonexistent/egl_vendor.json"}


def test_doctor_names_the_renderer_and_passes():
    proc = subprocess.run([sys.executable, "-m", "tplib", "doctor"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    renderer = gl.limits().renderer
    assert renderer in proc.stdout
    assert "max 3D texture size" in proc.stdout and "OK" in proc.stdout


def test_doctor_fails_naming_the_variable_that_leaves_egl_no_driver():
    proc = subprocess.run([sys.executable, "-m", "tplib", "doctor"], capture_output=True,
                          text=True, env=NO_CONTEXT)
    assert proc.returncode == 1
    assert "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json" in proc.stdout
    assert "apt-get install" not in proc.stdout  # the libraries are there


def test_doctor_asks_glx_for_a_context_with_the_x11_backend():
    env = {**os.environ, "TPLIB_GL_BACKEND": "x11", "DISPLAY": ":99"}
    proc = subprocess.run([sys.executable, "-m", "tplib", "doctor"], capture_output=True,
                          text=True, env=env)
    assert proc.returncode == 1
    # x11 really asks GLX for a context (glcontext has no backend *named* x11)
    assert "XOpenDisplay" in proc.stdout and "Cannot find supported backend" not in proc.stdout
    assert "DISPLAY=:99 could not be used" in proc.stdout


def test_doctor_fails_naming_what_the_driver_lacks_when_the_limits_cannot_be_read():
    """A context whose driver lacks an entry point tplib needs is refused, not half used."""
    code = ("import sys, tplib.gl.rawgl as raw\n"
            "def missing(name): raise OSError('the GL driver does not provide glGetIntegerv')\n"
            "raw.get_integer = missing\n"
            "from tplib.__main__ import main\n"
            "sys.exit(main(['doctor']))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert "limits could not be read: the GL driver does not provide glGetIntegerv" in proc.stdout
    assert "lacks the GL driver does not provide glGetIntegerv" in proc.stdout
    assert "apt-get install" not in proc.stdout and "Traceback" not in proc.stderr


def test_figures_without_a_context_prints_the_advice_not_a_traceback(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "tplib", "figures", "--out", str(tmp_path),
                           "--only", "q00_"], capture_output=True, text=True, env=NO_CONTEXT)
    assert proc.returncode == 1
    assert "__EGL_VENDOR_LIBRARY_FILENAMES" in proc.stderr and "Traceback" not in proc.stderr


def test_figures_writes_png_and_contact_sheet(tmp_path):
    paths = write_figures(tmp_path, only="q00_")
    assert [p.name for p in paths] == ["q00_first_picture.png"]
    image = np.asarray(Image.open(paths[0]))
    assert image.shape[0] > 0 and image[..., :3].std() > 10  # not blank
    assert "q00_first_picture.png" in (tmp_path / "index.html").read_text()


def test_figures_unknown_filter_is_an_error(tmp_path):
    with pytest.raises(ValueError, match="no figure name contains"):
        write_figures(tmp_path, only="no-such-figure")


def test_png_round_trip_and_bad_images():
    image = (np.arange(24 * 16 * 3) % 256).astype(np.uint8).reshape(16, 24, 3)
    import io

    back = np.asarray(Image.open(io.BytesIO(widgets.to_png(image))))
    assert np.array_equal(back, image)
    with pytest.raises(ValueError, match="uint8"):
        widgets.to_png(image.astype(float))
    with pytest.raises(ValueError, match="shape"):
        widgets.to_png(np.zeros((4, 4, 2), np.uint8))


def test_image_view_keeps_last_good_picture_on_error():
    good = np.full((8, 8, 3), 200, np.uint8)
    view = widgets.ImageView(good)
    png = view.image_widget.value

    def broken():
        raise ValueError("height_scale must be >= 0")

    assert view.update(broken) is False
    assert view.image_widget.value == png
    assert "height_scale must be" in view.error.value
    assert view.update(lambda: good[::-1] // 2) is True
    assert view.error.value == ""
    png = view.image_widget.value
    # a render that returns floats is shown as an error too, not raised into a callback
    assert view.update(lambda: good / 255.0) is False
    assert view.image_widget.value == png and "expected a uint8 image" in view.error.value


@pytest.mark.parametrize("args, message", [
    (("45", 64), "light_angle must be a number, got '45'"),
    ((True, 64), "light_angle must be a number, got True"),
    ((float("inf"), 64), "light_angle must be a finite number"),
    ((45.0, True), "size must be one integer"),
    ((45.0, 4), "size must be from 8 to 4096 pixels each way, got 4"),
])
def test_first_picture_refuses_bad_input_with_the_allowed_values(args, message):
    from tplib.lessons.start_here import first_picture

    with pytest.raises(ValueError, match=message.replace("(", r"\(")):
        first_picture(*args)


def test_figures_refuses_a_figure_that_is_not_a_uint8_image(tmp_path, monkeypatch):
    from tplib.lessons import figure_book as figures

    bad = figures.Figure("q99_float_image", "returns floats", lambda: np.zeros((4, 4, 3)))
    monkeypatch.setitem(figures._REGISTRY, bad.name, bad)
    with pytest.raises(ValueError, match="figure q99_float_image: expected a uint8 image"):
        figures.write_figures(tmp_path, only="q99_")
    assert not (tmp_path / "q99_float_image.png").exists()


def test_image_view_shows_the_picture_at_its_own_width():
    """An <img> without a width is stretched to the cell's width in JupyterLab."""
    view = widgets.ImageView(np.zeros((10, 37, 3), np.uint8))
    assert view.image_widget.layout.width == "37px"
    view.show(np.zeros((10, 52, 3), np.uint8))
    assert view.image_widget.layout.width == "52px"
    assert widgets.ImageView(np.zeros((10, 37, 3), np.uint8), width=320).image_widget.layout.width == "320px"


def test_interact_shows_whole_descriptions():
    import ipywidgets as w

    slider = w.FloatSlider(description="camera pitch")
    widgets.interact(lambda pitch: np.zeros((4, 4, 3), np.uint8), {"pitch": slider})
    assert slider.style.description_width == "initial"
