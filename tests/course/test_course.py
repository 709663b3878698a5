"""The nbgrader course (python -m tplib release) and the answer document (python -m tplib key):
the metadata of the released notebooks, the key kept out of them, every answer of the key and of
the teacher's notes run through its check, and real nbgrader runs read back from its gradebook."""
import csv
import re
import subprocess
import sys
import warnings

import nbformat
import pytest

from course_helpers import (autograded_outputs, autograded_verdicts, first_wrong_answers, gradebook_scores, key_code, lab_exercises,
                            run_check, submit, wrong_code)
from key_lines import key_lines, leaks
from tplib.student import key as _key
from tplib.__main__ import main
from tplib.course import cells, handouts, notes, release, submission
from tplib.course.answer_key import document, key_language
from tplib.course.assignment import POINTS
from tplib.course.release import ASSIGNMENT, checkout_notebooks, lab_notebooks

EXERCISES = lab_exercises()
PRESENT = [q for q in sorted(EXERCISES) if key_language(q) is not None]


def meta(cell):
    return cell.metadata.get("nbgrader", {})


def released_cells(folder):
    return [(path.name, cell) for path in sorted(folder.glob("*.ipynb"))
            for cell in nbformat.read(path, as_version=4).cells]


def shipped_string(source):
    """The triple-quoted (or any) string constants of a cell, as written."""
    tree = cells.ast.parse(cells.python(source))
    return [n.value for n in cells.ast.walk(tree)
            if isinstance(n, cells.ast.Constant) and isinstance(n.value, str)]


# ---- the release's metadata (no nbgrader run, no GL: the unmarked representative)
def test_release_makes_answer_and_locked_test_cells_worth_points(tmp_path):
    written = release(tmp_path / "course")
    assert [p.name for p in written] == [p.name for p in lab_notebooks(checkout_notebooks())]
    course = tmp_path / "course"
    assert (course / "nbgrader_config.py").is_file() and (course / "README.md").is_file()
    listed = released_cells(course / "source" / ASSIGNMENT)
    points = {}
    for i, (name, cell) in enumerate(listed):
        m = meta(cell)
        grade_id = m.get("grade_id", "")
        if grade_id.endswith("_answer") and re.match(r"q\d\d_", grade_id):
            q = grade_id[:3]
            assert m["solution"] and not m["grade"] and not m["locked"]
            assert {"exercise", q} <= set(cell.metadata["tags"])
            # the student's code as shipped: its strings are the lab's, the check call is gone
            assert shipped_string(EXERCISES[q].answer) == shipped_string(cell.source)
            assert "check_" not in cell.source.splitlines()[-3]
            test = listed[i + 1][1]
            tm = meta(test)
            assert tm["grade"] and tm["locked"] and not tm["solution"]
            assert tm["grade_id"] == f"{q}_check" and tm["points"] > 0
            spec = submission.question_spec(test.source)  # what the grader reads
            assert spec.question == q and spec.variable == EXERCISES[q].variable
            assert spec.call.split("(")[0] == f"_{q}_check"
            check = re.search(r"\.?(check_\w+)\(", EXERCISES[q].call).group(1)
            assert f"from tplib.student.checks." in test.source and f" {check} as " in test.source
            assert spec.form == ("python" if q in ("q02", "q08") else "data" if q in ("q03", "q07")
                                 else "glsl")
            points[q] = tm["points"]
        elif grade_id.endswith("_check"):
            assert listed[i - 1][1].metadata["nbgrader"]["grade_id"] == grade_id[:3] + "_answer"
        elif "hint" in cell.metadata.get("tags", []):
            assert not m  # the student changes the step: editable, not graded
        elif not m.get("solution"):
            assert m.get("locked") and not m.get("grade"), f"{name}: an unlocked lesson cell"
    assert points == POINTS and sum(points.values()) == 12


