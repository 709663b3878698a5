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
from tplib.i18n import N_, translator

LANGUAGE = {".glsl": "glsl", ".py": "python", ".json": "json"}


def key_language(question: str) -> str | None:
    """``"glsl"``, ``"python"`` or ``"json"``: the form of ``question``'s key file (None: the
    key has no answer for it)."""
    for name in _key.files():
        stem, _, suffix = name.partition(".")
        if stem == question:
            return LANGUAGE["." + suffix]
    return None


def _answer_block(question: str, tr) -> str:
    language = key_language(question)
    if language is None:
        return tr(N_("*The key has no answer for Q{n} yet: write `teacher/key/{q}.glsl`, `.py` "
                     "or `.json`.*")).format(n=int(question[1:]), q=question)
    answer = _key.answer(question)
    text = json.dumps(answer, indent=1, ensure_ascii=False) if language == "json" else answer
    return f"```{language}\n{dedent(text).strip(chr(10))}\n```"


#: the notes' sections the document gives, as their headings read in English (a French note's
#: headings are their French, :func:`tplib.i18n.translator`'s)
HEADINGS = (N_("Why"), WRONG, N_("The report's mistake"))
N_("Wrong answers the check catches")  # WRONG, for the catalogue

#: the languages the document is written in (the French notes: teacher/notes/fr/)
LANGUAGES = ("en", "fr")


def document(questions=None, lang: str = "en") -> str:
    """The answer document's Markdown.

    Parameters
    ----------
    questions : iterable of str, optional
        Default: Q1-Q12, in order.
    lang : str
        One of :data:`LANGUAGES`: ``"fr"`` writes it in French, from the French notes.

    Raises
    ------
    ValueError
        ``lang`` is not one of :data:`LANGUAGES`.
    """
    if lang not in LANGUAGES:
        raise ValueError(f"--lang {lang}: the answer document is written in "
                         f"{' or '.join(LANGUAGES)}")
    tr = translator(lang)
    questions = list(questions or POINTS)
    have_notes = notes_dir(lang) is not None
    total = sum(POINTS[q] for q in questions)
    parts = [tr(N_("# TP Shaders — the teacher's answer key")) + "\n",
             tr(N_("Each question: the answer (from `teacher/key/`), why, the wrong answers its "
                   "check catches, and the mistake of the student's report where it made one. "
                   "Keep this document away from students. Points: {total:g} in all "
                   "(`tplib/course/assignment.py`, POINTS).")).format(total=total) + "\n"]
    for q in questions:
        title = f"# Q{int(q[1:])}"
        found = sections(strip_ids(note(q, lang))) if have_notes else {}
        parts.append("#" + (found.get("") or title).lstrip() + "\n")
        answer = (tr(N_("### The answer ({points:g} point)")) if POINTS[q] == 1 else
                  tr(N_("### The answer ({points:g} points)"))).format(points=POINTS[q])
        parts.append(answer + "\n\n" + _answer_block(q, tr) + "\n")
        if not have_notes:
            parts.append(tr(N_("*The notes (why, wrong answers, the report's mistake) are in "
                               "tplib's checkout, `teacher/notes/`.*")) + "\n")
            continue
        for heading in map(tr, HEADINGS):
            body = found.get(heading, "").replace("\n### ", "\n#### ")
            if body.startswith("### "):
                body = "#" + body
            parts.append(f"### {heading}\n\n{body or '–'}\n")
    return "\n".join(parts)


def write_answer_document(out, lang: str = "en") -> list[Path]:
    """Write ``out/answer_key.md`` and ``out/answer_key.html``, in ``lang`` (:func:`document`).

    Returns
    -------
    list of Path
        The two files.
    """
    text = document(lang=lang)  # first: a refused language writes nothing
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    md = out / "answer_key.md"
    md.write_text(text, encoding="utf-8")
    import mistune  # nbconvert's Markdown renderer (the teacher extra brings it)

    title = translator(lang)(N_("TP Shaders — the answer key"))
    page = (f"<!DOCTYPE html>\n<html lang='{lang}'><head><meta charset='utf-8'><title>"
            f"{html.escape(title)}</title>"
            "<style>body{font-family:sans-serif;max-width:52em;margin:auto}"
            "pre{background:#f4f4f4;padding:.6em;overflow-x:auto}</style></head><body>\n"
            f"{mistune.html(text)}</body></html>\n")
    page_path = out / "answer_key.html"
    page_path.write_text(page, encoding="utf-8")
    return [md, page_path]


def missing() -> list[str]:
    """The questions Q1-Q12 the key has no answer for."""
    return [q for q in POINTS if key_language(q) is None]
