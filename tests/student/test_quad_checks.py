"""The exercise checks pass the reference answers and fail the typical wrong ones."""
import numpy as np
import pytest

from tplib import gl
from tplib.student.checks.quad import (check_parallax_offset, check_tangent_frame,
                                      run_parallax_offset)

pytestmark = pytest.mark.gl

LAB_LINES = ("vec2 p = viewDir.xy / viewDir.z * (height * height_scale);\n"
             "text_coords = text_coords - p;")


def reference(e1, e2, duv1, duv2):
    det = duv1[0] * duv2[1] - duv2[0] * duv1[1]
    return (duv2[1] * e1 - duv1[1] * e2) / det, (-duv2[0] * e1 + duv1[0] * e2) / det


def swapped_uv(e1, e2, duv1, duv2):  # ΔU read where ΔV belongs and back
    return reference(e1, e2, duv1[::-1], duv2[::-1])


def swapped_uv_same_det(e1, e2, duv1, duv2):  # ΔU and ΔV swapped in the matrix only
    det = duv1[0] * duv2[1] - duv2[0] * duv1[1]
    return (duv2[0] * e1 - duv1[0] * e2) / det, (-duv2[1] * e1 + duv1[1] * e2) / det


def no_determinant(e1, e2, duv1, duv2):
    return duv2[1] * e1 - duv1[1] * e2, -duv2[0] * e1 + duv1[0] * e2


def wrong_sign(e1, e2, duv1, duv2):
    t, b = reference(e1, e2, duv1, duv2)
    return -t, -b


def normalised(e1, e2, duv1, duv2):
    t, b = reference(e1, e2, duv1, duv2)
    return t / np.linalg.norm(t), b / np.linalg.norm(b)


def not_written(e1, e2, duv1, duv2):
    raise NotImplementedError("write T and B")


def test_tangent_check_passes_the_reference():
    result = check_tangent_frame(reference)
    assert result.passed, result.message


@pytest.mark.parametrize("answer, hint", [
    (swapped_uv, "swapped"), (swapped_uv_same_det, "swapped"), (no_determinant, "divide by the determinant"),
    (wrong_sign, "sign"), (normalised, "normalised"),
    (lambda e1, e2, d1, d2: (e1, e2), "T and B wrong"),
    (lambda e1, e2, d1, d2: (np.zeros(2), np.zeros(2)), "3-vectors"),
])
def test_tangent_check_fails_wrong_answers(answer, hint):
    result = check_tangent_frame(answer)
    assert not result.passed and hint in result.message, result.message
    assert repr(result).startswith("FAIL")


def test_unwritten_answers_wait():
    """The shipped placeholders (a raise, a string of comments) are no answer yet."""
    for result in (check_tangent_frame(not_written),
                   check_parallax_offset("\n// your two lines: vec2 p = ...;\n/* more */\n")):
        assert result.waiting and not result.passed, result
        assert repr(result).startswith("WAITING")


def test_offset_check_passes_the_lab_lines():
    result = check_parallax_offset(LAB_LINES)
    assert result.passed, result.message
    assert repr(result).startswith("PASS")


@pytest.mark.parametrize("code, hint", [
    (LAB_LINES.replace("- p", "+ p"), "the wrong way"),
    ("text_coords = text_coords;", "did not change"),
    ("text_coords -= viewDir.xy * (height * height_scale);", "does not grow enough at a grazing"),
    ("text_coords -= viewDir.xy / viewDir.z * height_scale;", "the same on the tile faces"),
    ("text_coords -= viewDir.xy * 0.5;", "are not the lab's"),
    ("text_coords -= viewDir.xy / viewDir.z * (height * 0.1);", "follow the uniform height_scale"),
])
def test_offset_check_fails_wrong_lines(code, hint):
    result = check_parallax_offset(code)
    assert not result.passed and hint in result.message, result.message


@pytest.mark.parametrize("code", [
    "text_coords -= viewDir.xy * 0.5;",
    "text_coords = text_coords;",
    LAB_LINES.replace("- p", "+ p"),
    # the copying student's first try, from hints 1 and 2: its FAIL once said "divide by
    # viewDir.z", the one step left to the answer
    "text_coords -= viewDir.xy * height * height_scale;",
    "text_coords -= viewDir.xy / viewDir.z * height_scale;",
])
def test_a_wrong_offset_is_not_told_the_fix(code):
    # any line that compiles would otherwise get the answer from the FAIL, and copy it
    message = check_parallax_offset(code).message
    for fix in ("/ viewDir.z", "by viewDir.z", "- p", "text_coords - ", "multiply by", "subtract"):
        assert fix not in message, (code, fix, message)