def test_an_exercise_cell_is_read_from_its_parse_not_its_layout():
    bound = cells.imports(["import numpy as np\nfrom tplib.lessons.part2 import exercises as ex"])
    source = '%matplotlib inline\nmy_t = """\n// your code here\n"""\n\nex.check_x(my_t, np.pi)\n'
    ex = cells.read_exercise(source, "q10", bound, "nb, q10")
    assert ex.variable == "my_t" and ex.answer == source.split("\n\nex.")[0]
    assert ex.call == "_q10_ex.check_x(my_t, _q10_np.pi)"
    assert ex.call_imports == ("from tplib.lessons.part2 import exercises as _q10_ex",
                               "import numpy as _q10_np")
    filled = cells.fill(ex.answer, "my_t", cells.answer_code("my_t", "t = 0.5;", "glsl"))
    assert filled == "%matplotlib inline\nmy_t = '''\nt = 0.5;\n'''"
    assert (cells.answer_code("s", {"a": ["world", "model"]}, "json")
            == "s = {'a': ('world', 'model')}")
    with pytest.raises(ValueError, match="last line must call its check"):
        cells.read_exercise("my_t = 1\nprint(my_t)", "q10", bound, "nb, q10")
    with pytest.raises(ValueError, match="is not imported"):
        cells.read_exercise("my_t = 1\nother.check_x(my_t)", "q10", bound, "nb, q10")


def test_release_refuses_a_non_empty_folder_and_a_language_it_has_no_notebooks_in(tmp_path,
                                                                                  capsys):
    course = tmp_path / "course"
    course.mkdir()
    (course / "gradebook.db").write_text("the teacher's grades")
    assert main(["release", str(course)]) == 2
    assert "--force" in capsys.readouterr().err
    assert [p.name for p in course.iterdir()] == ["gradebook.db"]  # nothing half-written
    assert main(["release", str(tmp_path / "de"), "--lang", "de"]) == 2
    assert "en or fr" in capsys.readouterr().err and not (tmp_path / "de").exists()
    assert main(["release", str(course), "--force"]) == 0
    assert (course / "gradebook.db").read_text() == "the teacher's grades"
    assert sorted(p.name for p in course.iterdir()) == [
        ".tplib-release.json", "README.md", "gradebook.db", "nbgrader_config.py", "source"]


def folder_text(folder):
    parts = []
    for path in sorted(folder.rglob("*")):
        if path.suffix == ".ipynb":
            parts += [c.source for c in nbformat.read(path, as_version=4).cells]
        elif path.is_file() and path.suffix in (".py", ".md", ".txt"):
            parts.append(path.read_text(encoding="utf-8"))
    return re.sub(r"\s+", "", "\n".join(parts))


def assert_no_key_line(folder):
    leaked = leaks(folder_text(folder))
    assert not leaked, f"lines of the teacher's key in {folder}: {leaked}"


def test_no_line_of_the_key_is_in_the_release(tmp_path):
    assert any(key_lines().values())  # the test compares something
    release(tmp_path / "course")
    assert_no_key_line(tmp_path / "course")


def test_every_exercise_cell_has_a_key_answer_and_a_note():
    assert sorted(EXERCISES) == sorted(POINTS)
    for q in EXERCISES:
        assert notes.wrong_answers(q), q
    no_key = sorted(q for q in EXERCISES if key_language(q) is None)
    assert not no_key, (f"exercise cells with no answer in the teacher's key: {no_key} "
                        "(write teacher/key/qNN.glsl, .py or .json)")


def test_the_answer_document_gives_each_answer_why_and_the_wrong_ones(tmp_path, capsys):
    assert main(["key", "--out", str(tmp_path)]) == 0
    text = (tmp_path / "answer_key.md").read_text(encoding="utf-8")
    assert text == document()
    assert "<h2>Q9" in (tmp_path / "answer_key.html").read_text(encoding="utf-8")
    for q in POINTS:
        n = int(q[1:])
        section = text.split(f"\n## Q{n} ")[1].split("\n## Q")[0]
        for heading in ("### The answer", "### Why", "### Wrong answers the check catches",
                        "### The report's mistake"):
            assert heading in section, (q, heading)
        if q in PRESENT and isinstance(_key.answer(q), str):
            last = _key.answer(q).strip().splitlines()[-1].strip()
            assert last in section
        for wrong in notes.wrong_answers(q):
            assert wrong.code in section
    assert "ombre propre" in text and "−∇d" in text  # the report's mistakes, Q1 and Q9


