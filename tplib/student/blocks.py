"""What fills the exercise blocks of the lab's shaders: the teacher's key, or the student's own
lines once their answer passed.

The shader files hold each GLSL exercise as an empty ``#begin snippet NAME`` ... ``#end
snippet`` block (the blank).  tplib registers :func:`fill` with
:func:`tplib.gl.shaders.set_block_source` when it is imported, so every pass, the compute path
included, compiles the key's lines there (the pictures before any answer), or, once the
student's answer to that question passed its check in this session (:func:`use_passed`),
the student's own lines: the lesson's later pictures are drawn with them.  The checks never
rely on this: they run the key's lines explicitly (:func:`key_lines`).
"""
from __future__ import annotations

from tplib.student import key as _key
from tplib.gl import shaders

#: block name -> the question whose answer it is
QUESTION_OF = {
    "normal_lighting": "q01",
    "parallax_offset": "q04",
    "case_index": "q05",
    "slice_layer": "q06",
    "gradient_normal": "q09",
    "edge_interpolation": "q10",
    "triplanar_blend": "q12",
}

_passed: dict[str, str] = {}  # question -> the student's GLSL that passed its check


def key_lines(name: str) -> str:
    """The key's lines for block ``name`` (an exercise's answer, or a block of the key's
    ``qNN.NAME.glsl`` files), whatever the student passed."""
    if name in QUESTION_OF:
        return _key.answer(QUESTION_OF[name])
    text = _key.block(name)
    if text is None:
        raise ValueError(f"the teacher's key has no lines for shader block {name!r}")
    return text


def fill(name: str, passed: bool = True) -> str | None:
    """The lines for block ``name`` of a shader: the student's that passed (unless ``passed``
    is False), else the key's; None for a block tplib does not know."""
    question = QUESTION_OF.get(name)
    if passed and question in _passed:
        return _passed[question]
    try:
        return key_lines(name)
    except ValueError:
        return None


def use_passed(question: str, code: str) -> None:
    """From now on, draw with the student's ``code`` for ``question`` (its check passed)."""
    if question in QUESTION_OF.values() and _passed.get(question) != code:
        _passed[question] = code
        shaders.block_source_changed()


def forget(question: str | None = None) -> None:
    """Draw with the key's lines again, for ``question`` or for every question."""
    if question is None:
        _passed.clear()
    else:
        _passed.pop(question, None)
    shaders.block_source_changed()


def register() -> None:
    """Make :func:`fill` the block source of tplib's shader loader."""
    shaders.set_block_source(fill)
