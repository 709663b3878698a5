"""Checks of the students' answers for Part 2 (Q5-Q8).

Each check runs the student's answer on test cases and returns a
:class:`tplib.checks.CheckResult` (shown as PASS or FAIL plus a hint).  A check never raises
because of the answer: an exception becomes a FAIL whose hint quotes it, so an exercise cell
runs top to bottom as shipped.
"""
from __future__ import annotations

import numpy as np

from ...checks import CheckResult, waiting
from .. import tables


def _cases_to_try(rng):
    """Corner densities covering every case, plus samples exactly 0."""
    for case in range(256):
        yield [(1.0 if case >> c & 1 else -1.0) * rng.uniform(0.1, 2.0) for c in range(8)]
    for _ in range(64):
        values = rng.normal(size=8)
        values[rng.integers(8)] = 0.0
        yield list(values)


def check_cube_case(student_cube_case) -> CheckResult:
    """Check the student's ``cube_case(corner_densities) -> int`` on all 256 cases.

    Parameters
    ----------
    student_cube_case : callable
        Takes a list of 8 floats, the corner densities in the corner order of
        :mod:`tplib.marching_cubes.tables`, and returns the case 0-255: bit ``c`` set when
        corner ``c`` is inside (density >= 0), as the geometry shader of ``list_triangles``
        forms it.  Tried on every case and on 64 cells with a corner exactly at 0.

    Returns
    -------
    CheckResult
        PASS, or FAIL naming the first wrong cell with a hint for the usual mistake (bits
        inverted, bit order reversed, ``> 0`` instead of ``>= 0``, not an int) or the
        exception raised.
    """
    rng = np.random.default_rng(0)
    for values in _cases_to_try(rng):
        expected = tables.cube_case(values)
        try:
            got = student_cube_case(list(values))
        except Exception as exc:  # the student's bug, reported as a hint
            return CheckResult(False, f"your function raised {type(exc).__name__}: {exc}")
        if not isinstance(got, (int, np.integer)) or got != expected:
            if _always_zero(student_cube_case):
                return waiting("cube_case in the cell above returns 0 for every cell, as shipped: "
                               "write the loop over the 8 corners where '# your code here' is, "
                               "then run the cell again.")
            return CheckResult(False, f"corners {np.round(values, 3).tolist()}: expected case "
                                      f"{expected}, got {got!r}.\nhint: "
                                      + _hint(values, got, expected))
    return CheckResult(True, "all 256 cases right, and corners exactly at 0 count as inside")


def _always_zero(student_cube_case) -> bool:
    """True when the answer gives case 0 for every cell: the exercise's shipped placeholder."""
    try:
        return all(student_cube_case(list(v)) == 0 for v in _cases_to_try(np.random.default_rng(0)))
    except Exception:  # raised, or not a number: an answer, judged by the check
        return False


def _hint(values, got, expected) -> str:
    if not isinstance(got, (int, np.integer)):
        return "return an int from 0 to 255"
    if got == 255 - expected:
        return "the bits are inverted: bit c is set when corner c is INSIDE (density >= 0)"
    reversed_bits = int(f"{expected:08b}"[::-1], 2)
    if got == reversed_bits:
        return "the bit order is reversed: corner c gives bit c, i.e. 2**c (corner 0 is bit 0)"
    if 0.0 in values and got == sum(1 << c for c in range(8) if values[c] > 0):
        return "a corner exactly at density 0 counts as inside: compare with >= 0, not > 0"
    return ("look at how list_triangles.geom forms cube_case: one bit per corner, bit c "
            "(worth 2**c) set when corner c has density >= 0")
