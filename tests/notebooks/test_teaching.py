"""The notebooks teach by asking, read from their committed .ipynb files (no kernel,
no GL context):

* every question Q1-Q12 has an exercise cell (cell tags ``exercise`` and ``qNN``) and a hint
  cell after it (tags ``hint`` and ``qNN``);
* no cell before a question's exercise, nor the exercise cell itself, holds or prints a line of
  that question's reference answer (the teacher's key, ``teacher/key/qNN.glsl``):
  neither in its source nor in the shader text it prints with ``read_shader``,
  ``shader_lines`` or ``answers.listing`` (those calls are evaluated from their literal
  arguments);
* the answer is revealed (``answers.reveal``) only after its exercise;
* a cell that builds sliders comes after a prediction cell (a code cell tagged ``prediction``;
  a "What do you expect?" cell in a notebook not reshaped yet) and is followed by a "What to
  look for" cell;
* the lesson (01-06) says nothing of how tplib makes the passes fast; the appendix
  ``07_under_the_hood`` does.
"""
from __future__ import annotations

import re
from pathlib import Path

import nbformat
import pytest

from key_lines import code_lines, squeeze
from printed_text import printed_shader_text
from tplib.student import key as _key
from tplib.student import answers
from tplib.gl import shaders

NOTEBOOK_DIR = Path(__file__).resolve().parents[2] / "notebooks"
NUMBERS = [f"{n:02d}" for n in range(8)]  # 00_start_here ... 07_under_the_hood
LESSON = NUMBERS[1:7]  # 01-06: the lab's passes only

#: machinery that belongs in 07, never in 01-06 (pattern, what it is)
MACHINERY = {
    r"(?i)llvmpipe": "llvmpipe",
    r"(?i)compute (fast )?path": "the compute (fast) path",
    r"(?i)subshell": "subshells",
    r"auto_method": "auto_method",
    r"COMPUTE_ABOVE_CELLS": "COMPUTE_ABOVE_CELLS",
    r"CELLS_PER_POINT": "CELLS_PER_POINT",
    r"(?i)\begl": "EGL",
}
#: what the appendix must explain, at least
APPENDIX_TERMS = ("llvmpipe", "the compute (fast) path", "subshells", "EGL")

PREDICTION, LOOK = "prediction", "What to look for"
CONTROLS = re.compile(r"\b(?:Int|Float|FloatLog)(?:Range)?Slider\(|\binteract\(|_panel\(|\bOrbitView\(|"
                      r"\borbit_render\(|\bCheckbox\(|^panel\(", re.MULTILINE)


def notebook_paths() -> dict[str, Path]:
    found = {}
    for number in NUMBERS:
        paths = sorted(NOTEBOOK_DIR.glob(f"{number}_*.ipynb"))
        assert len(paths) <= 1, f"two notebooks numbered {number}: {paths}"
        if paths:
            found[number] = paths[0]
    return found


NOTEBOOKS = {number: nbformat.read(path, as_version=4) for number, path in notebook_paths().items()}


def tags(cell) -> set[str]:
    return set(cell.get("metadata", {}).get("tags", []))


def reference_lines(question: str) -> list[str]:
    """The lines of ``question``'s reference answer (the teacher's key) worth searching for:
    comments and spaces removed; short lines and lines made only of keywords, numbers,
    punctuation and one-letter names left out (:func:`key_lines.code_lines`)."""
    return code_lines(_key.answer(question))


def exercise_cells() -> dict[str, list[tuple[str, int]]]:
    """question -> [(notebook number, cell index)] of its exercise cells."""
    found: dict[str, list[tuple[str, int]]] = {}
    for number, nb in NOTEBOOKS.items():
        for index, cell in enumerate(nb.cells):
            if "exercise" in tags(cell):
                for question in tags(cell) & set(answers.QUESTIONS):
                    found.setdefault(question, []).append((number, index))
    return found


EXERCISES = exercise_cells()


def test_the_eight_notebooks_exist():
    assert sorted(NOTEBOOKS) == NUMBERS, (
        f"notebooks/ must hold 00 ... 07 (07_under_the_hood the appendix); found "
        f"{sorted(notebook_paths().values())}")


@pytest.mark.parametrize("question", answers.QUESTIONS)
def test_every_question_has_a_tagged_exercise_cell(question):
    assert EXERCISES.get(question), (
        f"no cell is tagged 'exercise' and {question!r} in notebooks 00-07")
    assert len(EXERCISES[question]) == 1, (
        f"{question} has {len(EXERCISES[question])} exercise cells {EXERCISES[question]}: one")
    for number, index in EXERCISES[question]:
        assert NOTEBOOKS[number].cells[index].cell_type == "code", (
            f"{number}: the exercise cell {index} of {question} must be a code cell")


