"""The lab's path (00-06) on a small API, read from the committed notebooks:

* a notebook imports its lesson module (``tplib.lessons.NAME as lesson``), the student's side
  (``tplib.student.answers``) and at most two others (an engine, ``tplib.gl``);
* no code cell is longer than 12 lines: machinery lives in named, documented functions;
* the path, 00-06, holds at most 7,500 words of lesson text (markdown);
* every notebook 01-06 asks at least two predictions, each a code cell tagged ``prediction``,
  and asks none in prose.

"""
from __future__ import annotations

import ast
import re
from pathlib import Path

import nbformat
import pytest

from notebook_words import markdown_words

NOTEBOOK_DIR = Path(__file__).resolve().parents[2] / "notebooks"
PATH = [f"{n:02d}" for n in range(7)]  # 00-06: the lab's path
MAX_OTHERS, MAX_LINES, MIN_PREDICTIONS = 2, 12, 2
MAX_PATH_WORDS = 7500
PROSE_PREDICTION = re.compile(r"(?i)type your guess|what do you expect\?")


def _notebook(number):
    paths = sorted(NOTEBOOK_DIR.glob(f"{number}_*.ipynb"))
    assert len(paths) == 1, f"one notebook {number}_*.ipynb expected, found {paths}"
    return nbformat.read(paths[0], as_version=4)


def tplib_modules(source: str) -> set[str]:
    """The tplib modules a cell imports: ``import tplib.x as y``, ``from tplib.x import y``
    (``tplib.x.y`` where that is a module), ``from tplib.x import name`` (``tplib.x``)."""
    found = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.split(".")[0] == "tplib"}
        elif isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "tplib":
            for a in node.names:  # a module of a package counts as itself
                sub = f"{node.module}.{a.name}"
                path = NOTEBOOK_DIR.parent.joinpath(*sub.split("."))
                is_module = path.with_suffix(".py").exists() or (path / "__init__.py").exists()
                found.add(sub if is_module else node.module)
    return found


def _code(nb):
    return [c for c in nb.cells if c.cell_type == "code"]


def test_module_counter_counts_each_form_once():
    assert tplib_modules("import tplib.marching_cubes as mc\nfrom tplib import gl, parallax\n"
                         "from tplib.display.image_view import interact\nimport numpy") == {
        "tplib.marching_cubes", "tplib.gl", "tplib.parallax", "tplib.display.image_view"}


@pytest.mark.parametrize("number", sorted({p.name[:2] for p in NOTEBOOK_DIR.glob("[0-9]*.ipynb")}))
def test_a_notebook_imports_its_lesson_module_and_at_most_two_others(number):
    nb = _notebook(number)
    modules = set().union(*(tplib_modules(c.source) for c in _code(nb)))
    lesson = {m for m in modules if m.startswith("tplib.lessons")}
    assert len(lesson) == 1, f"{number} imports {sorted(lesson)} of tplib.lessons"
    (name,) = lesson
    assert "from tplib.lessons import " in "".join(c.source for c in _code(nb))
    others = modules - lesson - {"tplib.student.answers"}
    assert len(others) <= MAX_OTHERS, f"{number} imports {sorted(others)} besides its lesson"


@pytest.mark.parametrize("number", [n for n in PATH])
def test_no_code_cell_is_longer_than_twelve_lines(number):
    long = [(i, len(c.source.strip().splitlines())) for i, c in enumerate(_notebook(number).cells)
            if c.cell_type == "code" and len(c.source.strip().splitlines()) > MAX_LINES]
    assert not long, f"{number}: cells (index, lines) over {MAX_LINES} lines: {long}"


@pytest.mark.parametrize("number", [n for n in PATH[1:]])
def test_predictions_are_cells_not_prose(number):
    nb = _notebook(number)
    cells = [c for c in _code(nb) if "prediction" in c.metadata.get("tags", [])]
    assert len(cells) >= MIN_PREDICTIONS, f"{number} has {len(cells)} prediction cells"
    prose = [i for i, c in enumerate(nb.cells) if c.cell_type == "markdown"
             and PROSE_PREDICTION.search(c.source)]
    assert not prose, f"{number}: predictions asked in prose in cells {prose}"


def test_the_path_holds_at_most_7500_words():
    words = {n: markdown_words(_notebook(n)) for n in PATH}
    assert sum(words.values()) <= MAX_PATH_WORDS, f"00-06 hold {sum(words.values())} words: {words}"
