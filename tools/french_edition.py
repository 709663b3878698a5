"""Build the French edition: ``notebooks/fr/`` from the English notebooks and a French catalogue
of their prose, and tplib's compiled French messages.

    python tools/french_edition.py            # write notebooks/fr/*.ipynb and tplib's .mo
    python tools/french_edition.py --update   # first bring the catalogues up to the English
    python tools/french_edition.py --check    # change nothing; exit 1 if anything is stale

The English notebook is the source.  Each French notebook is built from it: its markdown cells
paragraph by paragraph, and in its code cells the comments and the string literals that hold
prose, each looked up in the notebook's catalogue ``notebooks/fr/locale/NN_name.po``.  Nothing
else is copied by hand, so the two editions cannot drift: the code cells are the English ones
token for token, plus one cell that chooses the language (``LANGUAGE_CELL``).

A catalogue entry's key is the English text itself (``msgid``) with the id of its cell as its
context (``msgctxt``).  When English prose changes, ``--update`` keeps each translation whose
English is unchanged, carries a changed paragraph's old translation over marked *fuzzy*, with
the English it translated (``#| msgid``) beside the new English, and adds new paragraphs
untranslated.  A missing or fuzzy entry falls back to the English in the build and ``--check``
names it: translate it, remove the ``fuzzy`` flag and build again.

Paragraphs already in French (the lab report's « Le rapport dit » / « En réalité » boxes, which
both editions show) are copied as they are and have no entry.

tplib's own messages (``tplib/locale/fr/LC_MESSAGES/tplib.po``) are extracted from tplib's
``_()`` and ``N_()`` calls by ``--update`` (Babel's extractor, merged as ``msgmerge`` does) and
compiled to the ``.mo`` beside it by every build: the ``.mo`` is committed, because an editable
install and a checkout read it from the tree.

The teacher's notes (``teacher/notes/qNN.md``, the answer document's prose) are built the same
way into ``teacher/notes/fr/`` from ``teacher/notes/locale/fr.po`` (a paragraph, a heading or a
wrong answer's comment per entry, the question as context; code blocks copied as they are).

Every catalogue is read and written with Babel (``babel.messages``).
"""
from __future__ import annotations

import argparse
import datetime
import difflib
import io
import re
import sys
import tokenize
from dataclasses import dataclass
from pathlib import Path

import nbformat
from babel.messages.catalog import Catalog, Message
from babel.messages.extract import extract_from_dir
from babel.messages.mofile import write_mo
from babel.messages.pofile import read_po, write_po

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tools"))
from normalise_notebooks import normal_form  # noqa: E402

ENGLISH = REPO / "notebooks"
FRENCH = ENGLISH / "fr"
CATALOGUES = FRENCH / "locale"
TPLIB_CATALOGUE = REPO / "tplib" / "locale" / "fr" / "LC_MESSAGES" / "tplib.po"
NOTES = REPO / "teacher" / "notes"
NOTES_CATALOGUE = NOTES / "locale" / "fr.po"

FIXED_DATE = datetime.datetime(2026, 1, 1, tzinfo=datetime.timezone.utc)

LANGUAGE_CELL_ID = "langue"
LANGUAGE_CELL = ('from tplib.i18n import set_language\n\n'
                 'set_language("fr")  # les messages de tplib en français')
"""The one code cell a French notebook adds, before its first code cell."""

#: a paragraph already in French: the report's boxes, shown in both editions
ALREADY_FRENCH = re.compile(r"Le rapport dit|En réalité")
#: a string literal that is code (GLSL), not prose: copied as it is
GLSL = re.compile(r"(?<!\s);\s*[\'\"]*$|//\s*Q\d|\b(vec[234]|ivec3|void|uniform)\b|"
                  r"\b(float|int)\s+\w+\s*(=|\(|[\'\"]|$)|\breturn\b[^.]*;|length\s*\(|\bws\b|"
                  r"^\s*[-+]?[\d.]+\s*[-+*/]")
WORD = re.compile(r"[A-Za-z]{2,}")
#: an f-string's replacement field (one level of nested braces)
FIELD = re.compile(r"\{[^{}]*(?:\{[^{}]*\}[^{}]*)*\}")


# ---- what a notebook has to translate

@dataclass(frozen=True)
class Entry:
    """One piece of English to translate: a markdown paragraph, a comment or a string."""

    cell: str      # the cell's id: the entry's context
    text: str      # the English: the entry's msgid
    kind: str      # "markdown", "comment" or "string"


