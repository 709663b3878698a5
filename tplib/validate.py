"""Checks of plain numbers at the public API's boundary, with messages that name the fix.

>>> in_range("pitch", 95, -89, 89, " degrees")
Traceback (most recent call last):
ValueError: pitch must be from -89 to 89 degrees, got 95.0
"""
from __future__ import annotations

import math
import numbers

import numpy as np


def is_integer(value) -> bool:
    """An int or a numpy integer, not a bool (``True`` as a count is a slip)."""
    return isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_))


def finite(name: str, value) -> float:
    """``value`` as a float; a ValueError naming ``name`` if it is not a finite number.

    A bool or a str is refused too: ``True`` or ``"0.5"`` is a slip, not a number.  numpy
    scalars (``np.int64(3)``, ``np.float32(0.5)``) are numbers.
    """
    if isinstance(value, (bool, np.bool_, str, bytes)):
        raise ValueError(f"{name} must be a number, got {value!r}")
    try:
        value = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(value):
        raise ValueError(f"{name} must be a finite number, got {value!r}")
    return value


def in_range(name: str, value, lo: float, hi: float, unit: str = "") -> float:
    """``value`` as a float in ``[lo, hi]``; a ValueError with the allowed range otherwise."""
    value = finite(name, value)
    if not lo <= value <= hi:
        raise ValueError(f"{name} must be from {lo:g} to {hi:g}{unit}, got {value!r}")
    return value


PICTURE_SIZE = (8, 4096)
"""The pixels a picture may have each way, in every part: from 8 to 4096."""


def picture_size(size, name: str = "size") -> tuple[int, int]:
    """A picture size as ``(width, height)``: one integer (a square) or two, each from 8 to 4096
    pixels (:data:`PICTURE_SIZE`).

    Raises
    ------
    ValueError
        Not one or two integers, or one outside 8 to 4096.
    """
    low, high = PICTURE_SIZE
    pair = (size, size) if is_integer(size) else size
    try:
        width, height = pair
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be (width, height) or one integer, got {size!r}") from None
    if not (is_integer(width) and is_integer(height)):
        raise ValueError(f"{name} must be integers (width, height), got {size!r}")
    if not (low <= width <= high and low <= height <= high):
        raise ValueError(f"{name} must be from {low} to {high} pixels each way, got {size!r}")
    return int(width), int(height)


def choice(name: str, value, allowed) -> str:
    """``value`` if it is one of ``allowed``; a ValueError listing them otherwise.

    >>> choice("up", "x", ("y", "z"))
    Traceback (most recent call last):
    ValueError: up must be one of 'y', 'z', got 'x'
    """
    if not isinstance(value, str) or value not in allowed:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, allowed))}, got {value!r}")
    return value


def is_number(value) -> bool:
    """A real number: int, float or a numpy scalar of either, not a bool nor a str.

    >>> [is_number(v) for v in (3, 2.5, np.int64(225), np.float32(1.0), True, "3", None)]
    [True, True, True, True, False, False, False]
    """
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))
