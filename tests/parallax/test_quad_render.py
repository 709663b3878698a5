"""render(): the lab's quad in each mode, checked against itself, the maps and stored pictures."""
import numpy as np
import pytest

from tplib.parallax import (MODES, SHOW, Surface, default_surface, normal_map, read_varying, render,
                            shifted_text_coords, texels_shown, tiles)
from tplib.parallax import QuadView
from tplib.parallax import matrices as px_matrices
from reference_images import check_reference

pytestmark = pytest.mark.gl

VIEW = dict(view=QuadView(camera_pitch=35.0, camera_yaw=20.0), size=128)


def _diff(a, b):
    return np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=-1)


def test_same_inputs_same_bytes():
    assert np.array_equal(render("pom", **VIEW), render("pom", **VIEW))


def test_height_scale_zero_is_exactly_normal_mapping():
    assert np.array_equal(render("parallax", height_scale=0.0, **VIEW), render("normal", **VIEW))


def test_difference_from_normal_mapping_grows_with_height_scale():
    normal = render("normal", **VIEW)
    means = [_diff(render("parallax", height_scale=s, **VIEW), normal).mean()
             for s in (0.0, 0.02, 0.05, 0.1)]
    assert means[0] == 0
    assert all(a < b for a, b in zip(means, means[1:])), means


def test_pom_matches_parallax_at_normal_incidence_not_at_grazing():
    # far away, the rays are nearly parallel: at pitch 0 they all meet the quad head-on
    def compare(pitch):
        kw = dict(view=QuadView(camera_pitch=pitch, camera_distance=12.0), size=256,
                  height_scale=0.08)
        a, b = render("parallax", **kw), render("pom", **kw)
        covered = (a[..., 3] > 0) | (b[..., 3] > 0)
        return _diff(a, b)[covered]

    head_on, grazing = compare(0.0), compare(70.0)
    assert head_on.mean() < 0.5 and (head_on > 16).mean() < 0.002
    assert grazing.mean() > 4.0 and (grazing > 16).mean() > 0.02


def test_normal_map_changes_only_where_it_is_not_flat():
    kw = dict(view=QuadView(light=(0.3, 0.8, 0.5)), size=256)
    flat, mapped = render("flat", **kw), render("normal", **kw)
    rows, cols = texels_shown(**kw)
    covered = rows >= 0
    rows, cols = rows[covered], cols[covered]
    surface = default_surface()
    bumpy = (surface.normal != (128, 128, 255)).any(axis=-1)
    # texels whose filtered footprint touches a non-flat texel (512² texels on ~210² pixels:
    # trilinear filtering between mipmap levels 1 and 2 reads a few texels away), and texels
    # well inside the non-flat region
    def grow(mask, texels):
        for _ in range(texels):  # one texel, 8-connected
            mask = mask | np.roll(mask, 1, 0) | np.roll(mask, -1, 0)
            mask = mask | np.roll(mask, 1, 1) | np.roll(mask, -1, 1)
        return mask

    near, inside = grow(bumpy, 8), ~grow(~bumpy, 2)
    changed = (flat != mapped).any(axis=-1)[covered]
    assert changed.any()
    assert not changed[~near[rows, cols]].any(), "shading changed where the normal map is flat"
    assert changed[inside[rows, cols]].mean() > 0.9


def test_varyings_and_the_model_matrix():
    # the quad turned by 90° about its normal: seen head-on, its picture turns by 90°
    def both(name):
        return read_varying(name, size=64), read_varying(name, view=QuadView(rotation=90.0),
                                                         size=64)

    # texture coordinates and the tangent-space position belong to the surface: they turn with it
    for name in ("text_coords", "tangent_frag_pos"):
        a, b = both(name)
        np.testing.assert_allclose(np.rot90(a), b, atol=1e-5, equal_nan=True)
    # the world position (through the model matrix) belongs to the pixel: it stays
    a, b = both("frag_pos")
    np.testing.assert_allclose(a, b, atol=1e-5, equal_nan=True)
    # the tangent, x before the rotation, is y after it
    t = read_varying("tangent", view=QuadView(rotation=90.0), size=32)
    np.testing.assert_allclose(t[16, 16], [0, 1, 0], atol=1e-6)


