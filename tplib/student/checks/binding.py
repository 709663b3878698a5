"""Q7's check: the host calls that make each sampler of ``list_triangles`` read its texture.

The student writes the calls, in order, as a list of tuples; :func:`bind` plays them on GL's
binding model (the active unit, a texture per target on each unit, an integer per sampler
uniform), the way the GL specification has it, and :func:`check_texture_calls` compares what
each sampler then reads with what the pass needs.  Any units pass, so the answer is not a
choice among a few: the lesson is the model, and a FAIL says what each sampler read and why.

The three forms of a call (each a tuple)::

    ("glActiveTexture", "GL_TEXTUREn")        # or "GL_TEXTURE0 + n": the enum of unit n
    ("glBindTexture", target, texture)        # "GL_TEXTURE_2D" or "GL_TEXTURE_3D", a TEXTURES name
    ("glUniform1i", sampler, value)           # a SAMPLERS name, then an int
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

from tplib.i18n import _
from tplib.student import answers
from tplib.student.verdicts import CheckResult

#: the host's textures for pass 2: name -> (target, what it holds)
TEXTURES = {"volume": "GL_TEXTURE_3D", "counts": "GL_TEXTURE_2D", "table": "GL_TEXTURE_2D"}
#: the samplers of ``list_triangles.geom``: name -> (the target its type reads, the texture
#: the pass needs it to read)
SAMPLERS = {"density": ("GL_TEXTURE_3D", "volume"),
            "case_triangles": ("GL_TEXTURE_2D", "counts"),
            "triangle_table": ("GL_TEXTURE_2D", "table")}
#: the unit pass 1 leaves active: a host that never calls glActiveTexture binds there
START_UNIT = 3
UNITS = 16  #: texture units the check's GL has (GL 4.3 guarantees at least 16 per stage)

_UNIT = re.compile(r"^\s*GL_TEXTURE(?:(\d+)|0\s*\+\s*(\d+))\s*$")


@dataclass
class BindingState:
    """GL's texture-binding state as the calls leave it."""

    active: int = START_UNIT
    bound: dict = field(default_factory=dict)      # (unit, target) -> texture
    uniforms: dict = field(default_factory=dict)   # sampler -> int
    errors: list = field(default_factory=list)     # what GL refused, in the lesson's words
    where: dict = field(default_factory=dict)      # texture -> units it was bound on
    refused: set = field(default_factory=set)      # samplers whose glUniform1i GL refused


def _call_error(k, call) -> str | None:
    """A FAIL message when call ``k`` is not one of the three forms, else None."""
    forms = _("each call is a tuple: (\"glActiveTexture\", \"GL_TEXTUREn\"), (\"glBindTexture\", "
              "target, texture) or (\"glUniform1i\", sampler, value)")
    if not isinstance(call, (tuple, list)) or not call or not isinstance(call[0], str):
        return _("call {k}: {forms}; got {call!r}.").format(k=k, forms=forms, call=call)
    name, args = call[0], tuple(call[1:])
    if name == "glActiveTexture" and len(args) == 1:
        return None
    if name == "glBindTexture" and len(args) == 2:
        if args[1] not in TEXTURES:
            return _("call {k}: the host's textures are {names}; got {texture!r}.").format(
                k=k, names=", ".join(TEXTURES), texture=args[1])
        if args[0] not in ("GL_TEXTURE_2D", "GL_TEXTURE_3D"):
            return _("call {k}: the targets here are GL_TEXTURE_2D and GL_TEXTURE_3D; got "
                     "{target!r}.").format(k=k, target=args[0])
        return None
    if name == "glUniform1i" and len(args) == 2:
        if args[0] not in SAMPLERS:
            return _("call {k}: the samplers of list_triangles are {names}; got {name!r}.").format(
                k=k, names=", ".join(SAMPLERS), name=args[0])
        return None
    return _("call {k}: {forms}; got {call!r}.").format(k=k, forms=forms, call=call)


def bind(calls) -> tuple[BindingState | None, str | None]:
    """Play ``calls`` on GL's binding model.

    Returns
    -------
    (BindingState, None), or (None, message) when a call is not one of the three forms.
    What GL itself refuses (a wrong enum, a texture bound to another target, a uniform that
    is not an int) is recorded in ``state.errors`` and the call ignored, as GL does.
    """
    state = BindingState()
    for k, call in enumerate(calls):
        message = _call_error(k, call)
        if message is not None:
            return None, message
        name, args = call[0], tuple(call[1:])
        if name == "glActiveTexture":
            found = _UNIT.match(args[0]) if isinstance(args[0], str) else None
            unit = None if found is None else int(found.group(1) or found.group(2))
            if unit is None or unit >= UNITS:
                state.errors.append(_(
                    "call {k}: glActiveTexture({arg!r}) is refused (GL_INVALID_ENUM) and the "
                    "active unit stays {unit}: glActiveTexture takes a unit's enum, "
                    "GL_TEXTURE0 to GL_TEXTURE{last}, not a number").format(
                    k=k, arg=args[0], unit=state.active, last=UNITS - 1))
                continue
            state.active = unit
        elif name == "glBindTexture":
            target, texture = args
            if TEXTURES[texture] != target:
                state.errors.append(_(
                    "call {k}: glBindTexture({target}, {texture}) is refused "
                    "(GL_INVALID_OPERATION): {texture} was made a {own} texture, and a texture "
                    "keeps its target").format(k=k, target=target, texture=texture,
                                               own=TEXTURES[texture][11:]))
                continue
            state.bound[state.active, target] = texture
            state.where.setdefault(texture, []).append(state.active)
        else:
            sampler, value = args
            if isinstance(value, bool) or not isinstance(value, int):
                state.errors.append(_(
                    "call {k}: glUniform1i({sampler}, {value!r}): a sampler uniform takes an "
                    "int, the number of a unit (what the enum of glActiveTexture is not); "
                    "{sampler} keeps {old}").format(k=k, sampler=sampler, value=value,
                                                    old=state.uniforms.get(sampler, 0)))
                state.refused.add(sampler)
                continue
            if not 0 <= value < UNITS:
                state.errors.append(_(
                    "call {k}: glUniform1i({sampler}, {value}) is refused (GL_INVALID_VALUE): "
                    "this GL has units 0 to {last}").format(k=k, sampler=sampler, value=value,
                                                            last=UNITS - 1))
                state.refused.add(sampler)
                continue
            state.uniforms[sampler] = value
    return state, None


