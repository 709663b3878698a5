"""Surfaces and the shading of Q12 (drawn by the one render pass): naive and triplanar agree on
faces looking along z and differ on steep ones; the weights picture; occ²; the vertex cache; the
rock texture; bad input."""
import numpy as np
import pytest

from tplib.marching_cubes import render, textures
from tplib.marching_cubes import surface_cache as shading
from tplib.student.checks.shading import triplanar_weights
from tplib.marching_cubes import OrbitCamera, Style, SurfaceOptions

pytestmark = pytest.mark.gl

BOUNDS = ((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0))
FLAT = "0.2 - ws.z"     # solid below z = 0.2: the surface faces +z
STEEP = "0.2 - ws.x"    # solid on the -x side: the surface faces +x (a wall)


def _render(density, texturing, yaw=20.0):
    v = shading.surface(density, bounds=BOUNDS, cells=16)
    return render(v, size=(96, 96), camera=OrbitCamera(yaw=yaw, pitch=35),
                  style=Style(texturing=texturing, texture_scale=0.5))


def test_naive_and_triplanar_agree_on_faces_facing_z():
    naive, tri = _render(FLAT, "naive"), _render(FLAT, "triplanar")
    assert np.abs(naive.astype(int) - tri).max() <= 1
    assert naive[..., :3].std() > 10  # the texture is there


def test_naive_and_triplanar_differ_on_steep_faces():
    naive, tri = _render(STEEP, "naive", yaw=70.0), _render(STEEP, "triplanar", yaw=70.0)
    on_surface = np.any(naive != naive[0, 0], axis=-1)  # the corner is background
    assert on_surface.mean() > 0.2
    diff = np.abs(naive[..., :3].astype(int) - tri[..., :3])[on_surface].mean()
    assert diff > 5, f"mean difference on the wall only {diff:.1f} (on a flat face: <= 1)"
    # naive reads texture(x, y) on a wall x = 0.2: along the wall's height (z) nothing changes
    v = shading.surface(STEEP, bounds=BOUNDS, cells=16)
    assert np.allclose(v["position"][:, 0], 0.2, atol=1e-6)


def test_the_weights_picture():
    wall = _render(STEEP, "weights", yaw=70.0)
    surface = wall[..., :3].astype(int).sum(-1) > 200
    assert (wall[surface][:, 0] >= 254).all() and (wall[surface][:, 1:3] <= 1).all()  # pure red
    v = shading.surface("0.8 - length(ws)", bounds=BOUNDS, cells=24)
    sphere = render(v, size=(96, 96), style=Style(texturing="weights", sharpness=4.0))
    lit = sphere[..., :3].astype(int)
    on = lit.sum(-1) > 200
    assert on.mean() > 0.2
    np.testing.assert_allclose(lit[on].sum(-1), 255, atol=3)  # the weights sum to 1
    # (that they are the numpy helper's: test_the_shader_weights_are_the_numpy_weights)


@pytest.mark.parametrize("sharpness", [1.0, 3.0])
def test_the_shader_weights_are_the_numpy_weights(sharpness):
    # a plane with unit normal (0.48, 0.6, 0.64): every pixel of the weights picture is
    # |n|^k / Σ|n|^k, the lab's |n| / Σ|n| for k = 1, whatever the camera.  The normals are set
    # exactly (the gradient normals agree with n to float rounding: only the shader is tested)
    n = np.array([0.48, 0.6, 0.64])
    v = shading.surface(f"0.1 - dot(ws, vec3({n[0]}, {n[1]}, {n[2]}))", bounds=BOUNDS, cells=8).copy()
    v["normal"] = n
    picture = render(v, size=(64, 64), style=Style(texturing="weights", sharpness=sharpness))[..., :3]
    on = np.any(picture != picture[0, 0], axis=-1)
    assert on.mean() > 0.3
    expected = 255 * triplanar_weights(n, sharpness)
    assert np.abs(picture[on] - expected).max() <= 1.0, (picture[on].mean(0), expected)
    if sharpness == 1.0:
        np.testing.assert_allclose(expected / 255, n / n.sum())


def test_sharpness_narrows_the_blend():
    v = shading.surface("0.8 - length(ws)", bounds=BOUNDS, cells=24)
    soft = render(v, size=(96, 96), style=Style(texturing="weights", sharpness=1.0))[..., :3].astype(float)
    sharp = render(v, size=(96, 96), style=Style(texturing="weights", sharpness=16.0))[..., :3].astype(float)
    on = soft.sum(-1) > 200
    assert sharp[on].max(-1).mean() > soft[on].max(-1).mean() + 40  # the dominant axis wins


def test_occlusion_darkens_and_is_squared():
    v = shading.surface(STEEP, bounds=BOUNDS, cells=16)
    half = v.copy()
    half["occlusion"] = 0.5
    on = render(half, size=(64, 64), style=Style(texturing="none", occlusion=True))[..., :3].astype(float)
    off = render(half, size=(64, 64), style=Style(texturing="none", occlusion=False))[..., :3].astype(float)
    surface = off.sum(-1) > 150
    ratio = on[surface].sum() / off[surface].sum()
    assert ratio == pytest.approx(0.25, abs=0.02)  # occ² with occ = 0.5


