"""A snippet's preprocessor lines are checked as a whole (tplib.gl.directives): a conditional
that does not open and close in order inside the snippet, or any '#include', is refused on the
student's line, where the compiler blamed the template (Q12's '#elif' at render.frag line 25,
an included 'quad.vert' at its line 1)."""
import numpy as np
import pytest

import tplib.gl as gl
import tplib.marching_cubes as mc
from tplib.student import key as _key
from tplib.student.checks import passes as mcx
from tplib.student.checks import shading as sh
from tplib.student.checks import quad as px

pytestmark = pytest.mark.gl

B = ((-1.2,) * 3, (1.2,) * 3)
GOOD = "1.0 - length(ws)"

# (id, library, line, words of the message)
LIBRARIES = [
    ("#elif with no #if", "float k = 1.0;\n#elif 1\nfloat j;", 2, "'#elif' has no '#if'"),
    ("#else with no #if", "#else\nfloat j;", 1, "'#else' has no '#if'"),
    ("#elif after #else", "#if 0\nfloat k;\n#else\nfloat k;\n#elif 1\n#endif", 5,
     "after the '#else' of line 3"),
    ("a second #else", "#ifdef FOO\n#else\n#else\n#endif", 3, "after the '#else' of line 2"),
    ("#ifndef with no #endif", "float k;\n#ifndef FOO\nfloat j;", 2, "'#ifndef' has no '#endif'"),
    ("#if with no condition", "#if\nfloat j;\n#endif", 1, "has no condition"),
    ("#ifdef with no name", "#ifdef\n#endif", 1, "needs one macro name"),
    ("#endif closing the template's", "float k;\n#endif", 2, "'#endif' has no '#if'"),
    ("#include of a stage file", '#include "parallax/quad.vert"', 1, "'#include' is not allowed"),
    ("#include of a shared file", 'float k;\n#include "common/noise.glsl"', 2,
     "'#include' is not allowed"),
]


@pytest.mark.parametrize("library, line, words", [k[1:] for k in LIBRARIES],
                         ids=[k[0] for k in LIBRARIES])
def test_a_directive_out_of_order_is_refused_on_the_students_line(library, line, words):
    with pytest.raises(gl.ShaderError) as info:
        mc.list_triangles(GOOD, library=library, bounds=B, cells=4)
    err = info.value
    assert (err.owner, err.line) == ("library", line), str(err)
    assert words in str(err) and "your library" in str(err), str(err)


def test_conditionals_in_order_compile():
    library = ("#define SHIFT 1\n#if SHIFT == 0\nfloat k = 2.0;\n#elif SHIFT == 1\n"
               "float k = 0.0;\n#else\nfloat k = 3.0;\n#endif\n#ifndef SHIFT\n#error no\n#endif")
    np.testing.assert_array_equal(
        mc.build_density(f"{GOOD} + k", library=library, bounds=B, cells=4),
        mc.build_density(GOOD, bounds=B, cells=4))


def test_q12s_elif_fails_on_the_students_line_not_in_render_frag():
    right = _key.answer("q12")
    verdict = sh.check_triplanar_blend("#elif 1\n" + right)
    assert not verdict.passed
    assert "your code, line 1" in verdict.message and "render.frag" not in verdict.message
    assert sh.check_triplanar_blend(right).passed


@pytest.mark.parametrize("check, question", [(px.check_normal_lighting, "q01"),
                                             (px.check_parallax_offset, "q04"),
                                             (mcx.check_case_index, "q05")])
def test_an_include_of_a_stage_file_in_an_exercise_fails_on_the_students_line(check, question):
    code = _key.answer(question).rstrip("\n") + '\n#include "parallax/quad.vert"'
    verdict = check(code)
    assert not verdict.passed, verdict.message
    first = verdict.message.split("\n")[0]
    assert f"your code, line {code.count(chr(10)) + 1}:" in first, verdict.message
    assert "'#include' is not allowed" in first and "quad.vert, line" not in verdict.message


def test_an_undef_of_a_template_macro_is_refused_like_its_define():
    code = _key.answer("q05").rstrip("\n") + "\n#undef CELLS_PER_POINT"
    verdict = mcx.check_case_index(code)
    assert not verdict.passed
    assert f"your code, line {code.count(chr(10)) + 1}: '#undef CELLS_PER_POINT' changes" \
        in verdict.message, verdict.message
