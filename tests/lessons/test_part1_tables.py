"""The values notebooks 00, 01, 02 and 10 hold their predictions against, and the tables they
print (tplib.lessons.start_here, tplib.lessons.part1.tables and .further), each against numpy or against what
the pictures must show."""
import re

from dataclasses import replace

import numpy as np
import pytest

import tplib.parallax as p1
from tplib.lessons import start_here as start
from tplib.lessons.part1 import measurements as pxm
from tplib.parallax.quad import tangent_frame, triangles
from tplib.lessons.part1.tables import VIEW_02, cast_shadow_seen, deep_texels_shift, flat_colour_count, glsl_function, offset_growth, offset_table, parts_that_move, symmetry_report, tangent_near_a_line, turned_varyings, varying_lines, varying_pictures, when_turned, where_the_relief_shows
from tplib.lessons.part1.further import discarded_table, least_accurate_mode, mode_error_picture, mode_errors, most_accurate_mode, steep_against_pom

pytestmark = pytest.mark.gl


@pytest.mark.parametrize("where, side", [((2, 32), "top"), ((62, 32), "bottom"),
                                         ((32, 2), "left"), ((32, 62), "right")])
def test_highlight_side_of_a_numpy_picture(where, side):
    image = np.zeros((65, 65, 4), np.uint8)
    image[where[0], where[1], :3] = 255
    assert start.highlight_side(image) == side


def test_00s_light_from_the_top_puts_the_highlight_on_top():
    assert start.highlight_side(start.first_picture(90, 64)) == "top"
    assert start.highlight_side(start.first_picture(225, 64)) != "top"
    assert "renderer" in start.setup_report()


def test_the_relief_shows_on_the_bevels_and_nothing_is_cast():
    assert where_the_relief_shows(256) == "bevels"
    assert pxm.normal_map_effect(256).bevels_changed > 0.99
    assert cast_shadow_seen() == "no"


def test_t_grows_without_bound_as_the_uvs_come_to_a_line():
    assert tangent_near_a_line() == "grow"
    # numpy: the determinant of the UV deltas goes to 0 with the distance to the line
    positions, uvs = triangles()
    moved = uvs[0].copy()
    moved[2] = (1e-3, -0.5)
    d1, d2 = moved[1] - moved[0], moved[2] - moved[0]
    assert abs(d1[0] * d2[1] - d2[0] * d1[1]) < 2e-3
    assert np.linalg.norm(tangent_frame(positions[0], moved).tangent) > 500


def test_three_varyings_are_one_flat_colour_on_the_flat_quad():
    assert flat_colour_count() == 3
    flat = []
    for name, picture in zip(p1.SHOW, varying_pictures(96)):
        drawn = picture[..., 3] > 0
        flat.append(name) if np.ptp(picture[..., :3][drawn], axis=0).max() <= 4 else None
    assert flat == ["tangent", "bitangent", "normal"]


@pytest.mark.parametrize("name, expected", [("text_coords", "stays"), ("tangent_frag_pos", "stays"),
                                            ("frag_pos", "changes"), ("tangent_light_dir", "changes")])
def test_what_turns_with_the_model_matrix(name, expected):
    assert when_turned(name) == expected


def test_parallax_moves_the_deep_texels_only_and_more_at_a_grazing_view():
    assert parts_that_move(height_scale=0.08) == "grout and bevels"
    assert parts_that_move(height_scale=0.0) == "nothing"
    assert offset_growth(pitches=(30.0, 70.0)) == "grows"
    assert offset_growth(pitches=(70.0, 30.0)) == "shrinks"


@pytest.mark.parametrize("view", [{}, {"camera_yaw": -60.0}, {"camera_pitch": -40.0}])
def test_parallax_moves_the_grout_towards_the_eye_on_the_screen(view):
    """What the deep texels show moves towards the camera's side of the quad (the eye's
    position, from the camera, against the move measured in the two pictures), whichever
    side the camera looks from; up the screen in 02's view, down it from below."""
    m = deep_texels_shift(0.08, {**VIEW_02, "view": replace(VIEW_02["view"], **view)})
    assert m["pixels"] > 3 and m["cosine"] > 0.95, m
    assert m["up"] == (0.0 if view.get("camera_pitch", 0) < 0 else 1.0), m


