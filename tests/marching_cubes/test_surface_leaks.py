"""The Q9-Q12 paths release what they make: density volumes, records, vertex buffers, the
shading's textures and framebuffers (the noise volumes are made once per seed, then kept)."""
import pytest
from tplib.marching_cubes import render
from tplib.marching_cubes.densities import terms
from tplib.marching_cubes import surface_cache as shading
from tplib.marching_cubes.passes.render import TEXTURINGS
from tplib.marching_cubes import Style, SurfaceOptions

pytestmark = pytest.mark.gl

BOUNDS = ((-1.0,) * 3, (1.0,) * 3)


def _everything(i):
    body, _ = terms.compose({"sphere": 1.0, "noise": 0.5}, uniform=True)
    uniforms = terms.weight_uniforms({"sphere": 1.0, "noise": 0.1 * i})
    v = shading.surface(body, bounds=BOUNDS, cells=12,
                        options=SurfaceOptions(uniforms=uniforms, occlusion_rays=4))
    for texturing in TEXTURINGS:
        render(v, size=(32, 32), style=Style(texturing=texturing, wireframe=True))
    shading.volume(body, bounds=BOUNDS, cells=6, uniforms=uniforms)
    terms.evaluate_plane("return Noise_HQ(ws, noiseVol3);", (0, 0, 0.1 * i), (1, 0, 0), (0, 1, 0),
                         (8, 8))


def test_no_gl_object_left_behind(assert_no_gl_leak):
    # programs and the noise volumes are made once, then cached
    before = assert_no_gl_leak(_everything, rounds=4)
    assert before["Texture"] >= 4 and before["Program"] >= 3  # the counts do see GL objects
