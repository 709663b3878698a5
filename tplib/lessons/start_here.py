"""What ``00_start_here.ipynb`` shows: the setup's report, a Phong-lit sphere drawn offscreen, a
first 3D view, the measurement of the highlight and the page's small exercise.
"""
from __future__ import annotations

import math

import numpy as np

from tplib import gl
from tplib.student.verdicts import CheckResult, waiting
from tplib.i18n import _
from tplib.validate import finite, is_integer, is_number, picture_size
from tplib.display.image_view import ImageView, interact
from tplib.lessons.figure_book import figure

__all__ = ["ImageView", "check_highlight", "first_picture", "highlight_angle", "highlight_side",
           "interact", "light_slider", "setup_report", "sphere_3d"]


def setup_report() -> str:
    """The OpenGL context's renderer, version and the limits the lab depends on, as lines to
    print (creating the kernel's one offscreen context the first time).

    Raises
    ------
    RuntimeError
        No OpenGL 4.3 context could be made; the message says what to install
        (:func:`tplib.gl.limits`).
    """
    lim = gl.limits()
    return _("renderer      : {renderer}\n"
             "OpenGL version: {version}\n"
             "max 3D texture: {texture}^3 texels   (marching cubes, Q5)\n"
             "geometry shader output vertices: {geometry}   (list_triangles, Q5)\n"
             "transform feedback components  : {feedback}   (gen_vertices, Q5)").format(
        renderer=lim.renderer, version=lim.version, texture=lim.max_3d_texture_size,
        geometry=lim.max_geometry_output_vertices,
        feedback=lim.max_transform_feedback_interleaved_components)


#: the shader files of the first picture
def sphere_3d():
    """A sphere in the 3D view Part 2 uses for its meshes (:func:`tplib.display.view3d.show`: the lab's
    render pass, turned by dragging)."""
    from tplib.display import view3d

    return view3d.show(view3d.sphere(radius=1.0, resolution=48), color="#d9733a",
                       smooth_shading=True, window_size=(360, 280))


def light_slider():
    """00's slider: ``light_angle`` from 0° to 360°, 45° to start (:func:`first_picture`)."""
    import ipywidgets as w

    return w.IntSlider(value=45, min=0, max=360, step=5, description="light_angle")


def first_picture(light_angle: float = 45.0, size: int = 256) -> np.ndarray:
    """A sphere lit from ``light_angle`` degrees (0 = from the right, 90 = from the top).

    Parameters
    ----------
    light_angle : float
        Direction of the light in the picture plane, in degrees.
    size : int
        Width and height in pixels, 8 to 4096.

    Returns
    -------
    ndarray, shape (size, size, 4), uint8

    Raises
    ------
    ValueError
        ``light_angle`` not a finite number, or ``size`` not an integer from 8 to 4096.
    """
    if not is_integer(size):
        raise ValueError(f"size must be one integer (the picture is square), got {size!r}")
    size, _ = picture_size(size)
    a = math.radians(finite("light_angle", light_angle))
    light = (math.cos(a), math.sin(a), 0.8)
    return gl.call(_draw, light, int(size))


def _draw(ctx, light, size):
    prog = gl.program(ctx, vertex="common/fullscreen.vert", fragment="start/first_picture.frag")
    prog["light_dir"].value = light
    return gl.fullscreen_pass(ctx, prog, (size, size))


def highlight_angle(image: np.ndarray) -> float:
    """Direction, in degrees (0 = right, 90 = top), of the brightest pixel of ``image`` seen
    from the picture's centre: where the specular highlight of :func:`first_picture` is.

    Parameters
    ----------
    image : ndarray (H, W, 3 or 4)
        A picture, rows top to bottom.
    """
    brightness = np.asarray(image)[..., :3].astype(float).sum(axis=2)
    row, col = np.unravel_index(np.argmax(brightness), brightness.shape)
    h, w = brightness.shape
    return float(np.degrees(np.arctan2((h - 1) / 2 - row, col - (w - 1) / 2)) % 360)


def highlight_side(image: np.ndarray) -> str:
    """``"right"``, ``"top"``, ``"left"`` or ``"bottom"``: the side of the sphere where the
    highlight of ``image`` is (:func:`highlight_angle`, to the nearest quarter turn)."""
    return ("right", "top", "left", "bottom")[int(((highlight_angle(image) + 45) % 360) // 90)]


#: where 00's exercise wants the highlight: the bottom-left of the sphere, and how close
TARGET_HIGHLIGHT, TOLERANCE = 225.0, 10.0


def check_highlight(angle) -> CheckResult:
    """Check 00's exercise: a light angle that puts the highlight at the bottom-left.

    The picture is drawn with ``light_angle=angle`` and its highlight measured
    (:func:`highlight_angle`).

    Parameters
    ----------
    angle : float
        The student's ``light_angle`` in degrees; ``...`` (as shipped): waiting.

    Returns
    -------
    CheckResult
        PASS, FAIL with the measured direction, or WAITING for the shipped ``...``.
    """
    if angle is None or angle is Ellipsis:
        return waiting(_("set my_angle in the cell above to a light angle in degrees, then run "
                         "the cell again."))
    if not is_number(angle) or not math.isfinite(angle):  # numpy scalars are numbers
        return CheckResult(False, _("my_angle must be a number of degrees, got {angle!r}.")
                           .format(angle=angle))
    measured = highlight_angle(first_picture(angle, 256))
    off = abs((measured - TARGET_HIGHLIGHT + 180) % 360 - 180)
    if off < TOLERANCE:
        return CheckResult(True, _("the highlight is at {measured:.0f}°, bottom-left of the "
                                   "sphere.").format(measured=measured))
    # the measured angle and the convention, not the target: "N° away from 225°" was the
    # answer in one try
    return CheckResult(False, _(
        "the highlight is at {measured:.0f}°, not at the bottom-left (0° is right, 90° top). "
        "Move the slider above and watch: how does the highlight's direction follow the "
        "light's?").format(measured=measured))


@figure("q00_first_picture", "The first offscreen picture: a Phong-lit sphere (00_start_here)")
def _first_picture():
    return first_picture(45.0, 256)
