"""Pass 1 (build_density): the GPU volume against numpy, instanced against the loop of draws,
and the refusals of bad input."""
import numpy as np
import pytest

import tplib.gl as gl
from tplib import marching_cubes as mc

pytestmark = pytest.mark.gl

BOUNDS = ((-1.25, -0.5, 0.25), (1.5, 1.0, 2.0))  # off the origin, not a cube
CELLS = (22, 12, 17)


def numpy_corners(bounds, cells):
    (x0, y0, z0), (x1, y1, z1) = bounds
    nx, ny, nz = cells
    x = x0 + np.arange(nx + 1) * (x1 - x0) / nx
    y = y0 + np.arange(ny + 1) * (y1 - y0) / ny
    z = z0 + np.arange(nz + 1) * (z1 - z0) / nz
    return np.meshgrid(x, y, z, indexing="ij")


def test_expression_matches_numpy_at_the_documented_positions():
    volume = mc.build_density("1.0 - length(ws - vec3(0.1, 0.2, 1.0))", bounds=BOUNDS, cells=CELLS)
    x, y, z = numpy_corners(BOUNDS, CELLS)
    expected = 1.0 - np.sqrt((x - 0.1) ** 2 + (y - 0.2) ** 2 + (z - 1.0) ** 2)
    assert volume.shape == (23, 13, 18) and volume.dtype == np.float32
    np.testing.assert_allclose(volume, expected, atol=1e-5)


def test_statement_body_with_return_matches_numpy():
    body = """
    float f = -ws.y;
    f += 0.5 * sin(3.0 * ws.x) * cos(2.0 * ws.z);
    return f;
    """
    volume = mc.build_density(body, bounds=BOUNDS, cells=CELLS)
    x, y, z = numpy_corners(BOUNDS, CELLS)
    np.testing.assert_allclose(volume, -y + 0.5 * np.sin(3 * x) * np.cos(2 * z), atol=1e-5)


def test_library_functions_are_callable():
    volume = mc.build_density("blob(ws, 0.7)", bounds=BOUNDS, cells=8,
                              library="float blob(vec3 p, float r) { return r - length(p); }")
    x, y, z = numpy_corners(BOUNDS, (8, 8, 8))
    np.testing.assert_allclose(volume, 0.7 - np.sqrt(x * x + y * y + z * z), atol=1e-5)


def test_instanced_and_loop_of_draws_give_identical_textures():
    body = "return 1.0 - length(ws) + 0.2 * sin(5.0 * ws.x * ws.y);"
    a = mc.build_density(body, bounds=BOUNDS, cells=CELLS, instanced=True)
    b = mc.build_density(body, bounds=BOUNDS, cells=CELLS, instanced=False)
    assert a.tobytes() == b.tobytes()
    assert np.ptp(a) > 0.5  # not trivially constant


def test_numpy_volume_is_uploaded_as_is_and_float64_converted():
    rng = np.random.default_rng(1)
    volume = rng.normal(size=(23, 13, 18))
    out = mc.build_density(volume, bounds=BOUNDS, cells=CELLS)
    assert out.dtype == np.float32
    assert out.tobytes() == volume.astype(np.float32).tobytes()
    ints = np.arange(23 * 13 * 18, dtype=np.int16).reshape(23, 13, 18) - 2000
    np.testing.assert_array_equal(mc.build_density(ints, bounds=BOUNDS, cells=CELLS), ints)


def test_glsl_error_points_at_the_students_line():
    with pytest.raises(gl.ShaderError) as info:
        mc.build_density("float f = 1.0;\nf += lenght(ws);\nreturn f;", bounds=BOUNDS, cells=4)
    assert "your density, line 2" in str(info.value)
    # nothing else broken: the next density works
    assert mc.build_density("1.0", bounds=BOUNDS, cells=2).min() == 1.0


@pytest.mark.parametrize("cells, words", [
    (0, "from 1 to"), (-3, "from 1 to"), ((4, 4), "three ints"), (2.5, "int"),
    ((4, 0, 4), "along y"),
])
def test_bad_cells(cells, words):
    with pytest.raises(ValueError, match=words):
        mc.build_density("1.0", bounds=BOUNDS, cells=cells)


def test_cells_above_the_3d_texture_limit_name_the_limit():
    limit = gl.limits().max_3d_texture_size
    with pytest.raises(ValueError, match=f"3D-texture limit is {limit}"):
        mc.build_density("1.0", bounds=BOUNDS, cells=(4, limit, 4))
    with pytest.raises(ValueError, match="GiB of density texture"):
        mc.build_density("1.0", bounds=BOUNDS, cells=(1000, 1000, 1000))


@pytest.mark.parametrize("bounds", [((0, 0, 0), (1, 0, 1)), ((0, 2, 0), (1, 1, 1)),
                                    ((0, 0), (1, 1)), ((0, 0, np.nan), (1, 1, 1))])
def test_bad_bounds(bounds):
    with pytest.raises(ValueError, match="bounds"):
        mc.build_density("1.0", bounds=bounds, cells=4)


def test_bad_volumes():
    good = np.zeros((5, 5, 5), np.float32)
    with pytest.raises(ValueError, match=r"shape \(5, 5, 5\)"):
        mc.build_density(np.zeros((4, 4, 4)), bounds=BOUNDS, cells=4)
    bad = good.copy()
    bad[1, 2, 3] = np.nan
    with pytest.raises(ValueError, match=r"NaN.*\(1, 2, 3\)"):
        mc.build_density(bad, bounds=BOUNDS, cells=4)
    with pytest.raises(TypeError, match="numbers"):
        mc.build_density(good.astype(str), bounds=BOUNDS, cells=4)
    with pytest.raises(TypeError, match="GLSL code"):
        mc.build_density(3.0, bounds=BOUNDS, cells=4)
    with pytest.raises(ValueError, match="empty"):
        mc.build_density("  ", bounds=BOUNDS, cells=4)


def test_the_lab_composite_matches_its_numpy_twin():
    from tplib.marching_cubes.densities import shapes
    cells = (32, 32, 21)
    volume = mc.build_density(shapes.COMPOSITE, bounds=shapes.COMPOSITE_BOUNDS, cells=cells)
    x, y, z = numpy_corners(shapes.COMPOSITE_BOUNDS, cells)
    expected = shapes.composite_numpy(x, y, z)
    assert np.isfinite(expected).all()
    # 1/length amplifies the float32 rounding of positions near a pillar's axis (values ~200)
    np.testing.assert_allclose(volume, expected, rtol=1e-4, atol=1e-5)


def test_the_lab_composite_is_guarded_on_the_pillars_axes():
    """shapes.COMPOSITE is made of the terms of terms.py: corners on the axes of the pillars
    and of the hollow centre stay finite (1/length capped at 1000, as the twin does)."""
    from tplib.marching_cubes.densities import shapes
    bounds, cells = ((-2.0, -2.0, -1.0), (2.0, 2.0, 1.0)), (8, 8, 4)  # corners at x, y = 0, ±1
    volume = mc.build_density(shapes.COMPOSITE, bounds=bounds, cells=cells)
    assert np.isfinite(volume).all()
    x, y, z = numpy_corners(bounds, cells)
    expected = shapes.composite_numpy(x, y, z)
    assert expected.max() > 900  # the guard's 1/0.001 on an axis
    np.testing.assert_allclose(volume, expected, rtol=1e-5, atol=1e-4)
