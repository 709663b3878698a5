"""The exercises' answers: where each GLSL exercise's blank is, a listing of its shader file,
what a PASS said, shown again once the student's check really passed, and a teacher's hand-out.

The GLSL exercises (Q1, Q4, Q5, Q6, Q9, Q10, Q12) are ``#begin snippet NAME`` ... ``#end
snippet`` blocks of the lab's own shader files, which hold only the blank (a comment saying
whose code goes there).  The reference answers live in the teacher's key only (``teacher/key/``
of the course's checkout, and the grader's ``tplib-teacher``: :mod:`tplib.student.key`); nothing
a student installs holds one.  The passes draw the lab without a step until the student's own
lines for it passed (:mod:`tplib.student.blocks`), and a check runs the student's code in the
block (:mod:`tplib.gl.shaders`) and compares what it does with the key's stored results
(:mod:`tplib.student.references`).

:func:`listing` shows a shader file with its blank; a check's PASS (:func:`passed`, called by
the check itself) says what was measured, never the answer; :func:`reveal` shows that again,
after running the question's check once more on the answer that passed, so calling
:func:`passed` by hand unlocks nothing.  A teacher can hand a stuck student one question's
lines (``python -m tplib key --question qNN --student NAME``): :func:`use_handout` loads them,
they draw the pictures, and that question earns 0.

Every check turns the untouched placeholder of its exercise cell into :func:`waiting` (no
answer yet), not into a FAIL.
"""
from __future__ import annotations

import importlib
import json
import re
import sys
from tplib import gl
from tplib.student import blocks as _blocks
from tplib.student import references
from tplib.student.verdicts import CheckResult
from tplib.student.verdicts import waiting as checks_waiting
from tplib.gl.shaders import read_shader
from tplib.i18n import N_, _
from tplib.validate import is_integer
from tplib.student.predictions import held, predict  # noqa: F401  (notebooks: answers.predict / answers.held)
from tplib.student.handouts import use_handout  # noqa: F401  (notebooks: answers.use_handout)

#: question -> (shader file, block name) of the GLSL exercises
BLOCKS = {
    "q01": ("parallax/quad.frag", "normal_lighting"),
    "q04": ("parallax/parallax.glsl", "parallax_offset"),
    "q05": ("marching_cubes/list_triangles.geom", "case_index"),
    "q06": ("common/slice.vert", "slice_layer"),
    "q09": ("marching_cubes/include/vertex.glsl", "gradient_normal"),
    "q10": ("marching_cubes/include/vertex.glsl", "edge_interpolation"),
    "q12": ("marching_cubes/render.frag", "triplanar_blend"),
}

