"""The notebooks as a student gets them, run top to bottom in a kernel of their own: no key in
the shaders' exercise blocks (``TPLIB_DRAW_WITH_KEY`` unset, which this run's conftest sets)
and nothing passed yet (an empty folder of passed lines).  No cell's output is an error; a
picture or a measurement that needs an answer not passed names the question and its notebook
(:mod:`tplib.student.needs`), and no output holds a key line.  Then, once the student's own
answers to Q5 and Q6 pass in notebook 03 (the key's lines typed into the exercise cells), 04
draws its spheres with them: its pictures, no longer a wait for Q5 or Q6.

00-02 run in the default run; the others, which take minutes together, are ``full``."""
from __future__ import annotations

import re
from pathlib import Path

import nbformat
import pytest

from course_helpers import key_code, lab_exercises
from key_lines import key_lines, squeeze
from tplib.course import cells

pytestmark = pytest.mark.gl

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"
NEEDS = re.compile(r"needs Q\d+'s answer")  # what a wait for an earlier answer says
DEFAULT = ("00_start_here", "01_normal_mapping", "02_parallax_mapping")
FULL = ("03_marching_cubes_passes", "04_normals_and_interpolation", "05_density_functions",
        "06_triplanar_texturing", "07_under_the_hood", "10_parallax_further",
        "11_marching_cubes_further", "12_density_further", "13_texturing_further")


@pytest.fixture
def student(monkeypatch, tmp_path):
    """The kernels started in this test are a student's: no key drawn, nothing passed (the
    folder of passed lines is this test's, empty)."""
    monkeypatch.delenv("TPLIB_DRAW_WITH_KEY", raising=False)
    passed = tmp_path / "passed"
    monkeypatch.setenv("TPLIB_PASSED_DIR", str(passed))
    return passed


def run(nb, timeout: int = 900):
    """Execute ``nb`` top to bottom in a fresh kernel, as Run All does, every cell run even
    after an error (so that the test lists them all); returns ``nb`` with its outputs."""
    from nbclient import NotebookClient

    NotebookClient(nb, timeout=timeout, allow_errors=True,
                   resources={"metadata": {"path": str(NOTEBOOKS)}}).execute()
    return nb


def read(name: str):
    return nbformat.read(NOTEBOOKS / f"{name}.ipynb", as_version=4)


def errors(nb) -> list[str]:
    """``"cell N: ErrorName: message"`` for each error output of ``nb``."""
    return [f"cell {i}: {out.ename}: {out.evalue}" for i, cell in enumerate(nb.cells)
            for out in cell.get("outputs", []) if out.output_type == "error"]


def text(out) -> str:
    """What an output shows, as text: a stream's text, else its plain and HTML forms."""
    if out.output_type == "stream":
        return out.text
    data = out.get("data", {})
    return "\n".join(str(data.get(kind, "")) for kind in ("text/plain", "text/html"))


def waits(nb) -> dict[int, str]:
    """``{cell index: what it shows}`` of the cells waiting for an earlier answer (a picture,
    a measurement or a prediction's verdict)."""
    shown = {i: "\n".join(text(o) for o in cell.get("outputs", []))
             for i, cell in enumerate(nb.cells)}
    return {i: s for i, s in shown.items() if NEEDS.search(s)}


def assert_no_key_line(nb):
    shown = squeeze("\n".join(text(o) for cell in nb.cells for o in cell.get("outputs", [])))
    for question, lines in key_lines().items():
        for line in lines:
            assert line not in shown, f"{question}'s key line {line!r} is shown"


def assert_runs_as_shipped(name):
    nb = run(read(name))
    assert not errors(nb), errors(nb)
    for i, shown in waits(nb).items():  # each wait says which question and where to pass it
        assert re.search(r"needs Q\d+'s answer \(.+\): pass Q\d+'s check in \d\d_\w+\.ipynb",
                         shown), (i, shown)
    assert_no_key_line(nb)
    return nb


@pytest.mark.parametrize("name", DEFAULT)
def test_the_first_notebooks_run_as_a_student_gets_them(name, student):
    assert_runs_as_shipped(name)


@pytest.mark.full
@pytest.mark.parametrize("name", FULL)
def test_every_notebook_runs_as_a_student_gets_them(name, student):
    nb = assert_runs_as_shipped(name)
    if name in ("03_marching_cubes_passes", "04_normals_and_interpolation"):
        # what has no surface before Q5 waits instead of raising or judging an empty one
        assert any("Q5's answer" in shown for shown in waits(nb).values())
    assert not any(student.glob("*.glsl")), "nothing was passed, yet lines were kept"


def _exercise_cell(nb, question):
    return next(c for c in nb.cells if {"exercise", question} <= set(c.metadata.get("tags", [])))


def _answered(nb, questions):
    """``nb`` with the key's answer to each of ``questions`` typed into its exercise cell."""
    exercises = lab_exercises()
    for q in questions:
        cell = _exercise_cell(nb, q)
        cell.source = cells.fill(cell.source, exercises[q].variable, key_code(exercises[q]))
    return nb


def _smoothing_cell(nb) -> int:
    return next(i for i, c in enumerate(nb.cells)
                if c.cell_type == "code" and "lesson.smoothing_steps(" in c.source)


@pytest.mark.full
def test_once_q5_and_q6_passed_04_draws_with_the_students_lines(student):
    passes = run(_answered(read("03_marching_cubes_passes"), ("q05", "q06")))
    assert not errors(passes), errors(passes)
    verdicts = [text(o) for q in ("q05", "q06") for o in _exercise_cell(passes, q).outputs]
    assert len(verdicts) == 2 and all("PASS" in v for v in verdicts), verdicts
    kept = {p.stem: p.read_text() for p in student.glob("*.glsl")}
    assert sorted(kept) == ["q05", "q06"]  # the student's own lines, kept for 04
    for q, lines in kept.items():
        cell = _exercise_cell(passes, q)
        assert squeeze(lines) and squeeze(lines) in squeeze(cell.source), q

    nb = run(read("04_normals_and_interpolation"))
    assert not errors(nb), errors(nb)
    shown = waits(nb)
    assert not any("Q5's answer" in s or "Q6's answer" in s for s in shown.values()), shown
    smoothing = nb.cells[_smoothing_cell(nb)]
    html = "\n".join(o.get("data", {}).get("text/html", "") for o in smoothing.outputs)
    assert html.count("<img") == 4, "04's four spheres are not drawn"
    notes = "\n".join(o.text for c in nb.cells for o in c.get("outputs", [])
                      if o.output_type == "stream" and o.name == "stderr")
    assert "without the cases of the cells" not in notes
    assert "without the density's slices" not in notes
    # what waits now waits for 04's own questions only (its predictions judge the finished lab)
    assert all(re.findall(r"needs Q(\d+)'s", s) and set(re.findall(r"needs Q(\d+)'s", s))
               <= {"9", "10"} for s in shown.values()), shown