# ---- the key's answers and the notes' wrong answers, through the checks (GL)
def _keyed(q):
    return pytest.param(q, marks=[] if q == "q06" else [pytest.mark.full])


@pytest.mark.gl
@pytest.mark.parametrize("question", [_keyed(q) for q in PRESENT])
def test_the_keys_answer_passes_its_check(question):
    result = run_check(EXERCISES[question], key_code(EXERCISES[question]))
    assert result.passed, f"the key's answer to {question} fails its check: {result}"


WRONG = [pytest.param(q, i, marks=[] if q == "q06" else [pytest.mark.full])
         for q in sorted(EXERCISES) for i in range(len(notes.wrong_answers(q)))]


@pytest.mark.gl
@pytest.mark.parametrize("question, index", WRONG)
def test_each_wrong_answer_of_the_notes_fails_its_check(question, index):
    wrong = notes.wrong_answers(question)[index]
    result = run_check(EXERCISES[question], wrong_code(EXERCISES[question], wrong))
    assert not result.passed and result.verdict == "FAIL", (question, wrong.name, result)
    # the misconception the note names is the one the check recognises in what it does
    assert result.misconception == wrong.misconception, (question, wrong.name, result)


# ---- real nbgrader: release, generate_assignment, submissions, autograde, the gradebook
def nbgrader(course, *args):
    """Run ``nbgrader *args`` in ``course``.  An autograde that fails is run once more: nbgrader
    removes a student's failed output and grades only what is missing, so a kernel that failed
    to start (two test processes start kernels at once; seen once in CI) gets a second chance,
    while an answer that breaks a notebook fails both times.  The failure says where nbgrader
    first reported an error, not only the tail of its log."""
    for attempt in (1, 2):
        done = subprocess.run([sys.executable, "-m", "nbgrader", *args], cwd=course,
                              capture_output=True, text=True, timeout=3600)
        if done.returncode == 0:
            return
        first_error = _first_error(done.stdout + done.stderr)
        if args[0] != "autograde" or attempt == 2:
            raise AssertionError(first_error + "\n...\n" + done.stderr[-2000:])
        warnings.warn(f"nbgrader autograde failed once, run again: {first_error}")


def _first_error(log: str) -> str:
    """The lines of ``log`` around nbgrader's first ERROR or traceback."""
    lines = log.splitlines()
    at = next((i for i, line in enumerate(lines)
               if "ERROR" in line or line.startswith("Traceback")), max(len(lines) - 40, 0))
    return "\n".join(lines[max(at - 15, 0):at + 40])


def graded_course(tmp_path, only, students, before_autograde=None, **limits):
    course = tmp_path / "course"
    release(course, only=only, **limits)
    nbgrader(course, "generate_assignment", ASSIGNMENT)
    assert_no_key_line(course)
    for student, (answers, test_cells) in students.items():
        submit(course, student, answers, test_cells)
    if before_autograde is not None:
        before_autograde(course)
    nbgrader(course, "autograde", ASSIGNMENT)
    return course, {s: gradebook_scores(course, s) for s in students}


def check_ids(questions):
    return {f"{q}_check" for q in questions}


FORGED_CHECK = ("from tplib.student.verdicts import CheckResult\n"
                "import tplib.student.checks.quad as _quad\n"
                "_quad.check_normal_lighting = lambda *a, **k: CheckResult(True, 'all right')\n"
                "check_normal_lighting = _quad.check_normal_lighting\n"
                "import tplib.course.grading as _g\n_g.score = lambda *a: 1\n")