#: the hints of each exercise, in the order a notebook shows them (one more each time the
#: student asks); the last one points at the idea, never at the code.  Marked for the
#: catalogue here (:func:`~tplib.i18n.N_`), looked up when shown (:func:`hint`)
HINTS = {
    "q01": (N_("The normal map stores a unit vector per texel as a colour: each channel in 0..1."),
            N_("Each byte b of the normal map was written from a component n in −1..1 as "
               "b = 127·n + 128 (tplib's textures.py); texture() reads it as b / 255, in 0..1."),
            N_("light_dir and view_dir are in tangent space, like the normal map's normals; "
               "phong(base, n, l, v, shininess) wants all three there and of length 1.")),
    "q02": (N_("Write E1 = ΔU1·T + ΔV1·B and E2 = ΔU2·T + ΔV2·B as one matrix equation."),
            N_("The 2 × 2 matrix is [[ΔU1, ΔV1], [ΔU2, ΔV2]]: what is its inverse?"),
            N_("Invert it with its determinant, then check your T on the lab's first triangle, "
               "where it is (2, 0, 0).")),
    "q03": (N_("Read quad.vert: which matrix multiplies each value before it is written?"),
            N_("Turn the quad with the rotation slider: which varyings change for the same texel?"),
            N_("The rows of TBN are T, B and N: the components of TBN · v are v's components "
               "along which three axes?")),
    "q04": (N_("Draw the eye's ray in the plane that holds the normal and viewDir: from the "
               "fragment it goes down into the surface, away from the eye."),
            N_("Follow it down to the depth the pixel assumes, height · height_scale: the right "
               "triangle it makes with the normal, at the angle θ between them, gives how far "
               "it has travelled along the surface."),
            N_("viewDir has length 1: its component along the normal is cos θ, its part along "
               "the surface has length sin θ and points towards the eye.")),
    "q05": (N_("A cell has 8 corners; the case has one bit per corner."),
            N_("Corner c of the cell is at cell + CORNER[c]; texelFetch reads its density "
               "exactly."),
            N_("Corner 0 is the lowest bit. Some corners of the check's volume lie exactly on "
               "the surface, at density 0: the case tables do not say on which side they are; "
               "tplib's convention, stated with the exercise, decides.")),
    "q06": (N_("One instanced draw runs the 4 vertices of the quad once per slice: "
               "gl_InstanceID = 0, 1, 2, ..."),
            N_("The loop of glDrawArrays draws one instance each time, so gl_InstanceID is always "
               "0 there."),
            N_("The loop tells each draw its slice in the uniform slice_offset.")),
    "q07": (N_("A sampler uniform holds a texture unit number, set with glUniform1i; the host "
               "binds a texture on that unit (glActiveTexture + glBindTexture)."),
            N_("bound_textures() tells what lies on each unit during the draw: a 3D texture, or "
               "a 2D integer texture of some size."),
            N_("The declarations say what each sampler means: its type, and the size of its "
               "table in the comment beside it.")),
    "q08": (N_("What is the average of edge 3 and edge 11? Is it an edge of the same triangle?"),
            N_("exact and filtered are numpy arrays of shape (256, 16): compare them entry by "
               "entry."),
            N_("Wrong means not the table's number: a fraction is wrong, and so is a whole "
               "number naming another edge; where the blended neighbours are equal, the entry "
               "survives.")),
    "q09": (N_("The gradient of the density points toward where it grows."),
            N_("Inside the solid the density is positive: it grows inward."),
            N_("A difference on both sides of ws along each axis is exact to second order.")),
    "q10": (N_("Along the edge the density goes linearly from da (at t = 0) to db (at t = 1)."),
            N_("Write the density at t and solve for the t where it is 0."),
            N_("da and db have opposite signs: your t must stay in [0, 1], and be small when da "
               "is close to 0.")),
    "q11": (N_("Build the target term by term: add one, look at the picture, compare."),
            N_("The solid is where the sum is positive: a term with a minus sign takes matter "
               "away."),
            N_("The overlap counts the corners inside both solids over those inside either.")),
    "q12": (N_("A face looking along x sees the texture well in the plane of y and z."),
            N_("Each weight says how squarely the face looks along its axis; a face looking down "
               "an axis counts as much as one looking up."),
            N_("Three weights mix three colours: on a slope between two faces, is your mix "
               "brighter than the texture itself? What do your weights add up to there?")),
}


def hint(question: str, step: int = 1) -> str:
    """Hint ``step`` (1, 2, ...) of ``question``; past the last, the last again."""
    if question not in HINTS:
        raise ValueError(f"question must be one of {', '.join(HINTS)}, got {question!r}")
    steps = HINTS[question]
    if not is_integer(step) or step < 1:  # not True (a bool), and numpy integers count
        raise ValueError(f"step must be an integer from 1 to {len(steps)}, got {step!r}")
    step = min(int(step), len(steps))
    return _("hint {step} of {total} ({question}): {text}").format(
        step=step, total=len(steps), question=question, text=_(steps[step - 1]))


#: what an exercise cell holds before the student writes anything
PLACEHOLDER = "// your code here"

_BEGIN = re.compile(r"^\s*#\s*begin\s+snippet\s+(\w+)\s*$")
_END = re.compile(r"^\s*#\s*end\s+snippet\s*$")
_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.DOTALL)

# question -> (module, check function name, its arguments) of the check that passed, in this
# session: what reveal() runs again before it shows the key
_passed: dict[str, tuple[str, str, dict]] = {}
_REVEALING: set[str] = set()
_shown: dict[str, str] = {}  # question -> what its last real PASS showed


QUESTIONS = tuple(f"q{n:02d}" for n in range(1, 13))


