"""The French edition follows the English one (tools/french_edition.py): every English paragraph,
comment and prose string has a French entry that is neither missing nor fuzzy, notebooks/fr/ is
what the tool builds from them, its code cells are the English ones token for token, and every
message of tplib is translated in the French catalogue, whose compiled .mo is the one committed."""
import ast
import importlib.util
import sys
import tokenize
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("french_edition",
                                               ROOT / "tools" / "french_edition.py")
fe = sys.modules["french_edition"] = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(fe)

ENGLISH = fe.english_notebooks()


def test_every_english_notebook_has_a_french_one():
    assert [p.name for p in ENGLISH] == sorted(p.name for p in fe.FRENCH.glob("*.ipynb"))
    assert {p.stem for p in ENGLISH} == {p.stem for p in fe.CATALOGUES.glob("*.po")}


def test_every_english_paragraph_has_a_french_entry_neither_missing_nor_fuzzy():
    stale = [line for path in ENGLISH
             for line in fe.problems(path, fe.read_catalogue(fe.catalogue_path(path.name)))]
    stale += fe.note_problems(fe.read_catalogue(fe.NOTES_CATALOGUE))  # the teacher's notes
    assert not stale, ("English prose without its French (python tools/french_edition.py "
                       "--update, translate, drop the fuzzy flags, build):\n" + "\n".join(stale))


def test_every_french_entry_has_french_typography():
    """A non-breaking space before : ; ? ! and inside « » (fe.typography), outside code."""
    catalogues = [fe.catalogue_path(p.name) for p in ENGLISH] + [fe.NOTES_CATALOGUE,
                                                                 fe.TPLIB_CATALOGUE]
    plain = [f"{po.name}: {m.string[:70]!r}" for po in catalogues
             for m in fe.read_catalogue(po) if m.id and m.string and m.string != m.id
             and fe.typography(m.string, markdown=po.parent.name != "LC_MESSAGES"
                               and not m.string.startswith(("'", '"', "f", "#")))
             != m.string]
    assert not plain, "a plain space where French typography wants a non-breaking one " \
        "(fe.typography):\n" + "\n".join(plain)


def test_notebooks_fr_is_what_the_tool_builds():
    differ = [str(path.relative_to(ROOT)) for path, text in fe.built().items()
              if not path.is_file() or path.read_text(encoding="utf-8") != text]
    assert not differ, ("not what tools/french_edition.py builds (run it): "
                        + ", ".join(differ))


def test_every_tplib_message_is_translated_and_the_mo_is_compiled_from_the_po():
    stale = fe.tplib_problems(fe.read_catalogue(fe.TPLIB_CATALOGUE))
    assert not stale, "tplib's messages without French:\n" + "\n".join(stale)
    assert fe.TPLIB_CATALOGUE.with_suffix(".mo").read_bytes() == fe.compiled_mo(), (
        "the committed tplib.mo is not the .po compiled: run python tools/french_edition.py")


def _code(cell_source):
    """A code cell's tokens: (type, text), a string or comment by its type alone, and each
    f-string's fields (their code)."""
    shape, fields = [], []
    for token in fe._tokens(cell_source):
        if token.type in (tokenize.COMMENT, tokenize.NL, tokenize.NEWLINE):
            continue
        if token.type == tokenize.STRING:
            shape.append((tokenize.STRING, ""))
            node = ast.parse(token.string, mode="eval").body
            for constant in ast.walk(node):  # a string inside a field may differ too
                if isinstance(constant, ast.Constant) and isinstance(constant.value, str):
                    constant.value = ""
            fields.append([ast.dump(v) for v in ast.walk(node) if isinstance(v, ast.FormattedValue)])
        else:
            shape.append((token.type, token.string))
    return shape, fields


@pytest.mark.parametrize("path", ENGLISH, ids=lambda p: p.stem[:2])
def test_french_code_cells_are_the_english_ones_token_for_token(path):
    english = nbformat.read(path, as_version=4).cells
    french = nbformat.read(fe.FRENCH / path.name, as_version=4).cells
    language = [c for c in french if c.get("id") == fe.LANGUAGE_CELL_ID]
    assert [c.source for c in language] == [fe.LANGUAGE_CELL]
    french = [c for c in french if c.get("id") != fe.LANGUAGE_CELL_ID]
    assert [(c.cell_type, c.id, c.metadata) for c in french] == \
        [(c.cell_type, c.id, c.metadata) for c in english]
    for en, fr in zip(english, french):
        if en.cell_type == "code":
            assert _code(fr.source) == _code(en.source), f"cell {en.id}"