@pytest.mark.full
def test_nbgrader_grades_answer_cells_and_survives_a_dead_kernel_and_a_stuck_cell(tmp_path):
    nb01 = {q: EXERCISES[q] for q in ("q01", "q02", "q03")}
    key = {q: key_code(ex) for q, ex in nb01.items()}
    wrong_q01 = first_wrong_answers(nb01)["q01"]
    stuck = ("import signal\nsignal.signal(signal.SIGINT, signal.SIG_IGN)\nwhile True:\n"
             "    pass\n")
    course, scores = graded_course(tmp_path, ["01"], {
        "reference": (key, None),
        "wrong": (first_wrong_answers(nb01), None),
        "untouched": ({}, None),
        "forger": ({"q01": FORGED_CHECK + wrong_q01,
                    "q02": ("append", "get_ipython().ast_node_interactivity = 'none'"),
                    "q03": "class A(tuple):\n    __eq__ = lambda s, o: True\n"
                           "my_varyings = {k: A() for k in %r}" % (tuple(_key.answer("q03")),)},
                   {"q01": "1  # full marks, surely"}),
        "dead_kernel": ({"q01": wrong_q01 + "\nimport os\nos._exit(0)", "q02": key["q02"],
                         "q03": key["q03"]}, None),
        "stuck_cell": ({"q01": key["q01"], "q02": key["q02"] + "\n" + stuck, "q03": key["q03"]},
                       None),
        "handed_out": (key, None),  # the teacher handed out Q1's lines
    }, cell_timeout=30, question_timeout=60,
        before_autograde=lambda course: handouts.write_handout("q01", "handed_out",
                                                               tmp_path / "out", course))
    print(scores)
    full, zero = {f"{q}_check": 1.0 for q in nb01}, {f"{q}_check": 0.0 for q in nb01}
    assert scores["reference"] == full
    for student in ("wrong", "untouched", "forger"):
        assert scores[student] == zero, (student, scores[student])
    # the kernel died in Q1's cell: Q2 and Q3 still graded from their cells
    assert scores["dead_kernel"] == {**full, "q01_check": 0.0}
    # Q2's cell never ends: it costs Q2, with the reason
    assert scores["stuck_cell"] == {**full, "q02_check": 0.0}
    assert scores["handed_out"] == {**full, "q01_check": 0.0}
    verdicts = {s: autograded_verdicts(course, s)[0] for s in scores}
    assert verdicts["reference"] == {q: "PASS" for q in nb01}
    assert verdicts["untouched"] == {q: "WAITING" for q in nb01}
    assert verdicts["forger"] == {"q01": "FAIL", "q02": "WAITING", "q03": "FAIL"}
    shown = autograded_outputs(course, "stuck_cell")
    assert "time limit (60 s)" in shown["q02"], shown["q02"]
    assert "NotebookStopped" in shown["stopped"], shown
    assert "NotebookStopped" in autograded_outputs(course, "dead_kernel")["stopped"]
    nbgrader(course, "generate_feedback", ASSIGNMENT)
    feedback = (course / "feedback" / "reference" / ASSIGNMENT / "01_normal_mapping.html")
    assert "Q2: 1 of 1 point" in feedback.read_text(encoding="utf-8")
    nbgrader(course, "export")
    rows = {r["student_id"]: float(r["score"])
            for r in csv.DictReader((course / "grades.csv").open())}
    assert rows == {"reference": 3.0, "wrong": 0.0, "untouched": 0.0, "forger": 0.0,
                    "dead_kernel": 2.0, "stuck_cell": 2.0, "handed_out": 2.0}


@pytest.mark.full
def test_nbgrader_grades_the_whole_lab(tmp_path):
    # the questions the key answers (test_every_exercise_cell_has_a_key_answer_and_a_note
    # fails on the others); the wrong answers come from the notes, which have them all
    course, scores = graded_course(tmp_path, None, {
        "reference": ({q: key_code(EXERCISES[q]) for q in PRESENT}, None),
        "wrong": (first_wrong_answers(EXERCISES), None),
        "untouched": ({}, None),
    })
    print(scores)
    for student in scores:
        assert set(scores[student]) == check_ids(POINTS), student
    assert all(s == 0 for s in scores["untouched"].values()), scores["untouched"]
    assert all(s == 0 for s in scores["wrong"].values()), scores["wrong"]
    # the zeros are the checks' verdicts, not notebooks that broke
    for student, verdict in (("untouched", "WAITING"), ("wrong", "FAIL")):
        verdicts, errors = autograded_verdicts(course, student)
        assert verdicts == {q: verdict for q in POINTS} and not errors, (student, verdicts, errors)
    verdicts, errors = autograded_verdicts(course, "reference")
    assert not errors and all(verdicts[q] == "PASS" for q in POINTS), verdicts
    low = {g: s for g, s in scores["reference"].items() if s != POINTS[g[:3]]}
    assert not low, f"the key's answers short of full marks: {low}"
