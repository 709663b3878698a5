"""Loops the driver would cut never give a silent surface (tplib.gl.loops): endless loops are
refused on their line, loops counted above llvmpipe's limit are refused, a loop of a few
thousand iterations gives the same surface on both paths, an uncountable loop warns."""
import warnings

import numpy as np
import pytest

import tplib.gl as gl
import tplib.marching_cubes as mc
from tplib.gl import loops

B = ((-1.2,) * 3, (1.2,) * 3)


@pytest.mark.parametrize("code, count, total", [
    ("for (int i = 0; i < 4000; i++) { x += 1.0; }", 4000, 4000),
    ("for (int i = 10; i > 0; i -= 2) x++;", 5, 5),
    ("for (int i = 0; i <= 9; ++i) x++;", 10, 10),
    ("for (uint i = 3u; i < 3u; i++) x++;", 0, 0),
    ("for (int j = 0; j < 300; j++) { for (int i = 0; i < 300; i++) { x += 1.0; } }", 300, 90300),
    ("for (int j = 0; j < 40000; j++) x++;\nfor (int i = 0; i < 40000; i++) x++;", 40000, 80000),
    ("for (int j = 0; j < n; j++) x += 1.0;", None, None),
    ("int i = 0; while (i < 5) { i++; }", None, None),
    ("do { x++; } while (x < 4.0);", None, None),
])
def test_loops_are_counted_from_their_text(code, count, total):
    found = loops.loops_in(code)
    assert found[0].count == count
    assert loops.total_iterations(found) == total
    assert all(loop.endless is None for loop in loops.walk(found))


@pytest.mark.parametrize("code, why", [
    ("for (;;) { x += 1.0; }", "no condition"),
    ("while (true) { x += 1.0; }", "always true"),
    ("do { x += 1.0; } while (true);", "always true"),
    ("for (int i = 0; i < 10; ) { x += float(i); }", "'i++' missing"),
    ("for (int i = 0; i < 10; i--) { x += 1.0; }", None),  # counted as unknown, not endless
])
def test_endless_loops_are_told_apart(code, why):
    (loop,) = loops.loops_in(code)
    if why is None:
        assert loop.endless is None and loop.count is None
    else:
        assert why in loop.endless


@pytest.mark.parametrize("code, why", [
    # 'if (' read as a call that might change 'c': Q5's loop missing its 'c++' looked ended
    ("for (int c = 0; c < 8; ) {\n  if (texelFetch(density, cell + CORNER[c], 0).r >= 0.0)"
     " cube_case |= 1 << c;\n}", "'c++' missing"),
    ("int c = 0;\nwhile (c < 8) { if (f(1.0) > 0.0) x += float(c); }", "nothing in it changes 'c'"),
    ("int c = 0;\nwhile (c < 8) { x += 1.0; if (x > 3.0) break; }", None),
    ("for (;;) { x += 1.0; if (x > 3.0) break; }", None),
    ("for (int i = 0; i < 10; ) { if (x > 1.0) return x; x += 0.5; }", None),
    ("do { x += 1.0; if (x > 3.0) break; } while (true);", None),
    ("int c = 1;\nwhile (c < 8) { c <<= 1; }", None),
])
def test_statements_are_not_calls_and_a_loop_with_a_way_out_may_end(code, why):
    loop = next(loops.walk(loops.loops_in(code)))
    if why is None:
        assert loop.endless is None, loop.endless
    else:
        assert loop.endless is not None and why in loop.endless


@pytest.mark.gl
def test_q5s_loop_missing_its_increment_fails_with_the_loop_guard_on_the_students_line():
    from tplib.student.checks import passes as mcx

    code = ("int cube_case = 0;\nfor (int c = 0; c < 8; ) {\n"
            "    if (texelFetch(density, cell + CORNER[c], 0).r >= 0.0) cube_case |= 1 << c;\n}")
    verdict = mcx.check_case_index(code)
    assert not verdict.passed
    assert "your code, line 2: this 'for' loop never ends" in verdict.message, verdict.message
    assert "outtripos" not in verdict.message


def test_a_loop_changed_through_a_function_is_not_called_endless():
    (loop,) = loops.loops_in("for (int i = 0; i < 10; ) { advance(i); }")
    assert loop.endless is None


LOOP = ("float x = 0.0;\nfor (int i = 0; i < {n}; i++) {{ x += 1.0; }}\n"
        "return 1.0 - length(ws) + (x - {n}.0);")


@pytest.mark.gl
@pytest.mark.parametrize("method", ["compute", "transform_feedback"])
def test_a_loop_of_4000_iterations_gives_the_loop_free_surface_on_each_path(method):
    # the loop adds exactly 0 when it runs whole; cut, it shrinks the sphere
    plain = mc.extract("1.0 - length(ws)", bounds=B, cells=32,
                       options=mc.SurfaceOptions(method=method))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no disagreement between the paths, no loop warning
        looped = mc.extract(LOOP.format(n=4000), bounds=B, cells=32,
                            options=mc.SurfaceOptions(method=method))
    assert len(looped.points) == len(plain.points) > 0
    np.testing.assert_allclose(looped.points, plain.points, atol=1e-5)


@pytest.mark.gl
def test_loops_above_llvmpipes_limit_are_refused_on_the_students_line():
    if not gl.limits().software:
        pytest.skip("the limit is llvmpipe's: a GPU runs the loop")
    with pytest.raises(gl.ShaderError, match="70000 iterations in all") as info:
        mc.extract(LOOP.format(n=70000), bounds=B, cells=8)
    assert info.value.line == 2 and info.value.owner == "density"
    assert "for (int i = 0; i < 70000" in info.value.source_line


@pytest.mark.gl
@pytest.mark.parametrize("body, line", [
    ("float x = 0.0;\nfor (;;) { x += 1.0; }\nreturn 1.0 - length(ws);", 2),
    ("float x = 0.0;\nint i = 0;\nwhile (true) { i++; }\nreturn 1.0 - length(ws);", 3),
])
def test_an_endless_loop_is_refused_before_compiling(body, line):
    with pytest.raises(gl.ShaderError, match="never ends") as info:
        mc.extract(body, bounds=B, cells=8)
    assert info.value.line == line


@pytest.mark.gl
def test_a_loop_tplib_cannot_count_warns_on_llvmpipe():
    if not gl.limits().software:
        pytest.skip("the limit is llvmpipe's")
    body = ("float x = 0.0;\nint i = 0;\nwhile (i < 10) { i++; x += 0.01; }\n"
            "return 1.0 - length(ws) + x - 0.1;")
    with pytest.warns(UserWarning, match="65 535"):
        mesh = mc.extract(body, bounds=B, cells=8)
    assert len(mesh.points) > 0


def test_long_densities_and_loops_take_the_texture_on_the_compute_path():
    from tplib.marching_cubes.compute_path import IN_PLACE_MAX_CHARS, evaluates_in_place
    from tplib.marching_cubes.grid import Density

    assert evaluates_in_place(Density(glsl="return 1.0 - length(ws);"))
    assert not evaluates_in_place(Density(glsl=LOOP.format(n=10)))
    long = "return 1.0 - length(ws)" + " + 0.0" * (IN_PLACE_MAX_CHARS // 6) + ";"
    assert not evaluates_in_place(Density(glsl=long))
