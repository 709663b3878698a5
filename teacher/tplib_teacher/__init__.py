"""The teacher's key and notes of the TP Shaders lab, as their own distribution.

tplib (what students install) holds no answer.  The grader's environment and the teacher install
this one from the course's checkout: ``pip install ./teacher``.  tplib finds it by name
(:mod:`tplib.student.key`); in a checkout it reads ``teacher/key/`` directly, so self-study from a
checkout needs no install.
"""
from __future__ import annotations

from pathlib import Path

__version__ = "1.0"

_HERE = Path(__file__).resolve().parent


def _folder(name: str) -> Path:
    # installed: tplib_teacher/key (the wheel's copy); in the checkout: teacher/key beside it
    inside = _HERE / name
    return inside if inside.is_dir() else _HERE.parent / name


def key_folder() -> Path:
    """The folder of the key's files (``qNN.glsl``, ``.py``, ``.json``, ``qNN.BLOCK.glsl``)."""
    return _folder("key")


def notes_folder() -> Path:
    """The folder of the teacher's notes (``qNN.md``)."""
    return _folder("notes")