def test_shading_changes_reuse_the_surface():
    a = shading.surface("0.7 - length(ws)", bounds=BOUNDS, cells=20)
    b = shading.surface("0.7 - length(ws)", bounds=BOUNDS, cells=20)
    c = shading.surface("0.7 - length(ws)", bounds=BOUNDS, cells=20,
                        options=SurfaceOptions(normals="face"))
    assert a is b and c is not a
    assert not a.flags.writeable


def test_noise_is_bound_for_the_density_pass():
    body = "return 0.3 - abs(ws.z) + 0.4 * Noise_MQ(ws, noiseVol0);"
    one = shading.volume(body, bounds=BOUNDS, cells=8, seed=1)
    same = shading.volume(body, bounds=BOUNDS, cells=8, seed=1)
    other = shading.volume(body, bounds=BOUNDS, cells=8, seed=2)
    assert one.tobytes() == same.tobytes() and np.abs(one - other).max() > 0.05


@pytest.mark.parametrize("kwargs, message", [
    (dict(texturing="shiny"), "texturing must be one of 'none', 'naive', 'triplanar', 'weights'"),
    (dict(sharpness=0.0), "sharpness must be from 1 to 64"),
    (dict(up="x"), "up must be one of"),
    (dict(texture=np.zeros((4, 4), np.uint8)), "texture must be a uint8 image"),
    (dict(pitch=90.0), "pitch must be from -89 to 89 degrees"),
    (dict(yaw="left"), "yaw must be a number"),
    (dict(distance=-2.0), "distance must be positive"),
    (dict(colour=(1.0, 0.5)), "colour must be three numbers"),
    (dict(colour=(2.0, 0.5, 0.5)), "colour must be three numbers from 0 to 1"),
])
def test_bad_render_options_are_refused(kwargs, message):
    made = OrbitCamera if set(kwargs) <= {"up", "pitch", "yaw", "distance"} else Style
    with pytest.raises(ValueError, match=message):
        made(**kwargs)
    v = shading.surface(FLAT, bounds=BOUNDS, cells=8)
    with pytest.raises(TypeError, match="camera must be an OrbitCamera"):
        render(v, camera=kwargs)
    with pytest.raises(TypeError, match="style must be a Style"):
        render(v, style=kwargs)


def test_no_surface_gives_a_picture_not_an_error():
    v = shading.surface("-1.0", bounds=BOUNDS, cells=8)
    assert len(v) == 0
    assert render(v, size=(64, 48)).shape == (48, 64, 4)


def test_rock_texture_tiles_and_is_deterministic():
    rock = textures.rock_texture(64)
    assert rock.tobytes() == textures.rock_texture(64).tobytes()
    assert rock.dtype == np.uint8 and rock.shape == (64, 64, 3) and rock.std() > 10
    seam = np.abs(rock[0].astype(int) - rock[-1]).mean()
    inside = np.abs(rock[10].astype(int) - rock[11]).mean()
    assert seam < 3 * inside + 2  # no seam where the tile repeats


@pytest.mark.parametrize("uniforms", [{"term_weight": (1.0, float("nan"))}, {"term_weight": "heavy"},
                                      {"term_weight": [[1.0, 2.0]]}])
def test_bad_uniforms_are_refused(uniforms):
    with pytest.raises(ValueError, match="uniform 'term_weight' must be a finite number"):
        shading.surface(FLAT, bounds=BOUNDS, cells=8, options=SurfaceOptions(uniforms=uniforms))


@pytest.mark.parametrize("density, view, along", [
    # a floor facing +y seen from above: the lab's xz projection, u = x along the picture's width
    ("0.2 - ws.y", dict(yaw=0.0, pitch=89.0), "columns"),
    # a wall facing +x seen from +x: the yz projection, u = y along the picture's height
    ("0.2 - ws.x", dict(yaw=90.0, pitch=0.0), "rows"),
])
def test_triplanar_reads_the_labs_projections(density, view, along):
    # a texture that changes along u only (its width): on each face the picture changes along
    # the world axis the projection puts first (ws.xz for a face along y, ws.yz along x).  The
    # light is added to the texture (texture · 0.8 + ...): a black texture leaves the light alone
    # (a periodic tent from 0 to 120, so that the sum stays below white)
    ramp = np.zeros((16, 64, 3), np.uint8)
    ramp[:] = (120 * (1 - np.abs(np.linspace(-1, 1, 64)))).astype(np.uint8)[None, :, None]
    v = shading.surface(density, bounds=BOUNDS, cells=8)

    def draw(texture):
        style = Style(texturing="triplanar", texture=texture, texture_scale=2.0,
                      occlusion=False, background=(0, 0, 0))
        return render(v, size=(64, 64), camera=OrbitCamera(**view),
                      style=style)[8:-8, 8:-8, 0].astype(float)

    picture = draw(ramp) - draw(np.zeros_like(ramp))
    assert picture.max() > 60  # the texture, times 0.8
    across_columns = np.abs(np.diff(picture, axis=1)).mean()
    across_rows = np.abs(np.diff(picture, axis=0)).mean()
    if along == "columns":
        assert across_columns > 5 * across_rows, (across_columns, across_rows)
    else:
        assert across_rows > 5 * across_columns, (across_columns, across_rows)
