"""The stored results the checks compare a student's answer with: what the teacher's key
gives on each check's test cases (pictures, sampled values, records), never its code.

The files ``references/qNN.npz`` ship in the wheel; ``references/lines.json`` says how many
lines each exercise block's answer has (what :func:`tplib.student.answers.listing` shows) and
on which GL renderer the results were drawn.  They are made from the key by the teacher-side
script ``tools/make_references.py`` (run it again after editing ``teacher/key/``);
``tests/student/test_references.py`` checks that they are current.
"""
from __future__ import annotations

import functools
import json
from pathlib import Path

import numpy as np

FOLDER = Path(__file__).resolve().parent / "references"


@functools.lru_cache(maxsize=None)
def _load(question: str) -> dict:
    path = FOLDER / f"{question}.npz"
    if not path.is_file():
        raise FileNotFoundError(f"tplib's stored results for {question} are missing ({path}); "
                                "reinstall tplib")
    with np.load(path, allow_pickle=False) as data:
        return {name: data[name] for name in data.files}


def results(question: str) -> dict[str, np.ndarray]:
    """``{name: array}``: the key's results on ``question``'s test cases (read-only copies)."""
    out = {}
    for name, array in _load(question).items():
        array = array.copy()
        array.setflags(write=False)
        out[name] = array
    return out


@functools.lru_cache(maxsize=1)
def _facts() -> dict:
    path = FOLDER / "lines.json"
    return json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {}


def line_count(block: str) -> int:
    """How many lines of code the lab's answer for shader block ``block`` has (0: unknown)."""
    return int(_facts().get("lines", {}).get(block, 0))


def renderer() -> str:
    """The GL renderer the stored results were drawn on."""
    return _facts().get("renderer", "")


def truth(question: str):
    """What the checks of Q3, Q5, Q6, Q7 and Q8 still compare with: the teacher's key's
    answer, where the key is on the machine (the one place these checks read it)."""
    from tplib.student import key as _key

    return _key.answer(question)
