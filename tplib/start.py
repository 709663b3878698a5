"""The first picture of ``00_start_here.ipynb``: a Phong-lit sphere drawn offscreen."""
from __future__ import annotations

import math

import numpy as np

from . import gl
from .validate import finite, is_integer, picture_size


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
