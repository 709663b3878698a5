"""``python -m tplib class-report COURSE [--json FILE]``: what the class got wrong, after
``nbgrader autograde``.

For each question: how many students submitted it (their notebook holds its answer cell), passed
it, or left it as shipped (WAITING), and the wrong answers grouped by the misconception the
check recognised in what each answer does (``CheckResult.misconception``, named by the
teacher's notes ``teacher/notes/qNN.md``; a FAIL that names none counts under ``"other"``),
each group with its count and one example.  For each prediction: the class's guesses, read from
the prediction cells' text, against the value the picture measured (what most notebooks'
pictures report, :data:`tplib.student.predictions.MEASURED_MIME`).

The grades are those the grader wrote into the autograded notebooks
(:data:`tplib.course.grader.GRADE_MIME`); nothing of the students' code runs here.  The page is
``COURSE/class_report.html``, its plots embedded PNGs, its words from the catalogue
(:mod:`tplib.i18n`: the course's language).
"""
from __future__ import annotations

import ast
import base64
import html
import io
import json
from collections import Counter
from pathlib import Path

import nbformat

from tplib.course import cells
from tplib.course.grader import GRADE_MIME
from tplib.course.release import ASSIGNMENT
from tplib.i18n import _
from tplib.student.predictions import MEASURED_MIME

OTHER = "other"
EXAMPLE_CHARS = 1500


def _grade_id(cell) -> str:
    return cell.get("metadata", {}).get("nbgrader", {}).get("grade_id", "")


def _guess(source: str):
    """``(pid, guess)`` of a prediction cell's ``predict("pid", GUESS, ...)`` call, the guess
    read as a literal (None: as shipped, or not a literal)."""
    try:
        tree = ast.parse(cells.python(source))
    except SyntaxError:
        return None, None
    for node in ast.walk(tree):
        if (isinstance(node, ast.Call) and len(node.args) >= 2
                and getattr(node.func, "attr", getattr(node.func, "id", "")) == "predict"):
            try:
                pid, guess = ast.literal_eval(node.args[0]), ast.literal_eval(node.args[1])
            except (ValueError, SyntaxError, TypeError):
                return None, None
            if guess is Ellipsis or isinstance(guess, bool) or not isinstance(
                    guess, (str, int, float)):
                return pid, None
            return pid, guess.strip().lower() if isinstance(guess, str) else float(guess)
    return None, None


def _choices(source: str):
    """The ``choices=`` of the teacher's prediction cell, or None (a number)."""
    for node in ast.walk(ast.parse(cells.python(source))):
        if isinstance(node, ast.Call):
            for keyword in node.keywords:
                if keyword.arg == "choices":
                    return [str(c).lower() for c in ast.literal_eval(keyword.value)]
    return None


def read_notebooks(course: Path) -> dict[str, list]:
    """``{student: [autograded notebooks]}`` of the course."""
    root = course / "autograded"
    found = {}
    for folder in sorted(root.glob(f"*/{ASSIGNMENT}")):
        found[folder.parent.name] = [nbformat.read(p, as_version=4)
                                     for p in sorted(folder.glob("*.ipynb"))]
    return found


def misconception_names() -> dict[str, str]:
    """``{misconception id: the name(s) of the notes' wrong answers that have it}`` (empty
    without the checkout's notes)."""
    from tplib.course import notes
    from tplib.course.assignment import POINTS

    names: dict[str, list[str]] = {}
    if notes.notes_dir() is None:
        return {}
    for q in POINTS:
        try:
            wrong = notes.wrong_answers(q)
        except (FileNotFoundError, ValueError):
            continue
        for answer in wrong:
            if answer.misconception:
                names.setdefault(answer.misconception, []).append(answer.name)
    return {k: "; ".join(v) for k, v in names.items()}


