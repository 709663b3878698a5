"""The noise volumes tplib makes in place of the lab's .vol files: periodic, deterministic per
seed, mipmapped, and the GLSL lookups equal their numpy twins."""
import numpy as np
import pytest

from tplib.marching_cubes.densities import noise
from tplib.marching_cubes.densities import terms
from tplib.marching_cubes import surface_cache as shading

pytestmark = pytest.mark.gl

SIZE = (23, 17)  # a non-square plane of samples


def _plane(expression, origin, seed=1, axis_u=(0.9, 0.2, 0.0), axis_v=(0.0, 0.3, 0.8)):
    return terms.evaluate_plane(f"return {expression};", origin, axis_u, axis_v, SIZE, seed=seed)


def _points(origin, axis_u=(0.9, 0.2, 0.0), axis_v=(0.0, 0.3, 0.8)):
    u = (np.arange(SIZE[0]) + 0.5) / SIZE[0]
    v = (np.arange(SIZE[1]) + 0.5) / SIZE[1]
    return (np.array(origin) + u[None, :, None] * np.array(axis_u)
            + v[:, None, None] * np.array(axis_v))


@pytest.mark.parametrize("quality", noise.QUALITIES)
def test_noise_is_periodic(quality):
    origin = np.array([0.13, -0.41, 0.27])
    base = _plane(f"Noise_{quality}(ws, noiseVol1)", origin)
    for shift in np.eye(3):
        moved = _plane(f"Noise_{quality}(ws, noiseVol1)", origin + shift)
        np.testing.assert_allclose(moved, base, atol=2e-5)
    assert base.std() > 0.1  # not a constant


def test_the_volumes_are_deterministic_per_seed():
    assert noise.noise_volumes(3).tobytes() == noise.noise_volumes(3).tobytes()
    assert noise.noise_volumes(3).tobytes() != noise.noise_volumes(4).tobytes()
    a = _plane("Noise_MQ(ws, noiseVol0)", (0.1, 0.2, 0.3), seed=3)
    b = _plane("Noise_MQ(ws, noiseVol0)", (0.1, 0.2, 0.3), seed=3)
    c = _plane("Noise_MQ(ws, noiseVol0)", (0.1, 0.2, 0.3), seed=4)
    assert a.tobytes() == b.tobytes()
    assert np.abs(a - c).max() > 0.1


def test_the_four_volumes_differ():
    v = noise.noise_volumes(1)
    assert v.shape == (4, 16, 16, 16, 4) and v.dtype == np.float16
    assert 0.0 <= v.min() and v.max() < 1.0
    assert all(np.abs(v[i].astype(float) - v[j]).mean() > 0.1 for i in range(4) for j in range(i))


@pytest.mark.parametrize("level", [1, 2, 3, 4])
def test_mip_levels_are_present_and_box_filtered(level):
    volume = noise.noise_volumes(5)[2, ..., 0].astype(np.float64)
    for _ in range(level):  # numpy box filter, 2x2x2 texels -> 1
        n = volume.shape[0] // 2
        volume = volume.reshape(n, 2, n, 2, n, 2).mean(axis=(1, 3, 5))
    n = volume.shape[0]
    # one plane through the texel centres of slice z = 1 of that level (z = 0 for the 1³ level)
    z = (min(1, n - 1) + 0.5) / n
    gpu = terms.evaluate_plane(f"return textureLod(noiseVol2, ws, {float(level)}).x;",
                               (0.0, 0.0, z), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (n, n), seed=5)
    np.testing.assert_allclose(gpu, volume[min(1, n - 1)], atol=2e-3)  # half-float rounding


@pytest.mark.parametrize("quality", noise.QUALITIES)
def test_lookup_equals_its_numpy_twin(quality):
    origin = (-0.37, 0.52, 1.91)
    gpu = _plane(f"Noise_{quality}_unsigned(ws, noiseVol3)", origin, seed=2)
    twin = noise.lookup(_points(origin), noise.noise_volumes(2)[3], quality)
    np.testing.assert_allclose(gpu, twin, atol=1e-5)


def test_mq_is_flat_at_texel_centres_where_lq_is_not():
    # along x through texel centres: the smoothstep warp makes the slope 0 there (no creases)
    h = 1e-3 / 16
    centres = (np.arange(1, 15) + 0.5) / 16
    origin = (centres[0] - h, 0.5 / 16 + 3 / 16, 7.5 / 16)
    for quality, flat in (("MQ", True), ("HQ", True), ("LQ", False)):
        ws = np.stack([np.repeat(centres, 2) + np.tile([-h, h], 14),
                       np.full(28, origin[1]), np.full(28, origin[2])], axis=-1)
        v = noise.lookup(ws, noise.noise_volumes(1)[0], quality)
        slope = np.abs(v[1::2] - v[::2]) / (2 * h)
        assert (slope.max() < 0.05) == flat, f"{quality}: slopes up to {slope.max():.2f}"