@pytest.mark.parametrize("show", SHOW)
def test_show_paints_false_colour(show):
    image = render(view=QuadView(rotation=30.0), show=show, size=32)
    raw = read_varying(show, view=QuadView(rotation=30.0), size=32)
    expected = raw if show == "text_coords" else 0.5 * raw + 0.5
    inside = ~np.isnan(raw[..., 0])
    np.testing.assert_allclose(image[..., :3][inside] / 255.0, np.clip(expected[inside], 0, 1),
                               atol=1 / 255 + 1e-6)


@pytest.mark.parametrize("mode", MODES)
def test_reference_pictures(mode):
    check_reference(f"parallax_{mode}", render(mode, height_scale=0.08, **VIEW))


def test_reference_self_shadow():
    check_reference("parallax_pom_self_shadow",
                    render("pom", height_scale=0.08, self_shadow=True, **VIEW))


def test_self_shadow_darkens_only():
    a = render("pom", height_scale=0.08, **VIEW).astype(int)
    b = render("pom", height_scale=0.08, self_shadow=True, **VIEW).astype(int)
    assert (b[..., :3] <= a[..., :3] + 1).all() and (b[..., :3] < a[..., :3] - 8).any()


def test_parallax_modes_discard_outside_the_texture():
    kw = dict(view=QuadView(camera_pitch=60.0), size=128, height_scale=0.2)
    assert (render("parallax", **kw)[..., 3] > 0).sum() < (render("normal", **kw)[..., 3] > 0).sum()


def test_own_surface():
    mine = tiles(64, count=2, seed=5)
    assert not np.array_equal(render(surface=mine, size=32), render(size=32))


@pytest.mark.parametrize("kwargs, match", [
    ({"mode": "bump"}, r"mode must be one of 'flat', 'normal', 'parallax'"),
    ({"size": 0}, "size must be from 8 to 4096"), ({"size": -5}, "size must be from 8 to 4096"),
    ({"size": (64, 0)}, "size must be from 8 to 4096"),
    ({"light": (0.0, float("nan"), 1.0)}, "light must be 3 finite numbers"),
    ({"light": (1.0, 2.0)}, "light must be 3 finite numbers"),
    ({"height_scale": -0.1}, "height_scale must be from 0"),
    ({"camera_pitch": 90}, "camera_pitch must be from -85"),
    ({"show": "colour"}, "show must be one of"),
    ({"self_shadow": "no"}, "self_shadow must be True or False"),
    ({"layers": 2}, "layers must be an integer from 4 to 256"),
    ({"surface": np.zeros((8, 8, 3), np.uint8)}, "Surface"),
])
def test_bad_input(kwargs, match):
    fields = {"light", "camera_pitch"}
    with pytest.raises(ValueError, match=match):
        if set(kwargs) <= fields:
            QuadView(**kwargs)
        else:
            render(**kwargs)


def test_a_view_that_is_not_a_quad_view_is_refused():
    with pytest.raises(TypeError, match="view must be a QuadView"):
        render(view={"camera_pitch": 30.0})


@pytest.mark.parametrize("view", [dict(camera_pitch=30.0, camera_yaw=20.0, rotation=15.0),
                                  dict(camera_pitch=-40.0, camera_yaw=-35.0, camera_distance=4.0)])
