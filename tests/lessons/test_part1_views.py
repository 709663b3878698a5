"""The one-call pictures and slider panels of notebooks 01, 02 and 10 (tplib/parallax/
lesson_views.py): each panel's picture is tplib's own render of the values its sliders show,
its sliders are the ones the page names, and moving one redraws with the new value."""
from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("moderngl")
pytest.importorskip("ipywidgets")

import tplib.parallax as p1  # noqa: E402
from tplib.lessons.part1.views import cross_section_panel, light_panel, modes_panel, parallax_panel, rotation_panel
from tplib.lessons.part1.tables import shader_frame_report, turned_varyings
from tplib.lessons.part1.measurements import shader_frame_difference


def _values(view):
    return {name: control.value for name, control in view.preview.controls.items()}


def test_the_light_panel_draws_the_lit_quad_of_its_three_sliders():
    box, view = light_panel()
    try:
        controls = view.preview.controls
        assert [c.description for c in controls.values()] == ["light x", "light y", "light z"]
        v = _values(view)
        expected = p1.render("normal",
                             view=p1.QuadView(light=(v["x"], v["y"], v["z"]), camera_pitch=30.0),
                             size=320)
        assert np.array_equal(view.image, expected)
        assert controls["z"].min > 0  # the light stays above the quad
    finally:
        view.close()


def test_the_light_panel_ignores_malformed_browser_messages_and_still_follows_its_sliders():
    """What a broken page might send the light panel's picture: each is ignored (no
    ValueError or TypeError in the handler), the picture stays, and a good value draws."""
    box, view = light_panel()
    try:
        before = view.image.copy()
        for values in ({"x": "abc"}, {"x": None}, {"x": float("nan")}, {"x": [1.0]},
                       {"x": 10 ** 400}, {"z": -1.0}, {"x": 99.0}, "x=1", [0.5]):
            for kind in ("values", "rest"):
                view.channel.receive({"type": kind, "values": values})
        for content in ({"type": "shown", "frame": "one"}, {"type": "pong", "id": [1]},
                        {"type": "values"}, {"type": 7}, None):
            assert view.channel.receive(content) is False
        assert np.array_equal(view.image, before) and view.error.value == ""
        assert sum(view.channel.ignored.values()) == 18 + 5
        view.channel.receive({"type": "values", "values": {"x": 1.5}})  # from code: drawn now
        v = {**_values(view), "x": 1.5}
        expected = p1.render("normal",
                             view=p1.QuadView(light=(v["x"], v["y"], v["z"]), camera_pitch=30.0),
                             size=320)
        assert np.array_equal(view.image, expected)
    finally:
        view.close()


def _camera_apart(values: dict) -> dict:
    """The sliders' values as render's keywords: the camera's two in a QuadView."""
    view = p1.QuadView(camera_pitch=values["camera_pitch"], camera_yaw=values["camera_yaw"])
    others = {k: v for k, v in values.items() if k not in ("camera_pitch", "camera_yaw")}
    return dict(others, view=view)


@pytest.mark.parametrize("panel, render", [
    (parallax_panel, lambda v: p1.render("parallax", size=400, **_camera_apart(v))),
    (modes_panel, lambda v: p1.render(size=400, **_camera_apart(v))),
    (rotation_panel, lambda v: turned_varyings(**v)),
])
def test_a_panels_first_picture_is_the_render_of_its_sliders_values(panel, render):
    box, view = panel()
    try:
        assert np.array_equal(view.image, render(_values(view)))
    finally:
        view.close()


def test_02s_sliders_are_the_labs_keys_and_the_camera():
    box, view = parallax_panel()
    try:
        controls = view.preview.controls
        assert {c.description for c in controls.values()} == {
            "height_scale", "camera pitch", "camera yaw"}
        assert (controls["height_scale"].min, controls["height_scale"].max) == (0.0, 0.2)
    finally:
        view.close()


def test_10s_panel_offers_every_mode_and_the_cross_section_follows_its_sliders():
    box, view = modes_panel()
    try:
        controls = view.preview.controls
        assert tuple(controls["mode"].options) == tuple(p1.MODES)
        assert set(controls) == {"height_scale", "camera_pitch", "camera_yaw", "layers", "mode",
                                 "self_shadow"}
        # following the view, the cross-section adds only its pixel sliders; alone, it makes
        # its own height_scale, pitch and layers
        assert _descriptions(cross_section_panel(view)) == ["pixel x", "pixel y"]
        assert "height_scale" in _descriptions(cross_section_panel())
    finally:
        view.close()


def _descriptions(widget):
    return [w.description for w in _descendants(widget) if getattr(w, "description", "")]


def _descendants(widget):
    yield widget
    for child in getattr(widget, "children", ()):
        yield from _descendants(child)


def test_the_shader_frame_report_quotes_the_measured_differences():
    text = shader_frame_report(rotations=(0.0, 30.0))
    lines = text.splitlines()
    assert len(lines) == 2
    for line, rotation in zip(lines, (0.0, 30.0)):
        quoted = float(line.rsplit(":", 1)[1])
        assert quoted == pytest.approx(shader_frame_difference(rotation), abs=1e-9)
        assert quoted < 1e-5  # the shader's frame is the formula's, normalised and turned
