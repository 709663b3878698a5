"""A lab notebook turned into an nbgrader source notebook: answer cells, locked test cells
worth points, every other cell of the lesson read-only.

* An exercise cell of question NN (tags ``exercise`` + ``qNN``) becomes two cells: the
  autograded answer cell (``grade_id`` ``qNN_answer``, the student's code as shipped, tags
  kept) and a locked autograder-test cell (``grade_id`` ``qNN_check``, :data:`POINTS`) that
  shows the check's verdict in the notebook (:func:`tplib.course.grading.score`) and names,
  for the grader, the check and the answer's form: ``nbgrader autograde`` gives the points
  from the answer cell's text (:mod:`tplib.course.grader`), never from the kernel.
* Other cells the student writes in (an exercise with no question, a prediction, a hint whose
  step they change) stay editable and ungraded.
* Every other cell is read-only: nbgrader restores it before grading.
"""
from __future__ import annotations

import ast
import copy

import nbformat

from tplib.course import cells, submission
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


def answer_form(exercise: cells.Exercise) -> str:
    """``"python"`` (the cell defines a function), ``"glsl"`` (a string) or ``"data"`` (any
    other literal): how the grader reads ``exercise``'s answer (:mod:`tplib.course.submission`)."""
    tree = ast.parse(cells.python(exercise.answer))
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name == exercise.variable:
            return "python"
        if isinstance(node, ast.Assign) and any(isinstance(t, ast.Name) and
                                                t.id == exercise.variable for t in node.targets):
            value = node.value
            return "glsl" if isinstance(value, ast.Constant) and isinstance(value.value, str) \
                else "data"
    raise ValueError(f"{exercise.question}: the exercise cell does not set "
                     f"{exercise.variable}, the answer its check is called on")


#: where the checks live: a test cell imports its check from there, not from a lesson module
#: that re-exports it (the grader's process loads the check alone)
CHECKS_PACKAGE = "tplib.student.checks"


def check_call(exercise: cells.Exercise) -> tuple[tuple[str, ...], str]:
    """``(import lines, call)`` of ``exercise``'s check, the check imported from its own
    module under :data:`CHECKS_PACKAGE` (``from tplib.student.checks.quad import
    check_normal_lighting as _q01_check``) when the notebook's name for it is a re-export."""
    import importlib

    call = ast.parse(exercise.call, mode="eval").body
    namespace: dict = {}
    exec("\n".join(exercise.call_imports), namespace)  # noqa: S102 - the lab's own imports
    function = eval(ast.unparse(call.func), namespace)  # noqa: S307
    module, name = getattr(function, "__module__", ""), getattr(function, "__name__", "")
    if not (module.startswith(CHECKS_PACKAGE + ".")
            and getattr(importlib.import_module(module), name, None) is function):
        return exercise.call_imports, exercise.call
    alias = f"_{exercise.question}_check"
    call.func = ast.Name(alias, ast.Load())
    text = ast.unparse(call)
    used = {n.id for n in ast.walk(call) if isinstance(n, ast.Name)}
    kept = tuple(line for line in exercise.call_imports if line.rsplit(" as ", 1)[-1] in used)
    return (f"from {module} import {name} as {alias}", *kept), text


def test_source(exercise: cells.Exercise, points: float, tr=lambda message: message) -> str:
    """The code of the locked autograder-test cell of ``exercise``, its comments looked up with
    ``tr`` (:func:`tplib.i18n.translator` of the course's language): it shows the check's
    verdict in the student's notebook; the points are the grader's
    (:mod:`tplib.course.grader`), which reads this cell's call."""
    q = exercise.question
    imports, call = check_call(exercise)
    return "\n".join([
        (tr(N_("# Q{n}'s autograder test ({points:g} point): the points come from the course's "
               "grader,")) if points == 1 else
         tr(N_("# Q{n}'s autograder test ({points:g} points): the points come from the course's "
               "grader,"))).format(n=int(q[1:]), points=points),
        tr(N_("# which reads your answer cell's text and runs this check apart from this "
              "notebook.")),
        f"from tplib.course.grading import score as {submission.GRADE_CALL}",
        *imports,
        f"{submission.GRADE_CALL}({q!r}, {points!r}, {answer_form(exercise)!r}, "
        f"lambda: {call})",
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
