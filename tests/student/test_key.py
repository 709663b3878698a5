"""The teacher's key: the answers live in teacher/key only; before a student's answer passed,
the passes draw the lab without that step (never the key), after it the student's own lines
(kept for the next notebooks); the key's lines fill the blocks only where the key is and
TPLIB_DRAW_WITH_KEY=1 (the teacher's pictures, this test run's); no PASS holds an answer."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from key_lines import key_lines, leaks
from tplib import gl
from tplib.student import blocks as _blocks
from tplib.student import key as _key
from tplib.student import answers

ROOT = Path(__file__).resolve().parents[2]


def test_the_key_has_lines_to_search_for():
    lines = key_lines()
    for question in ("q01", "q04", "q05", "q06", "q09", "q10", "q12"):
        assert lines[f"{question}.glsl"], question
    assert "t=clamp(da/(da-db),0.0,1.0)" in lines["q10.glsl"]
    assert leaks("    t = clamp(da / (da - db),\n 0.0, 1.0);") == [
        ("q10.glsl", "t=clamp(da/(da-db),0.0,1.0)")]  # spaces and line breaks ignored


@pytest.mark.parametrize("folder", ["shaders", "notebooks"])
def test_no_key_line_in_the_shaders_nor_the_notebooks(folder):
    found = []
    for path in sorted((ROOT / folder).rglob("*")):
        if path.is_file() and path.suffix in {".glsl", ".vert", ".frag", ".geom", ".comp",
                                              ".ipynb", ".md", ".py"}:
            found += [(path.relative_to(ROOT).as_posix(), *leak)
                      for leak in leaks(path.read_text(encoding="utf-8"))]
    assert not found, found


def test_no_key_line_in_the_readme():
    assert not leaks((ROOT / "README.md").read_text(encoding="utf-8"))


def test_the_block_names_are_the_answers_blocks():
    assert {block: q for q, (_, block) in answers.BLOCKS.items()} == _blocks.QUESTION_OF


def test_no_public_reference_and_a_forged_pass_reveals_nothing():
    assert not hasattr(_blocks, "key_lines")
    assert not hasattr(answers, "reference")
    answers._passed.pop("q10", None)
    forged = answers.passed("q10", "")  # called by hand, not by the check
    assert forged.passed and "clamp" not in forged.message
    assert "first" in answers.reveal("q10")
    # a forged record of a pass: reveal runs the check again on its answer, which fails
    answers._passed["q10"] = ("tplib.student.checks.shading",
                              "check_edge_interpolation", {"code": "t = 0.5;"})
    assert "first" in answers.reveal("q10")
    assert "q10" not in answers._passed


def test_the_listing_and_read_shader_show_the_blank():
    for question, (name, block) in answers.BLOCKS.items():
        for text in (answers.listing(question), gl.read_shader(name)):
            assert not leaks(text), (question, leaks(text))


def test_load_source_hands_out_the_blank_not_the_key():
    defines = {"INTERPOLATION": 1, "NORMALS": 1, "MAX_RAYS": 1, "OCCLUSION": 0,
               "LOCAL_SIZE": 64, "MAX_RECORDS": 5, "CELLS_PER_POINT": 1, "TEXTURING": 2}
    empty = {"density": "return 0.0;", "library": ""}
    for name in ("parallax/quad.frag", "marching_cubes/list_triangles.geom",
                 "common/slice.vert", "marching_cubes/render.frag",
                 "marching_cubes/compute/vertices.comp", "marching_cubes/compute/signs.comp"):
        snippets = empty if "compute" in name else None
        assert not leaks(gl.load_source(name, snippets, defines).text), name
        compiled = gl.shaders._compiled_source(name, snippets, defines).text
        assert leaks(compiled), name  # with the key (this run's setting): the lab (control)
        with pytest.MonkeyPatch.context() as m:
            m.setenv("TPLIB_DRAW_WITH_KEY", "0")  # a student's machine
            compiled = gl.shaders._compiled_source(name, snippets, defines).text
        assert not leaks(compiled), (name, leaks(compiled))


def _run(code: str, **env) -> None:
    """``code`` in a fresh interpreter with only ``env`` set (no key drawing unless asked)."""
    subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT,
                   env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin", **env})


LIST_TRIANGLES = ("text = shaders._compiled_source('marching_cubes/list_triangles.geom', "
                  "defines={'MAX_RECORDS': 5, 'CELLS_PER_POINT': 1}).text\n")


def test_the_provider_is_registered_by_importing_the_passes_alone(tmp_path):
    head = "import tplib.marching_cubes\nfrom tplib.gl import shaders\n" + LIST_TRIANGLES
    _run(head + "assert 'Q5 not passed yet' in text and 'cube_case |=' not in text, text\n",
         TPLIB_PASSED_DIR=str(tmp_path))
    _run(head + "assert 'cube_case |= 1 << c' in text, text\n", TPLIB_PASSED_DIR=str(tmp_path),
         TPLIB_DRAW_WITH_KEY="1")


def test_a_passed_answer_draws_in_the_next_session_too(tmp_path):
    mine = "int cube_case = 0; // mine\nfor (int c = 0; c < 8; ++c) cube_case += 0;"
    _run("from tplib.student import blocks\nblocks.use_passed('q05', %r)\n" % mine,
         TPLIB_PASSED_DIR=str(tmp_path))
    assert (tmp_path / "q05.glsl").read_text() == mine
    _run("import tplib\nfrom tplib.gl import shaders\n" + LIST_TRIANGLES
         + "assert '// mine' in text, text\n", TPLIB_PASSED_DIR=str(tmp_path))
    _run("from tplib.student import blocks\nblocks.forget('q05')\n",
         TPLIB_PASSED_DIR=str(tmp_path))
    assert not (tmp_path / "q05.glsl").exists()


def test_a_picture_without_a_step_names_the_question_and_its_notebook(monkeypatch, capsys):
    monkeypatch.setenv("TPLIB_DRAW_WITH_KEY", "0")
    monkeypatch.setattr(_blocks, "_told", set())
    assert _blocks.fill("case_index") == _blocks.WITHOUT["case_index"]
    assert _blocks.fill("case_index") == _blocks.WITHOUT["case_index"]
    said = capsys.readouterr().err
    assert said.count("Q5") == 2 and said.count("03_marching_cubes_passes.ipynb") == 1, said
    for name, question in _blocks.QUESTION_OF.items():
        assert (ROOT / "notebooks" / _blocks.NEEDS[question][0]).is_file()
        assert not leaks(_blocks.WITHOUT[name] or ""), name


def test_a_passed_answer_fills_the_block_and_the_key_comes_back():
    name = "marching_cubes/include/vertex.glsl"
    mine = "t = da / (da - db);  // mine"
    try:
        _blocks.use_passed("q10", mine)
        assert mine in gl.shaders._compiled_source("marching_cubes/compute/vertices.comp",
                                      defines={"INTERPOLATION": 1, "NORMALS": 1, "MAX_RAYS": 1,
                                               "OCCLUSION": 0, "LOCAL_SIZE": 64},
                                      snippets={"density": "return 0.0;", "library": ""}).text
    finally:
        _blocks.forget("q10")
    assert mine not in gl.read_shader(name)
    assert _key.answer("q10") in _blocks.fill("edge_interpolation")  # this run: the key
    with pytest.MonkeyPatch.context() as m:
        m.setenv("TPLIB_DRAW_WITH_KEY", "0")
        assert _blocks.fill("edge_interpolation") is None  # the blank: the midpoint


def test_the_q12_helper_comes_from_the_key_only_where_asked(monkeypatch):
    assert _blocks.fill("triplanar_weights") == _key.block("triplanar_weights")
    assert "pow(" not in gl.read_shader("marching_cubes/include/triplanar.glsl")
    monkeypatch.setenv("TPLIB_DRAW_WITH_KEY", "0")
    assert _blocks.fill("triplanar_weights") == _blocks.WITHOUT["triplanar_weights"]


def test_no_key_no_key_lines_even_when_asked(monkeypatch):
    """A student's install has no key: TPLIB_DRAW_WITH_KEY=1 changes nothing there."""
    from tplib.student import key as key_module

    monkeypatch.setattr(key_module, "key_dir", lambda: None)
    assert not key_module.available()
    with pytest.raises(key_module.KeyNotInstalled, match="pip install ./teacher"):
        key_module.files()
    assert _blocks.fill("case_index") == _blocks.WITHOUT["case_index"]


def test_an_error_never_quotes_the_lines_the_key_filled_in():
    source = gl.shaders._compiled_source("common/slice.vert")
    (origin,) = [o for o in source.origins if o.owner == "slice_layer"]
    assert origin.label == "the lines of block slice_layer"
    assert not "".join(origin.lines).strip()  # compiled, but not quoted in a diagnostic
    assert _key.answer("q06").strip() in source.text
