"""The exercises' answers: where each reference answer lives, a listing with it blanked, and the
lines revealed once the student's check passed.

The GLSL exercises (Q1, Q4, Q5, Q6, Q9, Q10, Q12) are ``#begin snippet NAME`` ... ``#end
snippet`` blocks of the lab's own shader files: the file's lines between are the reference
answer, which a student's code replaces when a check runs it (:mod:`tplib.gl.shaders`).  A
notebook shows :func:`listing` (the file with the answer blanked) before the exercise, and the
check's PASS carries the reference lines (:func:`passed`); :func:`reveal` shows them again
(for every question, Q1-Q12, once its check passed).

Every check turns the untouched placeholder of its exercise cell into :func:`waiting` (no
answer yet), not into a FAIL.
"""
from __future__ import annotations

import re

from . import gl
from .checks import CheckResult
from .checks import waiting as checks_waiting
from .gl.shaders import read_shader, snippet_block
from .validate import is_integer
from .predictions import held, predict  # noqa: F401  (notebooks: answers.predict / answers.held)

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
#: student asks); the last one points at the idea, never at the code
HINTS = {
    "q01": ("The normal map stores a unit vector per texel as a colour: each channel in 0..1.",
            "A colour c in 0..1 came from a component n in −1..1 by c = 0.5·n + 0.5.",
            "light_dir and view_dir are in tangent space, like the normal map's normals; "
            "phong(base, n, l, v, shininess) wants all three there and of length 1."),
    "q02": ("Write E1 = ΔU1·T + ΔV1·B and E2 = ΔU2·T + ΔV2·B as one matrix equation.",
            "The 2 × 2 matrix is [[ΔU1, ΔV1], [ΔU2, ΔV2]]: what is its inverse?",
            "Its determinant is ΔU1·ΔV2 − ΔU2·ΔV1; check your T on the lab's first triangle, "
            "where it is (2, 0, 0)."),
    "q03": ("Read quad.vert: which matrix multiplies each value before it is written?",
            "Turn the quad with the rotation slider: which varyings change for the same texel?",
            "The rows of TBN are T, B and N: TBN · v gives v's components along the surface's "
            "own axes."),
    "q04": ("The offset moves the texture coordinates along the view direction projected on "
            "the surface (viewDir.xy).",
            "Deeper points (larger height) must move further; height_scale scales the relief.",
            "At a grazing view viewDir.z is small and the offset must grow; the height texture "
            "holds depth, and the eye looks into the surface."),
    "q05": ("A cell has 8 corners; the case has one bit per corner.",
            "Corner c of the cell is at cell + CORNER[c]; texelFetch reads its density exactly.",
            "A corner is inside when its density is positive or exactly 0; corner 0 is the "
            "lowest bit."),
    "q06": ("One instanced draw runs the 4 vertices of the quad once per slice: "
            "gl_InstanceID = 0, 1, 2, ...",
            "The loop of glDrawArrays draws one instance each time, so gl_InstanceID is always "
            "0 there.",
            "The loop tells each draw its slice in the uniform slice_offset."),
    "q07": ("A sampler uniform holds a texture unit number, set with glUniform1i.",
            "Find, in the pass's code, texture.use(location=i) (glActiveTexture + "
            "glBindTexture) and the sampler set to i.",
            "The unit is the host's choice, made on each draw: the order in which the shader "
            "declares its samplers says nothing of it."),
    "q08": ("What is the average of edge 3 and edge 11? Is it an edge of the same triangle?",
            "Look at the figure integer_vs_filtered: where do the two tables differ?",
            "texelFetch takes integer texel coordinates and never filters."),
    "q09": ("The gradient of the density points toward where it grows.",
            "Inside the solid the density is positive: it grows inward.",
            "A difference on both sides of ws along each axis is exact to second order."),
    "q10": ("Along the edge the density goes linearly from da (at t = 0) to db (at t = 1).",
            "Write the density at t and solve for the t where it is 0.",
            "da and db have opposite signs: your t must stay in [0, 1], and be small when da "
            "is close to 0."),
    "q11": ("Build the target term by term: add one, look at the picture, compare.",
            "The solid is where the sum is positive: a term with a minus sign takes matter away.",
            "The overlap counts the corners inside both solids over those inside either."),
    "q12": ("A face looking along x sees the texture well in the plane of y and z.",
            "Each weight says how squarely the face looks along its axis; a face looking down "
            "an axis counts as much as one looking up.",
            "Three weights mix three colours: they must add up to 1, or the texture "
            "brightens."),
}


def hint(question: str, step: int = 1) -> str:
    """Hint ``step`` (1, 2, ...) of ``question``; past the last, the last again."""
    if question not in HINTS:
        raise ValueError(f"question must be one of {', '.join(HINTS)}, got {question!r}")
    steps = HINTS[question]
    if not is_integer(step) or step < 1:  # not True (a bool), and numpy integers count
        raise ValueError(f"step must be an integer from 1 to {len(steps)}, got {step!r}")
    step = min(int(step), len(steps))
    return f"hint {step} of {len(steps)} ({question}): {steps[step - 1]}"


