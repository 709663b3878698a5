"""What the course tests share: the lab's exercises read from the notebooks, answers written
into a student's copy as a student types them, a check run on an answer in this process, the
gradebook read back."""
from pathlib import Path

import nbformat

from tplib.student import key as _key
from tplib.course import cells, notes
from tplib.course.answer_key import key_language
from tplib.course.release import checkout_notebooks, lab_notebooks


def lab_exercises() -> dict:
    """``{question: Exercise}`` of every exercise cell of the lab's notebooks (00-09)."""
    found = {}
    for path in lab_notebooks(checkout_notebooks()):
        if int(path.name[:2]) >= 10:
            continue
        nb = nbformat.read(path, as_version=4)
        sources = []
        for cell in nb.cells:
            if cell.cell_type == "code":
                sources.append(cell.source)
            q = cells.question(cell)
            if q:
                found[q] = cells.read_exercise(cell.source, q, cells.imports(sources),
                                               f"{path.name}, {q}")
    return found


def key_code(exercise) -> str:
    """The key's answer to ``exercise`` as a student types it in the answer cell."""
    q = exercise.question
    language = key_language(q)
    assert language is not None, (
        f"the lab has an exercise cell for {q} but the teacher's key has no answer for it: "
        f"write teacher/key/{q}.glsl, .py or .json")
    return cells.answer_code(exercise.variable, _key.answer(q), language)


def wrong_code(exercise, wrong) -> str:
    """A wrong answer of the teacher's notes as a student types it."""
    return cells.answer_code(exercise.variable, wrong.code, wrong.language)


def run_check(exercise, code: str):
    """The verdict of ``exercise``'s check on the answer ``code``, as the test cell gets it."""
    namespace = {}
    exec(code, namespace)  # noqa: S102 - the teacher's own answers
    exec("\n".join(exercise.call_imports), namespace)  # noqa: S102
    return eval(exercise.call, namespace)  # noqa: S307


def submit(course: Path, student: str, answers: dict, test_cells: dict | None = None) -> None:
    """Write ``student``'s submission from the released (students') notebooks: ``answers``
    maps a question to the code that replaces its answer cell's binding of the answer (or, for
    a key ``("append", code)``, code added at the end of the cell); ``test_cells`` maps a
    question to what the student wrote over its locked test cell."""
    exercises = lab_exercises()
    folder = course / "submitted" / student / "tp_shaders"
    folder.mkdir(parents=True)
    for path in sorted((course / "release" / "tp_shaders").glob("*.ipynb")):
        nb = nbformat.read(path, as_version=4)
        for cell in nb.cells:
            grade_id = cell.metadata.get("nbgrader", {}).get("grade_id", "")
            q = grade_id.split("_")[0]
            if grade_id.endswith("_answer") and q in answers:
                code = answers[q]
                if isinstance(code, tuple):
                    cell.source = cell.source.rstrip("\n") + "\n" + code[1]
                else:
                    cell.source = cells.fill(cell.source, exercises[q].variable, code)
            if grade_id.endswith("_check") and test_cells and q in test_cells:
                cell.source = test_cells[q]
        nbformat.write(nb, folder / path.name)


def gradebook_scores(course: Path, student: str) -> dict:
    """``{grade cell: score}`` of ``student``'s autograded submission, from nbgrader's
    gradebook."""
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gradebook:
        submission = gradebook.find_submission("tp_shaders", student)
        return {grade.name: grade.score for nb in submission.notebooks for grade in nb.grades}


def first_wrong_answers(exercises) -> dict:
    """``{question: the first wrong answer of its note, as typed}``."""
    return {q: wrong_code(ex, notes.wrong_answers(q)[0]) for q, ex in exercises.items()}


def autograded_verdicts(course: Path, student: str) -> tuple[dict, list]:
    """``({question: verdict shown by its test cell}, [errors and stderr output of any cell])``
    of ``student``'s autograded notebooks."""
    import re

    verdicts, errors = {}, []
    for path in sorted((course / "autograded" / student / "tp_shaders").glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            for output in cell.get("outputs", []):
                if output.output_type == "error" or output.get("name") == "stderr":
                    errors.append((path.name, output.get("ename"), output.get("text")))
            grade_id = cell.metadata.get("nbgrader", {}).get("grade_id", "")
            if grade_id.endswith("_check"):
                shown = cell.outputs[-1]["data"]["text/html"] if cell.outputs else ""
                found = re.search(r"</b> \((\w+)\)", shown)
                verdicts[grade_id[:3]] = found.group(1) if found else None
    return verdicts, errors


def autograded_outputs(course: Path, student: str) -> dict:
    """``{question: the text its test cell shows}`` of ``student``'s autograded notebooks, and
    under ``"stopped"`` the errors where the run stopped (a dead kernel, a stuck cell)."""
    found = {"stopped": ""}
    for path in sorted((course / "autograded" / student / "tp_shaders").glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            grade_id = cell.metadata.get("nbgrader", {}).get("grade_id", "")
            for output in cell.get("outputs", []):
                if output.output_type == "error" and output.get("ename") == "NotebookStopped":
                    found["stopped"] += f"{grade_id}: NotebookStopped: {output.evalue}\n"
            if grade_id.endswith("_check") and cell.outputs:
                found[grade_id[:3]] = cell.outputs[-1].get("data", {}).get("text/html", "")
    return found
