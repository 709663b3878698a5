"""A teacher's hand-out: one question's lines given to a stuck student, so that the lessons
after it can go on.  ``python -m tplib key --question qNN --student NAME`` writes the file
(:mod:`tplib.course.handouts`, which also records it where the grader reads: that question
earns 0); the student's notebook loads it with ``answers.use_handout("FILE")``."""
from __future__ import annotations

import json
from pathlib import Path

from tplib.i18n import _
from tplib.student import blocks as _blocks

FORMAT = 1  #: the hand-out file's format number
QUESTIONS = tuple(f"q{n:02d}" for n in range(1, 13))

_used: dict[str, dict] = {}  # question -> the hand-out loaded in this session


def read_handout(path) -> dict:
    """The hand-out file at ``path``, validated: ``{"question", "student", "lines", ...}``.

    Raises
    ------
    ValueError
        The file is not a hand-out of tplib (not JSON, another format, a question outside
        q01-q12, no lines).
    FileNotFoundError
        There is no file at ``path``.
    """
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path} is not a hand-out: not JSON ({exc})") from None
    if not isinstance(data, dict) or data.get("tplib_handout") != FORMAT:
        raise ValueError(f"{path} is not a tplib hand-out (format {FORMAT}); ask your teacher "
                         "for the file python -m tplib key --question ... wrote")
    if data.get("question") not in QUESTIONS:
        raise ValueError(f"{path}: the question must be one of q01 to q12, got "
                         f"{data.get('question')!r}")
    if not isinstance(data.get("lines"), str) or not data["lines"].strip():
        raise ValueError(f"{path}: the hand-out holds no lines")
    return data


def use_handout(path) -> str:
    """Load a teacher's hand-out: its lines draw the pictures that need that question from now
    on (this session and the next ones), and the hand-out is recorded: that question earns 0.

    Parameters
    ----------
    path : str or Path
        The file the teacher gave you (``NAME.qNN.handout.json``).

    Returns
    -------
    str
        What was loaded, and that the question earns 0.
    """
    data = read_handout(path)
    question = data["question"]
    _used[question] = data
    if question in _blocks.QUESTION_OF.values():
        _blocks.use_passed(question, data["lines"])
    return _("Q{n}: your teacher's hand-out (for {student}) is loaded; its lines draw the "
             "pictures from now on. This question earns 0: the hand-out is recorded.").format(
        n=int(question[1:]), student=data.get("student", "?"))


def handouts_used() -> dict[str, dict]:
    """``{question: hand-out}`` of the hand-outs loaded in this session."""
    return dict(_used)