def _source_predictions(course: Path) -> dict[str, list | None]:
    """``{pid: choices or None}`` of the teacher's prediction cells (the course's source)."""
    found = {}
    for path in sorted((course / "source" / ASSIGNMENT).glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            if cell.cell_type == "code" and "prediction" in cells.tags(cell):
                pid, _guess_value = _guess(cell.source)
                if pid:
                    found[pid] = _choices(cell.source)
    return found


def summarise(course) -> dict:
    """The report's numbers (the JSON ``--json`` writes).

    Returns
    -------
    dict
        ``{"students": n, "questions": {q: {"submitted", "passed", "untouched", "wrong":
        {misconception: count}, "example": {misconception: {"student", "answer",
        "message"}}, "names": {misconception: the notes' name}}}, "predictions": {pid:
        {"choices": list or None, "guesses": {guess: count}, "measured": value, "guessed":
        n, "held": n}}}``.

    Raises
    ------
    FileNotFoundError
        ``course`` has no ``autograded/`` folder (run ``nbgrader autograde`` first).
    """
    course = Path(course)
    if not (course / "autograded").is_dir():
        raise FileNotFoundError(f"{course} has no autograded/ folder: run nbgrader autograde "
                                f"{ASSIGNMENT} in it first")
    names = misconception_names()
    questions: dict[str, dict] = {}
    guesses: dict[str, list] = {}
    measured: dict[str, Counter] = {}
    notebooks = read_notebooks(course)
    for student, nbs in notebooks.items():
        for nb in nbs:
            answers = {_grade_id(c)[:-len("_answer")]: c.source for c in nb.cells
                       if _grade_id(c).endswith("_answer")}
            for cell in nb.cells:
                if cell.cell_type != "code":
                    continue
                if "prediction" in cells.tags(cell):
                    pid, guess = _guess(cell.source)
                    if pid:
                        guesses.setdefault(pid, []).append(guess)
                for output in cell.get("outputs", []):
                    data = output.get("data", {})
                    if MEASURED_MIME in data:
                        seen = data[MEASURED_MIME]
                        measured.setdefault(seen["pid"], Counter())[json.dumps(
                            seen["measured"])] += 1
                    if GRADE_MIME in data and _grade_id(cell).endswith("_check"):
                        _count(questions, data[GRADE_MIME], student, answers, names)
    predictions = {}
    for pid, choices in _source_predictions(course).items():
        said = [g for g in guesses.get(pid, []) if g is not None]
        value = json.loads(measured[pid].most_common(1)[0][0]) if pid in measured else None
        predictions[pid] = {
            "choices": choices,
            "guesses": dict(Counter(str(g) if choices else g for g in said)) if choices
            else sorted(said),
            "measured": value, "guessed": len(said),
            "held": sum(1 for g in said if value is not None and _held(g, value, choices))}
    return {"students": len(notebooks), "questions": dict(sorted(questions.items())),
            "predictions": predictions}


def _held(guess, value, choices) -> bool:
    if choices:
        return str(guess) == str(value)
    return abs(float(guess) - float(value)) <= 0.25 * max(abs(float(value)), 1e-12)


def _count(questions: dict, grade: dict, student: str, answers: dict, names: dict) -> None:
    q = grade["question"]
    entry = questions.setdefault(q, {"submitted": 0, "passed": 0, "untouched": 0, "wrong": {},
                                     "example": {}, "names": {}})
    entry["submitted"] += 1
    if grade["verdict"] == "PASS":
        entry["passed"] += 1
        return
    if grade["verdict"] == "WAITING":
        entry["untouched"] += 1
        return
    group = grade.get("misconception") or OTHER
    entry["wrong"][group] = entry["wrong"].get(group, 0) + 1
    if group != OTHER:
        entry["names"][group] = names.get(group, group)
    entry["example"].setdefault(group, {"student": student,
                                        "answer": answers.get(q, "")[:EXAMPLE_CHARS],
                                        "message": grade.get("message", "")})


def _png(figure) -> str:
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=90, bbox_inches="tight")
    import matplotlib.pyplot as plt

    plt.close(figure)
    return base64.b64encode(buffer.getvalue()).decode("ascii")


