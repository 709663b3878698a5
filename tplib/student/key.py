"""The teacher's key: the reference answer of every exercise, read from one place.

In a checkout the key is the folder ``teacher/key/`` beside ``tplib/``, one file per question,
which a teacher reads and edits:

``qNN.glsl``  the GLSL lines of a shader exercise (what a student writes in the cell)
``qNN.py``    the Python a student writes (Q2)
``qNN.json``  a data answer: a dict, a number or a choice (Q3, Q7, Q8)
``qNN.BLOCK.glsl``  lines of question NN's answer that the lab's shaders need beyond the
              student's exercise (the ``#begin snippet BLOCK`` block of a shader: Q12's
              ``triplanar_weights``, which the weights-as-colours picture draws)

A wheel carries the same files packed into ``tplib/student/_key.bin`` (zlib-compressed JSON), so that
opening a file of the installed package shows no answer.  This stops a browsing student, not
one who takes tplib apart.  The module is private: the checks, the passes' pictures drawn before
a student's answer, and the teacher's commands read it; no public call of tplib hands out an
answer without a pass.
"""
from __future__ import annotations

import base64
import functools
import json
import zlib
from pathlib import Path

SUFFIXES = (".glsl", ".py", ".json")
PACKED = Path(__file__).resolve().parent / "_key.bin"


def key_dir() -> Path | None:
    """The checkout's ``teacher/key`` folder, or None in an installed wheel."""
    folder = Path(__file__).resolve().parents[2] / "teacher" / "key"
    return folder if folder.is_dir() else None


def read_folder(folder: Path) -> dict[str, str]:
    """``{file name: text}`` of every key file in ``folder``."""
    return {p.name: p.read_text(encoding="utf-8") for p in sorted(folder.iterdir())
            if p.suffix in SUFFIXES}


def pack(files: dict[str, str]) -> bytes:
    """The packed form of :func:`read_folder`'s files (what the wheel ships)."""
    return base64.b85encode(zlib.compress(json.dumps(files, sort_keys=True).encode("utf-8"), 9))


def unpack(data: bytes) -> dict[str, str]:
    """The files packed by :func:`pack`."""
    return json.loads(zlib.decompress(base64.b85decode(data)).decode("utf-8"))


@functools.lru_cache(maxsize=1)
def files() -> dict[str, str]:
    """Every key file's text, from the checkout's folder, else from the wheel's packed key.

    Raises
    ------
    FileNotFoundError
        Neither is there (an install made without its build hook).
    """
    folder = key_dir()
    if folder is not None:
        return read_folder(folder)
    if PACKED.is_file():
        return unpack(PACKED.read_bytes())
    raise FileNotFoundError(
        "tplib's teacher's key is missing: neither teacher/key/ beside tplib/ nor "
        f"{PACKED.name} inside it. Reinstall tplib from its checkout (pip install -e . there, "
        "or pip install . to build the wheel, which packs the key).")


def answer(question: str):
    """The reference answer of ``question`` (``"q01"`` ... ``"q12"``): the text of its
    ``.glsl`` or ``.py`` file, or the value of its ``.json`` file.

    Raises
    ------
    ValueError
        The key has no file for ``question``.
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
