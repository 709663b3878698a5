"""The exercise checks pass the reference answers and fail the typical wrong ones."""
import numpy as np
import pytest

from tplib import gl
from tplib.parallax.exercises import (check_parallax_offset, check_tangent_frame,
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
    (LAB_LINES.replace("- p", "+ p"), "you added the offset"),
    ("text_coords = text_coords;", "did not change"),
    ("text_coords -= viewDir.xy * (height * height_scale);", "offset limiting"),
    ("text_coords -= viewDir.xy / viewDir.z * height_scale;", "multiply by (height"),
    ("text_coords -= viewDir.xy * 0.5;", "are not the lab's"),
    ("text_coords -= viewDir.xy / viewDir.z * (height * 0.1);", "use the uniform height_scale"),
])
def test_offset_check_fails_wrong_lines(code, hint):
    result = check_parallax_offset(code)
    assert not result.passed and hint in result.message, result.message


def test_a_wrong_offset_is_not_told_the_formula():
    # any line that compiles would otherwise get the answer from the FAIL, and copy it
    message = check_parallax_offset("text_coords -= viewDir.xy * 0.5;").message
    assert "viewDir.z" not in message and "height_scale" not in message, message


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
