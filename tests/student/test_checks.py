"""Every question's check, Q1-Q12: the reference answer passes, two named typical wrong answers
fail with the hint for their mistake, broken GLSL fails on the student's own line, and the
untouched cell waits (never raises)."""
import numpy as np
import pytest
from tplib.student import key as _key
from tplib.student import answers
from tplib.lessons.part2 import accuracy
from tplib.student.checks import passes as mc
from tplib.student.checks import quad as px
from tplib.student.checks import shapes as shape
from tplib.marching_cubes.passes.render import BACKGROUND
from tplib.lessons.part1 import measurements as pxm
from tplib.parallax.renderer import read_varying, shader_frame
from tplib.parallax import QuadView
from exercise_table import CALLS, CASES, EXERCISES, GLSL, Q3, SHAPE, SPACES

pytestmark = pytest.mark.gl


def test_every_question_has_a_check():
    assert sorted(EXERCISES) == [f"q{n:02d}" for n in range(1, 13)]
    assert all(len(wrong) >= 2 for _, _, wrong in EXERCISES.values())


@pytest.mark.parametrize("question", sorted(EXERCISES))
def test_the_reference_answer_passes(question):
    check, rights, _ = EXERCISES[question]
    for right in rights:
        result = check(right)
        assert result.passed, result.message
        assert str(result).startswith("PASS")


@pytest.mark.parametrize("question, wrong", CASES)
def test_a_typical_wrong_answer_fails_with_its_hint(question, wrong):
    check, _, wrongs = EXERCISES[question]
    answer, words = wrongs[wrong]
    result = check(answer)
    assert not result.passed and str(result).startswith("FAIL")
    assert words in result.message, result.message
    assert "the lab's lines" not in result.message  # nothing revealed by a FAIL


# what a FAIL must never print, whatever the wrong answer: the answer's formula (compared
# without spaces, with − read as -), so that no wrong attempt hands the student the answer
SPELLED = {
    "q01": ["*2.0-1.0", "*2-1", "·2-1", "0.5·n+0.5", "127·n+128", "-128", "/127", "normalize("],
    "q02": ["ΔU1·ΔV2-ΔU2·ΔV1", "[[ΔV2,-ΔV1]"],
    "q04": ["/viewDir.z", "text_coords-p", "-=viewDir"],
    "q03": ["model@", "TBN@", "tbn@", "inv("],
    "q05": [">=0", "1<<c", "(1<<", "CORNER[c]", "ivec3(1,1,0)"],
    "q06": ["gl_InstanceID+slice_offset", "slice_offset+gl_InstanceID", "sliceimustwrite",
            "mustwriteslicei"],
    "q09": ["sample_density(ws+", "sample_density(ws-", "-normalize(", "minusthegradient",
            "-∇", "-grad"],
    "q07": ["(\"glActiveTexture\",\"GL_TEXTURE", "glUniform1i(density,0)"],
    "q08": ["roll(", "/4", "(t+", "average of four"],
    "q10": ["da/(da-db)", "db/(db-da)", "-da/(db-da)", "da+t·(db-da)", "da+t*(db-da)"],
    "q12": ["abs(n", "|n.x|", "sumto1", "addupto1", "p.yz", "(thetwoothercoordinates)"],
}


@pytest.mark.parametrize("question, wrong", [c for c in CASES if c[0] in SPELLED])
def test_a_wrong_answers_fail_does_not_spell_the_answer(question, wrong):
    check, _, cases = EXERCISES[question]
    result = check(cases[wrong][0])
    assert not result.passed
    said = str(result).replace(" ", "").replace("\u2212", "-")
    leaked = [f for f in SPELLED[question] if f in said]
    assert not leaked, f"{question} {wrong!r}: the FAIL spells {leaked}: {result}"


# what the last hint must not spell: the step that is the answer (Q5's inside rule, Q8's count)
LAST_HINT_SPELLS = {
    "q01": ["2.0 - 1.0", "* 2 − 1", "· 2 − 1", "normalize("],
    "q02": ["δu1·δv2 − δu2·δv1", "[[δv2"],
    "q04": ["/ viewdir.z", "tan θ", "- p"],
    "q05": [">=", "positive or exactly 0", "1 <<", "count a point of the surface as solid"],
    "q06": ["gl_instanceid +", "+ slice_offset"],
    "q07": ["gl_texture0 +", "gluniform1i(", "glactivetexture(\""],
    "q08": ["count the true", "sum(", "count_nonzero", "!="],
    "q09": ["−∇", "-∇", "minus the gradient", "-normalize", "−normalize"],
    "q10": ["da / (da", "da/(da", "db / (db"],
    "q12": ["abs(", "add up to 1", "sum to 1", "divide"],
}