def test_every_exercise_cell_names_its_question():
    """Outside 00's warm-up, an exercise cell carries exactly one question tag."""
    for number, nb in NOTEBOOKS.items():
        for index, cell in enumerate(nb.cells):
            if "exercise" in tags(cell) and number != "00":
                questions = tags(cell) & set(answers.QUESTIONS)
                assert len(questions) == 1, (
                    f"{number} cell {index}: tagged 'exercise' with question tags "
                    f"{sorted(questions)}; it needs exactly one of q01 ... q12")


@pytest.mark.parametrize("question", answers.QUESTIONS)
def test_a_hint_cell_follows_each_exercise(question):
    for number, index in EXERCISES.get(question, []):
        after = NOTEBOOKS[number].cells[index + 1:]
        hints = [cell for cell in after if {"hint", question} <= tags(cell)]
        assert hints, f"{number}: no cell tagged 'hint' and {question!r} after its exercise"
        assert any(re.search(rf"answers\.hint\(\s*['\"]{question}['\"]", cell.source)
                   for cell in hints), f"{number}: {question}'s hint cell must call answers.hint"
    if not EXERCISES.get(question):
        pytest.fail(f"{question} has no exercise cell (see the test above)")


def test_reference_lines_are_specific():
    """The search below has something to look for in every GLSL exercise (it could fail)."""
    for question in answers.BLOCKS:
        assert reference_lines(question), f"{question}: no reference line left to search for"
    assert "textcoords" not in "".join(reference_lines("q04"))
    assert "text_coords=text_coords-p" in reference_lines("q04")


@pytest.mark.parametrize("question", list(answers.BLOCKS))
def test_no_answer_before_its_exercise(question):
    """No cell up to the exercise (the exercise cell included) holds or prints a line of the
    reference answer."""
    lines = reference_lines(question)
    for number, index in EXERCISES.get(question, []):
        for before, cell in enumerate(NOTEBOOKS[number].cells[:index + 1]):
            text = cell.source
            if cell.cell_type == "code":
                text += "\n" + printed_shader_text(cell.source)
            text = squeeze(text)
            leaked = [line for line in lines if line in text]
            assert not leaked, (
                f"{number} cell {before} shows {question}'s answer before its exercise (cell "
                f"{index}): {leaked}. Print answers.listing({question!r}) instead, or move "
                f"the cell after the exercise.")
    if not EXERCISES.get(question):
        pytest.fail(f"{question} has no exercise cell")


def _spaces_named_before_q03() -> list[str]:
    """Lines before Q3's exercise that name a varying's space: a line holding the varying
    and "<its space> space" (prose, code, printed shader text), or a comment of the printed
    ``quad.vert`` saying into which space a matrix goes (``world -> tangent``)."""
    from tplib.student import key as _key

    truth = _key.answer("q03")
    found = []
    for number, index in EXERCISES.get("q03", []):
        for before, cell in enumerate(NOTEBOOKS[number].cells[:index + 1]):
            text = cell.source
            if cell.cell_type == "code":
                printed = printed_shader_text(cell.source)
                text += "\n" + printed
                if "parallax/quad.vert" in cell.source:
                    found += [f"{number} cell {before}: {line.strip()}" for line in
                              printed.splitlines() if "//" in line and re.search(
                                  r"(?i)\b(object|world|tangent|camera|clip)\b\s*(space|->)",
                                  line.split("//", 1)[1])]
            for line in text.splitlines():
                for varying, (space, _) in truth.items():
                    named = "(?:texture|UV)" if space == "texture" else space  # UV: texture space
                    if varying in line and re.search(rf"(?i)\b{named}\b[ -]space", line):
                        found.append(f"{number} cell {before}: {line.strip()}")
    return found


def test_no_varying_space_named_before_q03():
    """Q3 asks in which space each varying is: nothing before its exercise says so."""
    assert EXERCISES.get("q03"), "q03 has no exercise cell"
    leaked = _spaces_named_before_q03()
    assert not leaked, f"Q3's answer shown before its exercise: {leaked}"


def test_the_search_catches_a_printed_answer(tmp_path):
    """Control: the offender once found in 02 (the offset lines printed by shader_lines,
    when parallax.glsl held them; here a file of the search path that holds the key's lines)
    is caught, and the blanked listing is not."""
    (tmp_path / "leaky_parallax.glsl").write_text(
        "vec2 parallax_mapping(vec2 text_coords, vec3 viewDir) {\n" + _key.answer("q04")
        + "    return text_coords;\n}\n")
    shaders.add_search_dir(tmp_path)
    offender = 'print(gl.shader_lines("leaky_parallax.glsl", "vec2 parallax_mapping", ' \
               '"return text_coords;"))'
    assert any(line in squeeze(printed_shader_text(offender)) for line in reference_lines("q04"))
    blanked = 'print(answers.listing("q04", "vec2 parallax_mapping", "return text_coords;"))'
    assert not any(line in squeeze(printed_shader_text(blanked))
                   for line in reference_lines("q04"))


