"""What fills the exercise blocks of the lab's shaders: the student's own lines once their
answer passed, else the lab without that step (never an answer).

The shader files hold each GLSL exercise as an empty ``#begin snippet NAME`` ... ``#end
snippet`` block (the blank).  tplib registers :func:`fill` with
:func:`tplib.gl.shaders.set_block_source` when it is imported, so every pass, the compute path
included, compiles there:

* the student's lines, once their answer to that question passed its check (:func:`use_passed`,
  called by the PASS; kept in the student's folder of passed lines, :func:`passed_dir`, so that
  the next notebooks draw with them too), or a teacher's hand-out loaded by the student;
* else :data:`WITHOUT`: the lab without that step (the midpoint on each edge, no triangle
  before the cases, an unlit normal ...), and the picture says which question and notebook
  draws the step (:data:`NEEDS`, shown once per question).

Where the teacher's key is on the machine (the teacher's checkout, the grader, the tests) and
``TPLIB_DRAW_WITH_KEY=1`` is set, the key's lines fill the blocks instead: the pictures of the
finished lab.  A student's install has no key, so the setting changes nothing there.
The checks never rely on this: they run the student's lines explicitly and compare with
stored results (:mod:`tplib.student.references`).
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

from tplib.gl import shaders
from tplib.i18n import N_, _
from tplib.student import key as _key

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

#: question -> (notebook, what the step draws): what a picture drawn without it says (marked
#: for the catalogue, looked up when shown)
NEEDS = {
    "q01": ("01_normal_mapping.ipynb", N_("the normal map's lighting")),
    "q04": ("02_parallax_mapping.ipynb", N_("the parallax offset")),
    "q05": ("03_marching_cubes_passes.ipynb", N_("the cases of the cells, and so every triangle")),
    "q06": ("03_marching_cubes_passes.ipynb", N_("the density's slices")),
    "q09": ("04_normals_and_interpolation.ipynb", N_("the gradient normals")),
    "q10": ("04_normals_and_interpolation.ipynb", N_("the vertices along their edges")),
    "q12": ("06_triplanar_texturing.ipynb", N_("the triplanar blend")),
}

#: block name -> what fills it before its question passed: the lab without that step (None:
#: the blank block itself compiles to that)
WITHOUT = {
    # the quad's flat shading; normal_tex read (the pass binds it), not decoded
    "normal_lighting": "colour *= step(-1.0, texture(normal_tex, uv).a);  // Q1 not passed yet",
    "parallax_offset": None,      # text_coords unchanged: no offset
    # no cell has a case, so no triangle (255, all inside, has none either); density read
    "case_index": "int cube_case;  // Q5 not passed yet\n"
                  "cube_case = texelFetch(density, cell, 0).r > 3.0e38 ? 255 : 0;",
    "slice_layer": "v_slice = min(slice_offset, 0);  // Q6 not passed yet: every quad, layer 0",
    "gradient_normal": "return vec3(0.0, 0.0, 1.0);  // Q9 not passed yet: one normal, up",
    "edge_interpolation": None,   # t stays 0.5: the midpoint of each edge
    "triplanar_blend": "return base_colour;  // Q12 not passed yet: no texture",
    "triplanar_weights": "return vec3(1.0 / 3.0);  // Q12 not passed yet: equal weights",
}

_passed: dict[str, str] = {}  # question -> the student's GLSL that passed (or a hand-out's)
_told: set[str] = set()  # questions whose missing step a picture has named in this session


def passed_dir() -> Path:
    """The folder of the student's passed lines, one ``qNN.glsl`` each:
    ``$TPLIB_PASSED_DIR``, else ``~/.tplib/passed``."""
    folder = os.environ.get("TPLIB_PASSED_DIR", "").strip()
    return Path(folder) if folder else Path.home() / ".tplib" / "passed"


def _stored(question: str) -> str | None:
    path = passed_dir() / f"{question}.glsl"
    try:
        return path.read_text(encoding="utf-8") if path.is_file() else None
    except OSError:
        return None


def passed_lines(question: str) -> str | None:
    """The student's lines that passed ``question`` (this session, or an earlier one), or
    None."""
    if question not in _passed:
        text = _stored(question)
        if text is None:
            return None
        _passed[question] = text
    return _passed[question]


def _with_key() -> bool:
    return os.environ.get("TPLIB_DRAW_WITH_KEY", "").strip() == "1" and _key.available()


def draws(question: str) -> bool:
    """True when the blocks draw ``question``'s step: the student's lines passed (or a
    hand-out was loaded), or the key fills the blocks (``TPLIB_DRAW_WITH_KEY=1``); False
    when the pictures are drawn without it (:data:`WITHOUT`)."""
    if question not in NEEDS:
        raise ValueError(f"no exercise block answers {question!r}; the blocks' questions are "
                         f"{', '.join(sorted(NEEDS))}")
    return passed_lines(question) is not None or _with_key()


def _tell(question: str) -> None:
    """Say once per session that a picture is drawn without ``question``'s step."""
    if question in _told:
        return
    _told.add(question)
    notebook, what = NEEDS[question]
    print(_("Note: this picture is drawn without {what}, which is Q{n}'s answer: pass Q{n}'s "
            "check in {notebook} and your own lines draw it here.").format(
        what=_(what), n=int(question[1:]), notebook=notebook), file=sys.stderr)


def fill(name: str, passed: bool = True) -> str | None:
    """The lines for block ``name`` of a shader: the student's that passed (unless ``passed``
    is False: the program did not compile with them), else the lab without that step; None
    for a block tplib does not know, or whose blank is that step left out."""
    question = QUESTION_OF.get(name)
    if passed and question is not None:
        lines = passed_lines(question)
        if lines is not None:
            return lines
    if name not in WITHOUT:
        return None
    if _with_key():
        return _key.answer(question) if question is not None else _key.block(name)
    if question is not None and passed:
        _tell(question)
    return WITHOUT[name]


def use_passed(question: str, code: str, *, keep: bool = True) -> None:
    """From now on, draw with the student's ``code`` for ``question`` (its check passed), in
    this session and, with ``keep``, in the next ones (:func:`passed_dir`)."""
    if question not in QUESTION_OF.values():
        return
    if keep:
        try:
            folder = passed_dir()
            folder.mkdir(parents=True, exist_ok=True)
            (folder / f"{question}.glsl").write_text(code, encoding="utf-8")
        except OSError:  # a read-only home: this session still draws with them
            pass
    if _passed.get(question) != code:
        _passed[question] = code
        shaders.block_source_changed()


def forget(question: str | None = None) -> None:
    """Draw without the student's lines again, for ``question`` or for every question (in
    this session and the next ones)."""
    for q in ([question] if question else list(QUESTION_OF.values())):
        _passed.pop(q, None)
        try:
            (passed_dir() / f"{q}.glsl").unlink(missing_ok=True)
        except OSError:
            pass
    shaders.block_source_changed()


def register() -> None:
    """Make :func:`fill` the block source of tplib's shader loader."""
    shaders.set_block_source(fill)
