"""The exercises as the notebooks ship them, run: every cell ending in a ``check_*`` call waits
(WAITING) as shipped; each tagged cell, filled in with the lab's answer, passes, and filled in
with typical wrong answers, fails; and, run top to bottom, no cell before an exercise shows its
answer, in its source or its output.  The page's structure read from the
committed files (tags, hints, reference lines in sources, predictions, machinery) is
test_notebook_teaching's.

The answers come from the lab's own files (the ``#begin snippet`` blocks of the shaders) and
from the live program, never from the notebook; the wrong ones are the mistakes the checks name.
One row of :data:`EXERCISES` per question of a notebook.
"""
from __future__ import annotations

import ast
import re
from pathlib import Path

import nbformat
import pytest

from tplib.student import key as _key
from tplib.student import answers

pytestmark = pytest.mark.gl

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"


def _lab(question):
    return _key.answer(question)


class Code:
    """An answer that replaces the cell's statement binding ``variable`` (a list, a def)."""

    def __init__(self, variable, code):
        self.variable, self.code = variable, code

    def __repr__(self):
        return self.code


CALLS = ('my_calls = [("glActiveTexture", "GL_TEXTURE4"), ("glBindTexture", "GL_TEXTURE_3D", '
         '"volume"), ("glUniform1i", "density", 4), ("glActiveTexture", "GL_TEXTURE0 + 7"), '
         '("glBindTexture", "GL_TEXTURE_2D", "counts"), ("glUniform1i", "case_triangles", 7), '
         '("glActiveTexture", "GL_TEXTURE1"), ("glBindTexture", "GL_TEXTURE_2D", "table"), '
         '("glUniform1i", "triangle_table", 1)]')
READ = ("def filtered_read(table):\n    import numpy as np\n    up = np.roll(table, 1, axis=0)\n"
        "    return (table + up + np.roll(table, 1, axis=1) + np.roll(up, 1, axis=1)) / 4")

#: question -> (notebook, the right answer, two wrong answers), each answer a function of
#: nothing (the GL work runs when the test does)
EXERCISES = {
    "q05": ("03_marching_cubes_passes.ipynb", lambda: _lab("q05"),
            [lambda: _lab("q05").replace(">=", ">"),
             lambda: _lab("q05").replace("1 << c", "1 << (7 - c)")]),
    "q06": ("03_marching_cubes_passes.ipynb", lambda: _lab("q06"),
            [lambda: "v_slice = gl_InstanceID + slice_offset + 1;",
             lambda: "v_slice = 0 * (gl_InstanceID + slice_offset);"]),
    "q07": ("03_marching_cubes_passes.ipynb", lambda: Code("my_calls", CALLS),
            [lambda: Code("my_calls", CALLS.replace('"GL_TEXTURE4"', '"GL_TEXTURE0"')),
             lambda: Code("my_calls", CALLS.replace('"density", 4', '"density", "GL_TEXTURE4"'))]),
    "q08": ("03_marching_cubes_passes.ipynb", lambda: Code("filtered_read", READ),
            [lambda: Code("filtered_read", "def filtered_read(table):\n    return table"),
             lambda: Code("filtered_read", READ.replace("1, axis=1", "-1, axis=1"))]),
}


def _cells(notebook):
    return nbformat.read(NOTEBOOKS / notebook, as_version=4).cells


def _tagged(cells, *tags):
    return [i for i, c in enumerate(cells) if set(tags) <= set(c.metadata.get("tags", []))]


def _filled(source: str, answer) -> str:
    """The exercise cell's source with its placeholder replaced by ``answer``."""
    if isinstance(answer, Code):
        from tplib.course import cells

        return cells.fill(source, answer.variable, answer.code)
    if isinstance(answer, str) and answers.PLACEHOLDER in source:
        return source.replace(answers.PLACEHOLDER, answer)
    lines = source.splitlines()
    first = next(i for i, line in enumerate(lines) if re.match(r"\s*\w+ = .*\.\.\.", line))
    name = lines[first].split("=")[0].strip()
    return "\n".join(lines[:first] + [f"{name} = {answer!r}"] + lines[first + 1:])


def notebook_namespace(notebook: str) -> dict:
    """What the notebook imports before its exercise cells: every import statement of its code
    cells, run (so each notebook's own aliases, e.g. ``ex``, mean what they mean there)."""
    namespace: dict = {}
    for cell in _cells(notebook):
        if cell.cell_type == "code":
            imports = [node for node in ast.parse(cell.source).body
                       if isinstance(node, (ast.Import, ast.ImportFrom))]
            exec(compile(ast.Module(imports, []), "<imports>", "exec"), namespace)
    return namespace