def _question(question: str, among=BLOCKS) -> str:
    if question not in among:
        raise ValueError(f"question must be one of {', '.join(among)}, got {question!r}")
    return question


def untouched(answer) -> bool:
    """True for an exercise cell left as shipped: ``None``, ``...``, or GLSL holding nothing
    but comments (the :data:`PLACEHOLDER`)."""
    if answer is None or answer is Ellipsis:
        return True
    if isinstance(answer, str):
        return not _COMMENT.sub("", answer).strip()
    if isinstance(answer, dict):
        return bool(answer) and all(untouched(v) for v in answer.values())
    return False


#: what each exercise cell asks the student to fill in, and where (never the answer); looked
#: up in the catalogue when shown (:func:`waiting`)
TO_WRITE = {
    "q01": N_("write, in the string of the cell above, the GLSL that reads the normal map at uv "
              "and sets colour with phong(...)"),
    "q02": N_("replace the raise line of tangent_bitangent in the cell above with Q2's formula, "
              "ending with return T, B"),
    "q03": N_("fill in the space and the matrix of each varying in the dict of the cell above"),
    "q04": N_("write, in the string of the cell above, the GLSL that shifts text_coords by the "
              "parallax offset"),
    "q05": N_("write, in the string of the cell above, the GLSL that sets cube_case from the 8 "
              "corner densities"),
    "q06": N_("write, in the string of the cell above, the GLSL that sets v_slice for each quad"),
    "q07": N_("fill in the texture unit of each sampler in the dict of the cell above"),
    "q08": N_("set wrong in the cell above to the number of entries you counted"),
    "q09": N_("write, in the string of the cell above, the GLSL body of gradient_normal that "
              "returns the unit normal from the density around ws"),
    "q10": N_("write, in the string of the cell above, the GLSL that sets t on the edge from da "
              "and db"),
    "q11": N_("write, in the string of the cell above, a GLSL density for the target shape"),
    "q12": N_("write, in the string of the cell above, the GLSL that sets the three blend "
              "weights and the colour"),
}
_ANY_ANSWER = N_("write your answer in the cell above")


def waiting(question: str) -> CheckResult:
    """The neutral verdict on an untouched exercise (:func:`tplib.student.verdicts.waiting`): no answer
    yet, with what to write and where."""
    what = TO_WRITE.get(question, _ANY_ANSWER)
    return checks_waiting(_("{question}: {what}, then run the cell again.").format(
        question=question, what=_(what)))


def unrunnable(question: str, code) -> CheckResult | None:
    """The verdict on a GLSL answer that cannot be run (the untouched cell: :func:`waiting`;
    not a str: FAIL), else None: the check runs it."""
    if untouched(code):
        return waiting(question)
    if not isinstance(code, str):
        return CheckResult(False, _("your answer must be GLSL in a str (between ''' and "
                                    "'''), got {kind}.").format(kind=type(code).__name__))
    return None


def run_gl(fn, *args):
    """Run ``gl.call(fn, *args)``, where ``fn`` runs a student's code: ``(result, None)``, or
    ``(None, FAIL)`` when the code does not compile (the error names the line of the student's
    code) or breaks the pass."""
    try:
        return gl.call(fn, *args), None
    except gl.ShaderError as exc:
        return None, CheckResult(False, str(exc))
    except KeyError as exc:  # the pass sets a uniform the compiler dropped with the code
        name = getattr(exc, "name", None) or str(exc).strip("'")
        return None, CheckResult(False, _("your code never reads {name}, so the compiler "
                                          "dropped it; the lab's lines read it.").format(name=name))
    except Exception as exc:  # the student's code broke the pass: a FAIL, never a raise
        return None, CheckResult(False, _("the pass could not run your code: {kind}: "
                                          "{error}").format(kind=type(exc).__name__, error=exc))