def test_the_tangent_check_refuses_tplibs_own_tangent_frame():
    # the notebook prints T and B with px.tangent_frame: wrapping it is copying, not writing
    import tplib.parallax as px

    def wrapped(e1, e2, d1, d2):
        frame = px.tangent_frame(np.array([[np.zeros(3), e1, e2]]),
                                 np.array([[np.zeros(2), d1, d2]]))
        return frame.tangent[0], frame.bitangent[0]

    result = check_tangent_frame(wrapped)
    assert not result.passed and "calls px.tangent_frame" in result.message, result.message


def test_offset_compile_error_points_at_the_students_line():
    code = "vec2 p = viewDir.xy / viewDir.z * (height * height_scale);\ntext_coords = text_coords - q;"
    with pytest.raises(gl.ShaderError) as info:
        run_parallax_offset(code)
    assert info.value.file == "your code" and info.value.line == 2
    assert "text_coords - q" in info.value.source_line
    result = check_parallax_offset(code)
    assert not result.passed and "your code, line 2" in result.message


def test_offset_check_of_a_non_string_fails_without_raising():
    result = check_parallax_offset(3)
    assert not result.passed and "str" in result.message


# --- Q2's reference: the teacher's key's results, stored; no PASS shows the formula -----------

def test_the_keys_q02_is_the_numpy_formula_on_random_triangles():
    from tplib.student import key as _key
    from tplib.parallax.quad import tangent_frame

    namespace = {"np": np}
    exec(_key.answer("q02"), namespace)
    key = namespace["tangent_bitangent"]
    rng = np.random.default_rng(7)
    for _ in range(20):
        p, t = rng.normal(size=(3, 3)), rng.uniform(0, 1, size=(3, 2))
        frame = tangent_frame(p, t)
        got = key(p[1] - p[0], p[2] - p[0], t[1] - t[0], t[2] - t[0])
        assert np.allclose(got[0], frame.tangent) and np.allclose(got[1], frame.bitangent)
        # and the equations of the page hold: E1 = ΔU1·T + ΔV1·B, E2 = ΔU2·T + ΔV2·B
        d1, d2 = t[1] - t[0], t[2] - t[0]
        assert np.allclose(d1[0] * got[0] + d1[1] * got[1], p[1] - p[0])
        assert np.allclose(d2[0] * got[0] + d2[1] * got[1], p[2] - p[0])


def test_q02s_pass_holds_no_formula_and_reveal_shows_it_again():
    from tplib.student import answers

    result = check_tangent_frame(reference)
    assert result.passed and "ΔV2, −ΔV1" not in result.message and "1 /" not in result.message
    assert answers.reveal("q02") == result.message


def test_no_fail_of_q02_gives_the_formula():
    for answer in (swapped_uv, no_determinant, wrong_sign, normalised,
                   lambda e1, e2, d1, d2: (e1, e2)):
        message = check_tangent_frame(answer).message
        assert "ΔV2, −ΔV1" not in message and "dUV2[1] * E1" not in message, message


# --- Q3: texture (UV) space; a FAIL says how many, not which; a tenth try in a minute waits ---

from fake_clock import clock  # noqa: E402,F401  (the fixture: a fake clock, no try counted)
from tplib.student import key as _key
from tplib.student import tries  # noqa: E402
from tplib.student.checks.quad import SPACES, VARYINGS, check_varying_spaces  # noqa: E402

RIGHT = {v: tuple(pair) for v, pair in _key.answer("q03").items()}


def test_texture_coordinates_are_in_texture_space(clock):
    assert "texture" in SPACES
    assert RIGHT["vf_text_coords"] == ("texture", "none")
    assert check_varying_spaces(RIGHT, clock=clock).passed
    # the report's (and the old check's) object space for them is now caught
    result = check_varying_spaces({**RIGHT, "vf_text_coords": ("object", "none")}, clock=clock)
    assert not result.passed and "4 of 5" in result.message


@pytest.mark.parametrize("wrong", [
    {"vf_frag_pos": ("object", "model")},             # the report's
    {"vf_tangent_light_pos": ("object", "TBN")},      # the report's, for the tangent vectors
    {"vf_frag_pos": ("world", "TBN")},                # the right space by the wrong matrix
    {"vf_text_coords": ("object", "none")},
    {"vf_frag_pos": ("object", "none"), "vf_tangent_frag_pos": ("world", "model")},
])
def test_a_q03_fail_says_how_many_are_right_not_which(wrong, clock):
    result = check_varying_spaces({**RIGHT, **wrong}, clock=clock)
    right = len(VARYINGS) - len(wrong)
    assert not result.passed and not result.waiting
    assert f"{right} of {len(VARYINGS)} varyings right" in result.message, result.message
    for varying in VARYINGS:
        assert varying not in result.message, result.message


