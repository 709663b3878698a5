"""The lab's pictures before any answer are byte for byte those drawn when the answers sat in
the shader files: every pass's output that an exercise block feeds, drawn now with
the teacher's key filling the blank blocks, against digests recorded at commit 824a366 (before
the blocks were blanked) by ``python tests/key_pictures.py``.

Bytes are exact on one driver only: the test runs where the renderer is the recorded one
(llvmpipe of this project's machines) and is skipped elsewhere, where the reference-image
tests, with their tolerances, still hold."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

import key_pictures

pytestmark = pytest.mark.gl

RECORD = json.loads((Path(__file__).parents[1] / "reference" / "key_pictures.json").read_text())


@pytest.fixture(scope="module")
def outputs():
    from tplib.student import blocks as _blocks
    _blocks.forget()  # before any answer: the key in every block
    if key_pictures.renderer() != RECORD["renderer"]:
        pytest.skip(f"digests recorded on {RECORD['renderer']}, not {key_pictures.renderer()}")
    return key_pictures.outputs()


def test_every_recorded_output_is_drawn(outputs):
    assert sorted(outputs) == sorted(RECORD["digests"])


@pytest.mark.parametrize("name", sorted(RECORD["digests"]))
def test_the_picture_before_any_answer_is_byte_identical(name, outputs):
    assert key_pictures.digest(outputs[name]) == RECORD["digests"][name]
