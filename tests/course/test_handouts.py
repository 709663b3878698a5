"""A teacher hands one question's lines to a stuck student: the hand-out file holds them and
says the question earns 0, the course's ledger records it (what the grader reads), and the
student's notebook loads it: its lines draw the pictures from then on."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tplib.course import handouts
from tplib.student import answers
from tplib.student import blocks as _blocks
from tplib.student import key as _key
from tplib.student.handouts import handouts_used, read_handout

ROOT = Path(__file__).resolve().parents[2]


def test_a_handout_holds_the_questions_lines_and_the_ledger_records_it(tmp_path):
    path = handouts.write_handout("q10", "alice", tmp_path / "out", tmp_path / "course")
    data = json.loads(path.read_text())
    assert path.name == "alice.q10.handout.json"
    assert data["lines"] == _key.answer("q10") and data["block"] == "edge_interpolation"
    assert "earns 0" in data["note"] and data["student"] == "alice"
    handouts.write_handout("q03", "alice", tmp_path / "out", tmp_path / "course")
    assert json.loads(read_handout(tmp_path / "out" / "alice.q03.handout.json")["lines"]) == \
        _key.answer("q03")  # a data answer: its JSON
    ledger = handouts.handed_out(tmp_path / "course")
    assert sorted(ledger["alice"]) == ["q03", "q10"]
    assert handouts.earned(tmp_path / "course", "alice", "q10", 1) == 0
    assert handouts.earned(tmp_path / "course", "alice", "q09", 1) == 1
    assert handouts.earned(tmp_path / "course", "bob", "q10", 1) == 1
    assert handouts.handed_out(tmp_path / "nowhere") == {}


@pytest.mark.parametrize("question, student, match", [
    ("q13", "alice", "q01 to q12"), ("q05", "../alice", "student's id"), ("q05", "", "id")])
def test_a_bad_question_or_student_writes_nothing(tmp_path, question, student, match):
    with pytest.raises(ValueError, match=match):
        handouts.write_handout(question, student, tmp_path, tmp_path)
    assert not list(tmp_path.iterdir())


def test_a_broken_ledger_is_named_and_nothing_is_written(tmp_path):
    (tmp_path / "handouts.json").write_text("[1, 2")
    with pytest.raises(ValueError, match="handouts.json"):
        handouts.write_handout("q05", "alice", tmp_path / "out", tmp_path)
    assert not (tmp_path / "out").exists()


def test_the_command_writes_the_handout_and_refuses_half_a_request(tmp_path):
    def run(*args):
        return subprocess.run([sys.executable, "-m", "tplib", "key", *args], cwd=ROOT,
                              capture_output=True, text=True)

    proc = run("--question", "q05", "--student", "bob", "--out", str(tmp_path),
               "--course", str(tmp_path))
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "bob.q05.handout.json").is_file() and "earns 0" in proc.stdout
    assert "q05" in handouts.handed_out(tmp_path)["bob"]
    proc = run("--question", "q05")
    assert proc.returncode == 2 and "--student" in proc.stderr


def test_the_student_loads_a_handout_and_its_lines_draw(tmp_path, monkeypatch):
    monkeypatch.setenv("TPLIB_DRAW_WITH_KEY", "0")  # a student's machine
    # nothing passed yet: no lines kept from an earlier check in this process or on disk
    monkeypatch.setenv("TPLIB_PASSED_DIR", str(tmp_path / "passed"))
    monkeypatch.setattr(_blocks, "_passed", {})
    path = handouts.write_handout("q10", "alice", tmp_path, tmp_path)
    assert _blocks.fill("edge_interpolation") is None  # before: the midpoint
    said = answers.use_handout(path)
    assert "Q10" in said and "earns 0" in said
    assert _blocks.fill("edge_interpolation") == _key.answer("q10")
    assert handouts_used()["q10"]["student"] == "alice"


@pytest.mark.parametrize("text, match", [
    ("not json", "not JSON"), ('{"a": 1}', "not a tplib hand-out"),
    ('{"tplib_handout": 1, "question": "q99", "lines": "x"}', "q01 to q12"),
    ('{"tplib_handout": 1, "question": "q05", "lines": " "}', "no lines")])
def test_a_file_that_is_no_handout_is_refused_by_name(tmp_path, text, match):
    path = tmp_path / "x.handout.json"
    path.write_text(text)
    with pytest.raises(ValueError, match=match):
        answers.use_handout(path)
