"""The teacher's key: the answers live in teacher/key only, the passes draw with
them until the student's own passed, and no public call hands an answer out without a pass."""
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
        assert leaks(compiled), name  # what the program compiles holds the key (control)


def test_the_provider_is_registered_by_importing_the_passes_alone():
    code = ("import tplib.marching_cubes\nfrom tplib.gl import shaders\n"
            "text = shaders._compiled_source('marching_cubes/list_triangles.geom', "
            "defines={'MAX_RECORDS': 5, 'CELLS_PER_POINT': 1}).text\n"
            "assert 'cube_case |= 1 << c' in text, text\n")
    subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT,
                   env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"})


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
    assert _key.answer("q10") in _blocks.fill("edge_interpolation")


def test_the_q12_helper_comes_from_the_key():
    assert _blocks.fill("triplanar_weights") == _key.block("triplanar_weights")
    assert "pow(" not in gl.read_shader("marching_cubes/include/triplanar.glsl")


def test_an_error_never_quotes_the_lines_the_key_filled_in():
    source = gl.shaders._compiled_source("common/slice.vert")
    (origin,) = [o for o in source.origins if o.owner == "slice_layer"]
    assert origin.label == "the lines of block slice_layer"
    assert not "".join(origin.lines).strip()  # compiled, but not quoted in a diagnostic
    assert _key.answer("q06").strip() in source.text