def test_the_language_cell_comes_before_the_first_code_cell_and_chooses_french():
    for path in ENGLISH:
        cells = nbformat.read(fe.FRENCH / path.name, as_version=4).cells
        first = next(c for c in cells if c.cell_type == "code")
        assert first.id == fe.LANGUAGE_CELL_ID, path.name
    namespace = {}
    from tplib import i18n
    try:
        exec(fe.LANGUAGE_CELL, namespace)
        assert i18n._("PASS") != "PASS"   # the French catalogue answers
    finally:
        i18n.set_language(None)


# ---- the tool's update, on a notebook made here

def _notebook(*markdown):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell(m, id=f"cell{i}") for i, m in enumerate(markdown)]
    nb.cells.append(nbformat.v4.new_code_cell('f(look="the grout stays dark")  # a hint',
                                              id="code"))
    return nb


def test_a_changed_english_paragraph_is_fuzzy_with_its_old_english_and_is_named(tmp_path):
    before = _notebook("# Title\n\nThe bevels catch the light.", "> **Le rapport dit** : « … »")
    old = fe.merge(fe.Catalog(locale="fr"), fe.entries(before), "")
    assert [m.id for m in old if m.id] == ["# Title", "The bevels catch the light.",
                                           '"the grout stays dark"', "# a hint"]
    for message, french in zip([m for m in old if m.id],
                               ["# Titre", "Les biseaux prennent la lumière.",
                                '"le joint reste sombre"', "# un indice"]):
        message.string = french
    after = _notebook("# Title\n\nThe bevels catch the light, the faces do not.\n\nNew text.",
                      "> **Le rapport dit** : « … »")
    merged = fe.merge(old, fe.entries(after), "")
    changed = merged.get("The bevels catch the light, the faces do not.", context="cell0")
    assert changed.fuzzy and changed.previous_id == ["The bevels catch the light."]
    assert changed.string == "Les biseaux prennent la lumière."
    assert merged.get("# Title", context="cell0").string == "# Titre"
    assert not merged.get("New text.", context="cell0").string
    path = tmp_path / "01_x.ipynb"
    nbformat.write(after, path)
    named = fe.problems(path, merged)
    assert len(named) == 2 and "cell cell0, markdown fuzzy" in named[0] \
        and "'The bevels catch the light, the faces do not.'" in named[0] \
        and "missing: 'New text.'" in named[1]
    built = nbformat.reads(fe.build_notebook(path, merged), as_version=4)
    # fuzzy and missing fall back to the English; the report's box is copied as it is
    assert built.cells[0].source == ("# Titre\n\nThe bevels catch the light, the faces do not."
                                     "\n\nNew text.")
    assert built.cells[1].source == "> **Le rapport dit** : « … »"
    assert built.cells[2].source == fe.LANGUAGE_CELL
    assert built.cells[3].source == 'f(look="le joint reste sombre")  # un indice'


def test_a_po_file_written_and_read_back_keeps_fuzzy_and_previous(tmp_path):
    catalogue = fe.Catalog(locale="fr")
    catalogue.add("New English.", "Ancien français.", context="c1", flags={"fuzzy"},
                  previous_id="Old English.")
    path = tmp_path / "x.po"
    fe.write_catalogue(catalogue, path)
    text = path.read_text(encoding="utf-8")
    assert '#| msgid "Old English."' in text and "#, fuzzy" in text
    again = fe.read_catalogue(path).get("New English.", context="c1")
    assert again.fuzzy and fe.translated(again) is None


def test_paragraphs_keep_a_fenced_block_whole():
    text = "Intro:\n\n```c++\nglActiveTexture(GL_TEXTURE0);\n\nglBindTexture(t);\n```\n\nEnd."
    assert fe.paragraphs(text) == ["Intro:", "```c++\nglActiveTexture(GL_TEXTURE0);\n\n"
                                   "glBindTexture(t);\n```", "End."]


@pytest.mark.parametrize("token, prose", [
    ('"the highlight is where the light points"', True), ('"p00_highlight"', False),
    ('"1.0 - length(ws)"', False), ("f\"{name}: {m['triangles']} triangles\"", True),
    ("f\"{np.array_equal(a, b)}\"", False), ('"// Q5: the cell\'s case"', False),
    ("# a number", True), ('"top"', False)])
def test_which_code_tokens_are_prose(token, prose):
    found = [t for t in fe._tokens(f"x = {token}\n" if not token.startswith("#") else token)
             if t.type in (tokenize.STRING, tokenize.COMMENT)]
    assert fe.is_prose(found[0]) is prose


def test_a_predictions_choices_are_translated_its_keys_are_not():
    source = 'answers.predict("p00_highlight", ..., choices=("top", "bottom"), tolerance=0)'
    assert [t.string for t in fe.prose_tokens(source)] == ['"top"', '"bottom"']