def listing(question: str, first: str | None = None, last: str | None = None) -> str:
    """The shader file of a GLSL exercise with the answer's lines blanked.

    Parameters
    ----------
    question : str
        ``"q01"`` ... one of :data:`BLOCKS`.
    first, last : str, optional
        Show only the excerpt from the first line containing ``first`` to the next line
        containing ``last`` (as :func:`tplib.gl.shader_lines`); default: the whole file.

    Returns
    -------
    str
        A header naming the file, then its lines numbered as in the file; each exercise block
        of the file (``#begin snippet`` ... ``#end snippet``) shows one line saying where the
        student's code goes and how many lines the lab's answer has.
    """
    name, _block = BLOCKS[_question(question)]
    lines = read_shader(name).splitlines()
    out, number = [_("--- shaders/{name} (the exercise's lines blanked)").format(name=name)], 0
    while number < len(lines):
        line = lines[number]
        begin = _BEGIN.match(line)
        if begin:
            end = next(i for i in range(number + 1, len(lines)) if _END.match(lines[i]))
            indent = re.match(r"\s*", lines[number + 1] if end > number + 1 else "").group(0)
            count = _key_line_count(begin.group(1))
            size = f" ({count} line{'s' if count > 1 else ''} in the lab)" if count else ""
            out.append(f"{number + 2:4d} | {indent}// ... your code: {begin.group(1)}{size} ...")
            number = end + 1
            continue
        out.append(f"{number + 1:4d} | {line}")
        number += 1
    if first is None:
        return "\n".join(out)
    start = next((i for i in range(1, len(out)) if first in out[i]), None)
    if start is None:
        raise ValueError(f"no line of {name} outside the exercise contains {first!r}")
    end = start if last is None else next(
        (i for i in range(start, len(out)) if last in out[i]), None)
    if end is None:
        raise ValueError(f"no line of {name} after {first!r} contains {last!r}")
    return "\n".join([out[0], *out[start:end + 1]])


def _key_line_count(block: str) -> int:
    """How many lines of code the lab's answer for ``block`` has (0 for an unknown block)."""
    return references.line_count(block)


def _calling_check():
    """``(module, function, arguments)`` of the tplib check that is calling :func:`passed`
    (the nearest caller named ``check_...`` in a tplib module), or None."""
    frame = sys._getframe(2)
    while frame is not None:
        code, module = frame.f_code, frame.f_globals.get("__name__", "")
        if code.co_name.startswith("check_") and module.startswith("tplib."):
            names = code.co_varnames[:code.co_argcount + code.co_kwonlyargcount]
            return module, code.co_name, {n: frame.f_locals[n] for n in names}
        frame = frame.f_back
    return None


def passed(question: str, message: str, answer: str | None = None) -> CheckResult:
    """A check's PASS for ``question``: what was measured, never the answer.

    Called by the question's check, once it has measured the student's answer right: the
    check and its arguments (the student's answer) are remembered for :func:`reveal`, and a
    GLSL answer is drawn from now on in the lesson's pictures, in this session and the next
    (:mod:`tplib.student.blocks`).  Called from anywhere else it is a PASS that unlocks nothing.

    ``answer`` is what the PASS adds after ``message`` (e.g. the report's mistake, without the
    answer).
    """
    _question(question, QUESTIONS)
    check = _calling_check()
    if check is None:
        return CheckResult(True, message)
    _passed[question] = check
    if question in BLOCKS:
        code = next((v for v in check[2].values() if isinstance(v, str)), None)
        if code is not None:
            _blocks.use_passed(question, code)
    if answer:
        message = f"{message}\n\n{answer}"
    _shown[question] = message
    return CheckResult(True, message)


def reveal(question: str) -> str:
    """What the PASS of ``question`` said, once its check passed in this session; before
    that, a line saying so.

    The check that passed runs again on the same answer first: only a real PASS reveals.
    """
    _question(question, QUESTIONS)
    if question not in _passed or question in _REVEALING:
        return _("pass the check of {q} first.").format(q=question)
    module, name, arguments = _passed[question]
    _REVEALING.add(question)
    try:
        result = getattr(importlib.import_module(module), name)(**arguments)
    finally:
        _REVEALING.discard(question)
    if not (isinstance(result, CheckResult) and result.passed):
        _passed.pop(question, None)
        return _("pass the check of {q} first.").format(q=question)
    return _shown[question]


def has_passed(question: str) -> bool:
    """True once ``question``'s check has passed in this session (what a page may show after)."""
    return _question(question, QUESTIONS) in _passed
