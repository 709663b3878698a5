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

    A bool or a str is refused too: ``True`` or ``"0.5"`` is a slip, not a number.
    """
    if isinstance(value, (bool, str, bytes)):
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
