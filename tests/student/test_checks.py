"""Every question's check, Q1-Q12: the reference answer passes, two named typical wrong answers
fail with the hint for their mistake, broken GLSL fails on the student's own line, and the
untouched cell waits (never raises)."""
import numpy as np
import pytest
from tplib.student import key as _key
from tplib.student import answers
from tplib.lessons.part2 import accuracy
from tplib.student.checks import passes as mc
from tplib.student.checks import shapes as shape
from tplib.marching_cubes.passes.render import BACKGROUND
from tplib.lessons.part1 import measurements as pxm
from tplib.parallax.renderer import read_varying, shader_frame
from tplib.parallax import QuadView
from fake_clock import clock  # noqa: F401  (the fixture: no try counted around each test)
from exercise_table import CASES, EXERCISES, GLSL, SHAPE, SPACES, UNITS

pytestmark = [pytest.mark.gl, pytest.mark.usefixtures("clock")]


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
    "q05": [">=0", "1<<c", "(1<<", "CORNER[c]"],
    "q06": ["gl_InstanceID+slice_offset", "slice_offset+gl_InstanceID", "sliceimustwrite",
            "mustwriteslicei"],
    "q09": ["sample_density(ws+", "sample_density(ws-", "-normalize(", "minusthegradient",
            "-∇", "-grad"],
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
    "q03": ["tangent space", "world", "surface's own axes"],
    "q04": ["/ viewdir.z", "tan θ", "- p"],
    "q05": [">=", "positive or exactly 0", "1 <<", "count a point of the surface as solid"],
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

    placeholder = {"q02": stub, "q03": {v: (..., ...) for v in SPACES},
                   "q07": {s: ... for s in UNITS}, "q08": ...}.get(question, answers.PLACEHOLDER)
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
    # the key says what the GPU does: text_coords unchanged by the model matrix (the p_object
    # made from them is turned into frag_pos above), frag_pos by model, the rest by TBN
    from tplib.student import key as _key

    key = {v: tuple(pair) for v, pair in _key.answer("q03").items()}
    assert key == {"vf_text_coords": ("texture", "none"), "vf_frag_pos": ("world", "model"),
                   **{f"vf_tangent_{n}_pos": ("tangent", "TBN") for n in ("light", "view", "frag")}}


def test_q08s_key_is_the_live_measurement():
    from tplib.student import key as _key

    m = mc._integer_table_measurement()
    assert m["exact"] and m["wrong"] > m["not_whole"] > 0 and m["wrong_at_centres"] == 0
    assert _key.answer("q08") == m["wrong"] == EXERCISES["q08"][1][0]


def test_q08_counting_the_fractions_only_gets_its_hint():
    m = mc._integer_table_measurement()
    result = mc.check_integer_table(m["not_whole"])
    assert not result.passed and "fractions only" in result.message


def test_q07s_key_is_the_live_program():
    from tplib.student import key as _key
    from tplib.marching_cubes import gpu_state as engine_gpu_state

    mc._run_pass("list_triangles")
    assert _key.answer("q07") == engine_gpu_state.live_units("list_triangles") == UNITS


def test_q07s_probe_shows_what_the_host_bound_on_each_unit():
    """textureSize on each unit, right after pass 2's draw: the tables (256 × 1, 16 × 256) and
    the density (9³ corners of an 8³ grid) on the units the live program's samplers hold."""
    from tplib.marching_cubes import gpu_state as engine_gpu_state

    rows = {r["unit"]: r for r in engine_gpu_state.bound_textures()}
    sizes = {"case_triangles": (256, 1), "triangle_table": (16, 256), "density": (9, 9, 9)}
    for sampler, unit in UNITS.items():
        got = rows[unit]["texture_3d" if sampler == "density" else "texture_2d"]
        assert got == sizes[sampler], (sampler, unit, rows[unit])
    assert rows[3]["texture_3d"] is None and rows[3]["texture_2d"] is None  # unused unit


def test_q07s_fail_says_how_many_not_which():
    wrong = {"density": 2, "case_triangles": 1, "triangle_table": 0}
    message = mc.check_texture_units(wrong).message
    assert "1 of 3 samplers right" in message
    assert not any(name in message.split("hint")[0] for name in UNITS)


def test_units_stay_hidden_until_q07_passes(monkeypatch):
    from tplib.student import answers
    from tplib.lessons.part2 import gpu_state

    monkeypatch.setattr(answers, "_passed", {})
    mc._run_pass("list_triangles")
    hidden = [r for r in gpu_state.texture_units() if r["pass"] == "list_triangles"]
    assert hidden and all(r["unit"] is None for r in hidden)
    assert mc.check_texture_units(UNITS).passed
    shown = {r["sampler"]: r["unit"] for r in gpu_state.texture_units() if r["pass"] == "list_triangles"}
    assert shown == UNITS


@pytest.mark.parametrize("question", ["q07", "q08"])
def test_a_tenth_try_within_a_minute_is_refused(question, clock):
    check, wrong = {"q07": (mc.check_texture_units, {"density": 0, "case_triangles": 1,
                                                     "triangle_table": 2}),
                    "q08": (mc.check_integer_table, 0)}[question]
    right = EXERCISES[question][1][0]
    for _ in range(9):
        clock.now += 1.0
        result = check(wrong, clock=clock)
        assert not result.passed and "tries in the last minute" not in result.message
    clock.now += 1.0
    refused = check(right, clock=clock)   # even the right answer: the tenth try waits
    assert not refused.passed and "tries in the last minute" in refused.message
    assert "think instead of trying" in refused.message
    clock.now += 60.0                      # a minute after the first of the nine
    assert check(right, clock=clock).passed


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


def test_no_public_name_of_gpu_state_hands_out_q07s_units(monkeypatch):
    """Before Q7 passed, every public function of gpu_state a student can reach through
    ``mc.lab`` that takes no argument or a pass name keeps list_triangles' units hidden."""
    import inspect

    from tplib.lessons.part2 import gpu_state


    monkeypatch.setattr(answers, "_passed", {})
    mc._run_pass("list_triangles")
    for name, fn in vars(gpu_state).items():
        if name.startswith("_") or not inspect.isfunction(fn) or fn.__module__ != gpu_state.__name__:
            continue
        params = [p for p in inspect.signature(fn).parameters.values() if p.default is p.empty]
        if params and params[0].name != "pass_name":
            continue
        out = fn("list_triangles") if params else fn()
        rows = out if isinstance(out, list) else []
        shown = {r.get("sampler"): r.get("unit") for r in rows
                 if isinstance(r, dict) and r.get("pass") == "list_triangles"}
        assert not (isinstance(out, dict) and out == UNITS) and shown != UNITS, \
            f"gpu_state.{name} hands out Q7's answer: {out}"


def test_no_public_call_of_the_checks_module_hands_out_q08s_count():
    """Q8's count is measured by the check's own private function: no public function of the
    module that takes no argument returns it before Q8 passed (integer_table_measurement()
    did, through mc.lab.exercises)."""
    import inspect

    count = _key.answer("q08")
    for name, fn in vars(mc).items():
        if name.startswith("_") or not inspect.isfunction(fn) or fn.__module__ != mc.__name__:
            continue
        if any(p.default is p.empty for p in inspect.signature(fn).parameters.values()):
            continue
        out = fn()
        values = list(out.values()) if isinstance(out, dict) else []
        assert count not in values, f"exercises.{name}() hands out Q8's count: {out}"