def run_cell(source: str, namespace: dict):
    """The value of the cell's last expression (the check's verdict), run in ``namespace``."""
    tree = ast.parse(source)
    exec(compile(ast.Module(tree.body[:-1], []), "<cell>", "exec"), namespace)
    return eval(compile(ast.Expression(tree.body[-1].value), "<cell>", "eval"), namespace)


def _run(notebook, source):
    return run_cell(source, notebook_namespace(notebook))


def shipped_checks():
    """(notebook, cell source) of every cell, in every notebook, that ends by calling a tplib
    ``check_*``."""
    for path in sorted(NOTEBOOKS.glob("*.ipynb")):
        for cell in _cells(path.name):
            if cell.cell_type != "code":
                continue
            last = ast.parse(cell.source).body[-1:]
            if (last and isinstance(last[0], ast.Expr) and isinstance(last[0].value, ast.Call)
                    and ast.unparse(last[0].value.func).split(".")[-1].startswith("check_")):
                yield path.name, cell.source


# A cell that shows a check on purpose with a wrong answer (not a placeholder for the student's).
DEMONSTRATIONS = {"02_parallax_mapping.ipynb": "not the answer: just a line that compiles"}


def test_every_shipped_exercise_waits_for_an_answer():
    """Each notebook's exercise cell, run as shipped, shows the neutral WAITING verdict (saying
    which name to fill in), not FAIL; the demonstration of a wrong answer still fails."""
    from tplib.student.verdicts import COLOURS

    cells = list(shipped_checks())
    assert len(cells) >= 7
    namespaces: dict = {}
    for notebook, source in cells:  # in notebook order, each notebook in its own namespace
        if notebook not in namespaces:
            namespaces[notebook] = notebook_namespace(notebook)
        result = run_cell(source, namespaces[notebook])
        if DEMONSTRATIONS.get(notebook, "\0") in source:
            assert result.verdict == "FAIL", (notebook, str(result))
            continue
        assert result.verdict == "WAITING" and not result, (notebook, str(result))
        assert str(result).startswith("WAITING for your answer: ")
        assert COLOURS["WAITING"] in result._repr_html_()
        assert "cell above" in result.message


@pytest.mark.parametrize("question", EXERCISES)
def test_the_right_answer_passes_and_wrong_ones_fail(question):
    """(As shipped the cell waits: :func:`test_every_shipped_exercise_waits_for_an_answer`.)"""
    notebook, right, wrong = EXERCISES[question]
    cells = _cells(notebook)
    source = cells[_tagged(cells, "exercise", question)[0]].source
    passed = _run(notebook, _filled(source, right()))
    assert passed.passed, passed
    for answer in wrong:
        result = _run(notebook, _filled(source, answer()))
        assert not result.passed and not result.waiting, (answer(), result)


def _answer_marks(question):
    """Text that gives ``question``'s answer away when it shows before its exercise."""
    if question in answers.BLOCKS:
        return [line.strip() for line in _lab(question).splitlines() if len(line.strip()) > 3]
    marks = {  # the parts of each answer the page once handed out next to its exercise
        "q05": ["CORNER[c]", "texelFetch(density,", "≥ 0 is solid", ">= 0 is solid"],
        "q06": ["offset.value = z", "offset.value = 0", "0 for the instanced draw"],
        # a call of the answer's kind, and what tplib's own pass bound (listed after it)
        "q07": [re.compile(r"glUniform1i\W+(density|case_triangles|triangle_table)"),
                re.compile(r"glActiveTexture\W+GL_TEXTURE\d"), "bound_textures_text("],
        # the blend, and the count it leads to (measured after the exercise)
        "q08": ["np.roll", "/ 4", "integer_table_text(", re.compile(r"\b3030\b")],
    }
    return marks.get(question, [])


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
def test_no_cell_run_before_an_exercise_shows_its_answer(question, executed):
    notebook = EXERCISES[question][0]
    cells = executed[notebook]
    before = cells[:_tagged(cells, "exercise", question)[0]]
    marks = _answer_marks(question)
    for number, cell in enumerate(before):
        found = _found(marks, _text(cell))
        assert not found, f"{notebook} cell {number} shows {question}'s answer: {found}"
    after = "\n".join(_text(c) for c in cells[len(before):])
    if question == "q07":  # what tplib's own pass binds: shown after the exercise
        assert re.search(r"case_triangles\s+unit\s+\d", after)
    if question == "q08":  # the count stays, as the measurement after the exercise
        assert re.search(r"\b\d+ of the 4096 entries", after)