def reads(state: BindingState) -> dict[str, tuple[int, str | None]]:
    """``{sampler: (unit, texture or None)}``: what each sampler reads at the draw."""
    out = {}
    for sampler, (target, _needed) in SAMPLERS.items():
        unit = state.uniforms.get(sampler, 0)
        out[sampler] = unit, state.bound.get((unit, target))
    return out


def _clashes(read) -> list[str]:
    """Samplers of different types on one unit: the draw is refused (GL_INVALID_OPERATION)."""
    by_unit = {}
    for sampler, (unit, _texture) in read.items():
        by_unit.setdefault(unit, []).append(sampler)
    return [_("{names} read unit {unit}, but a sampler3D and an isampler2D may not share a "
              "unit: the draw is refused (GL_INVALID_OPERATION)").format(
        names=_(" and ").join(names), unit=unit)
        for unit, names in by_unit.items()
        if len({SAMPLERS[n][0] for n in names}) > 1]


def _why(sampler, unit, texture, state) -> str:
    """Why ``sampler`` reads ``texture`` (or nothing) on ``unit`` instead of its own."""
    needed = SAMPLERS[sampler][1]
    if sampler not in state.uniforms and sampler in state.refused:
        cause = _("GL refused its glUniform1i, so it holds 0, the default").format(
            sampler=sampler)
    elif sampler not in state.uniforms:
        cause = _("{sampler} was never given a unit, so it holds 0, the default").format(
            sampler=sampler)
    elif needed not in state.where:
        cause = _("{texture} was never bound").format(texture=needed)
    elif unit not in state.where[needed]:
        cause = _("{texture} was bound on unit {units}, the unit active at that moment").format(
            texture=needed, units=", ".join(map(str, state.where[needed])))
    else:
        cause = _("{texture} was bound there, then another texture of the same target "
                  "took its place on that unit").format(texture=needed)
    what = texture if texture is not None else _("nothing")
    return _("{sampler} reads unit {unit}, where it finds {what}: {cause}").format(
        sampler=sampler, unit=unit, what=what, cause=cause)


def check_texture_calls(calls) -> CheckResult:
    """Check the student's answer to Q7: the host calls, in order, after which pass 2's draw
    finds ``density`` reading ``volume``, ``case_triangles`` reading ``counts`` and
    ``triangle_table`` reading ``table``.

    The program is in use (``glUseProgram`` done); pass 1 left ``GL_TEXTURE3`` active
    (:data:`START_UNIT`); the sampler uniforms hold 0, GL's default.  Any units the student
    chooses pass.

    Parameters
    ----------
    calls : list of tuple
        See the module's docstring for the three forms.

    Returns
    -------
    CheckResult
        PASS; FAIL saying what GL refused and, sampler by sampler, what it read and why;
        WAITING as shipped.
    """
    if answers.untouched(calls) or (isinstance(calls, (list, tuple)) and (
            not calls or all(answers.untouched(c) for c in calls))):
        return answers.waiting("q07")
    if not isinstance(calls, (list, tuple)):
        return CheckResult(False, _("answer with a list of calls, each a tuple, got {kind}.")
                           .format(kind=type(calls).__name__))
    state, message = bind(calls)
    if message is not None:
        return CheckResult(False, message)
    read = reads(state)
    clashes = _clashes(read)
    wrong = [_why(s, unit, texture, state) for s, (unit, texture) in read.items()
             if texture != SAMPLERS[s][1]]
    if not wrong and not clashes and not state.errors:
        return answers.passed("q07", _("{reads}: the draw finds each table where its sampler "
                                       "looks.").format(reads="; ".join(
                                           _("{sampler} reads {texture} on unit {unit}").format(
                                               sampler=s, texture=t, unit=u)
                                           for s, (u, t) in read.items())))
    said = [*state.errors, *clashes, *wrong]
    return CheckResult(False, _("after your calls:\n- {said}.\nhint: three pieces of state "
                                "decide what a sampler reads: the unit its uniform holds, the "
                                "texture bound on that unit for its type's target, and which "
                                "unit was active when that texture was bound.").format(
        said=";\n- ".join(said)))
