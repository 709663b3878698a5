"""Pasted characters keep the student's lines (tplib.gl.student_text): a line or paragraph
separator, a form feed or U+0085 in a comment neither ends the comment nor shifts the lines
after it; NUL and other invisible characters in the code are named on their line and column."""
import numpy as np
import pytest

import tplib.gl as gl
import tplib.marching_cubes as mc
from tplib.student import key as _key
from tplib.gl.student_text import character_name, compilable, student_lines
from tplib.student.checks import quad as px

B = ((-1.2,) * 3, (1.2,) * 3)
# what str.splitlines ends a line at, and the compiler and the student's cell do not
SEPARATORS = ["\u2028", "\u2029", "\x0c", "\x0b", "\x85", "\x1c", "\x1d", "\x1e"]


@pytest.mark.parametrize("separator", SEPARATORS, ids=[f"U+{ord(s):04X}" for s in SEPARATORS])
def test_only_line_ends_end_a_line(separator):
    text = f"float r = 1.0; // one{separator}two\nreturn r;"
    assert len(text.splitlines()) == 3  # what shifted the lines
    assert student_lines(text) == [f"float r = 1.0; // one{separator}two", "return r;"]


def test_crlf_and_a_lone_cr_are_line_ends_and_a_final_one_starts_no_line():
    assert student_lines("a\r\nb\rc\n") == ["a", "b", "c"]
    assert student_lines("") == [""] and student_lines("\n") == [""]


def test_the_compiler_gets_spaces_for_what_it_does_not_read_on_the_same_line():
    lines = ["float r = 1.0;\x0c// é\u2028\x00", "return r;"]
    assert compilable(lines) == ["float r = 1.0; // " + " " * 3, "return r;"]


@pytest.mark.gl
@pytest.mark.parametrize("separator", SEPARATORS, ids=[f"U+{ord(s):04X}" for s in SEPARATORS])
def test_a_separator_in_a_comment_changes_nothing_and_the_next_error_keeps_its_line(separator):
    plain = mc.build_density("1.0 - length(ws)", bounds=B, cells=4)
    commented = mc.build_density(f"// the sphere{separator} 2.0 of radius 1\n1.0 - length(ws)",
                                 bounds=B, cells=4)
    np.testing.assert_array_equal(commented, plain)
    body = f"float r = length(ws); // radius{separator} 2.0\nfloat k = 1.0;\nreturn 1.0 - q;"
    with pytest.raises(gl.ShaderError) as info:
        mc.build_density(body, bounds=B, cells=4)
    assert info.value.line == 3 and info.value.source_line == "return 1.0 - q;", str(info.value)


@pytest.mark.gl
@pytest.mark.parametrize("char, name", [("\x00", "U+0000 NUL"), ("\x01", "U+0001 SOH"),
                                        ("\x7f", "U+007F DEL"), ("\x85", "U+0085 NEXT LINE"),
                                        ("\u2028", "U+2028 LINE SEPARATOR"),
                                        ("\u200b", "U+200B ZERO WIDTH SPACE")])
def test_an_invisible_character_in_the_code_is_named_on_its_line_and_column(char, name):
    body = f"float r = length(ws);\nfloat k ={char} 1.0;\nreturn k - r;"
    with pytest.raises(gl.ShaderError) as info:
        mc.build_density(body, bounds=B, cells=4)
    err = info.value
    assert err.line == 2 and err.owner == "density", str(err)
    assert name in str(err) and "line 2, column 10" in str(err) and "invisible" in str(err)
    assert mc.build_density("1.0 - length(ws)", bounds=B, cells=4).shape == (5, 5, 5)


@pytest.mark.gl
def test_a_nul_in_a_comment_compiles_and_crlf_keeps_the_lines():
    plain = mc.build_density("1.0 - length(ws)", bounds=B, cells=4)
    np.testing.assert_array_equal(
        mc.build_density("// NUL \x00 here\r\n1.0 - length(ws)", bounds=B, cells=4), plain)
    with pytest.raises(gl.ShaderError) as info:
        mc.build_density("float r = length(ws);\r\nfloat k = 1.0;\r\nreturn k - q;", bounds=B,
                         cells=4)
    assert info.value.line == 3


def test_a_visible_character_is_named_with_its_unicode_name():
    assert character_name("−") == "U+2212 MINUS SIGN" and character_name("\x0c") == "U+000C FF"


@pytest.mark.gl
def test_an_exercise_check_keeps_its_lines_with_a_pasted_separator():
    right = _key.answer("q04")
    # a separator pasted into a comment of the right answer: it still passes
    assert px.check_parallax_offset("// the offset\u2028 (see the figure)\n" + right).passed
    verdict = px.check_parallax_offset("// the offset\u2028 x\nvec2 q = undefined_name;\n" + right)
    assert not verdict.passed and "your code, line 2" in verdict.message, verdict.message