def test_a_tenth_q03_try_within_a_minute_is_refused(clock):
    wrong = {**RIGHT, "vf_frag_pos": ("object", "model")}
    for k in range(tries.MOST):
        clock.now += 5
        assert "varyings right" in check_varying_spaces(wrong, clock=clock).message
    clock.now += 5
    refused = check_varying_spaces(RIGHT, clock=clock)  # even the right answer waits
    assert not refused.passed and "think" in refused.message and "varyings right" not in refused.message
    # malformed or untouched answers are not tries, and say what they said before
    assert check_varying_spaces({**RIGHT, "vf_frag_pos": ("nowhere", "model")},
                                clock=clock).message.startswith("vf_frag_pos:")
    assert check_varying_spaces({v: (..., ...) for v in VARYINGS}, clock=clock).waiting
    clock.now += 16  # the first try is now more than a minute old
    assert check_varying_spaces(RIGHT, clock=clock).passed


def test_a_loop_over_one_varying_is_slowed_down(clock):
    """The brute force once tried: changing one entry at a time, 30 pairs each; with the
    limit a loop gets 9 answers a minute."""
    judged = 0
    for space in SPACES:
        for matrix in ("none", "model", "TBN", "view", "projection"):
            result = check_varying_spaces({**RIGHT, "vf_frag_pos": (space, matrix)}, clock=clock)
            judged += "right" in result.message or result.passed
    assert judged == tries.MOST


def test_the_keys_q03_is_what_quad_vert_does_on_the_gpu():
    """Each varying read back from the GPU, quad turned by 50° (object ≠ world), classified by
    what it equals, and the classification compared with the key (teacher/key/q03.json)."""
    from tplib.parallax import QuadView, matrices, read_varying, shader_frame
    from tplib.parallax.renderer import DEFAULT_LIGHT

    kw = dict(view=QuadView(rotation=50.0, camera_pitch=30.0), size=40)
    uv = read_varying("text_coords", **kw)[..., :2]
    drawn = np.isfinite(uv[..., 0])
    uv = uv[drawn]
    m = matrices(rotation=50.0, camera_pitch=30.0)
    model = m["model"][:3, :3]
    frame = shader_frame(50.0)
    tbn = np.stack([frame["tangent"][0], frame["bitangent"][0], frame["normal"][0]])
    p_object = np.concatenate([2 * uv - 1, np.zeros((len(uv), 1))], axis=1)
    world = p_object @ model.T

    def unit(v):
        return v / np.linalg.norm(v, axis=-1, keepdims=True)

    measured = {}
    frag = read_varying("frag_pos", **kw)[drawn]
    # texture coordinates: the quad's uv attribute as the mesh gives it, no matrix: the object
    # point under each pixel (frag_pos turned back) is at 2·uv − 1, though the quad is turned
    back = frag @ model  # model is a rotation: its inverse is its transpose
    measured["vf_text_coords"] = ("texture", "none") if np.allclose(
        uv, (back[:, :2] + 1) / 2, atol=2e-3) and np.ptp(uv, axis=0).min() > 0.5 else None
    measured["vf_frag_pos"] = ("world", "model") if np.allclose(frag, world, atol=2e-3) and \
        not np.allclose(frag, p_object, atol=0.1) else None
    tangent_frag = read_varying("tangent_frag_pos", **kw)[drawn]
    measured["vf_tangent_frag_pos"] = ("tangent", "TBN") if np.allclose(
        tangent_frag, frag @ tbn.T, atol=2e-3) else None
    # the light and eye positions: the fragment shader's directions are made from them
    for name, point, shown in (("vf_tangent_light_pos", DEFAULT_LIGHT, "tangent_light_dir"),
                               ("vf_tangent_view_pos", m["eye"], "tangent_view_dir")):
        expected = unit((np.asarray(point) - world) @ tbn.T)
        got = read_varying(shown, **kw)[drawn]
        measured[name] = ("tangent", "TBN") if np.allclose(got, expected, atol=5e-3) else None
    assert measured == RIGHT


def test_q1_code_that_never_reads_the_normal_map_is_told_so_in_one_sentence():
    from tplib.student.checks.quad import check_normal_lighting
    result = check_normal_lighting("colour = phong(base, vec3(0.0, 0.0, 1.0), light_dir, "
                                   "view_dir, 32.0);")
    assert not result.passed
    assert "your code never reads normal_tex, so the compiler dropped it" in result.message
    assert "git checkout" not in result.message and result.message.count("dropped") == 1