@pytest.mark.parametrize("question", answers.QUESTIONS)
def test_reveal_comes_after_the_exercise(question):
    pattern = re.compile(rf"answers\.reveal\(\s*['\"]{question}['\"]")
    for number, nb in NOTEBOOKS.items():
        first = min((i for n, i in EXERCISES.get(question, []) if n == number), default=None)
        for index, cell in enumerate(nb.cells):
            if cell.cell_type == "code" and pattern.search(cell.source):
                assert first is not None and index > first, (
                    f"{number} cell {index} reveals {question}'s answer before its exercise")


@pytest.mark.parametrize("number", NUMBERS[:7])
def test_sliders_have_a_prediction_before_and_guidance_after(number):
    nb = NOTEBOOKS.get(number)
    if nb is None:
        pytest.fail(f"notebook {number} is missing")
    controls = [i for i, cell in enumerate(nb.cells)
                if cell.cell_type == "code" and CONTROLS.search(cell.source)]
    markdown = {i: cell.source for i, cell in enumerate(nb.cells) if cell.cell_type == "markdown"}
    predictions = [i for i, cell in enumerate(nb.cells)
                   if cell.cell_type == "code" and PREDICTION in tags(cell)]
    for k, index in enumerate(controls):
        previous = controls[k - 1] if k else -1
        following = controls[k + 1] if k + 1 < len(controls) else len(nb.cells)
        assert any(previous < i < index for i in predictions), (
            f"{number} cell {index} builds controls with no code cell tagged '{PREDICTION}' "
            f"before it (after cell {previous})")
        assert any(LOOK in text for i, text in markdown.items() if index < i < following), (
            f"{number} cell {index} builds controls with no '{LOOK}' cell after it "
            f"(before cell {following})")


def mentions(nb) -> dict[str, list[int]]:
    """machinery term -> the cells (markdown and code, and the comments of the shader text a
    code cell prints: they are prose too) that mention it."""
    found: dict[str, list[int]] = {}
    for index, cell in enumerate(nb.cells):
        printed = printed_shader_text(cell.source) if cell.cell_type == "code" else ""
        comments = "\n".join(line.split("//", 1)[1] for line in printed.splitlines() if "//" in line)
        shown = cell.source + "\n" + comments
        for pattern, term in MACHINERY.items():
            if re.search(pattern, shown):
                found.setdefault(term, []).append(index)
    return found


@pytest.mark.parametrize("number", LESSON)
def test_the_lesson_says_nothing_of_the_machinery(number):
    nb = NOTEBOOKS.get(number)
    if nb is None:
        pytest.fail(f"notebook {number} is missing")
    found = mentions(nb)
    assert not found, (f"notebook {number} mentions machinery that belongs in "
                       f"07_under_the_hood: {found} (term: cells)")


def test_the_appendix_explains_the_machinery():
    nb = NOTEBOOKS.get("07")
    assert nb is not None, "notebooks/07_under_the_hood.ipynb is missing"
    assert notebook_paths()["07"].name == "07_under_the_hood.ipynb"
    found = mentions(nb)
    missing = [term for term in APPENDIX_TERMS if term not in found]
    assert not missing, f"07_under_the_hood does not mention {missing}"


def test_the_machinery_search_finds_what_it_looks_for():
    """Control: the patterns match the words they stand for, in prose and in code."""
    samples = {"llvmpipe": "Mesa's *llvmpipe* runs it", "the compute (fast) path":
               "the compute fast path draws it", "subshells": "comms over subshells",
               "auto_method": "mc.auto_method(cells)", "COMPUTE_ABOVE_CELLS":
               "COMPUTE_ABOVE_CELLS = 64", "CELLS_PER_POINT": "CELLS_PER_POINT = 8",
               "EGL": "the EGL display"}
    for term, text in samples.items():
        cell = nbformat.v4.new_markdown_cell(text)
        assert term in mentions(nbformat.v4.new_notebook(cells=[cell])), term
    quiet = nbformat.v4.new_markdown_cell("the four passes: build_density, list_triangles, "
                                          "gen_vertices, render (a legible page)")
    assert not mentions(nbformat.v4.new_notebook(cells=[quiet]))


def test_the_page_before_q09_does_not_name_the_gradients_method():
    """The vertex.glsl listing of notebook 04 once said "central differences, gradient_step
    cells either side" above the blanked Q9 block: the method of the exercise, before its
    hints."""
    number, index = exercise_cells()["q09"][0]
    cells = NOTEBOOKS[number].cells[:index]
    shown = "\n".join(c.source + "\n" + (printed_shader_text(c.source) if c.cell_type == "code" else "")
                      for c in cells)
    found = re.findall(r"(?i)central difference|cells either side", shown)
    assert not found, f"notebook {number} names Q9's method before its exercise: {found}"
