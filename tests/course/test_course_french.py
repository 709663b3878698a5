"""The teacher's side in French: ``python -m tplib release DIR --lang fr`` makes the nbgrader
course of the French edition (notebooks/fr/, the same cells and grading as the English course,
its README and test cells' comments in French), and ``python -m tplib key --lang fr`` writes the
answer document from the French notes (teacher/notes/fr/, built by tools/french_edition.py)."""
import nbformat
import pytest

from key_lines import key_lines, leaks
from tplib.__main__ import main
from tplib.course import notes, release
from tplib.course.answer_key import HEADINGS, document
from tplib.course.assignment import POINTS
from tplib.course.release import ASSIGNMENT
from tplib.i18n import translator

pytest.importorskip("nbgrader")
FR = translator("fr")


def _cells(folder):
    return {path.name: nbformat.read(path, as_version=4).cells
            for path in sorted((folder / "source" / ASSIGNMENT).glob("*.ipynb"))}


def test_the_french_release_is_the_english_course_in_french(tmp_path):
    assert main(["release", str(tmp_path / "fr"), "--lang", "fr"]) == 0
    release(tmp_path / "en")
    french, english = _cells(tmp_path / "fr"), _cells(tmp_path / "en")
    assert list(french) == list(english)
    for name in english:
        language = [c for c in french[name] if c.get("id") == "langue"]
        assert len(language) == 1 and 'set_language("fr")' in language[0].source
        assert language[0].metadata["nbgrader"]["locked"]  # a lesson cell
        rest = [c for c in french[name] if c.get("id") != "langue"]
        assert [c.metadata.get("nbgrader") for c in rest] == \
            [c.metadata.get("nbgrader") for c in english[name]], name
        for fr, en in zip(rest, english[name]):
            if en.metadata.get("nbgrader", {}).get("grade"):  # a test cell: the same code
                assert [l for l in fr.source.splitlines() if not l.startswith("#")] == \
                    [l for l in en.source.splitlines() if not l.startswith("#")]
                assert fr.source.startswith("# Test de correction automatique de Q")
    readme = (tmp_path / "fr" / "README.md").read_text(encoding="utf-8")
    assert readme.startswith("# TP Shaders\u00a0: un cours nbgrader") and "12 points en tout" in readme
    assert any(key_lines().values())
    text = "".join(c.source for cells in french.values() for c in cells) + readme
    assert not leaks("".join(text.split())), "lines of the key in the French release"


def test_a_language_without_notebooks_is_refused_before_anything_is_written(tmp_path):
    with pytest.raises(ValueError, match="en or fr"):
        release(tmp_path / "de", lang="de")
    assert not (tmp_path / "de").exists()
    assert main(["key", "--out", str(tmp_path / "key"), "--lang", "de"]) == 2
    assert not (tmp_path / "key").exists()


def test_the_french_notes_have_the_headings_the_document_looks_up():
    for q in POINTS:
        found = notes.sections(notes.note(q, "fr"))
        assert set(found) == {"", *map(FR, HEADINGS)}, q
        assert found[""].startswith(f"# Q{int(q[1:])} — ")


def test_the_french_answer_document_gives_each_answer_why_and_the_wrong_ones(tmp_path):
    assert main(["key", "--out", str(tmp_path), "--lang", "fr"]) == 0
    text = (tmp_path / "answer_key.md").read_text(encoding="utf-8")
    assert text == document(lang="fr")
    assert text.startswith("# TP Shaders — le corrigé de l'enseignant")
    page = (tmp_path / "answer_key.html").read_text(encoding="utf-8")
    assert "<html lang='fr'>" in page and "le corrigé" in page
    for q in POINTS:
        section = text.split(f"\n## Q{int(q[1:])} ")[1].split("\n## Q")[0]
        for heading in ("### La réponse (1 point)", "### Pourquoi",
                        "### Les mauvaises réponses que la vérification détecte",
                        "### L'erreur du rapport"):
            assert heading in section, (q, heading)
        for wrong in notes.wrong_answers(q):  # the same code as the English notes'
            assert wrong.code in section, (q, wrong.name)
    assert "ombre propre" in text and "−∇d" in text


@pytest.mark.full
def test_nbgrader_grades_a_french_notebook_in_french(tmp_path):
    """The French 02 through nbgrader: the key's answer earns its point, a wrong one none, and
    the feedback speaks French (the notebook's language cell chose it before the test cell)."""
    from course_helpers import first_wrong_answers, gradebook_scores, key_code, lab_exercises, submit
    from test_course import nbgrader

    ex = lab_exercises()["q04"]
    course = tmp_path / "course"
    release(course, lang="fr", only=["02"])
    nbgrader(course, "generate_assignment", ASSIGNMENT)
    submit(course, "reference", {"q04": key_code(ex)})
    submit(course, "wrong", first_wrong_answers({"q04": ex}))
    nbgrader(course, "autograde", ASSIGNMENT)
    assert gradebook_scores(course, "reference") == {"q04_check": 1.0}
    assert gradebook_scores(course, "wrong") == {"q04_check": 0.0}
    nbgrader(course, "generate_feedback", ASSIGNMENT)
    page = (course / "feedback" / "wrong" / ASSIGNMENT / "02_parallax_mapping.html").read_text(
        encoding="utf-8")
    assert "Q4\u00a0: 0 point sur 1" in page and "(ÉCHEC)" in page
