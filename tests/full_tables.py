"""Parametrised tables whose whole runs in CI only (``@pytest.mark.full``, see conftest.py).

:func:`sampled` keeps every ``keep``-th case of a table in the default run, so the README's
``pytest`` still exercises each kind of case, and marks the others ``full``.
"""
from __future__ import annotations

import pytest


def sampled(cases, keep: int, ids=None) -> list:
    """``cases`` as ``pytest.param`` objects: cases ``0, keep, 2*keep, ...`` run by default,
    the others are ``full`` (CI and ``TPLIB_FULL_TESTS=1``).

    Parameters
    ----------
    cases : iterable
        The table's cases (a tuple is one case, not unpacked).
    keep : int
        One case in ``keep`` stays in the default run (1 keeps them all).
    ids : list of str, optional
        The cases' test ids.
    """
    cases = list(cases)
    if keep < 1:
        raise ValueError(f"keep must be at least 1, got {keep!r}")
    ids = list(ids) if ids is not None else [None] * len(cases)
    return [pytest.param(case, id=name, marks=() if i % keep == 0 else pytest.mark.full)
            for i, (case, name) in enumerate(zip(cases, ids))]
