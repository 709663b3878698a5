"""Q11: write a density for a shape, checked against a hidden target by the overlap of the
two solids (intersection over union of the inside corners), never by the formula's text.

* :func:`shape_targets`        the report picture's steps the check can ask for; and
  :data:`NOTEBOOK_TARGET`, notebook 05's shape, which no picture of the report shows: its
  density is in the teacher's key only (``teacher/key/q11.glsl``); tplib stores its solid
  and its pictures (:mod:`tplib.student.references`), never its formula.
* :func:`target_picture`       a target drawn, without its formula.
* :func:`check_density_shape`  the check (a :class:`tplib.student.verdicts.CheckResult`, never a raise).
"""
from __future__ import annotations

import re

import numpy as np

from tplib import gl
from tplib.student import answers
from tplib.student import references
from tplib.student.checks.volumes import density_volume
from tplib.i18n import _
from tplib.student.verdicts import CheckResult
from tplib.marching_cubes import surface_cache as shading
from tplib.marching_cubes.densities import terms
from tplib.camera import OrbitCamera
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
    """The GLSL density of a report step (the notebook's target has none here)."""
    _check_target(target)
    if target == NOTEBOOK_TARGET:
        raise ValueError(f"the density of {NOTEBOOK_TARGET!r} is the teacher's key's; tplib "
                         "stores its solid and pictures only")
    return terms.compose({name: 1.0 for name in shape_targets()[target]})[0]


def _parts_from_lines(body: str) -> dict:
    """``{label: the term's density at the corners}``, one per ``f += …;`` or ``f -= …;`` line
    of a density (the key's target: what ``tools/make_references.py`` measures)."""
    parts = {}
    for line in body.splitlines():
        found = _KEY_TERM.match(line)
        if found:
            sign, expression, label = found.groups()
            parts[label or expression] = density_volume(
                f"return {sign}({expression});", bounds=terms.SHAPE_BOUNDS,
                cells=SHAPE_CELLS).astype(np.float64)
    if not parts:  # a density written otherwise: one part, the whole density
        parts[NOTEBOOK_TARGET] = density_volume(body, bounds=terms.SHAPE_BOUNDS,
                                                cells=SHAPE_CELLS).astype(np.float64)
    return parts


def _masks(parts: dict, ws) -> dict:
    """What the check compares a solid with, from the target's ``parts``: the target's solid
    (``wanted``), for each part the solid without it and with its sign flipped, and the solid
    with each term of the report's composite that is no part of it added."""
    total = sum(parts.values())
    out = {"wanted": total >= 0}
    for label, part in parts.items():
        out[f"without:{label}"] = total - part >= 0
        out[f"flipped:{label}"] = total - 2 * part >= 0
    for name in terms.COMPOSITE:
        spare = terms.TERMS[name].twin(ws)
        if name != "noise" and not _is_a_part(spare, parts):
            out[f"extra:{name}"] = total + spare >= 0
    return out


def measure_target(body: str) -> dict:
    """Q11's stored results for the notebook's target of density ``body`` (the key's): its
    solids (:func:`_masks`, bits packed) and its pictures (:data:`TARGET_VIEWS`)."""
    masks = _masks(_parts_from_lines(body), _corner_positions())
    out = {f"mask:{name}": np.packbits(mask.reshape(-1)) for name, mask in masks.items()}
    vertices = shading.surface(body, bounds=terms.SHAPE_BOUNDS, cells=64)
    for k, view in enumerate(TARGET_VIEWS):
        out[f"picture:{k}"] = render(vertices, size=view["size"],
                                     camera=OrbitCamera(view["yaw"], view["pitch"], up="z"))
    return out


def _target_masks(target: str, ws) -> dict:
    if target != NOTEBOOK_TARGET:
        return _masks({name: terms.TERMS[name].twin(ws) for name in shape_targets()[target]}, ws)
    shape = ws.shape[:3]
    return {name[len("mask:"):]: np.unpackbits(bits)[:np.prod(shape)].reshape(shape).astype(bool)
            for name, bits in references.results("q11").items() if name.startswith("mask:")}


#: the views of the notebook's target that tplib stores (:func:`target_picture`)
TARGET_VIEWS = (dict(size=(300, 300), yaw=35.0, pitch=20.0),
                dict(size=(300, 300), yaw=35.0, pitch=80.0))


def target_picture(target: str = "falloff", *, size=(320, 320), yaw: float = 35.0,
                   pitch: float = 20.0) -> np.ndarray:
    """The target shape of :func:`check_density_shape` drawn (the z axis up), without showing
    its formula.

    Parameters
    ----------
    target : str
        A key of :func:`shape_targets`, or :data:`NOTEBOOK_TARGET` (a stored picture: one of
        :data:`TARGET_VIEWS`).
    size, yaw, pitch
        As in :class:`tplib.camera.OrbitCamera` and :func:`tplib.marching_cubes.render`.

    Returns
    -------
    ndarray (height, width, 4) uint8
    """
    _check_target(target)
    if target == NOTEBOOK_TARGET:
        wanted = dict(size=tuple(size), yaw=float(yaw), pitch=float(pitch))
        for k, view in enumerate(TARGET_VIEWS):
            if wanted == view:
                return references.results("q11")[f"picture:{k}"].copy()
        raise ValueError(f"the target {NOTEBOOK_TARGET!r} is stored as pictures of the views "
                         f"{list(TARGET_VIEWS)} only, got {wanted}")
    vertices = shading.surface(_target_body(target), bounds=terms.SHAPE_BOUNDS, cells=64)
    return render(vertices, size=size, camera=OrbitCamera(yaw, pitch, up="z"))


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
        :data:`NOTEBOOK_TARGET` (notebook 05's, compared with its stored solids).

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
        volume = density_volume(code, bounds=terms.SHAPE_BOUNDS, cells=SHAPE_CELLS)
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
    masks = _target_masks(target, ws)
    wanted = masks["wanted"]
    solid = volume >= 0
    overlap = _overlap(solid, wanted)
    if overlap >= PASS_OVERLAP:
        return answers.passed("q11", _(
            "your solid and the target's overlap at {overlap:.1%} (intersection over union of "
            "the {corners}³ corners).").format(overlap=overlap, corners=SHAPE_CELLS + 1),
            None if target == NOTEBOOK_TARGET  # the key's density: never shown
            else _("the target's density:\n{formula}").format(formula=_target_body(target)))
    extra = np.count_nonzero(solid & ~wanted)
    missing = np.count_nonzero(wanted & ~solid)
    message = _("your solid and the target's overlap at {overlap:.1%} (PASS from {least:.0%}): "
                "{extra} corners solid in yours only, {missing} in the target's "
                "only.").format(overlap=overlap, least=PASS_OVERLAP, extra=extra, missing=missing)
    labels = [name.split(":", 1)[1] for name in masks if name.startswith("without:")]
    for name in labels:
        if _overlap(solid, masks[f"without:{name}"]) >= PASS_OVERLAP:
            return CheckResult(False, _("{message}\nhint: your shape has everything but one "
                                        "term; which part of the target is not in "
                                        "yours?").format(message=message))
        if _overlap(solid, masks[f"flipped:{name}"]) >= PASS_OVERLAP:
            return CheckResult(False, _("{message}\nhint: one term has the wrong sign: the "
                                        "solid is where the density is positive "
                                        "({name}?).").format(message=message, name=name))
    for name in masks:
        if name.startswith("extra:") and _overlap(solid, masks[name]) >= PASS_OVERLAP:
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