def paragraphs(markdown: str) -> list[str]:
    """``markdown`` cut at its blank lines, a fenced code block kept whole."""
    found, current, fenced = [], [], False
    for line in markdown.split("\n"):
        if line.lstrip().startswith("```"):
            fenced = not fenced
        if not line.strip() and not fenced:
            if current:
                found.append("\n".join(current))
            current = []
        else:
            current.append(line)
    if current:
        found.append("\n".join(current))
    return found


def _tokens(source: str) -> list[tokenize.TokenInfo]:
    """The Python tokens of a code cell (a ``%magic`` or ``!shell`` line read as a comment)."""
    lines = ["#" + line if line.lstrip().startswith(("%", "!")) else line
             for line in source.splitlines(True)]
    return list(tokenize.generate_tokens(io.StringIO("".join(lines)).readline))


def is_prose(token: tokenize.TokenInfo) -> bool:
    """Whether a code cell's token is prose a French reader should read in French: a comment,
    or a string literal of words that is not GLSL."""
    if token.type == tokenize.COMMENT:
        return bool(WORD.search(token.string)) and not token.string.startswith(("#%", "#!"))
    if token.type != tokenize.STRING:
        return False
    prefix = re.match(r"[rRbBfFuU]*", token.string).group()
    body = token.string[len(prefix):]
    if "f" in prefix.lower():  # an f-string: its words, not its fields
        body = FIELD.sub("", body)
    if "print(" in body:  # a program in a string: what it prints is read (its code is kept)
        return True
    return " " in body.strip("'\" \n") and bool(WORD.search(body)) and not GLSL.search(body)


def prose_tokens(source: str) -> list[tokenize.TokenInfo]:
    """The tokens of a code cell to translate: :func:`is_prose`, and the words a prediction
    offers (each string of a ``choices=(...)`` tuple: the student writes one of them)."""
    found, depth = [], None
    tokens = _tokens(source)
    for i, token in enumerate(tokens):
        if depth is None and token.string == "choices" and i + 2 < len(tokens) \
                and tokens[i + 1].string == "=" and tokens[i + 2].string == "(":
            depth = 0
        elif depth is not None and token.type == tokenize.OP and token.string in "()":
            depth += 1 if token.string == "(" else -1
            if depth == 0:
                depth = None
        if is_prose(token) or (depth and token.type == tokenize.STRING):
            found.append(token)
    return found


def entries(nb) -> list[Entry]:
    """The English pieces of notebook ``nb`` to translate, in order (each key once)."""
    found, seen = [], set()
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            pieces = [(p, "markdown") for p in paragraphs(cell.source)
                      if not ALREADY_FRENCH.search(p)]
        elif cell.cell_type == "code":
            pieces = [(t.string, "comment" if t.type == tokenize.COMMENT else "string")
                      for t in prose_tokens(cell.source)]
        else:
            pieces = []
        for text, kind in pieces:
            if (cell.id, text) not in seen:
                seen.add((cell.id, text))
                found.append(Entry(cell.id, text, kind))
    return found


# ---- French typography

NBSP = "\u00a0"
#: what French typography never breaks nor lets touch: a space before : ; ? ! and inside « »
_SPACED = re.compile(r" ([:;?!])(?=\s|$|[*_)»\"'])|« | »")
#: in Markdown, what is not prose: fenced blocks, code, maths, link targets, HTML tags
_NOT_PROSE = re.compile(r"```.*?```|`[^`]*`|\$\$.*?\$\$|\$[^$]*\$|\]\([^)]*\)|<[^>]*>", re.S)


def typography(text: str, markdown: bool = True) -> str:
    """``text`` with French typography: a non-breaking space before ``:`` ``;`` ``?`` ``!``
    and inside « », where a plain space stood; code, maths and link targets untouched (in a
    Python string, its f-string fields)."""
    def fix(prose):
        return _SPACED.sub(lambda m: (NBSP + m.group(1)) if m.group(1) else
                           m.group().replace(" ", NBSP), prose)
    skip = _NOT_PROSE if markdown else FIELD
    out, last = [], 0
    for m in skip.finditer(text):
        out += [fix(text[last:m.start()]), m.group()]
        last = m.end()
    return "".join(out + [fix(text[last:])])


# ---- the catalogues

def catalogue_path(name: str) -> Path:
    """The catalogue of the notebook called ``name`` (``01_normal_mapping.ipynb``)."""
    return CATALOGUES / (Path(name).stem + ".po")


