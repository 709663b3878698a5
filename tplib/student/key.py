"""Where the teacher's key is found, on the machines that have it: the teacher's and the grader's.

What students install (tplib's wheel) holds no answer in any form.  The key is the folder
``teacher/key/`` of the course's checkout, one file per question, which a teacher reads and edits:

``qNN.glsl``  the GLSL lines of a shader exercise (what a student writes in the cell)
``qNN.py``    the Python a student writes (Q2)
``qNN.json``  a data answer: a dict, a number or a choice (Q3, Q7, Q8)
``qNN.BLOCK.glsl``  lines of question NN's answer that the lab's shaders need beyond the
              student's exercise (the ``#begin snippet BLOCK`` block of a shader: Q12's
              ``triplanar_weights``, which the weights-as-colours picture draws)

It is found in the checkout beside ``tplib/`` (self-study, the teacher), else in the
distribution ``tplib-teacher`` (``pip install ./teacher``: the grading environment).  Nothing a
student runs reads it: the checks compare with stored results (:mod:`tplib.student.references`),
and the pictures before a PASS draw the lab without that step (:mod:`tplib.student.blocks`).
The teacher's commands (the answer document, a hand-out), the script that makes the stored
results and the tests read it.
"""
from __future__ import annotations

import importlib.util
import json
from pathlib import Path

SUFFIXES = (".glsl", ".py", ".json")
DISTRIBUTION = "tplib_teacher"  #: the package of ``pip install ./teacher``


class KeyNotInstalled(FileNotFoundError):
    """The teacher's key is not on this machine (a student's install)."""


def key_dir() -> Path | None:
    """The key's folder: the checkout's ``teacher/key``, else the installed ``tplib-teacher``'s,
    else None (what students install)."""
    folder = Path(__file__).resolve().parents[2] / "teacher" / "key"
    if folder.is_dir():
        return folder
    if importlib.util.find_spec(DISTRIBUTION) is not None:
        folder = importlib.import_module(DISTRIBUTION).key_folder()
        if folder.is_dir():
            return folder
    return None


def available() -> bool:
    """True where the key is on this machine (the teacher's checkout, the grader)."""
    return key_dir() is not None


def read_folder(folder: Path) -> dict[str, str]:
    """``{file name: text}`` of every key file in ``folder``."""
    return {p.name: p.read_text(encoding="utf-8") for p in sorted(folder.iterdir())
            if p.suffix in SUFFIXES}


def files() -> dict[str, str]:
    """Every key file's text.

    Raises
    ------
    KeyNotInstalled
        This machine has no key (tplib installed from its wheel, without ``tplib-teacher``).
    """
    folder = key_dir()
    if folder is None:
        raise KeyNotInstalled(
            "the teacher's key is not on this machine: tplib's wheel holds no answer. It is the "
            "folder teacher/key/ of the course's checkout; a grading environment installs it "
            "with pip install ./teacher (run in the checkout).")
    return read_folder(folder)


def answer(question: str):
    """The reference answer of ``question`` (``"q01"`` ... ``"q12"``): the text of its
    ``.glsl`` or ``.py`` file, or the value of its ``.json`` file.

    Raises
    ------
    ValueError
        The key has no file for ``question``.
    KeyNotInstalled
        This machine has no key.
    """
    texts = files()
    for suffix in SUFFIXES:
        name = question + suffix
        if name in texts:
            return json.loads(texts[name]) if suffix == ".json" else texts[name]
    have = sorted({n.split(".")[0] for n in texts})
    raise ValueError(f"the teacher's key has no answer for {question!r}; it has "
                     f"{', '.join(have) or 'none'} (files teacher/key/qNN.glsl, .py or .json)")


def block(name: str) -> str | None:
    """The lines of the key's ``qNN.NAME.glsl`` file (a shader block that belongs to question
    NN's answer but is no exercise of its own), or None when the key has none."""
    for file, text in files().items():
        parts = file.split(".")
        if len(parts) == 3 and parts[1] == name and parts[2] == "glsl":
            return text
    return None


def questions() -> list[str]:
    """The questions the key answers, in order."""
    return sorted({n.split(".")[0] for n in files()})