def test_the_offset_table_is_tan_theta_times_height_scale():
    rows = offset_table(scales=(0.1,), angles=(0, 60)).splitlines()
    assert rows[1].split()[1:] == ["0.0", f"{np.tan(np.radians(60)) * 0.1 * 512:.1f}"]


def test_glsl_function_finds_each_function_whole_and_names_a_missing_one():
    text = glsl_function("vec2 steep_parallax_mapping")
    assert text.splitlines()[1].startswith("vec2 steep_parallax_mapping(")
    assert text.splitlines()[-1] == "}" and "return mix(uv, before, w);" in text
    assert "shaders/common/phong.glsl" in glsl_function("vec3 phong")
    with pytest.raises(ValueError, match="defines 'vec2 nowhere'"):
        glsl_function("vec2 nowhere")


def test_the_varying_lines_and_the_symmetry_report():
    lines = varying_lines()
    for line in ("vf_frag_pos = vec3(model", "vf_text_coords = text_coords",
                 "vf_tangent_frag_pos = TBN * vf_frag_pos"):
        assert line in lines
    report = symmetry_report()
    assert report.count("True") == 3 and "6 of 12" in report


def test_pom_lands_closest_plain_parallax_farthest_and_steep_shrinks_slowly():
    assert most_accurate_mode(size=96) == "pom"
    assert least_accurate_mode(size=96) == "parallax"
    view = dict(view=p1.QuadView(camera_pitch=70.0, camera_yaw=20.0, camera_distance=2.2),
                height_scale=0.08, size=128)
    assert np.nanmax(mode_errors("pom", **view, layers=256)) == 0
    table = steep_against_pom(view, layers=(8, 64))
    assert 1 < table.shrink < 8 and "layers" in str(table)



def test_the_rotation_sliders_picture_is_the_four_passes_under_their_names():
    """01's rotation slider redraws while dragged: its picture is the four renders laid side by
    side in numpy under a title row drawn once (matplotlib per frame took 0.5 s of 0.7)."""
    import tplib.parallax as p1
    from tplib.lessons.part1.tables import TURNED, TURNED_GAP, TURNED_SIZE, _turned_titles

    picture = turned_varyings(35.0)
    titles = _turned_titles()
    assert picture.shape == (titles.shape[0] + TURNED_SIZE, titles.shape[1], 3)
    assert (titles < 128).any()  # the names are drawn
    for k, name in enumerate(TURNED):
        im = p1.render(view=p1.QuadView(rotation=35.0, camera_pitch=30.0), show=name,
                       size=TURNED_SIZE)
        x = k * (TURNED_SIZE + TURNED_GAP)
        panel = picture[titles.shape[0]:, x:x + TURNED_SIZE]
        drawn = im[..., 3] > 0
        assert drawn.mean() > 0.3
        assert np.array_equal(panel[drawn], im[..., :3][drawn]), name
        assert (panel[~drawn] == 255).all(), name


def test_at_a_grazing_view_plain_parallax_discards_the_most_and_offset_limiting_the_least():
    """10's text under discarded_table, checked against the pictures: the share of pixels lost
    at pitch 75°, each mode against mode "normal"; and the layers walked follow mix(32, 8, z)."""
    from tplib.lessons.part1.further import GRAZING

    line = discarded_table(GRAZING, pitches=(75.0,), size=128)
    lost = {mode: float(share) for mode, share in re.findall(r"(\w+)\s+([\d.]+)%", line)}
    assert set(lost) == {"parallax", "offset_limited", "steep", "pom"}, line
    assert max(lost, key=lost.get) == "parallax" and min(lost, key=lost.get) == "offset_limited"
    layers = float(line.rsplit("layers", 1)[1])
    assert layers == pytest.approx(32 + (8 - 32) * np.cos(np.radians(75.0)), abs=0.05)


def test_the_mode_error_picture_shows_every_parallax_mode():
    from tplib.lessons.part1.further import GRAZING, PARALLAX_MODES

    picture = mode_error_picture(GRAZING, pitch=70.0, size=48)
    assert picture.dtype == np.uint8 and picture.ndim == 3 and picture.shape[1] > picture.shape[0]
    assert len(PARALLAX_MODES) == 4
