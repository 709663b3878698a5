"""The first picture of ``00_start_here.ipynb``: a Phong-lit sphere drawn offscreen, the
measurement of its highlight and the page's small exercise."""
from __future__ import annotations

import math

import numpy as np

from . import gl
from .checks import CheckResult, waiting
from .validate import finite, is_integer, is_number, picture_size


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
        return waiting("set my_angle in the cell above to a light angle in degrees, then run "
                       "the cell again.")
    if not is_number(angle) or not math.isfinite(angle):  # numpy scalars are numbers
        return CheckResult(False, f"my_angle must be a number of degrees, got {angle!r}.")
    measured = highlight_angle(first_picture(angle, 256))
    off = abs((measured - TARGET_HIGHLIGHT + 180) % 360 - 180)
    if off < TOLERANCE:
        return CheckResult(True, f"the highlight is at {measured:.0f}°, bottom-left of the sphere.")
    return CheckResult(False, f"the highlight is at {measured:.0f}°, {off:.0f}° away from the "
                              f"bottom-left ({TARGET_HIGHLIGHT:.0f}°: 0° is right, 90° top). "
                              "Look back at the measurement above: how does the highlight's "
                              "direction follow the light's?")