def english_notebooks() -> list[Path]:
    return sorted(p for p in ENGLISH.glob("*.ipynb") if re.match(r"\d\d_", p.name))


def read_catalogue(path: Path) -> Catalog:
    if not path.is_file():
        return Catalog(locale="fr", project="tplib", fuzzy=False)
    with path.open("rb") as f:
        return read_po(f, locale="fr")


def write_catalogue(catalogue: Catalog, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    buffer = io.BytesIO()
    write_po(buffer, catalogue, width=0, include_previous=True, omit_header=False,
             ignore_obsolete=True, no_location=True)
    text = _without_dates(buffer.getvalue().decode("utf-8"))
    if not path.is_file() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


def _without_dates(po_text: str) -> str:
    """A .po without the header lines that change on every write (dates, Babel's version)."""
    return re.sub(r'^"(POT-Creation-Date|PO-Revision-Date|Generated-By): [^"]*\\n"\n', "",
                  po_text, flags=re.M)


def translated(message: Message | None) -> str | None:
    """The French of ``message``, or None where it is missing or fuzzy."""
    if message is None or not message.string or message.fuzzy:
        return None
    return message.string


def merge(old: Catalog, pieces: list[Entry], header_comment: str) -> Catalog:
    """A catalogue of ``pieces`` in order, keeping ``old``'s translations: an unchanged English
    keeps its French; a changed paragraph gets the old French of the most similar English of
    the same cell, marked fuzzy with that English as ``previous_id``; a new one, none."""
    new = Catalog(locale="fr", project="tplib", fuzzy=False, header_comment=header_comment)
    by_cell: dict[str, list[Message]] = {}
    by_text: dict[str, Message] = {}
    for message in old:
        if message.id and message.string:
            by_cell.setdefault(message.context, []).append(message)
            by_text.setdefault(message.id, message)
    wanted = {(p.cell, p.text) for p in pieces}
    used: set[tuple[str, str]] = set()
    for piece in pieces:
        comment = [piece.kind]
        same = old.get(piece.text, context=piece.cell)
        if same is not None and same.string:
            new.add(piece.text, same.string, context=piece.cell, auto_comments=comment,
                    flags=same.flags - {"python-format"}, previous_id=same.previous_id or ())
            continue
        moved = by_text.get(piece.text)
        if moved is not None:  # the same English, now in another cell
            new.add(piece.text, moved.string, context=piece.cell, auto_comments=comment,
                    flags={"fuzzy"} & moved.flags)
            continue
        candidates = [m for m in by_cell.get(piece.cell, [])
                      if (m.context, m.id) not in wanted and (m.context, m.id) not in used]
        carried = _fields_carried(piece, candidates)
        if carried is not None:  # an f-string whose code changed, not its words
            old_message, french = carried
            used.add((old_message.context, old_message.id))
            new.add(piece.text, french, context=piece.cell, auto_comments=comment,
                    flags=old_message.flags - {"python-format", "python-brace-format"})
            continue
        best = max(candidates, key=lambda m: _similarity(m.id, piece.text), default=None)
        if best is not None and _similarity(best.id, piece.text) >= 0.4:
            used.add((best.context, best.id))
            new.add(piece.text, best.string, context=piece.cell, auto_comments=comment,
                    flags={"fuzzy"}, previous_id=best.id)
        else:
            new.add(piece.text, "", context=piece.cell, auto_comments=comment)
    return new


def _fields_carried(piece: Entry, candidates: list[Message]):
    """For an f-string whose words are an old entry's and only its fields (code) changed:
    (that entry, its French with each old field replaced by the new one), else None."""
    if piece.kind != "string" or not piece.text.lstrip("rRbBuU").lower().startswith("f"):
        return None
    for old in candidates:
        if FIELD.sub("", old.id) != FIELD.sub("", piece.text):
            continue
        before, after = FIELD.findall(old.id), FIELD.findall(piece.text)
        if len(before) != len(after):
            continue
        french = old.string
        for a, b in zip(before, after):
            french = french.replace(a, b)
        return old, french
    return None


def _similarity(a: str, b: str) -> float:
    return difflib.SequenceMatcher(None, a, b, autojunk=False).ratio()


# ---- the French notebook

def french_code(source: str, lookup) -> str:
    """The code cell ``source`` with each prose token replaced by ``lookup(token)`` (its French,
    or None to keep it)."""
    lines = source.splitlines(True)
    # replace from the end, so that earlier positions stay valid
    for token in reversed(prose_tokens(source)):
        french = lookup(token.string)
        if french is None or french == token.string:
            continue
        (row0, col0), (row1, col1) = token.start, token.end
        head = "".join(lines[:row0 - 1]) + lines[row0 - 1][:col0]
        tail = lines[row1 - 1][col1:] + "".join(lines[row1:])
        text = head + french + tail
        lines = text.splitlines(True)
    return "".join(lines)


def build_notebook(path: Path, catalogue: Catalog) -> str:
    """The French notebook of the English notebook at ``path``, in its committed form."""
    nb = nbformat.read(path, as_version=4)

    def lookup(cell_id, text):
        return translated(catalogue.get(text, context=cell_id))

    cells = []
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            parts = [p if ALREADY_FRENCH.search(p) else (lookup(cell.id, p) or p)
                     for p in paragraphs(cell.source)]
            cell.source = "\n\n".join(parts)
        elif cell.cell_type == "code":
            if not any(c.cell_type == "code" for c in cells):
                cells.append(nbformat.v4.new_code_cell(LANGUAGE_CELL, id=LANGUAGE_CELL_ID))
            cell.source = french_code(cell.source, lambda text, c=cell.id: lookup(c, text))
        cells.append(cell)
    nb.cells = cells
    return normal_form(nbformat.writes(nb))


def problems(path: Path, catalogue: Catalog) -> list[str]:
    """What the catalogue lacks for the English notebook at ``path``: one line per entry."""
    found = []
    for piece in entries(nbformat.read(path, as_version=4)):
        message = catalogue.get(piece.text, context=piece.cell)
        if translated(message) is None:
            state = "fuzzy (its English changed)" if message is not None and message.string \
                else "missing"
            first = piece.text.strip().splitlines()[0][:70]
            found.append(f"{catalogue_path(path.name).relative_to(REPO)}: cell {piece.cell}, "
                         f"{piece.kind} {state}: {first!r}")
    return found


# ---- the teacher's notes (the answer document's French: python -m tplib key --lang fr)

def note_pieces(markdown: str) -> list[tuple[str, str]]:
    """A note cut into (piece, what follows it): its paragraphs, a heading line on its own."""
    found = []
    for block in paragraphs(markdown.rstrip("\n")):
        segments, fenced = [], False  # [heading], then runs of text or of a fenced block
        for line in block.split("\n"):
            starts = line.lstrip().startswith("```")
            kind = "fence" if fenced or starts else ("heading" if line.startswith("#") else "text")
            if segments and segments[-1][0] == kind and kind != "heading" and not (
                    starts and not fenced):
                segments[-1][1].append(line)
            else:
                segments.append((kind, [line]))
            if starts:
                fenced = not fenced
        for i, (_, lines) in enumerate(segments):
            found.append(("\n".join(lines), "\n" if i < len(segments) - 1 else "\n\n"))
    return found


def _note_prose(piece: str) -> bool:
    return not piece.startswith("```") and not ALREADY_FRENCH.search(piece) and \
        bool(WORD.search(piece))


def english_notes() -> list[Path]:
    return sorted(NOTES.glob("q[0-9][0-9].md"))


def note_entries(path: Path) -> list[Entry]:
    return [Entry(path.stem, piece, "markdown")
            for piece, _ in note_pieces(path.read_text(encoding="utf-8")) if _note_prose(piece)]


def build_note(path: Path, catalogue: Catalog) -> str:
    """The French of the note at ``path``: each prose piece looked up, code and French kept."""
    parts = []
    for piece, after in note_pieces(path.read_text(encoding="utf-8")):
        french = translated(catalogue.get(piece, context=path.stem)) if _note_prose(piece) \
            else None
        parts += [french or piece, after]
    return "".join(parts).rstrip("\n") + "\n"


def note_problems(catalogue: Catalog) -> list[str]:
    found = []
    for path in english_notes():
        for piece in note_entries(path):
            message = catalogue.get(piece.text, context=piece.cell)
            if translated(message) is None:
                state = "fuzzy" if message is not None and message.string else "missing"
                found.append(f"{NOTES_CATALOGUE.relative_to(REPO)}: {piece.cell} {state}: "
                             f"{piece.text.splitlines()[0][:70]!r}")
    return found


# ---- tplib's messages

def tplib_template() -> Catalog:
    """tplib's messages as Babel's extractor finds them (``_``, ``N_``: its default keywords)."""
    template = Catalog(project="tplib", fuzzy=False)
    for filename, lineno, message, comments, context in extract_from_dir(REPO / "tplib"):
        template.add(message, None, [(f"tplib/{filename}", lineno)], auto_comments=comments,
                     context=context)
    return template


def tplib_problems(catalogue: Catalog) -> list[str]:
    """tplib's messages that the French catalogue lacks or marks fuzzy, one line each."""
    found = []
    for message in tplib_template():
        if not message.id:
            continue
        own = catalogue.get(message.id, context=message.context)
        if translated(own) is None:
            where = ", ".join(f"{f}:{n}" for f, n in message.locations[:2])
            state = "fuzzy" if own is not None and own.string else "missing"
            found.append(f"{TPLIB_CATALOGUE.relative_to(REPO)}: {state}: {message.id!r} "
                         f"({where})")
    return found


def update_tplib_catalogue() -> None:
    catalogue = read_catalogue(TPLIB_CATALOGUE)
    catalogue.update(tplib_template(), update_creation_date=False)
    buffer = io.BytesIO()
    write_po(buffer, catalogue, width=0, include_previous=True, ignore_obsolete=True,
             sort_by_file=True)
    TPLIB_CATALOGUE.parent.mkdir(parents=True, exist_ok=True)
    TPLIB_CATALOGUE.write_text(_without_dates(buffer.getvalue().decode("utf-8")),
                               encoding="utf-8")


def compiled_mo() -> bytes:
    """tplib's French .mo compiled from its .po (fuzzy entries left out, as msgfmt does)."""
    catalogue = read_catalogue(TPLIB_CATALOGUE)
    # the .po keeps no dates (they would change on every write): nor does the .mo, whose header
    # Babel fills with them, so that the same .po always compiles to the same bytes
    catalogue.creation_date = catalogue.revision_date = FIXED_DATE
    buffer = io.BytesIO()
    write_mo(buffer, catalogue, use_fuzzy=False)
    return buffer.getvalue()


# ---- the command

HEADER = ("# The French of notebooks/{name}: one entry per paragraph, comment or string.\n"
          "# msgctxt: the cell's id; msgid: the English.  Written by tools/french_edition.py.")


NOTES_HEADER = ("# The French of teacher/notes/qNN.md: one entry per paragraph or heading.\n"
                "# msgctxt: the question; msgid: the English.  Written by tools/french_edition.py.")


def built() -> dict[Path, str]:
    """Every French notebook and note as the tool builds it, by its path."""
    notes = read_catalogue(NOTES_CATALOGUE)
    return {**{FRENCH / path.name: build_notebook(path, read_catalogue(catalogue_path(path.name)))
               for path in english_notebooks()},
            **{NOTES / "fr" / path.name: build_note(path, notes) for path in english_notes()}}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--update", action="store_true",
                      help="bring the catalogues up to the English (new entries empty, changed "
                           "ones fuzzy), then build")
    mode.add_argument("--check", action="store_true",
                      help="change nothing; list what is stale, exit 1 if anything is")
    args = parser.parse_args(argv)
    if args.update:
        for path in english_notebooks():
            po = catalogue_path(path.name)
            merged = merge(read_catalogue(po), entries(nbformat.read(path, as_version=4)),
                           HEADER.format(name=path.name))
            write_catalogue(merged, po)
        write_catalogue(merge(read_catalogue(NOTES_CATALOGUE),
                              [e for path in english_notes() for e in note_entries(path)],
                              NOTES_HEADER), NOTES_CATALOGUE)
        update_tplib_catalogue()
    stale = []
    for path in english_notebooks():
        stale += problems(path, read_catalogue(catalogue_path(path.name)))
    stale += note_problems(read_catalogue(NOTES_CATALOGUE))
    stale += tplib_problems(read_catalogue(TPLIB_CATALOGUE))
    mo = TPLIB_CATALOGUE.with_suffix(".mo")
    outputs = {**built(), mo: compiled_mo()}
    for target, content in outputs.items():
        current = target.read_bytes() if target.is_file() else None
        wanted = content.encode("utf-8") if isinstance(content, str) else content
        if current == wanted:
            continue
        if args.check:
            stale.append(f"{target.relative_to(REPO)}: not what the tool builds "
                         "(run python tools/french_edition.py)")
        else:
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(wanted)
            print(f"written: {target.relative_to(REPO)}")
    for line in stale:
        print(line)
    if stale:
        print(f"{len(stale)} to do: translate each entry named (and drop its fuzzy flag)"
              if args.check else f"{len(stale)} entries to translate (listed above)")
    return 1 if (args.check and stale) else 0


if __name__ == "__main__":
    sys.exit(main())