#: what an exercise cell holds before the student writes anything
PLACEHOLDER = "// your code here"

_BEGIN = re.compile(r"^\s*#\s*begin\s+snippet\s+(\w+)\s*$")
_END = re.compile(r"^\s*#\s*end\s+snippet\s*$")
_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.DOTALL)

_passed: dict[str, str] = {}  # question -> what its PASS revealed, in this session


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


#: what each exercise cell asks the student to fill in, and where (never the answer)
TO_WRITE = {
    "q01": "write, in the string of the cell above, the GLSL that reads the normal map at uv "
           "and sets colour with phong(...)",
    "q02": "replace the raise line of tangent_bitangent in the cell above with Q2's formula, "
           "ending with return T, B",
    "q03": "fill in the space and the matrix of each varying in the dict of the cell above",
    "q04": "write, in the string of the cell above, the GLSL that shifts text_coords by the "
           "parallax offset",
    "q05": "write, in the string of the cell above, the GLSL that sets cube_case from the 8 "
           "corner densities",
    "q06": "write, in the string of the cell above, the GLSL that sets v_slice for each quad",
    "q07": "fill in the texture unit of each sampler in the dict of the cell above",
    "q08": "set answer in the cell above to the letter of the explanation you choose",
    "q09": "write, in the string of the cell above, the GLSL body of gradient_normal that "
           "returns the unit normal from the density around ws",
    "q10": "write, in the string of the cell above, the GLSL that sets t on the edge from da "
           "and db",
    "q11": "write, in the string of the cell above, a GLSL density for the target shape",
    "q12": "write, in the string of the cell above, the GLSL that sets the three blend "
           "weights and the colour",
}


def waiting(question: str) -> CheckResult:
    """The neutral verdict on an untouched exercise (:func:`tplib.checks.waiting`): no answer
    yet, with what to write and where."""
    what = TO_WRITE.get(question, "write your answer in the cell above")
    return checks_waiting(f"{question}: {what}, then run the cell again.")


def unrunnable(question: str, code) -> CheckResult | None:
    """The verdict on a GLSL answer that cannot be run (the untouched cell: :func:`waiting`;
    not a str: FAIL), else None: the check runs it."""
    if untouched(code):
        return waiting(question)
    if not isinstance(code, str):
        return CheckResult(False, f"your answer must be GLSL in a str (between ''' and "
                                  f"'''), got {type(code).__name__}.")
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
        return None, CheckResult(False, f"your code never reads {exc}, so the compiler "
                                        "dropped it; the lab's lines read it.")
    except Exception as exc:  # the student's code broke the pass: a FAIL, never a raise
        return None, CheckResult(False, f"the pass could not run your code: "
                                        f"{type(exc).__name__}: {exc}")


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
        student's code goes and how many lines the lab used.
    """
    name, _ = BLOCKS[_question(question)]
    lines = read_shader(name).splitlines()
    out, number = [f"--- shaders/{name} (the exercise's lines blanked)"], 0
    while number < len(lines):
        line = lines[number]
        begin = _BEGIN.match(line)
        if begin:
            end = next(i for i in range(number + 1, len(lines)) if _END.match(lines[i]))
            indent = re.match(r"\s*", lines[number + 1] if end > number + 1 else "").group(0)
            out.append(f"{number + 2:4d} | {indent}// ... your code: {begin.group(1)} "
                       f"({end - number - 1} line{'s' if end - number - 1 > 1 else ''} in the lab) ...")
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


def reference(question: str) -> str:
    """The reference lines of a GLSL exercise with their file and line numbers (used once
    the check passed: see :func:`passed` and :func:`reveal`)."""
    name, block = BLOCKS[_question(question)]
    first, lines = snippet_block(name, block)
    body = "\n".join(f"{first + i:4d} | {line}" for i, line in enumerate(lines))
    return f"--- shaders/{name}, lines {first}-{first + len(lines) - 1}, the lab's lines:\n{body}"


def passed(question: str, message: str, answer: str | None = None) -> CheckResult:
    """A PASS for ``question`` carrying the lab's answer, remembered for :func:`reveal`.

    The answer is the reference lines of the shader file for a GLSL exercise, else ``answer``
    (e.g. the target's formula of Q11) when the check gives one.
    """
    _question(question, QUESTIONS)
    if question in BLOCKS:
        answer = reference(question)
    if answer:
        message = f"{message}\n\n{answer}"
    _passed[question] = answer or message
    return CheckResult(True, message)


def reveal(question: str) -> str:
    """The lab's answer to ``question`` (for a GLSL exercise its reference lines), once its
    check passed in this session; before that, a line saying so."""
    _question(question, QUESTIONS)
    if question not in _passed:
        return f"pass the check of {question} first: its PASS shows the lab's answer."
    return _passed[question]
