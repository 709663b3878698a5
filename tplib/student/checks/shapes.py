"""Q11: write a density for a shape, checked against a hidden target by the overlap of the
two solids (intersection over union of the inside corners), never by the formula's text.

* :func:`shape_targets`        the report picture's steps the check can ask for; and
  :data:`NOTEBOOK_TARGET`, notebook 05's shape, which no picture of the report shows: its
  density is in the teacher's key only (``teacher/key/q11.glsl``), never handed out here.
* :func:`target_picture`       a target drawn, without its formula.
* :func:`check_density_shape`  the check (a :class:`tplib.student.verdicts.CheckResult`, never a raise).
"""
from __future__ import annotations

import re

import numpy as np

from tplib import gl
from tplib.student import key as _key
from tplib.student import answers
from tplib.i18n import _
from tplib.student.verdicts import CheckResult
from tplib.marching_cubes import surface_cache as shading
from tplib.marching_cubes.passes.build_density import build_density
from tplib.marching_cubes.densities import terms
from tplib.marching_cubes.passes.render import render

SHAPE_CELLS = 40  #: cells per side of the grid the shapes are compared on
PASS_OVERLAP = 0.97  #: the intersection over union a density must reach

#: the target of notebook 05's exercise: terms of the report's composite in a combination that
#: no picture of the report shows, and two ticks or more away from each preset of the density
#: builder's menu (the student finds its terms by comparing the builder's picture with the
#: target's).  Its density is the teacher's key's ``q11``, one ``f += term;`` line per term.
NOTEBOOK_TARGET = "q11"
_KEY_TERM = re.compile(r"^\s*f\s*([+-])=\s*(.+?);\s*(?://\s*(.*))?$")


def shape_targets() -> dict:
    """The report picture's steps Q11's check can ask for, before the noise: ``{name: its
    terms, each at weight 1}``.  The check also takes :data:`NOTEBOOK_TARGET`, whose terms
    are the teacher's key's and are not listed here."""
    return {name: chosen for name, chosen in terms.REPORT_STEPS.items() if "noise" not in chosen}


def _check_target(target: str) -> None:
    names = [*shape_targets(), NOTEBOOK_TARGET]
    if target not in names:
        raise ValueError(f"target must be one of {', '.join(names)}, got {target!r}")


def _target_body(target: str) -> str:
    """The GLSL density of ``target`` (read from the teacher's key for
    :data:`NOTEBOOK_TARGET`)."""
    _check_target(target)
    if target == NOTEBOOK_TARGET:
        return _key.answer(NOTEBOOK_TARGET)
    return terms.compose({name: 1.0 for name in shape_targets()[target]})[0]


def _target_parts(target: str, ws: np.ndarray) -> dict:
    """``{label: the term's density at the corners ws}``, one per term of ``target`` (for the
    key's target: one per ``f += …;`` or ``f -= …;`` line, run by pass 1)."""
    if target != NOTEBOOK_TARGET:
        return {name: terms.TERMS[name].twin(ws) for name in shape_targets()[target]}
    parts = {}
    for line in _target_body(target).splitlines():
        found = _KEY_TERM.match(line)
        if found:
            sign, expression, label = found.groups()
            code = f"return {sign}({expression});"
            parts[label or expression] = build_density(code, bounds=terms.SHAPE_BOUNDS,
                                                       cells=SHAPE_CELLS).astype(np.float64)
    if not parts:  # a key written otherwise: one part, the whole density
        parts[target] = build_density(_target_body(target), bounds=terms.SHAPE_BOUNDS,
                                      cells=SHAPE_CELLS).astype(np.float64)
    return parts


