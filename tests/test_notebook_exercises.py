"""The exercises as the notebooks ship them: each tagged cell, filled in with the lab's answer,
passes, and filled in with typical wrong answers, fails; and no cell before an exercise shows
its answer, in its source or, run top to bottom, in its output.

The answers come from the lab's own files (the ``#begin snippet`` blocks of the shaders) and
from the live program, never from the notebook; the wrong ones are the mistakes the checks name.
One row of :data:`EXERCISES` per question of a notebook.
"""
from __future__ import annotations

import re
from pathlib import Path

import nbformat
import pytest

from tplib import answers
from tplib.gl.shaders import snippet_block

pytestmark = pytest.mark.gl

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"


def _lab(question):
    name, block = answers.BLOCKS[question]
    return "\n".join(snippet_block(name, block)[1])


def _units(pass_name):
    from tplib.marching_cubes.lab import exercises, gpu_state

    exercises._run_pass(pass_name)  # the check runs it too: its program is then live
    return {r["sampler"]: r["unit"] for r in gpu_state.texture_units() if r["pass"] == pass_name}


def _swapped(units):
    a, b = sorted(units)[:2]
    return {**units, a: units[b], b: units[a]}


#: question -> (notebook, the right answer, two wrong answers), each answer a function of
#: nothing (the GL work runs when the test does)
EXERCISES = {
    "q05": ("03_marching_cubes_passes.ipynb", lambda: _lab("q05"),
            [lambda: _lab("q05").replace(">=", ">"),
             lambda: _lab("q05").replace("1 << c", "1 << (7 - c)")]),
    "q06": ("03_marching_cubes_passes.ipynb", lambda: _lab("q06"),
            [lambda: "v_slice = gl_InstanceID + slice_offset + 1;",
             lambda: "v_slice = 0 * (gl_InstanceID + slice_offset);"]),
    "q07": ("03_marching_cubes_passes.ipynb", lambda: _units("list_triangles"),
            [lambda: _swapped(_units("list_triangles")),
             lambda: dict(list(_units("list_triangles").items())[:-1])]),
    "q08": ("03_marching_cubes_passes.ipynb", lambda: "b", [lambda: "a", lambda: "c"]),
}


def _cells(notebook):
    return nbformat.read(NOTEBOOKS / notebook, as_version=4).cells


def _tagged(cells, *tags):
    return [i for i, c in enumerate(cells) if set(tags) <= set(c.metadata.get("tags", []))]


def _filled(source: str, answer) -> str:
    """The exercise cell's source with its placeholder replaced by ``answer``."""
    if isinstance(answer, str) and answers.PLACEHOLDER in source:
        return source.replace(answers.PLACEHOLDER, answer)
    lines = source.splitlines()
    first = next(i for i, line in enumerate(lines) if re.match(r"\s*\w+ = .*\.\.\.", line))
    name = lines[first].split("=")[0].strip()
    return "\n".join(lines[:first] + [f"{name} = {answer!r}"] + lines[first + 1:])


def _run(notebook, source):
    """Run the notebook's first code cell (its imports), then ``source``; return the value
    of its last line (the check's verdict)."""
    cells = _cells(notebook)
    imports = next(c.source for c in cells if c.cell_type == "code")
    namespace: dict = {}
    exec(compile(imports, "imports", "exec"), namespace)
    *body, last = source.rstrip().splitlines()
    exec(compile("\n".join(body), "exercise", "exec"), namespace)
    return eval(compile(last, "exercise", "eval"), namespace)


@pytest.mark.parametrize("question", EXERCISES)
def test_the_exercise_cell_and_its_hint_are_tagged(question):
    notebook = EXERCISES[question][0]
    cells = _cells(notebook)
    exercise, hint = _tagged(cells, "exercise", question), _tagged(cells, "hint", question)
    assert len(exercise) == 1, f"{notebook}: {len(exercise)} cells tagged exercise + {question}"
    assert len(hint) == 1 and hint[0] > exercise[0], f"{notebook}: no hint cell after {question}"
    assert f'answers.hint("{question}"' in cells[hint[0]].source


@pytest.mark.parametrize("question", EXERCISES)
def test_the_shipped_cell_waits_the_right_answer_passes_and_wrong_ones_fail(question):
    notebook, right, wrong = EXERCISES[question]
    cells = _cells(notebook)
    source = cells[_tagged(cells, "exercise", question)[0]].source
    shipped = _run(notebook, source)
    assert shipped.waiting and not shipped.passed, shipped
    passed = _run(notebook, _filled(source, right()))
    assert passed.passed, passed
    for answer in wrong:
        result = _run(notebook, _filled(source, answer()))
        assert not result.passed and not result.waiting, (answer(), result)


def _answer_marks(question):
    """Text that gives ``question``'s answer away when it shows before its exercise."""
    if question in answers.BLOCKS:
        return [line.strip() for line in _lab(question).splitlines() if len(line.strip()) > 3]
    if question == "q07":  # the live units, as texture_units() lists them
        return [re.compile(r"case_triangles\s+unit\s+\d"), "texture_units("]
    return []


def _found(marks, text):
    return [m for m in marks if (m.search(text) if hasattr(m, "search") else m in text)]


@pytest.fixture(scope="module")
def executed():
    """Each notebook of :data:`EXERCISES`, run top to bottom with its exercises unsolved."""
    from nbclient import NotebookClient

    out = {}
    for notebook in {row[0] for row in EXERCISES.values()}:
        nb = nbformat.read(NOTEBOOKS / notebook, as_version=4)
        NotebookClient(nb, timeout=600, kernel_name="python3",
                       resources={"metadata": {"path": str(NOTEBOOKS)}}).execute()
        out[notebook] = nb.cells
    return out


def _text(cell) -> str:
    parts = [cell.source]
    for output in cell.get("outputs", []):
        parts.append(output.get("text", ""))
        data = output.get("data", {})
        parts += [data.get(kind, "") for kind in ("text/plain", "text/html", "text/markdown")]
    return "\n".join(p if isinstance(p, str) else "".join(p) for p in parts)


@pytest.mark.parametrize("question", EXERCISES)
def test_no_cell_before_an_exercise_shows_its_answer(question, executed):
    notebook = EXERCISES[question][0]
    cells = executed[notebook]
    before = cells[:_tagged(cells, "exercise", question)[0]]
    marks = _answer_marks(question)
    for number, cell in enumerate(before):
        found = _found(marks, _text(cell))
        assert not found, f"{notebook} cell {number} shows {question}'s answer: {found}"
    after = "\n".join(_text(c) for c in cells[len(before):])
    if question == "q07":  # the measurement moved after the exercise is still there
        assert _found(marks[:1], after), "texture_units() no longer listed after Q7"
