"""Notebooks 00-02's measurement helpers against numpy and symmetry: tplib.lessons.part1.measurements
(01), tplib.lessons.start_here.highlight_angle / check_highlight (00), answers.listing's excerpt and the
cross-section panel driven by the notebook's own sliders (02)."""
import numpy as np
import pytest

import tplib.parallax as px
from tplib.student import answers
from tplib.camera import rotation_z
from tplib.lessons.part1 import measurements as pxm
from tplib.lessons.start_here import check_highlight, highlight_angle

pytestmark = pytest.mark.gl


def test_every_bevel_pixel_changes_and_the_bevel_share_is_the_maps():
    effect = pxm.normal_map_effect(size=512)
    assert effect.bevels_changed > 0.995  # a handful of bevel texels shade like a flat one
    # head-on enough that the pixels sample the map about evenly: the share of pixels showing
    # a bevel is the share of bevel texels in the map (numpy), within a few per cent
    in_map = (px.default_surface().normal != pxm.FLAT_TEXEL).any(axis=-1).mean()
    assert abs(effect.showing_bevel - in_map) < 0.05
    # filtering: at 256² more flat texels change than at 1024²
    small, large = pxm.normal_map_effect(size=256), pxm.normal_map_effect(size=1024)
    assert small.changed_showing_bevel < large.changed_showing_bevel
    assert small.texels_per_pixel == pytest.approx(4 * large.texels_per_pixel, rel=0.01)


def test_bevels_facing_the_light_are_brighter_and_mirror_each_other():
    mean = pxm.brightness_by_facing(light_x=(-1.5, 1.5))
    left, right = mean[-1.5], mean[1.5]
    assert right["right-facing"] > right["left-facing"] + 50
    assert left["left-facing"] > left["right-facing"] + 50
    # the tiles are mirror-symmetric: the light mirrored swaps the two groups
    assert right["right-facing"] == pytest.approx(left["left-facing"], abs=3)
    assert right["flat"] == pytest.approx(left["flat"], abs=3)


def test_the_shader_frame_is_the_numpy_formula_turned():
    assert pxm.shader_frame_difference(0.0) < 1e-5
    assert pxm.shader_frame_difference(30.0) < 1e-5


def test_varyings_at_a_texel_follow_the_model_matrix():
    u, v = 0.75, 0.5
    values = pxm.varyings_at_texel(rotations=(0.0, 90.0), u=u, v=v)
    for tc in values["text_coords"]:
        assert np.allclose(tc[:2], (u, v), atol=0.02)
    p_object = np.array([2 * u - 1, 2 * v - 1, 0.0])
    assert np.allclose(values["frag_pos"][0], p_object, atol=0.04)
    assert np.allclose(values["frag_pos"][1], rotation_z(90.0)[:3, :3] @ p_object, atol=0.04)


def test_highlight_angle_on_a_numpy_picture():
    image = np.zeros((65, 65, 4), np.uint8)
    image[60, 4, :3] = 255  # below and left of the centre (32, 32)
    assert highlight_angle(image) == pytest.approx(np.degrees(np.arctan2(-28, -28)) % 360)


def test_the_start_exercise_waits_passes_and_fails():
    assert check_highlight(...).verdict == "WAITING"
    assert check_highlight(225).verdict == "PASS"
    assert check_highlight(45).verdict == "FAIL"


@pytest.mark.parametrize("angle", [0, 45, 200, 250])
def test_00s_fail_does_not_name_the_angle_it_wants(angle):
    # "the highlight is at 199°, 26° away from the bottom-left (225°…)" gave the answer after
    # any first try
    message = check_highlight(angle).message
    assert "225" not in message and "away" not in message, message
    assert check_highlight("225").verdict == "FAIL"


def test_listing_excerpt_is_part_of_the_listing_without_the_answer():
    whole = answers.listing("q04").splitlines()
    part = answers.listing("q04", "vec2 parallax_mapping", "return text_coords;").splitlines()
    assert part[0] == whole[0] and part[1].endswith("vec2 parallax_mapping(vec2 text_coords, "
                                                    "vec3 viewDir) {")
    assert part[-1].endswith("return text_coords;") and set(part) <= set(whole)
    assert "your code: parallax_offset" in "\n".join(part)
    assert "viewDir.z * (height" not in "\n".join(part)
    with pytest.raises(ValueError, match="no line"):
        answers.listing("q04", "no such line")


def test_cross_section_follows_the_notebooks_sliders():
    import ipywidgets as w

    from tplib.lessons.diagrams.cross_section import cross_section_panel

    controls = {"height_scale": w.FloatSlider(value=0.1, min=0, max=0.2, step=0.005),
                "camera_pitch": w.FloatSlider(value=55.0, min=-80, max=80),
                "camera_yaw": w.FloatSlider(value=0.0, min=-180, max=180),
                "layers": w.IntSlider(value=32, min=4, max=64)}
    panel = cross_section_panel(controls)
    view = panel.children[1].children[0]  # the ImageView's <img>
    shown = [s.description for s in panel.children[0].children]
    assert shown == ["pixel x", "pixel y"]  # the notebook shows the shared sliders itself
    before = view.value
    controls["height_scale"].value = 0.15
    assert view.value != before
    with pytest.raises(ValueError, match="layers"):
        cross_section_panel({"height_scale": controls["height_scale"],
                             "camera_pitch": controls["camera_pitch"]})


@pytest.mark.gl
def test_the_quads_samplers_hold_the_units_the_host_bound():
    """01's texture units: each sampler uniform of the live program holds a unit number, the
    one the renderer binds its texture to (one unit each)."""
    from tplib.parallax.renderer import TEXTURE_UNITS

    units = pxm.quad_texture_units()
    assert units == TEXTURE_UNITS and len(set(units.values())) == 3
    text = pxm.quad_texture_units_text()
    assert "normal_tex" in text and "the normal map" in text
