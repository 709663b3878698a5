"""The parallax cross-section (tplib.lessons.diagrams.cross_section): each mode's landing point, read
from the shader, equals the mode's formula in numpy on the pixel's own varyings; POM lands on
the true intersection, plain parallax does not."""
import numpy as np
import pytest

from tplib.lessons.diagrams import cross_section as cs

pytestmark = pytest.mark.gl

TEXEL = 1 / 512


def numpy_landings(c, layers):
    depth = lambda uv: float(cs.sample_depth(c.depth_map, uv))  # noqa: E731
    v, hs, uv0 = c.view, c.height_scale, c.uv
    h = depth(uv0)
    out = {"parallax": uv0 - v[:2] / v[2] * h * hs, "offset_limited": uv0 - v[:2] * h * hs}
    n = layers + (max(layers // 4, 1) - layers) * abs(v[2])
    delta = v[:2] / v[2] * hs / n
    ray, uv, surface, i = 0.0, uv0.copy(), depth(uv0), 0
    while i < layers and ray < surface:
        uv, ray, i = uv - delta, ray + 1 / n, i + 1
        surface = depth(uv)
    out["steep"] = uv
    before = uv + delta
    after_gap, before_gap = surface - ray, depth(before) - (ray - 1 / n)
    w = after_gap / (after_gap - before_gap)
    out["pom"] = uv + (before - uv) * w
    return out


@pytest.mark.parametrize("setting", [dict(), dict(height_scale=0.2, camera_pitch=40.0, layers=32),
                                     dict(pixel=(48, 40), camera_pitch=65.0),
                                     dict(pixel=(60, 48), height_scale=0.05, layers=8),
                                     dict(pixel=(48, 48), camera_pitch=30.0, camera_yaw=40.0)])
def test_landings_are_each_modes_formula(setting):
    c = cs.cross_section(**setting)
    expected = numpy_landings(c, setting.get("layers", 16))
    # the pixel's ray starts over relief: every mode moves its coordinates by texels
    assert np.linalg.norm(c.landings["offset_limited"] - c.uv) > 5 * TEXEL
    for mode, uv in c.landings.items():
        assert not np.isnan(uv).any(), mode
        assert np.abs(uv - expected[mode]).max() < 0.05 * TEXEL, mode


def test_pom_lands_on_the_true_intersection_and_parallax_does_not():
    c = cs.cross_section()
    assert c.true_depth == pytest.approx(float(cs.sample_depth(c.depth_map, c.true_uv)), abs=1e-3)
    off = {m: np.linalg.norm(uv - c.true_uv) / TEXEL for m, uv in c.landings.items()}
    assert off["pom"] < 1.0
    assert off["steep"] < 3.0
    assert off["parallax"] > 20 and off["offset_limited"] > 10


def test_sample_depth_is_bilinear_at_texel_centres():
    depth = np.arange(16, dtype=np.uint8).reshape(4, 4) * 16
    # texel (row 0, col 1) is v = 1 - 0.5/4, u = 1.5/4; halfway to col 2 averages them
    assert cs.sample_depth(depth, (1.5 / 4, 1 - 0.5 / 4)) == pytest.approx(depth[0, 1] / 255)
    assert cs.sample_depth(depth, (2 / 4, 1 - 0.5 / 4)) == pytest.approx(
        (depth[0, 1] + depth[0, 2]) / 2 / 255)


def test_a_pixel_off_the_quad_is_refused():
    with pytest.raises(ValueError, match="not on the quad"):
        cs.cross_section(pixel=(2, 2))
