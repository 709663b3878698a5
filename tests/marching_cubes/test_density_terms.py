"""The density terms of Q11: each GLSL term equals its numpy twin, the composite equals the sum
of the twins, and the guarded singularities keep every value finite."""
import numpy as np
import pytest

from tplib.marching_cubes.densities import terms
from tplib.marching_cubes import surface_cache as shading

pytestmark = pytest.mark.gl

# A non-square grid of 49 x 31 pixels on planes at several heights z: pixel centres every 0.125,
# so samples land exactly on the singular axes x, y in {-1, 0, 1} of the pillars.
WIDTH, HEIGHT = 49, 31          # 49 columns of x, 31 rows of y (non-square)
ORIGIN = (-3.0625, -1.9375, 0.0)
AXIS_U = (6.125, 0.0, 0.0)      # pixel pitch 0.125 along x, centres at -3.0 .. 3.0
AXIS_V = (0.0, 3.875, 0.0)      # pixel pitch 0.125 along y, centres at -1.875 .. 1.875
HEIGHTS = (-2.7, -1.0, 0.0, 0.4, 1.9)


def _points(z):
    u = (np.arange(WIDTH) + 0.5) / WIDTH
    v = (np.arange(HEIGHT) + 0.5) / HEIGHT
    origin = np.array(ORIGIN) + (0.0, 0.0, z)
    return origin + u[None, :, None] * np.array(AXIS_U) + v[:, None, None] * np.array(AXIS_V)


def _gpu(body, z):
    return terms.evaluate_plane(body, np.array(ORIGIN) + (0, 0, z), AXIS_U, AXIS_V, (WIDTH, HEIGHT))


def _assert_twin(gpu, twin, name, scale=None):
    # 1e-5, relative where the density is large (up to 999 next to a pillar's axis); for a sum,
    # relative to the size of what was added (float32 rounds each summand, not the total)
    scale = np.abs(twin) if scale is None else scale
    error = np.abs(gpu - twin) / np.maximum(1.0, scale)
    assert error.max() <= 1e-5, f"{name}: GPU and numpy differ by {error.max():.2e}"


def test_the_grid_hits_the_singular_axes():
    p = _points(0.0)
    on_axis = np.isclose(p[..., 0], 0.0) & np.isclose(p[..., 1], 0.0)
    on_pillar = np.isclose(p[..., 0], 1.0) & np.isclose(p[..., 1], -1.0)
    assert on_axis.sum() == 1 and on_pillar.sum() == 1


@pytest.mark.parametrize("name", list(terms.TERMS))
def test_each_term_equals_its_numpy_twin(name):
    body, twin = terms.compose({name: 1.0})
    for z in HEIGHTS:
        gpu = _gpu(body, z)
        assert np.isfinite(gpu).all(), f"{name}: NaN or inf at z = {z}"
        _assert_twin(gpu, twin(_points(z)), f"{name} at z = {z}")


def test_the_guard_is_what_the_axis_sees():
    body, _ = terms.compose({"hollow_centre": 1.0})
    gpu = _gpu(body, 0.0)
    centre = np.unravel_index(np.argmin(np.linalg.norm(_points(0.0)[..., :2], axis=-1)), gpu.shape)
    assert gpu[centre] == pytest.approx(-(1.0 / terms.GUARD - 2.5), rel=1e-6)  # -997.5


def test_composite_equals_the_sum_of_the_twins():
    weights = {"pillars": 1.0, "horizontal_pillar": 0.5, "hollow_centre": 1.0, "helix": 0.75,
               "falloff": 0.25, "noise": 2.0}
    body, twin = terms.compose(weights)
    for z in HEIGHTS:
        points = _points(z)
        parts = [w * terms.TERMS[n].twin(points) for n, w in weights.items()]
        expected = sum(parts)
        np.testing.assert_allclose(twin(points), expected, rtol=1e-12)
        _assert_twin(_gpu(body, z), expected, f"composite at z = {z}",
                     scale=sum(np.abs(p) for p in parts))


def test_disabled_terms_are_not_in_the_shader():
    body, twin = terms.compose({"helix": 0.0, "sphere": 1.0})
    assert "cos(ws.z)" not in body and "length(ws)" in body
    p = _points(0.4)
    np.testing.assert_allclose(twin(p), terms.TERMS["sphere"].twin(p))


