"""A lab notebook turned into an nbgrader source notebook: answer cells, locked test cells
worth points, every other cell of the lesson read-only.

* An exercise cell of question NN (tags ``exercise`` + ``qNN``) becomes two cells: the
  autograded answer cell (``grade_id`` ``qNN_answer``, the student's code as shipped, tags
  kept) and a locked autograder-test cell (``grade_id`` ``qNN_check``, :data:`POINTS`) that
  imports the check again from tplib and scores it (:func:`tplib.course.grading.score`).
* Other cells the student writes in (an exercise with no question, a prediction, a hint whose
  step they change) stay editable and ungraded.
* Every other cell is read-only: nbgrader restores it before grading.
"""
from __future__ import annotations

import copy

import nbformat

from tplib.course import cells
from tplib.i18n import N_

#: the points of each question: one each, twelve in all (a teacher changes them here, or in
#: the formgrader after generate_assignment)
POINTS = {f"q{n:02d}": 1 for n in range(1, 13)}

#: the solution region nbgrader's ClearSolutions replaces by the (empty) code stub of the
#: course's nbgrader_config.py: the student's cell is kept as shipped
SOLUTION_REGION = "### BEGIN SOLUTION\n### END SOLUTION"


def _meta(grade_id: str, *, solution=False, grade=False, locked=False, points=None) -> dict:
    meta = {"grade": grade, "grade_id": grade_id, "locked": locked, "schema_version": 3,
            "solution": solution, "task": False}
    if points is not None:
        meta["points"] = points
    return meta


def test_source(exercise: cells.Exercise, points: float, tr=lambda message: message) -> str:
    """The code of the locked autograder-test cell of ``exercise``, its comments looked up with
    ``tr`` (:func:`tplib.i18n.translator` of the course's language)."""
    q = exercise.question
    return "\n".join([
        (tr(N_("# Q{n}'s autograder test ({points:g} point): the check is imported again from "
               "tplib,")) if points == 1 else
         tr(N_("# Q{n}'s autograder test ({points:g} points): the check is imported again from "
               "tplib,"))).format(n=int(q[1:]), points=points),
        tr(N_("# so a check redefined above does not count; the answer as shipped (WAITING) "
              "scores 0.")),
        "from tplib.course.grading import score as _score",
        *exercise.call_imports,
        f"_score({q!r}, {points!r}, lambda: {exercise.call})",
    ])


def course_notebook(nb, name: str, graded: bool = True, tr=lambda message: message):
    """The nbgrader source version of a lab notebook.

    Parameters
    ----------
    nb : nbformat.NotebookNode
        The notebook as the lab ships it (not changed).
    name : str
        Its file name, named in errors.
    graded : bool
        False for a going-further notebook: its exercises keep their check call and earn no
        points.
    tr : callable, optional
        The course language's lookup (:func:`tplib.i18n.translator`) for the test cells'
        comments; default English.

    Returns
    -------
    nbformat.NotebookNode

    Raises
    ------
    ValueError
        An exercise cell is not of the shape :func:`tplib.course.cells.read_exercise` reads.
    """
    out = copy.deepcopy(nb)
    out.cells = []
    sources: list[str] = []
    for index, cell in enumerate(nb.cells):
        cell = copy.deepcopy(cell)
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
            sources.append(cell.source)
        ident = cell.get("id") or f"cell-{index}"
        question = cells.question(cell)
        nbmeta = cell.metadata
        if question and graded:
            exercise = cells.read_exercise(cell.source, question, cells.imports(sources),
                                           f"{name}, {question}")
            points = POINTS[question]
            cell.source = exercise.answer + "\n" + SOLUTION_REGION
            nbmeta["nbgrader"] = _meta(f"{question}_answer", solution=True)
            test = nbformat.v4.new_code_cell(test_source(exercise, points, tr))
            test.id = f"{question}-check"
            test.metadata["nbgrader"] = _meta(f"{question}_check", grade=True, locked=True,
                                              points=points)
            out.cells += [cell, test]
            continue
        if cell.cell_type == "code" and set(cells.tags(cell)) & set(cells.STUDENT_TAGS):
            if "hint" not in cells.tags(cell):
                cell.source = cell.source + "\n" + SOLUTION_REGION
                nbmeta["nbgrader"] = _meta(f"answer_{ident}", solution=True)
        else:
            nbmeta["nbgrader"] = _meta(f"lesson_{ident}", locked=True)
        out.cells.append(cell)
    return out
