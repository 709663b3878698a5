"""The teacher's key on the GPU: with the blocks blank in the shaders, the passes draw with the
key's lines where it is asked for (this test run: TPLIB_DRAW_WITH_KEY=1), the checks compare
with the key's stored results (never with an earlier passed answer), no PASS holds the key's
lines, and Q12's guard judges what the code does."""
from __future__ import annotations

import numpy as np
import pytest

from key_lines import leaks
from tplib.student import blocks as _blocks
from tplib.student import key as _key
from tplib.student import answers
from tplib import marching_cubes as mc
from tplib.marching_cubes import tables
from tplib.lessons.part2 import gpu_state
from tplib.marching_cubes import gpu_state as engine_gpu_state
from tplib.student.checks import shading as sh
from tplib.parallax import QuadView

pytestmark = pytest.mark.gl

SPHERE = "1.0 - length(ws)"
BOUNDS = ((-1.2,) * 3, (1.2,) * 3)


def _edge_fractions(vertices, records, cells):
    """How far along its edge each vertex lies (from the lower corner a), and the fraction
    where the density, linear along the edge, crosses 0 (numpy, from the corner samples)."""
    volume = mc.build_density(SPHERE, bounds=BOUNDS, cells=cells)
    spacing = (BOUNDS[1][0] - BOUNDS[0][0]) / cells
    corner, edges = np.array(tables.CORNERS), np.array(tables.EDGE_CORNERS)
    cell = np.repeat(records["cell"], 3, axis=0)
    edge = records["edges"].reshape(-1)
    a, b = cell + corner[edges[edge, 0]], cell + corner[edges[edge, 1]]
    local = (vertices["position"] - BOUNDS[0][0]) / spacing
    t = np.sum((local - a) * (b - a), axis=-1)
    da, db = volume[tuple(a.T)], volume[tuple(b.T)]
    return t, da / (da - db)


def test_the_linear_sphere_is_drawn_with_linear_interpolation_not_midpoints():
    records = mc.list_triangles(SPHERE, bounds=BOUNDS, cells=10)
    vertices = mc.gen_vertices(SPHERE, records, bounds=BOUNDS, cells=10,
                               options=mc.SurfaceOptions(normals="face"))
    t, linear = _edge_fractions(vertices, records, 10)
    assert not np.allclose(t, 0.5, atol=1e-3)  # not the midpoints of a blank block
    np.testing.assert_allclose(t, linear, atol=1e-4)


def test_the_check_compares_with_the_stored_results_not_with_an_earlier_passed_answer():
    try:
        _blocks.use_passed("q10", "t = 0.5;")  # as if the midpoint had been recorded
        assert sh.check_edge_interpolation("t = da / (da - db);").passed
        assert not sh.check_edge_interpolation("t = 0.5;").passed
    finally:
        _blocks.forget("q10")


def test_a_passed_answer_draws_the_later_pictures_and_reveal_reruns_its_check():
    mine = "t = clamp(da / (da - db), 0.0, 1.0) * 1.0;"
    try:
        result = sh.check_edge_interpolation(mine)
        assert result.passed and not leaks(result.message)
        assert _blocks.fill("edge_interpolation") == mine
        assert answers.reveal("q10") == result.message
    finally:
        _blocks.forget("q10")
        answers._passed.pop("q10", None)


HELPER_BLEND = ("return w.x * texture(surface_texture, p.yz).rgb\n"
                "     + w.y * texture(surface_texture, p.xz).rgb\n"
                "     + w.z * texture(surface_texture, p.xy).rgb;")


@pytest.mark.parametrize("weights", [
    "vec3 w = triplanar_weights(n, sharpness);",
    "#define TW triplanar_weights\nvec3 w = TW(n, sharpness);",
    "#define TW(a, b) triplanar_weights(a, b)\nvec3 w = TW(n, 1.0);",
], ids=["call", "define", "function-like define"])
def test_q12_refuses_the_helper_whatever_its_spelling(weights):
    result = sh.check_triplanar_blend(weights + "\n" + HELPER_BLEND)
    assert not result.passed and "calls triplanar_weights" in result.message, result


def test_q12_judges_a_copy_of_the_helpers_body_on_what_it_does():
    """The helper's body is in the key only; copied into the blend it works the weights out
    itself, and is judged on its pictures, as any answer (right here, wrong if broken)."""
    body = _key.block("triplanar_weights").replace("vec3(k)", "vec3(sharpness)")
    body = body.replace("return w / (w.x + w.y + w.z);", "w = w / (w.x + w.y + w.z);")
    assert sh.check_triplanar_blend(body + "\n" + HELPER_BLEND).passed
    broken = body.replace("w = w / (w.x + w.y + w.z);", "")
    result = sh.check_triplanar_blend(broken + "\n" + HELPER_BLEND)
    assert not result.passed and "calls triplanar_weights" not in result.message


def test_texture_units_hide_q7s_answer_until_its_check_passed():
    answers._passed.pop("q07", None)
    mc.list_triangles(SPHERE, bounds=BOUNDS, cells=6)
    rows = [r for r in gpu_state.texture_units() if r["pass"] == "list_triangles"]
    assert rows and all(r["unit"] is None for r in rows)
    assert all(isinstance(r["unit"], int) for r in engine_gpu_state._live_units())


def test_passed_lines_that_do_not_compile_elsewhere_leave_the_keys_lines_there():
    """Q4's check runs the offset in offset_exercise.frag, where ``uv`` is the texture
    coordinates too: lines that read it pass, but quad.frag has no ``uv`` in parallax_mapping.
    The picture then uses the lines that depend on no answer there (here the key's: this run
    draws with it), with a warning, instead of failing."""
    from tplib.student.checks import quad as px
    from tplib.parallax import render

    before = render("parallax", view=QuadView(camera_pitch=40.0), size=48)
    mine = "text_coords = uv - viewDir.xy / viewDir.z * (height * height_scale);"
    try:
        assert px.check_parallax_offset(mine).passed
        assert _blocks.fill("parallax_offset") == mine
        with pytest.warns(UserWarning, match="your passed lines do not compile"):
            after = render("parallax", view=QuadView(camera_pitch=40.0), size=48)
    finally:
        _blocks.forget()
        answers._passed.pop("q04", None)
    np.testing.assert_array_equal(after, before)


def test_the_program_cache_follows_the_lines_in_the_blocks():
    """A passed answer draws the next picture with its own lines, and going back to the key
    draws the key's picture again (the programs are keyed on the lines that filled them)."""
    from tplib.parallax import render

    key = render("normal", view=QuadView(camera_pitch=30.0), size=48)
    mine = ("vec3 n = normalize(texture(normal_tex, uv).rgb * 2.0 - 1.0);\n"
            "colour = phong(base, n, light_dir, view_dir, 32.0) * 0.5;")  # a visibly other one
    try:
        _blocks.use_passed("q01", mine)
        other = render("normal", view=QuadView(camera_pitch=30.0), size=48)
    finally:
        _blocks.forget("q01")
    assert np.abs(other.astype(int) - key.astype(int)).max() > 20
    np.testing.assert_array_equal(render("normal", view=QuadView(camera_pitch=30.0), size=48), key)