def target_picture(target: str = "falloff", *, size=(320, 320), yaw: float = 35.0,
                   pitch: float = 20.0) -> np.ndarray:
    """The target shape of :func:`check_density_shape` drawn (the z axis up), without showing
    its formula.

    Parameters
    ----------
    target : str
        A key of :func:`shape_targets`, or :data:`NOTEBOOK_TARGET`.
    size, yaw, pitch
        As in :func:`tplib.marching_cubes.render`.

    Returns
    -------
    ndarray (height, width, 4) uint8
    """
    vertices = shading.surface(_target_body(target), bounds=terms.SHAPE_BOUNDS, cells=64)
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
        hollow centre, helix and falloff, the report's shape before the noise), or
        :data:`NOTEBOOK_TARGET` (notebook 05's, from the teacher's key).

    Returns
    -------
    CheckResult
        PASS, or FAIL with the overlap, where the solids differ and, when it matches, that a
        term is missing, has the wrong sign or is one too many; a compile error on your line.
    """
    _check_target(target)
    early = answers.unrunnable("q11", code)
    if early is not None:
        return early
    try:
        volume = build_density(code, bounds=terms.SHAPE_BOUNDS, cells=SHAPE_CELLS)
    except gl.ShaderError as exc:
        return CheckResult(False, str(exc))
    except Exception as exc:  # the student's answer broke the pass: a FAIL, never a raise
        return CheckResult(False, _("the density could not run: {kind}: {error}").format(
            kind=type(exc).__name__, error=exc))
    if not np.isfinite(volume).all():
        return CheckResult(False, _("your density is not a number (NaN or infinite) at {n} "
                                    "corners: guard each 1/length with max(length, "
                                    "0.001).").format(n=np.count_nonzero(~np.isfinite(volume))))
    ws = _corner_positions()
    parts = _target_parts(target, ws)
    wanted = sum(parts.values()) >= 0
    solid = volume >= 0
    overlap = _overlap(solid, wanted)
    if overlap >= PASS_OVERLAP:
        return answers.passed("q11", _(
            "your solid and the target's overlap at {overlap:.1%} (intersection over union of "
            "the {corners}³ corners).").format(overlap=overlap, corners=SHAPE_CELLS + 1),
            None if target == NOTEBOOK_TARGET  # the PASS shows the key's lines: once
            else _("the target's density:\n{formula}").format(formula=_target_body(target)))
    extra = np.count_nonzero(solid & ~wanted)
    missing = np.count_nonzero(wanted & ~solid)
    message = _("your solid and the target's overlap at {overlap:.1%} (PASS from {least:.0%}): "
                "{extra} corners solid in yours only, {missing} in the target's "
                "only.").format(overlap=overlap, least=PASS_OVERLAP, extra=extra, missing=missing)
    total = sum(parts.values())
    for name, part in parts.items():
        if _overlap(solid, total - part >= 0) >= PASS_OVERLAP:
            return CheckResult(False, _("{message}\nhint: your shape has everything but one "
                                        "term; which part of the target is not in "
                                        "yours?").format(message=message))
        if _overlap(solid, total - 2 * part >= 0) >= PASS_OVERLAP:
            return CheckResult(False, _("{message}\nhint: one term has the wrong sign: the "
                                        "solid is where the density is positive "
                                        "({name}?).").format(message=message, name=name))
    for name in terms.COMPOSITE:
        spare = terms.TERMS[name].twin(ws)
        if name != "noise" and not _is_a_part(spare, parts) and _overlap(
                solid, total + spare >= 0) >= PASS_OVERLAP:
            return CheckResult(False, _("{message}\nhint: your shape has one term too many; "
                                        "which part of yours is not in the "
                                        "target?").format(message=message))
    hint = (_("your solid is too big: a term that takes matter away is missing")
            if extra > missing else
            _("your solid is too small: a term that adds matter is missing"))
    return CheckResult(False, _("{message}\nhint: {hint}.").format(message=message, hint=hint))


def _is_a_part(values: np.ndarray, parts: dict) -> bool:
    """Whether ``values`` (a term's twin at the corners) is one of the target's ``parts``."""
    return any(np.allclose(values, part, rtol=1e-3, atol=1e-3) for part in parts.values())