def test_noise_octaves_equal_their_twin():
    term = terms.noise_term(octaves=[(0.25, 1.0), (0.5, 0.5), (1.0, 0.25)], quality="HQ",
                            signed=True, seed=7)
    body, twin = terms.compose({"noise": 1.0}, noise=term)
    assert "noise_rotation(1)" in body and "noiseVol2" in body
    for z in (0.0, 1.3):
        gpu = terms.evaluate_plane(body, np.array(ORIGIN) + (0, 0, z), AXIS_U, AXIS_V,
                                   (WIDTH, HEIGHT), seed=7)
        _assert_twin(gpu, twin(_points(z)), "3 octaves")


def test_every_term_has_its_file_and_formula():
    for term in terms.TERMS.values():
        assert "ws" in term.glsl and term.formula
        assert not term.glsl.lstrip().startswith("//")


@pytest.mark.parametrize("weights, message", [
    ({"spehre": 1.0}, "unknown density term 'spehre'"),
    ({"sphere": "a lot"}, "must be a number"),
    ({"sphere": float("nan")}, "must be a finite number"),
])
def test_bad_composition_is_refused(weights, message):
    with pytest.raises(ValueError, match=message):
        terms.compose(weights)


# ---- the same through the lab's density pass (build_density), a non-cubic grid off the origin
BOUNDS = ((-2.5, -1.5, -3.0), (3.5, 2.5, 2.0))
CELLS = (24, 16, 10)            # corners every 0.25 in x and y, 0.5 in z: on the pillars' axes


def _grid_points():
    axes = [np.linspace(lo, hi, n + 1) for lo, hi, n in zip(*BOUNDS, CELLS)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)


@pytest.mark.parametrize("name", list(terms.TERMS))
def test_each_term_volume_equals_its_twin(name):
    body, twin = terms.compose({name: 1.0})
    volume = shading.volume(body, bounds=BOUNDS, cells=CELLS)
    assert volume.shape == (25, 17, 11)
    assert np.isfinite(volume).all()
    _assert_twin(volume, twin(_grid_points()), name)


def test_composite_volume_equals_the_sum_of_the_twins():
    weights = {name: w for name, w in zip(terms.COMPOSITE, (1.0, 0.5, 1.0, 0.75, 0.25, 2.0))}
    body, twin = terms.compose(weights)
    volume = shading.volume(body, bounds=BOUNDS, cells=CELLS)
    points = _grid_points()
    parts = [w * terms.TERMS[n].twin(points) for n, w in weights.items()]
    assert np.isfinite(volume).all()
    _assert_twin(volume, sum(parts), "composite", scale=sum(np.abs(p) for p in parts))
    # the grid reaches the axes, where the guard holds the density at 1/0.001
    assert np.abs(volume).max() > 900


def test_uniform_weights_give_the_same_volume_as_written_ones():
    weights = {"pillars": 1.0, "hollow_centre": 0.5, "helix": 0.75, "falloff": 0.25, "noise": 1.5}
    written, twin = terms.compose(weights)
    body, same_twin = terms.compose(weights, uniform=True)
    assert "term_weight[6]" in body and "0.75" not in body
    a = shading.volume(written, bounds=BOUNDS, cells=CELLS)
    b = shading.volume(body, bounds=BOUNDS, cells=CELLS, uniforms=terms.weight_uniforms(weights))
    np.testing.assert_allclose(b, a, rtol=1e-6, atol=1e-5)
    # a weight moved: same shader text, new uniform values, a new volume equal to its twin
    moved = dict(weights, helix=-2.0)
    assert terms.compose(moved, uniform=True)[0] == body
    c = shading.volume(body, bounds=BOUNDS, cells=CELLS, uniforms=terms.weight_uniforms(moved))
    points = _grid_points()
    parts = [w * terms.TERMS[n].twin(points) for n, w in moved.items()]
    _assert_twin(c, sum(parts), "moved", scale=sum(np.abs(p) for p in parts))
    # a zero weight keeps the term in the shader (a slider at 0 must not recompile)
    assert "cos(ws.z)" in terms.compose(dict(weights, helix=0.0), uniform=True)[0]


@pytest.mark.parametrize("weights, message", [
    ({"helix": float("inf")}, "weight of 'helix' must be a finite number"),
    ({"helix": None}, "must be a number"),
    ({"helics": 1.0}, "unknown density term 'helics'"),
])
def test_bad_uniform_weights_are_refused(weights, message):
    with pytest.raises(ValueError, match=message):
        terms.weight_uniforms(weights)
