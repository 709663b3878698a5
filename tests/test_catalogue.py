"""The messages a student reads go through the one catalogue (tplib.i18n): the tables written
before they are shown (hints, what to write, the verdicts' words, the ideas of a refused try)
are marked where they are defined, so that extraction finds them, and are looked up when
shown, so that a catalogue loaded later still changes them."""
from pathlib import Path

import pytest

import tplib
from tplib import i18n
from tplib.student import answers
from tplib.student import verdicts as checks
from tplib.student import tries
from tplib.student.checks import passes as mc

extract = pytest.importorskip("babel.messages.extract")  # jupyterlab's dependency

TPLIB = Path(tplib.__file__).resolve().parent


def extracted(*modules):
    """The message ids Babel's Python extractor finds in ``modules`` (default keywords)."""
    found = set()
    for module in modules:
        for _lineno, message, _comments, _context in extract.extract_from_file(
                "python", TPLIB / module):
            found.add(message)
    return found


def test_extraction_sees_every_hint_and_every_what_to_write():
    found = extracted("student/answers.py")
    for question, steps in answers.HINTS.items():
        for step in steps:
            assert step in found, (question, step)
    for question, what in answers.TO_WRITE.items():
        assert what in found, (question, what)
    assert "hint {step} of {total} ({question}): {text}" in found
    assert "{question}: {what}, then run the cell again." in found


def test_extraction_sees_the_verdicts_words_and_the_refusals():
    assert set(checks.LABELS.values()) <= extracted("student/verdicts.py")
    assert set(mc._THINK.values()) <= extracted("student/checks/passes.py")
    assert tries.THINK in extracted("student/tries.py")


class Marking:
    """A catalogue loaded after import: it knows each message of ``known``, shown as «…»."""

    def __init__(self, known):
        self.known = set(known)

    def gettext(self, message):
        return f"«{message}»" if message in self.known else message


@pytest.mark.parametrize("question", ["q02", "q08"])
def test_a_hint_is_looked_up_when_shown(monkeypatch, question):
    steps = answers.HINTS[question]
    monkeypatch.setattr(i18n, "_translation", Marking([steps[1]]))
    assert answers.hint(question, 2).endswith(f"«{steps[1]}»")
    assert not answers.hint(question, 1).endswith("»")


def test_a_waiting_verdict_is_looked_up_when_shown(monkeypatch):
    what = answers.TO_WRITE["q07"]
    monkeypatch.setattr(i18n, "_translation",
                        Marking([what, checks.LABELS["WAITING"]]))
    shown = str(answers.waiting("q07"))
    assert shown.startswith("«WAITING for your answer»: q07: ") and f"«{what}»" in shown


def test_the_verdicts_words_are_looked_up_when_shown(monkeypatch):
    monkeypatch.setattr(i18n, "_translation", Marking(["PASS", "FAIL"]))
    passed, failed = checks.CheckResult(True, "right"), checks.CheckResult(False, "wrong")
    assert str(passed) == "«PASS»: right" and str(failed) == "«FAIL»: wrong"
    assert "<b>«FAIL»</b>: wrong" in failed._repr_html_()
    assert passed.verdict == "PASS" and failed.verdict == "FAIL"  # the key stays the same


def test_the_gl_layers_messages_go_through_the_catalogue(monkeypatch):
    """tplib.gl imports nothing of tplib outside gl: tplib registers its lookup there
    (tplib.gl.messages), so a refusal on the student's line follows the catalogue too."""
    import tplib.gl as gl
    from tplib.gl import messages
    from tplib.gl.diagnostics import Origin
    from tplib.gl.directives import check_directives

    assert messages._lookup is i18n._
    message = "this '#{word}' has no '#if' before it in {label}"
    monkeypatch.setattr(i18n, "_translation", Marking([message]))
    with pytest.raises(gl.ShaderError, match="«this '#elif' has no '#if' before it in your code»"):
        check_directives(Origin("your code", ["#elif 1"], True, "q12"), "#elif 1")


def test_extraction_sees_the_gl_layers_messages():
    found = set()
    for path in (TPLIB / "gl").glob("*.py"):
        for _lineno, message, _comments, _context in extract.extract_from_file("python", path):
            found.add(message)
    from tplib.gl import environment

    assert set(environment.OVERRIDES.values()) <= found
    assert "this '#{word}' has no '#if' before it in {label}" in found