@pytest.mark.parametrize("question", sorted(LAST_HINT_SPELLS))
def test_the_last_hint_leaves_the_last_step_to_the_student(question):
    last = answers.hint(question, 3).lower()
    leaked = [w for w in LAST_HINT_SPELLS[question] if w in last]
    assert not leaked, f"{question}'s hint 3 spells {leaked}: {last}"


@pytest.mark.parametrize("question", GLSL)
def test_broken_glsl_fails_on_the_students_line(question):
    check, rights, _ = EXERCISES[question]
    code = rights[-1] + "\nfloat broken = undefined_name;"
    result = check(code)
    line = code.count("\n") + 1
    # a density exercise's code is "your density" (tplib.gl.student_code.SNIPPET_LABELS)
    assert not result.passed, result.message
    assert any(f"your {what}, line {line}" in result.message for what in ("code", "density"))


@pytest.mark.parametrize("question", sorted(EXERCISES))
def test_the_untouched_cell_waits(question):
    check = EXERCISES[question][0]
    def stub(e1, e2, d1, d2):  # the shipped cell of Q2
        raise NotImplementedError("your code: return T, B")

    def q08_stub(table):  # the shipped cell of Q8
        raise NotImplementedError("what texture() returns for each entry")

    placeholder = {"q02": stub, "q03": {v: ... for v in SPACES}, "q07": [],
                   "q08": q08_stub}.get(question, answers.PLACEHOLDER)
    result = check(placeholder)
    assert result.waiting and not result.passed and question in result.message, result


@pytest.mark.parametrize("question", sorted(EXERCISES))
def test_a_wrong_type_fails_without_raising(question):
    result = EXERCISES[question][0](3.5)
    assert not result.passed


def test_q03s_truth_is_what_the_gpu_computes():
    """vf_frag_pos = model · position (world, not object, once the quad is turned); the
    tangent vectors = TBN · (their world values), TBN's rows the vertex shader's T, B, N."""
    rotation = 50.0
    uv = read_varying("text_coords", view=QuadView(rotation=rotation), size=32)[..., :2]
    frag = read_varying("frag_pos", view=QuadView(rotation=rotation), size=32)
    tangent_frag = read_varying("tangent_frag_pos", view=QuadView(rotation=rotation), size=32)
    drawn = np.isfinite(frag[..., 0])
    assert drawn.sum() > 200
    a = np.radians(rotation)
    model = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    p_object = np.concatenate([2 * uv - 1, np.zeros(uv.shape[:-1] + (1,))], axis=-1)[drawn]
    world = p_object @ model.T
    assert np.allclose(frag[drawn], world, atol=2e-3)            # world space ...
    assert not np.allclose(frag[drawn], p_object, atol=0.1)      # ... not object space
    frame = shader_frame(rotation)
    tbn = np.stack([frame["tangent"][0], frame["bitangent"][0], frame["normal"][0]])
    assert np.allclose(tangent_frag[drawn], frag[drawn] @ tbn.T, atol=2e-3)  # TBN · world


def test_q03s_tilted_vertex_tells_the_spaces_apart_and_the_gpu_agrees_with_numpy():
    """On Q3's vertex the check's truth (the GPU's varyings) is the numpy reading of quad.vert,
    and object, world and tangent space give three different sets of numbers."""
    gpu = px._gpu_varyings()
    for name, value in SPACES.items():
        assert np.allclose(gpu[name], value, atol=1e-4), name
    assert not np.allclose(SPACES["vf_frag_pos"], Q3["position"], atol=0.1)      # world ≠ object
    assert not np.allclose(SPACES["vf_tangent_frag_pos"], Q3["position"], atol=0.1)  # tangent ≠ object
    unit = [Q3[n] / np.linalg.norm(Q3[n]) for n in ("tangent", "bitangent", "normal")]
    assert min(abs(u @ e) for u in unit for e in np.eye(3) if abs(u @ e) < 0.999) > 0.05
    # the key, where the course reads it, is the GPU's numbers
    assert all(np.allclose(_key.answer("q03")[n], gpu[n], atol=1e-3) for n in gpu)


def test_q08s_measurement_and_the_numpy_read_are_the_gpus():
    from tplib.marching_cubes import gpu_state as engine_gpu_state
    from tplib.marching_cubes import tables
    from exercise_table import filtered_read

    m = mc.integer_table_measurement()
    assert m["exact"] and m["wrong"] > m["not_whole"] > 0 and m["wrong_at_centres"] == 0
    table = tables.triangle_table().astype(float)
    blurred = engine_gpu_state.read_triangle_table(filtered=True)
    assert np.allclose(filtered_read(table), blurred, atol=1e-5)
    assert int((~np.isclose(filtered_read(table), table)).sum()) == m["wrong"]
    assert str(m["wrong"]) in mc.integer_table_text()


def test_q08_the_triangle_tables_own_read_fails_on_the_checks_tables():
    """A function that hands back the GPU's read of the triangle table (what the page
    shows) is wrong on the check's other tables."""
    from tplib.marching_cubes import gpu_state as engine_gpu_state

    blurred = engine_gpu_state.read_triangle_table(filtered=True)
    assert not mc.check_filtered_read(lambda table: blurred).passed