def test_octaves_glsl_reads_each_volume_in_turn():
    text = noise.octaves_glsl([(1, 1), (2, 0.5), (4, 0.25), (8, 0.125), (16, 0.06)], "LQ")
    assert [f"noiseVol{k % 4}" in line for k, line in enumerate(text.split("\n+ "))] == [True] * 5
    assert "noise_rotation(4)" in text


def test_rotations_are_rotations():
    for k in range(5):
        r = noise.rotation(k)
        np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(r) == pytest.approx(1.0)
    assert np.abs(noise.rotation(1) - np.eye(3)).max() > 0.5


@pytest.mark.parametrize("kwargs, message", [
    (dict(octaves=[]), "1 to 8"),
    (dict(octaves=[(0.0, 1.0)]), "frequency > 0"),
    (dict(octaves=[(1.0, 1.0)], quality="XQ"), "quality must be one of"),
])
def test_bad_octaves_are_refused(kwargs, message):
    with pytest.raises(ValueError, match=message):
        noise.octaves_glsl(**kwargs)


def test_bad_seed_is_refused():
    with pytest.raises(ValueError, match="seed must be an integer"):
        noise.noise_volumes(-1)


def test_uniform_octaves_equal_written_ones():
    octaves = [(0.5, 1.0), (1.0, 0.5), (2.0, 0.25)]
    written = noise.octaves_glsl(octaves, "MQ")
    uniform = noise.octaves_glsl(octaves, "MQ", uniform=True)
    assert "0.25" not in uniform and "noise_octave[2].y" in uniform
    assert noise.octaves_glsl([(9.0, 9.0)] * 3, "MQ", uniform=True) == uniform
    box = ((-1.0, -0.5, 0.0), (1.5, 1.0, 2.0))
    a = shading.volume(f"return {written};", bounds=box, cells=(10, 6, 8))
    b = shading.volume(f"return {uniform};", bounds=box, cells=(10, 6, 8),
                       uniforms=noise.octave_uniforms(octaves))
    np.testing.assert_allclose(b, a, atol=1e-6)
    assert a.std() > 0.05


@pytest.mark.parametrize("call, message", [
    (lambda: noise.rotation(-1), "octave must be an integer >= 0"),
    (lambda: noise.rotation(1.5), "octave must be an integer >= 0"),
    (lambda: noise.lookup(np.zeros((4, 2)), noise.noise_volumes(1)[0]), r"shape \(\.\.\., 3\)"),
    (lambda: noise.lookup(np.zeros((4, 3)), np.zeros((16, 8, 16))), "cube of texels"),
])
def test_bad_lookup_and_rotation_are_refused(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_every_pass_reads_the_noise_of_its_seed_and_its_uniforms():
    """The density pass binds the noise volumes and sets the uniforms itself: build_density,
    extract and the world take ``Noise_*`` with a seed, no shading module involved."""
    from tplib import marching_cubes as mc
    from tplib.marching_cubes.grid import make_grid

    bounds, cells = ((0.1, -0.2, 0.3), (0.5, 0.1, 0.6)), (12, 9, 7)  # finer than a texel: mip 0
    code = "Noise_MQ_unsigned(ws, noiseVol1) * gain"
    points = make_grid(bounds, cells, texture_limit=4096).points()  # 13 corners: any GL takes it
    gpu = mc.build_density(code, bounds=bounds, cells=cells, library="uniform float gain;",
                           seed=3, uniforms={"gain": 2.0})
    twin = 2.0 * noise.lookup(points, noise.noise_volumes(3)[1], "MQ")
    np.testing.assert_allclose(gpu, twin, atol=2e-5)
    other = mc.build_density(code, bounds=bounds, cells=cells, library="uniform float gain;",
                             seed=4, uniforms={"gain": 2.0})
    assert np.abs(other - gpu).max() > 0.1
    blobs = "Noise_MQ(ws * 0.5, noiseVol0) - 0.2"
    box = ((-2.0, -2.0, -2.0), (2.0, 2.0, 2.0))
    a = mc.extract(blobs, bounds=box, cells=24, options=mc.SurfaceOptions(seed=5))
    b = mc.extract(blobs, bounds=box, cells=24, options=mc.SurfaceOptions(seed=6))
    assert a.n_cells > 100 and a.n_cells != b.n_cells
    world = mc.build_world(blobs, blocks=(1, 1, 1), block_cells=24, block_size=(4.0,) * 3,
                           origin=box[0], progress=False, options=mc.SurfaceOptions(seed=5))
    assert world.triangles_per_block.sum() == a.n_cells
