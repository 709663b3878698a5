"""``python -m tplib key --out DIR``: the teacher's answer document (the corrigé).

For each question Q1-Q12: the key's answer (``teacher/key/qNN.*``), why it is right, the wrong
answers its check catches and the report's mistake (``teacher/notes/qNN.md``).  Written as
``DIR/answer_key.md`` and, rendered, ``DIR/answer_key.html``.
"""
from __future__ import annotations

import html
import json
from pathlib import Path
from textwrap import dedent

from tplib.student import key as _key
from tplib.course.assignment import POINTS
from tplib.course.notes import WRONG, note, notes_dir, sections, strip_ids

LANGUAGE = {".glsl": "glsl", ".py": "python", ".json": "json"}


def key_language(question: str) -> str | None:
    """``"glsl"``, ``"python"`` or ``"json"``: the form of ``question``'s key file (None: the
    key has no answer for it)."""
    for name in _key.files():
        stem, _, suffix = name.partition(".")
        if stem == question:
            return LANGUAGE["." + suffix]
    return None


def _answer_block(question: str) -> str:
    language = key_language(question)
    if language is None:
        return (f"*The key has no answer for Q{int(question[1:])} yet: write "
                f"`teacher/key/{question}.glsl`, `.py` or `.json`.*")
    answer = _key.answer(question)
    text = json.dumps(answer, indent=1, ensure_ascii=False) if language == "json" else answer
    return f"```{language}\n{dedent(text).strip(chr(10))}\n```"


def document(questions=None) -> str:
    """The answer document's Markdown.

    Parameters
    ----------
    questions : iterable of str, optional
        Default: Q1-Q12, in order.
    """
    questions = list(questions or POINTS)
    have_notes = notes_dir() is not None
    parts = ["# TP Shaders — the teacher's answer key\n",
             "Each question: the answer (from `teacher/key/`), why, the wrong answers its check "
             "catches, and the mistake of the student's report where it made one. Keep this "
             f"document away from students. Points: {sum(POINTS[q] for q in questions):g} in "
             "all (`tplib/course/assignment.py`, POINTS).\n"]
    for q in questions:
        title = f"# Q{int(q[1:])}"
        found = sections(strip_ids(note(q))) if have_notes else {}
        parts.append("#" + (found.get("") or title).lstrip() + "\n")
        parts.append(f"### The answer ({POINTS[q]:g} point{'s' if POINTS[q] != 1 else ''})\n\n"
                     + _answer_block(q) + "\n")
        if not have_notes:
            parts.append("*The notes (why, wrong answers, the report's mistake) are in tplib's "
                         "checkout, `teacher/notes/`.*\n")
            continue
        for heading in ("Why", WRONG, "The report's mistake"):
            body = found.get(heading, "").replace("\n### ", "\n#### ")
            if body.startswith("### "):
                body = "#" + body
            parts.append(f"### {heading}\n\n{body or '–'}\n")
    return "\n".join(parts)


def write_answer_document(out) -> list[Path]:
    """Write ``out/answer_key.md`` and ``out/answer_key.html``.

    Returns
    -------
    list of Path
        The two files.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    text = document()
    md = out / "answer_key.md"
    md.write_text(text, encoding="utf-8")
    import mistune  # nbconvert's Markdown renderer (the teacher extra brings it)

    page = (f"<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>"
            f"{html.escape('TP Shaders — the answer key')}</title>"
            "<style>body{font-family:sans-serif;max-width:52em;margin:auto}"
            "pre{background:#f4f4f4;padding:.6em;overflow-x:auto}</style></head><body>\n"
            f"{mistune.html(text)}</body></html>\n")
    page_path = out / "answer_key.html"
    page_path.write_text(page, encoding="utf-8")
    return [md, page_path]


def missing() -> list[str]:
    """The questions Q1-Q12 the key has no answer for."""
    return [q for q in POINTS if key_language(q) is None]
