"""Exercise blocks in the lab's shaders: blank in the files, the teacher's key compiled there by
default, a student's code in its place (errors on the student's line), the listing blanked and
the reference revealed only after a pass."""
import numpy as np
import pytest

from key_lines import leaks
from tplib import gl
from tplib.student import key as _key
from tplib.student import answers
from tplib.marching_cubes.densities import terms
from tplib.student.checks.passes import check_slice_layer
from tplib.student.checks.shapes import check_density_shape, shape_targets

pytestmark = pytest.mark.gl


@pytest.mark.parametrize("question", sorted(answers.BLOCKS))
def test_every_block_is_blank_in_its_file_and_compiles_the_keys_lines(question):
    name, block = answers.BLOCKS[question]
    text = gl.read_shader(name)
    inside = text.split(f"#begin snippet {block}\n", 1)[1].split("#end snippet", 1)[0]
    assert all(line.strip().startswith("//") for line in inside.splitlines()), inside  # blank
    assert question.upper()[0] + question[1:] in inside or question[1:].lstrip("0") in inside
    stage = (name if name.endswith((".frag", ".geom", ".vert")) else "parallax/quad.frag"
             if "parallax" in name else "marching_cubes/gen_vertices.geom")
    options = dict(defines={"INTERPOLATION": 1, "NORMALS": 1, "MAX_RAYS": 1, "OCCLUSION": 0,
                            "CELLS_PER_POINT": 1, "GROUPS": 0, "MAX_RECORDS": 5,
                            "TEXTURING": 2},
                   snippets={"density": "return 0.0;", "library": ""})
    assert not leaks(gl.load_source(stage, **options).text)  # what a student can print: blank
    source = gl.shaders._compiled_source(stage, **options)  # what the program compiles
    lines = _key.answer(question).splitlines()
    assert lines and all(line in source.text for line in lines if line.strip())  # the key's
    assert "#begin snippet" not in source.text and "#end snippet" not in source.text


def test_a_students_code_replaces_the_block_and_its_errors_land_on_its_line():
    code = "v_slice = gl_InstanceID + slice_offset;\nint x = ;"
    source = gl.load_source("common/slice.vert", snippets={"slice_layer": code})
    assert "int x = ;" in source.text
    assert "v_slice = gl_InstanceID + slice_offset;" in source.text  # the student's line only once
    assert source.text.count("v_slice = gl_InstanceID + slice_offset;") == 1
    result = check_slice_layer(code)
    assert not result.passed and "your code, line 2" in result.message


def test_a_block_without_its_end_is_refused(tmp_path):
    (tmp_path / "open_block.vert").write_text("#version 430\n#begin snippet x\nvoid main() {}\n")
    gl.shaders.add_search_dir(tmp_path)
    with pytest.raises(ValueError, match="without its '#end snippet'"):
        gl.load_source("open_block.vert", snippets={"x": "void main() {}"})


@pytest.mark.parametrize("question", sorted(answers.BLOCKS))
def test_the_listing_blanks_the_answer(question):
    name, block = answers.BLOCKS[question]
    lines = _key.answer(question).splitlines()
    listing = answers.listing(question)
    assert f"your code: {block}" in listing
    for line in lines:
        if len(line.strip()) > 2 and not line.strip().startswith("//"):  # not a lone brace
            assert line.strip() not in listing, line


def test_the_q12_listing_hides_the_weights_too():
    """The blend weights (abs, their sum) are half of Q12's answer: render.frag includes them
    from their own file, so the listing shown before the exercise holds neither."""
    listing = answers.listing("q12")
    assert "triplanar.glsl" in listing
    assert "abs(" not in listing and "w.x + w.y + w.z" not in listing


def test_a_pass_holds_no_answer_and_reveal_shows_it_again_only_after_it():
    answers._passed.pop("q06", None)
    assert "pass the check of q06 first" in answers.reveal("q06")
    mine = "v_slice = slice_offset + gl_InstanceID;"
    result = check_slice_layer(mine)
    assert result.passed
    assert not leaks(result.message) and mine not in result.message
    assert answers.reveal("q06") == result.message


@pytest.mark.parametrize("answer, waits", [
    (None, True), (..., True), ("// your code here", True), ("  /* later */ \n", True),
    ({"a": ..., "b": None}, True), ("t = 0.5;", False), ({"a": 1}, False), (0, False),
])
def test_untouched_placeholders_are_recognised(answer, waits):
    assert answers.untouched(answer) is waits


@pytest.mark.parametrize("question", [f"q{n:02d}" for n in range(1, 13)])
def test_hints_come_in_steps_and_the_last_is_not_the_answer(question):
    steps = answers.HINTS[question]
    assert len(steps) >= 3
    assert answers.hint(question, 1).startswith(f"hint 1 of {len(steps)}")
    last = answers.hint(question, 99)
    if question in answers.BLOCKS:
        lines = _key.answer(question).splitlines()
        code = [line.split("//")[0].strip() for line in lines]
        assert not any(len(c) > 3 and c in last for c in code), last
    for formula in ("da / (da - db)", "-normalize", "1 << c", ">= 0.0", "* 2.0 - 1.0",
                    "viewDir.xy / viewDir.z *", "(ΔV2·E1", "abs(n) /"):
        assert formula not in last


def test_a_non_glsl_question_reveals_its_answer_after_its_pass():
    answers._passed.pop("q11", None)
    assert "first" in answers.reveal("q11")
    body = terms.compose({n: 1.0 for n in shape_targets()["falloff"]})[0]
    assert body not in str(check_density_shape("return 1.0 - length(ws);"))
    result = check_density_shape(body.replace("return f;", "return 3.0 * f;"))
    assert result.passed and body in result.message and body in answers.reveal("q11")


def test_q11s_pass_on_the_notebooks_target_never_shows_its_density():
    from tplib.student.checks.shapes import NOTEBOOK_TARGET
    body = _key.answer(NOTEBOOK_TARGET)
    result = check_density_shape(body, NOTEBOOK_TARGET)
    assert result.passed and "dot(ws.xy, ws.xy)" not in result.message
    assert not leaks(result.message)
