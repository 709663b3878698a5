"""``python -m tplib key --question qNN --student NAME``: one question's lines handed to a stuck
student, recorded where the grader reads it; that question earns 0 for that student.

The hand-out file (``OUT/NAME.qNN.handout.json``) is what the student's notebook loads
(``answers.use_handout``: :mod:`tplib.student.handouts`); the course's ledger
``COURSE/handouts.json`` (``{student: {question: when}}``) is what the grader reads
(:func:`handed_out`, :func:`earned`).
"""
from __future__ import annotations

import json
import re
from datetime import datetime, timezone
from pathlib import Path

from tplib.student import key as _key
from tplib.student.blocks import QUESTION_OF
from tplib.student.handouts import FORMAT, QUESTIONS

LEDGER = "handouts.json"
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")  # nbgrader's student ids, as file names


def _lines(question: str) -> str:
    """The key's answer to ``question`` as the student writes it (GLSL or Python text, or the
    JSON of a data answer)."""
    answer = _key.answer(question)
    return answer if isinstance(answer, str) else json.dumps(answer, indent=1,
                                                             ensure_ascii=False)


def handed_out(course) -> dict[str, dict[str, str]]:
    """``{student: {question: when}}``: the hand-outs recorded in ``course`` (none: ``{}``).

    Raises
    ------
    ValueError
        ``COURSE/handouts.json`` is not a ledger of hand-outs.
    """
    path = Path(course) / LEDGER
    if not path.is_file():
        return {}
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path} is not a ledger of hand-outs: {exc}") from None
    if not isinstance(data, dict) or not all(isinstance(v, dict) for v in data.values()):
        raise ValueError(f"{path} is not a ledger of hand-outs ({{student: {{question: when}}}})")
    return data


def earned(course, student: str, question: str, points: float) -> float:
    """What ``question`` earns ``student`` whose answer scored ``points``: 0 where the teacher
    handed its lines out, else ``points``."""
    return 0.0 if question in handed_out(course).get(student, {}) else points


def write_handout(question: str, student: str, out=".", course=".") -> Path:
    """Write ``out/STUDENT.QUESTION.handout.json`` (the key's lines for ``question``) and record
    the hand-out in ``course/handouts.json``.

    Parameters
    ----------
    question : str
        ``"q01"`` ... ``"q12"``.
    student : str
        The student's id (nbgrader's: letters, digits, ``.``, ``_``, ``-``).
    out, course : str or Path
        Where the hand-out goes, and the course folder whose ledger records it.

    Returns
    -------
    Path
        The hand-out file.

    Raises
    ------
    ValueError
        An unknown question or a student id that is not a plain name.
    tplib.student.key.KeyNotInstalled
        This machine has no key.
    """
    if question not in QUESTIONS:
        raise ValueError(f"--question must be one of q01 to q12, got {question!r}")
    if not _NAME.match(student or ""):
        raise ValueError(f"--student must be the student's id (letters, digits, '.', '_', "
                         f"'-'), got {student!r}")
    lines = _lines(question)
    when = datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    block = next((b for b, q in QUESTION_OF.items() if q == question), None)
    handout = {"tplib_handout": FORMAT, "question": question, "student": student,
               "issued": when, "block": block, "lines": lines,
               "note": f"Handed out by the teacher: Q{int(question[1:])} earns 0 for {student} "
                       f"(recorded in the course's {LEDGER})."}
    out, course = Path(out), Path(course)
    ledger = handed_out(course)  # a broken ledger fails before anything is written
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"{student}.{question}.handout.json"
    path.write_text(json.dumps(handout, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    ledger.setdefault(student, {})[question] = when
    course.mkdir(parents=True, exist_ok=True)
    temporary = course / (LEDGER + ".tmp")
    temporary.write_text(json.dumps(ledger, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    temporary.replace(course / LEDGER)
    return path
