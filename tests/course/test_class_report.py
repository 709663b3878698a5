"""``python -m tplib class-report``: a synthetic class whose misconceptions are known, graded by
the course's grader, counted back by the report."""
import ast
import json
from pathlib import Path
from concurrent.futures import ThreadPoolExecutor

import nbformat
import pytest

from tplib.__main__ import main
from tplib.course import cells, class_report, grader, notes, release
from tplib.course.release import ASSIGNMENT
from tplib.student.predictions import MEASURED_MIME

NOTEBOOK = "01_normal_mapping.ipynb"
RIGHT = {name: tuple(value) for name, value in
         json.loads((Path(__file__).resolve().parents[2] / "teacher" / "key" / "q03.json")
                    .read_text(encoding="utf-8")).items()}
"""Q3's right numbers (the teacher's key)."""


def varyings(**changed):
    return "my_varyings = " + repr({**RIGHT, **changed})


NOTE = {w.misconception: w.code for w in notes.wrong_answers("q03")}

#: student: (Q3's answer as typed, what the report must count it as; p01_shadow's guess)
CLASS = {
    "ana": (varyings(), "passed", "no"),
    "ben": ("my_varyings = {\n" + "".join(f"  {k!r}: {list(v)!r},\n" for k, v in RIGHT.items())
            + "}", "passed", "yes"),
    "carla": ("my_varyings = " + NOTE["frag_pos_in_object_space"], "frag_pos_in_object_space",
              "yes"),
    # the same mistake, written otherwise: recognised by what it does, not its text
    "dan": (varyings(vf_frag_pos=list(ast.literal_eval(NOTE["frag_pos_in_object_space"])
                                      ["vf_frag_pos"])), "frag_pos_in_object_space", "no"),
    "eve": ("my_varyings = " + NOTE["tangent_vectors_in_object_space"],
            "tangent_vectors_in_object_space", ...),
    "femi": (varyings(vf_text_coords=(0.25, 0.75)), "other", "yes"),
    "gus": (None, "untouched", ...),
}
MEASURED = {"p01_shadow": "no", "p01_turn": "stays"}


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    folder = tmp_path_factory.mktemp("class") / "course"
    release(folder, only=["01"])
    source = nbformat.read(folder / "source" / ASSIGNMENT / NOTEBOOK, as_version=4)
    specs = {q: s for q, s in grader.question_specs(source).items() if q == "q03"}

    def autograded(student):
        answer, _expected, guess = CLASS[student]
        nb = nbformat.from_dict(json.loads(json.dumps(source)))
        for cell in nb.cells:
            grade_id = cell.metadata.get("nbgrader", {}).get("grade_id", "")
            if grade_id == "q03_answer" and answer is not None:
                cell.source = cells.fill(cell.source, "my_varyings", answer)
            if "p01_shadow" in cells.tags(cell):
                if guess is not ...:
                    cell.source = cell.source.replace("...", repr(guess))
        grades = grader.grade_notebook(nb, specs)
        for cell in nb.cells:
            grade_id = cell.metadata.get("nbgrader", {}).get("grade_id", "")
            if grade_id == "q03_check":
                cell.outputs = [grades["q03"].output()]
            for pid in MEASURED:  # what the picture after each prediction reports
                if pid in cell.source and "held(" in cell.source:
                    value = "yes" if student == "femi" else MEASURED[pid]  # one forged output
                    cell.outputs = [nbformat.v4.new_output("execute_result", data={
                        MEASURED_MIME: {"pid": pid, "measured": value}})]
        out = folder / "autograded" / student / ASSIGNMENT
        out.mkdir(parents=True)
        nbformat.write(nb, out / NOTEBOOK)

    with ThreadPoolExecutor(max_workers=3) as pool:
        list(pool.map(autograded, CLASS))
    return folder


def test_the_report_counts_the_class_misconceptions(course, tmp_path, capsys):
    out = tmp_path / "report.json"
    assert main(["class-report", str(course), "--json", str(out)]) == 0, capsys.readouterr()
    summary = json.loads(out.read_text(encoding="utf-8"))
    assert summary["students"] == len(CLASS)
    q3 = summary["questions"]["q03"]
    expected = [e for _a, e, _g in CLASS.values()]
    assert q3["submitted"] == len(CLASS)
    assert q3["passed"] == expected.count("passed") and q3["untouched"] == 1
    assert q3["wrong"] == {"frag_pos_in_object_space": 2, "tangent_vectors_in_object_space": 1,
                           "other": 1}
    for group, example in q3["example"].items():
        assert CLASS[example["student"]][1] == group
        assert "my_varyings" in example["answer"] and example["message"]
    names = {w.misconception: w.name for w in notes.wrong_answers("q03")}
    assert q3["names"]["frag_pos_in_object_space"] == names["frag_pos_in_object_space"]
    shadow = summary["predictions"]["p01_shadow"]
    assert shadow["choices"] == ["yes", "no"] and shadow["measured"] == "no"
    assert shadow["guesses"] == {"yes": 3, "no": 2} and shadow["guessed"] == 5
    assert shadow["held"] == 2
    turn = summary["predictions"]["p01_turn"]
    assert turn["measured"] == "stays" and turn["guessed"] == 0
    page = (course / "class_report.html").read_text(encoding="utf-8")
    assert page.count("data:image/png;base64,") == 1 + len(summary["predictions"])
    assert names["tangent_vectors_in_object_space"] in page


def test_the_reports_words_come_from_the_catalogue(course, monkeypatch):
    monkeypatch.setattr(class_report, "_", lambda text: f"«{text}»")
    page = class_report.page(class_report.summarise(course))
    assert "<h1>«What the class got wrong»</h1>" in page and "«Predictions»" in page


def test_the_report_needs_an_autograded_course(tmp_path, capsys):
    assert main(["class-report", str(tmp_path)]) == 2
    assert "nbgrader autograde" in capsys.readouterr().err
