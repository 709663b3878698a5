"""The teacher's notes on each question, ``teacher/notes/qNN.md`` beside the key: why the
answer is right, the wrong answers its check catches (code the tests run), the report's mistake.

See ``teacher/notes/README.md`` for the format.  Like the key, the notes are the teacher's: they
live in the checkout, not in any file a notebook points at.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

WRONG = "Wrong answers the check catches"
_FENCE = re.compile(r"^```(\w+)\n(.*?)^```", re.S | re.M)


def notes_dir(lang: str = "en") -> Path | None:
    """The checkout's ``teacher/notes`` folder, else the installed ``tplib-teacher``'s, else
    None (what students install); ``lang`` ``"fr"``: its ``fr/`` folder, the notes in French
    (built from the English by ``tools/french_edition.py``)."""
    folder = Path(__file__).resolve().parents[2] / "teacher" / "notes"
    if not folder.is_dir():
        try:
            import tplib_teacher
        except ImportError:
            return None
        folder = tplib_teacher.notes_folder()
    if lang != "en":
        folder = folder / lang
    return folder if folder.is_dir() else None


def note(question: str, lang: str = "en") -> str:
    """The Markdown of ``question``'s note, in ``lang``.

    Raises
    ------
    FileNotFoundError
        There is no ``teacher/notes/qNN.md`` (or no checkout).
    """
    folder = notes_dir(lang)
    path = folder / f"{question}.md" if folder else None
    if path is None or not path.is_file():
        raise FileNotFoundError(
            f"no teacher's note for {question}: write teacher/notes/{question}.md in tplib's "
            "checkout (format: teacher/notes/README.md)")
    return path.read_text(encoding="utf-8")


def sections(text: str) -> dict[str, str]:
    """``{title: body}`` of a note's ``## title`` sections, and ``""`` for its title line."""
    parts = re.split(r"^## (.+)\n", text, flags=re.M)
    found = {"": parts[0].strip()}
    for title, body in zip(parts[1::2], parts[2::2]):
        found[title.strip()] = body.strip()
    return found


#: a wrong answer's heading: ``### name {#misconception_id}`` (the id is optional)
_HEADING = re.compile(r"^(.*?)\s*(?:\{#(\w+)\})?\s*$")


@dataclass(frozen=True)
class WrongAnswer:
    """One typical wrong answer of a note: its name, language (``glsl`` or ``python``), code,
    what the note says of it, and the misconception id its check's FAIL carries (None: the
    note gives none)."""

    name: str
    language: str
    code: str
    comment: str
    misconception: str | None = None


def strip_ids(text: str) -> str:
    """``text`` without the ``{#id}`` of its wrong answers' headings (the answer document)."""
    return re.sub(r"^(### .*?)\s*\{#\w+\}[ \t]*$", r"\1", text, flags=re.M)


def wrong_answers(question: str) -> list[WrongAnswer]:
    """The wrong answers of ``question``'s note, in order.

    Raises
    ------
    ValueError
        A wrong answer has no fenced code block, or the note none at all.
    """
    body = sections(note(question)).get(WRONG, "")
    found = []
    for block in re.split(r"^### ", body, flags=re.M)[1:]:
        heading, _, rest = block.partition("\n")
        name, misconception = _HEADING.match(heading).groups()
        fence = _FENCE.search(rest)
        if fence is None:
            raise ValueError(f"teacher/notes/{question}.md: the wrong answer {name!r} has no "
                             "fenced code block (```glsl or ```python)")
        found.append(WrongAnswer(name.strip(), fence.group(1), fence.group(2).rstrip("\n"),
                                 rest[fence.end():].strip(), misconception))
    if not found:
        raise ValueError(f"teacher/notes/{question}.md has no '### name' under '## {WRONG}'")
    return found
