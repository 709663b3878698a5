"""The exercises' answers: where each reference answer lives, a listing with it blanked, and the
lines revealed once the student's check passed.

The GLSL exercises (Q1, Q4, Q5, Q6, Q9, Q10, Q12) are ``#begin snippet NAME`` ... ``#end
snippet`` blocks of the lab's own shader files: the file's lines between are the reference
answer, which a student's code replaces when a check runs it (:mod:`tplib.gl.shaders`).  A
notebook shows :func:`listing` (the file with the answer blanked) before the exercise, and the
check's PASS carries the reference lines (:func:`passed`); :func:`reveal` shows them again.

Every check turns the untouched placeholder of its exercise cell into :func:`waiting` (no
answer yet), not into a FAIL.
"""
from __future__ import annotations

import re

from . import gl
from .checks import CheckResult
from .gl.shaders import read_shader, snippet_block

#: question -> (shader file, block name) of the GLSL exercises
BLOCKS = {
    "q01": ("parallax/quad.frag", "normal_lighting"),
    "q04": ("parallax/parallax.glsl", "parallax_offset"),
    "q05": ("marching_cubes/list_triangles.geom", "case_index"),
    "q06": ("common/slice.vert", "slice_layer"),
    "q09": ("marching_cubes/vertex.glsl", "gradient_normal"),
    "q10": ("marching_cubes/vertex.glsl", "edge_interpolation"),
    "q12": ("marching_cubes/render.frag", "triplanar_blend"),
}

#: what an exercise cell holds before the student writes anything
PLACEHOLDER = "// your code here"

_BEGIN = re.compile(r"^\s*#\s*begin\s+snippet\s+(\w+)\s*$")
_END = re.compile(r"^\s*#\s*end\s+snippet\s*$")
_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.DOTALL)

_passed: set[str] = set()  # the questions whose check passed in this session


def _question(question: str) -> str:
    if question not in BLOCKS:
        raise ValueError(f"question must be one of {', '.join(BLOCKS)}, got {question!r}")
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


def waiting(question: str) -> CheckResult:
    """The verdict on an untouched exercise: no answer yet.

    It is a CheckResult that did not pass; once :mod:`tplib.checks` has its neutral WAITING
    state, this is the one place that returns it.
    """
    return CheckResult(False, f"no answer yet ({question}): write yours in the cell above and "
                              "run it again.")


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


def listing(question: str) -> str:
    """The shader file of a GLSL exercise with the answer's lines blanked.

    Parameters
    ----------
    question : str
        ``"q01"`` ... one of :data:`BLOCKS`.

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
    return "\n".join(out)


def reference(question: str) -> str:
    """The reference lines of a GLSL exercise with their file and line numbers (used once
    the check passed: see :func:`passed` and :func:`reveal`)."""
    name, block = BLOCKS[_question(question)]
    first, lines = snippet_block(name, block)
    body = "\n".join(f"{first + i:4d} | {line}" for i, line in enumerate(lines))
    return f"--- shaders/{name}, lines {first}-{first + len(lines) - 1}, the lab's lines:\n{body}"


def passed(question: str, message: str) -> CheckResult:
    """A PASS for ``question`` carrying the lab's reference lines (GLSL exercises) and
    remembering that it passed, for :func:`reveal`."""
    _passed.add(question)
    if question in BLOCKS:
        message = f"{message}\n\n{reference(question)}"
    return CheckResult(True, message)


def reveal(question: str) -> str:
    """The lab's reference lines of ``question``, once its check passed in this session;
    before that, a line saying so."""
    _question(question)
    if question not in _passed:
        return f"pass the check of {question} first: its PASS shows the lab's lines."
    return reference(question)