def test_matrices_place_the_quad_where_it_is_drawn(view):
    # the corners projected in numpy with matrices() bound the pixels render() covers
    from matplotlib.path import Path

    from tplib.parallax.quad import CORNERS

    width, height = 96, 64
    m = px_matrices(aspect=width / height, **view)
    clip = (m["projection"] @ m["view"] @ m["model"] @ np.c_[CORNERS, np.ones(4)].T).T
    ndc = clip[:, :2] / clip[:, 3:]
    corners = np.c_[(ndc[:, 0] + 1) / 2 * width, (1 - ndc[:, 1]) / 2 * height]  # rows go down
    y, x = np.mgrid[0:height, 0:width] + 0.5
    inside = Path(corners).contains_points(np.c_[x.ravel(), y.ravel()]).reshape(height, width)
    drawn = render("flat", size=(width, height), view=QuadView(**view))[..., 3] > 0
    assert inside.sum() > 0.1 * inside.size
    assert (inside != drawn).sum() <= 8  # a pixel centre exactly on an edge may go either way


def test_matrices_refuse_a_view_straight_down_the_up_vector():
    with pytest.raises(ValueError, match="camera_pitch must be from -85"):
        px_matrices(camera_pitch=90.0)
    with pytest.raises(ValueError, match="aspect must be a positive number"):
        px_matrices(aspect=0.0)


def test_texels_shown_head_on():
    # seen head-on the 64-texel texture spans the quad: left to right is column 0 to 63, top to
    # bottom row 0 to 63 (row 0 is v = 1), and outside the quad there is no texel
    mine = tiles(64, count=2)
    rows, cols = texels_shown(size=128, surface=mine)
    drawn = render("flat", size=128, surface=mine)[..., 3] > 0
    assert np.array_equal(rows >= 0, drawn) and np.array_equal(cols >= 0, drawn)
    r, c = np.nonzero(drawn)
    assert rows[r.min(), c.min()] == 0 and cols[r.min(), c.min()] == 0
    assert rows[r.max(), c.max()] == 63 and cols[r.max(), c.max()] == 63
    assert (np.diff(rows[r.min():r.max() + 1, 64]) >= 0).all()  # down the picture: rows grow
    assert (np.diff(cols[64, c.min():c.max() + 1]) >= 0).all()  # across: columns grow


def test_shifted_coordinates_without_offset_are_the_varying():
    kw = dict(view=QuadView(camera_pitch=40.0, camera_yaw=15.0), size=64)
    uv = read_varying("text_coords", **kw)[..., :2]
    np.testing.assert_array_equal(shifted_text_coords("normal", **kw), uv)
    np.testing.assert_array_equal(shifted_text_coords("parallax", height_scale=0.0, **kw), uv)


@pytest.mark.parametrize("pitch", [0.0, 60.0])
def test_shifted_coordinates_on_a_relief_of_constant_depth(pitch):
    # at one depth everywhere the lab's formula is exact: parallax and POM both give, to float
    # precision, uv - viewDir.xy / viewDir.z * depth * height_scale computed here in numpy from
    # the read-back varyings; steep stops at a layer boundary (up to one layer off); offset
    # limiting does not divide by viewDir.z
    depth = np.full((64, 64), 128, np.uint8)
    flat = Surface(tiles(64).colour, normal_map(depth), depth)
    kw = dict(view=QuadView(camera_pitch=pitch, camera_yaw=25.0), size=96, surface=flat,
              height_scale=0.1)
    uv = read_varying("text_coords", **kw)[..., :2]
    view = read_varying("tangent_view_dir", **kw)
    expected = uv - view[..., :2] / view[..., 2:] * (128 / 255 * 0.1)

    def error(mode):
        got = shifted_text_coords(mode, **kw)
        kept = ~np.isnan(got[..., 0])
        assert kept.mean() > 0.3
        return np.abs(got - expected)[kept].max()

    assert error("parallax") < 1e-6 and error("pom") < 1e-6
    one_layer = np.nanmax(np.hypot(*(view[..., :2] / view[..., 2:]).T)) * 0.1 / 8  # 8: fewest
    assert 1e-4 < error("steep") <= one_layer
    assert error("offset_limited") > 1e-3


def test_shifted_coordinates_refuse_show():
    with pytest.raises(ValueError, match="leave show out"):
        shifted_text_coords("pom", show="tangent")