def _question_plot(q: str, entry: dict) -> str:
    import matplotlib.pyplot as plt

    labels = [_("passed"), _("untouched")] + [entry["names"].get(k, _("other"))
                                              for k in entry["wrong"]]
    counts = [entry["passed"], entry["untouched"], *entry["wrong"].values()]
    colours = ["#1b7f3b", "#999999"] + ["#b00020"] * len(entry["wrong"])
    figure, axes = plt.subplots(figsize=(6.5, 0.45 * len(labels) + 0.8))
    axes.barh(range(len(labels)), counts, color=colours)
    axes.set_yticks(range(len(labels)), [label[:48] for label in labels])
    axes.invert_yaxis()
    axes.set_xlabel(_("students"))
    axes.set_title(_("Q{n}: {submitted} submitted").format(n=int(q[1:]),
                                                          submitted=entry["submitted"]))
    return _png(figure)


def _prediction_plot(pid: str, entry: dict) -> str:
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(6.5, 2.6))
    if entry["choices"]:
        choices = entry["choices"]
        counts = [entry["guesses"].get(c, 0) for c in choices]
        axes.bar(range(len(choices)), counts, color=[
            "#1b7f3b" if c == entry["measured"] else "#8a5a00" for c in choices])
        axes.set_xticks(range(len(choices)), choices)
    else:
        if entry["guesses"]:
            axes.hist(entry["guesses"], bins=min(20, max(5, len(entry["guesses"]))),
                      color="#8a5a00")
        if entry["measured"] is not None:
            axes.axvline(entry["measured"], color="#1b7f3b", linewidth=2,
                         label=_("measured: {value:g}").format(value=entry["measured"]))
            axes.legend()
    axes.set_ylabel(_("students"))
    axes.set_title(_("{pid}: the class's guesses (green: what the picture measured)").format(
        pid=pid))
    return _png(figure)


def page(summary: dict) -> str:
    """The report's HTML page."""
    import matplotlib

    matplotlib.use("Agg")
    e = html.escape
    parts = [f"<h1>{e(_('What the class got wrong'))}</h1>",
             f"<p>{e(_('{n} students, from the autograded notebooks.').format(n=summary['students']))}</p>"]
    for q, entry in summary["questions"].items():
        parts.append(f"<h2>Q{int(q[1:])}</h2><img alt='{e(q)}' src='data:image/png;base64,"
                     f"{_question_plot(q, entry)}'>")
        parts.append("<ul>" + "".join(
            f"<li><b>{e(entry['names'].get(k, _('other')))}</b>: {n}"
            f"<details><summary>{e(_('an example ({student})').format(student=entry['example'][k]['student']))}"
            f"</summary><pre>{e(entry['example'][k]['answer'])}</pre><pre>"
            f"{e(entry['example'][k]['message'])}</pre></details></li>"
            for k, n in sorted(entry["wrong"].items(), key=lambda kv: -kv[1])) + "</ul>")
    parts.append(f"<h1>{e(_('Predictions'))}</h1>")
    for pid, entry in summary["predictions"].items():
        parts.append(f"<h2>{e(pid)}</h2><p>{e(_('{guessed} guesses, {held} held.').format(guessed=entry['guessed'], held=entry['held']))}</p>"
                     f"<img alt='{e(pid)}' src='data:image/png;base64,"
                     f"{_prediction_plot(pid, entry)}'>")
    return ("<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>"
            f"{e(_('What the class got wrong'))}</title><style>body{{font-family:sans-serif;"
            "max-width:60em;margin:auto}pre{background:#f4f4f4;padding:.5em;white-space:"
            "pre-wrap}</style></head><body>\n" + "\n".join(parts) + "\n</body></html>\n")


def write_report(course, json_path=None) -> list[Path]:
    """Write ``COURSE/class_report.html`` and, with ``json_path``, the JSON of
    :func:`summarise`.  Returns the files written."""
    course = Path(course)
    summary = summarise(course)
    out = course / "class_report.html"
    out.write_text(page(summary), encoding="utf-8")
    written = [out]
    if json_path is not None:
        Path(json_path).write_text(json.dumps(summary, indent=1, ensure_ascii=False),
                                   encoding="utf-8")
        written.append(Path(json_path))
    return written
