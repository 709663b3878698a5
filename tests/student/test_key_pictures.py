"""The lab's pictures, byte for byte, against digests recorded by ``python tests/key_pictures.py
OUT.json``: every pass's output that an exercise block feeds.

* With the teacher's key in the blocks (the teacher's machine, this test run:
  ``TPLIB_DRAW_WITH_KEY=1``), the pictures are those drawn when the answers sat in the shader
  files (tests/reference/key_pictures.json, recorded at commit 824a366, before the blocks were
  blanked).
* Before any answer, in a fresh process as a student's kernel starts (no key in the blocks:
  the lab without each step), they are those of tests/reference/before_answers.json: the
  parallax modes without Q1's lighting and Q4's offset (only "flat" is as with the key), pass 1
  with every quad on layer 0 (Q6), and no triangle after it (Q5), so empty passes 2 to 4.

Bytes are exact on one driver only: the test runs where the renderer is the recorded one
(llvmpipe of this project's machines) and is skipped elsewhere, where the reference-image
tests, with their tolerances, still hold."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import key_pictures

pytestmark = pytest.mark.gl

REFERENCE = Path(__file__).parents[1] / "reference"
RECORD = json.loads((REFERENCE / "key_pictures.json").read_text())
BEFORE = json.loads((REFERENCE / "before_answers.json").read_text())


@pytest.fixture(scope="module")
def outputs():
    from tplib.student import blocks as _blocks
    _blocks.forget()  # no student's answer: the key in every block (this run's setting)
    if key_pictures.renderer() != RECORD["renderer"]:
        pytest.skip(f"digests recorded on {RECORD['renderer']}, not {key_pictures.renderer()}")
    return key_pictures.outputs()


@pytest.fixture(scope="module")
def before(tmp_path_factory):
    """The digests a fresh process draws before any answer, without the key."""
    if key_pictures.renderer() != BEFORE["renderer"]:
        pytest.skip(f"digests recorded on {BEFORE['renderer']}, not {key_pictures.renderer()}")
    folder = tmp_path_factory.mktemp("before")
    env = {**os.environ, "TPLIB_DRAW_WITH_KEY": "0", "TPLIB_PASSED_DIR": str(folder / "passed")}
    proc = subprocess.run([sys.executable, key_pictures.__file__, str(folder / "out.json")],
                          env=env, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "Note: this picture is drawn without" in proc.stderr  # the picture says so
    return json.loads((folder / "out.json").read_text())


def test_every_recorded_output_is_drawn(outputs):
    assert sorted(outputs) == sorted(RECORD["digests"]) == sorted(BEFORE["digests"])


@pytest.mark.parametrize("name", sorted(RECORD["digests"]))
def test_the_picture_with_the_key_is_byte_identical(name, outputs):
    assert key_pictures.digest(outputs[name]) == RECORD["digests"][name]


@pytest.mark.parametrize("name", sorted(BEFORE["digests"]))
def test_the_picture_before_any_answer_is_byte_identical(name, before):
    assert before["digests"][name] == BEFORE["digests"][name]


def test_before_any_answer_only_the_flat_quad_is_the_keys(before):
    same = {n for n, d in before["digests"].items() if RECORD["digests"][n] == d}
    assert same == {"parallax_flat_oblique", "parallax_flat_grazing"}