def test_q07_any_units_pass_and_the_probe_shows_what_tplibs_pass_bound():
    """Q7 has no short list of answers: any units the calls choose pass; textureSize on each
    unit, right after tplib's pass 2 draw, finds the tables (256 × 1, 16 × 256) and the density
    (9³ corners of an 8³ grid) on the units its samplers hold."""
    from tplib.marching_cubes import gpu_state as engine_gpu_state
    from tplib.student.checks import binding

    for units in ((5, 9, 0), (1, 2, 3), (2, 0, 1)):
        calls = []
        for (sampler, (target, texture)), unit in zip(binding.SAMPLERS.items(), units):
            calls += [("glActiveTexture", f"GL_TEXTURE0 + {unit}"),
                      ("glBindTexture", target, texture), ("glUniform1i", sampler, unit)]
        assert binding.check_texture_calls(calls).passed, units
    rows = {r["unit"]: r for r in engine_gpu_state.bound_textures()}
    live = engine_gpu_state.live_units("list_triangles")
    sizes = {"case_triangles": (256, 1), "triangle_table": (16, 256), "density": (9, 9, 9)}
    for sampler, unit in live.items():
        got = rows[unit]["texture_3d" if sampler == "density" else "texture_2d"]
        assert got == sizes[sampler], (sampler, unit, rows[unit])


def test_q07s_fail_says_what_each_sampler_reads_and_never_the_calls_to_write():
    from tplib.student.checks import binding

    swapped = [("glUniform1i", "case_triangles", 2) if c == ("glUniform1i", "case_triangles", 1)
               else ("glUniform1i", "triangle_table", 1) if c == ("glUniform1i", "triangle_table", 2)
               else c for c in CALLS]
    message = binding.check_texture_calls(swapped).message
    assert "case_triangles reads unit 2, where it finds table" in message
    assert "glActiveTexture\", \"GL_TEXTURE" not in message and "of 3" not in message


def test_q11_passes_another_formula_for_the_same_solid_and_fails_a_near_miss():
    # the density scaled by 2 is the same solid: the overlap, not the text, decides
    body = SHAPE.replace("return f;", "return 2.0 * f;")
    assert shape.check_density_shape(body).passed
    result = shape.check_density_shape(SHAPE.replace("return f;", "return f - 0.8;"))
    assert not result.passed and "overlap" in result.message


# ---- the measurements behind the notebooks' «Le rapport dit … / En réalité …» boxes
def test_q1_the_relief_is_shading_not_a_cast_shadow():
    m = pxm.shading_not_shadow()
    assert m["flat_pixels"] > 1000 and m["bevel_pixels"] > 1000
    assert m["flat_difference"] < 1.5 / 255    # flat texels: as without the normal map
    assert m["bevel_difference"] > 20 / 255    # the bevels alone are shaded differently
    assert m["away_darkening"] > 10 / 255      # the ombre propre: bevels turned away are darker


def test_q3_frag_pos_is_world_space_and_tangent_values_tangent_space():
    m = pxm.varying_space_errors(rotation=50.0)
    assert m["frag_pos_vs_model_p"] < 1e-4 < 0.3 < m["frag_pos_vs_p"]
    assert m["tangent_frag_pos_vs_tbn"] < 1e-4


def test_q9_the_reports_normalised_gradient_points_inward():
    m = accuracy.gradient_direction_on_sphere()
    assert m["report_cosine"] < -0.999 and m["lab_cosine"] > 0.999


def test_q10_the_reports_formula_fed_distances_leaves_the_edge():
    # (fed the densities it is Q10's answer: the check's PASS says so, test_exercises_gaming_04_06)
    m = accuracy.interpolation_weights()
    assert set(m) == {"with_distances", "distances_outside"}
    assert m["with_distances"] > 0.5 and m["distances_outside"] > 0.9


def test_q11s_target_is_drawn_and_is_the_shape_the_check_wants():
    picture = shape.target_picture("falloff", size=(64, 64))
    background = np.all(np.abs(picture[..., :3] / 255 - BACKGROUND) < 2 / 255, axis=-1)
    assert 0.1 < background.mean() < 0.9  # a shape, framed
    with pytest.raises(ValueError, match="target must be one of"):
        shape.target_picture("noise")


def test_q06s_experiment_shows_what_the_host_puts_in_slice_offset():
    """Hint 3's experiment: a line that uses only slice_offset fails, and its FAIL says, for
    both ways, which slice each layer received: the host's values found, not read."""
    message = mc.check_slice_layer("v_slice = slice_offset;").message
    assert "the one instanced draw: layer 0 ← slice 0, layer 1 ← nothing" in message
    assert "the loop of draws: every layer holds its slice" in message
    assert "gl_InstanceID +" not in message
