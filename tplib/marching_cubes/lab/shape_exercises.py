"""Q11: write a density for a shape, checked against a hidden target by the overlap of the
two solids (intersection over union of the inside corners), never by the formula's text.

* :func:`shape_targets`        the shapes the check can ask for (the report picture's steps,
  and :data:`NOTEBOOK_TARGET`, a shape no picture of the report shows).
* :func:`target_picture`       a target drawn, without its formula.
* :func:`check_density_shape`  the check (a :class:`tplib.checks.CheckResult`, never a raise).
"""
from __future__ import annotations

import numpy as np

from ... import answers, gl
from ...checks import CheckResult
from .. import shading
from ..passes.build_density import build_density
from ..densities import terms
from ..passes.render import render

SHAPE_CELLS = 40  #: cells per side of the grid the shapes are compared on
PASS_OVERLAP = 0.97  #: the intersection over union a density must reach

#: the target of notebook 05's exercise: terms of the report's composite in a combination that
#: no picture of the report shows, and two ticks or more away from each preset of the density
#: builder's menu (the student finds its terms by comparing the builder's picture with the
#: target's: a bar across, an empty core, closed, and no vertical pillar)
NOTEBOOK_TARGET = "q11"
_NOTEBOOK_TERMS = ("horizontal_pillar", "hollow_centre", "falloff")


def shape_targets() -> dict:
    """The shapes Q11's check can ask for: ``{name: its terms, each at weight 1}`` (the
    notebook shows each one drawn, not its formula): the report picture's steps before the
    noise, and :data:`NOTEBOOK_TARGET`."""
    targets = {name: chosen for name, chosen in terms.REPORT_STEPS.items() if "noise" not in chosen}
    targets[NOTEBOOK_TARGET] = _NOTEBOOK_TERMS
    return targets


def target_picture(target: str = "falloff", *, size=(320, 320), yaw: float = 35.0,
                   pitch: float = 20.0) -> np.ndarray:
    """The target shape of :func:`check_density_shape` drawn (the z axis up), without showing
    its formula.

    Parameters
    ----------
    target : str
        A key of :func:`shape_targets`.
    size, yaw, pitch
        As in :func:`tplib.marching_cubes.render`.

    Returns
    -------
    ndarray (height, width, 4) uint8
    """
    targets = shape_targets()
    if target not in targets:
        raise ValueError(f"target must be one of {', '.join(targets)}, got {target!r}")
    body = terms.compose({name: 1.0 for name in targets[target]})[0]
    vertices = shading.surface(body, bounds=terms.SHAPE_BOUNDS, cells=64)
    return render(vertices, size=size, yaw=yaw, pitch=pitch, up="z")


def _corner_positions():
    axes = [np.linspace(lo, hi, SHAPE_CELLS + 1) for lo, hi in zip(*terms.SHAPE_BOUNDS)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)


def _overlap(a, b) -> float:
    union = np.count_nonzero(a | b)
    return 1.0 if union == 0 else np.count_nonzero(a & b) / union


def check_density_shape(code, target: str = "falloff") -> CheckResult:
    """Check the student's GLSL density for Q11 against a target shape, by volume overlap.

    The code is a density in ``ws`` as :func:`tplib.marching_cubes.build_density` takes it
    (an expression, or statements ending in ``return``); pass 1 evaluates it at the
    41³ corners of the report's box.  The solid (density ≥ 0) is compared with the target's:
    PASS when their intersection over union is at least :data:`PASS_OVERLAP`.  A formula that
    differs from the lab's but makes the same solid passes; no formula text is compared.

    Parameters
    ----------
    code : str
    target : str
        A key of :func:`shape_targets` (default ``"falloff"``: pillars, horizontal pillar,
        hollow centre, helix and falloff, the report's shape before the noise; notebook 05
        asks for :data:`NOTEBOOK_TARGET`).

    Returns
    -------
    CheckResult
        PASS, or FAIL with the overlap, where the solids differ and, when it matches, that a
        term is missing, has the wrong sign or is one too many; a compile error on your line.
    """
    targets = shape_targets()
    if target not in targets:
        raise ValueError(f"target must be one of {', '.join(targets)}, got {target!r}")
    early = answers.unrunnable("q11", code)
    if early is not None:
        return early
    try:
        volume = build_density(code, bounds=terms.SHAPE_BOUNDS, cells=SHAPE_CELLS)
    except gl.ShaderError as exc:
        return CheckResult(False, str(exc))
    except Exception as exc:  # the student's answer broke the pass: a FAIL, never a raise
        return CheckResult(False, f"the density could not run: {type(exc).__name__}: {exc}")
    if not np.isfinite(volume).all():
        return CheckResult(False, "your density is not a number (NaN or infinite) at "
                                  f"{np.count_nonzero(~np.isfinite(volume))} corners: guard "
                                  "each 1/length with max(length, 0.001).")
    ws = _corner_positions()
    parts = {name: terms.TERMS[name].twin(ws) for name in targets[target]}
    wanted = sum(parts.values()) >= 0
    solid = volume >= 0
    overlap = _overlap(solid, wanted)
    if overlap >= PASS_OVERLAP:
        formula = terms.compose({name: 1.0 for name in targets[target]})[0]
        return answers.passed("q11", f"your solid and the target's overlap at {overlap:.1%} "
                                     f"(intersection over union of the {SHAPE_CELLS + 1}³ "
                                     "corners).", f"the target's density:\n{formula}")
    extra = np.count_nonzero(solid & ~wanted)
    missing = np.count_nonzero(wanted & ~solid)
    message = (f"your solid and the target's overlap at {overlap:.1%} (PASS from "
               f"{PASS_OVERLAP:.0%}): {extra} corners solid in yours only, {missing} in the "
               "target's only.")
    total = sum(parts.values())
    for name, part in parts.items():
        if _overlap(solid, total - part >= 0) >= PASS_OVERLAP:
            return CheckResult(False, f"{message}\nhint: your shape has everything but one "
                                      f"term; which part of the target is not in yours?")
        if _overlap(solid, total - 2 * part >= 0) >= PASS_OVERLAP:
            return CheckResult(False, f"{message}\nhint: one term has the wrong sign: the "
                                      f"solid is where the density is positive ({name}?).")
    for name in terms.COMPOSITE:
        if name not in parts and name != "noise" and _overlap(
                solid, total + terms.TERMS[name].twin(ws) >= 0) >= PASS_OVERLAP:
            return CheckResult(False, f"{message}\nhint: your shape has one term too many; "
                                      "which part of yours is not in the target?")
    hint = ("your solid is too big: a term that takes matter away is missing"
            if extra > missing else "your solid is too small: a term that adds matter is missing")
    return CheckResult(False, f"{message}\nhint: {hint}.")
