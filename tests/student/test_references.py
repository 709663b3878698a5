"""The stored results the checks compare with (tplib/student/references/) are the key's: made
again from the checkout's teacher/key by tools/make_references.py, they are the committed ones;
and the key's own answers pass the checks that read them."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from key_lines import leaks
from tplib.student import references

pytestmark = pytest.mark.gl

ROOT = Path(__file__).resolve().parents[2]
QUESTIONS = ("q01", "q02", "q04", "q09", "q10", "q11", "q12")


@pytest.fixture(scope="module")
def remade(tmp_path_factory):
    from tplib import gl

    here = gl.call(lambda ctx: f"{ctx.info['GL_RENDERER']} | {ctx.info['GL_VERSION']}")
    if here != references.renderer():
        pytest.skip(f"stored on {references.renderer()}, not {here}: exact on one driver only")
    out = tmp_path_factory.mktemp("references")
    env = {**os.environ, "PYTHONPATH": str(ROOT),
           "TPLIB_PASSED_DIR": str(out / "passed")}  # no student's passed lines
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "make_references.py"), str(out)],
                          env=env, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    return out


def test_every_question_has_its_stored_results():
    assert sorted(p.stem for p in references.FOLDER.glob("*.npz")) == list(QUESTIONS)
    assert references.line_count("edge_interpolation") >= 1


@pytest.mark.parametrize("question", QUESTIONS)
def test_the_stored_results_are_current(question, remade):
    with np.load(remade / f"{question}.npz") as fresh:
        stored = references.results(question)
        assert sorted(fresh.files) == sorted(stored)
        for name in fresh.files:
            np.testing.assert_array_equal(fresh[name], stored[name], err_msg=name)


def test_the_line_counts_are_current(remade):
    assert json.loads((remade / "lines.json").read_text()) == json.loads(
        (references.FOLDER / "lines.json").read_text())


def test_the_stored_results_hold_no_key_line():
    for path in references.FOLDER.iterdir():
        with open(path, "rb") as f:
            assert not leaks(f.read().decode("latin-1")), path


def test_the_keys_answers_pass_the_checks_that_read_the_stored_results(monkeypatch):
    from tplib.student import key as _key
    from tplib.student.checks import quad, shading, shapes

    monkeypatch.setenv("TPLIB_DRAW_WITH_KEY", "0")  # the checks never need the key's lines
    namespace = {"np": np}
    exec(_key.answer("q02"), namespace)
    for check, answer in ((quad.check_normal_lighting, _key.answer("q01")),
                          (quad.check_tangent_frame, namespace["tangent_bitangent"]),
                          (quad.check_parallax_offset, _key.answer("q04")),
                          (shading.check_gradient_glsl, _key.answer("q09")),
                          (shading.check_edge_interpolation, _key.answer("q10")),
                          (lambda c: shapes.check_density_shape(c, shapes.NOTEBOOK_TARGET),
                           _key.answer("q11")),
                          (shading.check_triplanar_blend, _key.answer("q12"))):
        result = check(answer)
        assert result.passed, (check, result.message)
        assert not leaks(result.message), (check, leaks(result.message))
