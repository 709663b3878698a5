"""The pictures and slider panels of notebooks 01, 02 and 10, one call each: the lesson shows
the lab's pictures, not the widget wiring that puts them on the page.

Each ``*_panel`` returns ``(box, view)`` as :func:`tplib.display.image_view.interact` does: display the
box; ``view`` is the picture (``view.close()`` closes the panel).
"""
from __future__ import annotations

from dataclasses import fields

from tplib.i18n import _
from tplib.display.image_view import interact, side_by_side
from tplib.lessons.part1.tables import VIEW_01, VIEW_02, turned_varyings
from tplib.parallax.renderer import MODES, QuadView, default_surface, render


def _html(images, captions, operators=None, *, height: int = 200):
    from IPython.display import HTML

    return HTML(side_by_side(images, captions, operators, height=height))


def _slider(value, low, high, step, description, **kw):
    import ipywidgets as w

    kind = w.IntSlider if isinstance(step, int) else w.FloatSlider
    return kind(value=value, min=low, max=high, step=step, description=description, **kw)


# --- 01 -------------------------------------------------------------------------------------

def colour_normal_result():
    """Q1's picture, as the report draws it: colour texture + normal texture = the lit quad."""
    surface = default_surface()
    return _html([surface.colour, surface.normal, render("normal", **VIEW_01)],
                 [_("colour texture"), _("normal texture"), _("result")], ["+", "="])


def light_panel():
    """The lit quad (mode ``"normal"``, camera pitch 30°) under three light sliders, the lab's
    keyboard moves of the light."""
    controls = {axis: _slider(value, low, 2.0, 0.05, _("light {axis}").format(axis=axis))
                for axis, value, low in (("x", 0.5, -2.0), ("y", 1.0, -2.0), ("z", 0.6, 0.05))}
    return interact(lambda x, y, z: render("normal",
                                           view=QuadView(light=(x, y, z), camera_pitch=30.0),
                                           size=320), controls)


def rotation_panel():
    """Q3's varyings as false colour (:func:`~tplib.lessons.part1.tables.turned_varyings`) under a
    slider that turns the quad about its normal (the model matrix)."""
    return interact(turned_varyings, {"rotation": _slider(0.0, -180.0, 180.0, 5.0,
                                                          _("rotation"))})


# --- 02 -------------------------------------------------------------------------------------

def height_and_maps():
    """The height map (depth) beside the colour and normal maps made from it."""
    surface = default_surface()
    return _html([surface.depth, surface.colour, surface.normal],
                 [_("height map (depth)"), _("colour"), _("normal map")])


def normal_against_parallax(height_scale: float = 0.08):
    """The quad with normal mapping alone and with the lab's parallax mapping, same view."""
    return _html([render("normal", **VIEW_02),
                  render("parallax", height_scale=height_scale, **VIEW_02)],
                 [_("normal mapping alone"),
                  _("parallax mapping, height_scale = {h}").format(h=height_scale)])


def _render_controls(mode: str | None = None, **values):
    """:func:`~tplib.parallax.renderer.render` at 400 pixels of the controls' ``values``: those
    named after a field of :class:`~tplib.parallax.renderer.QuadView` (``camera_pitch``...)
    make its view; ``mode``, when given, is fixed."""
    view = {k: v for k, v in values.items() if k in _VIEW_FIELDS}
    others = {k: v for k, v in values.items() if k not in _VIEW_FIELDS}
    if mode is not None:
        others["mode"] = mode
    return render(size=400, view=QuadView(**view), **others)


_VIEW_FIELDS = {field.name for field in fields(QuadView)}


def _camera_controls(pitch: float) -> dict:
    return {
        "height_scale": _slider(0.1, 0.0, 0.2, 0.001, "height_scale", readout_format=".3f"),
        "camera_pitch": _slider(pitch, -80.0, 80.0, 1.0, _("camera pitch")),
        "camera_yaw": _slider(0.0, -180.0, 180.0, 1.0, _("camera yaw")),
    }


def parallax_panel():
    """The lab's parallax mapping under ``height_scale`` (the lab's 'e'/'E' keys) and the
    camera's pitch and yaw."""
    return interact(lambda **kw: _render_controls("parallax", **kw), _camera_controls(30.0))


# --- 10 -------------------------------------------------------------------------------------

def modes_panel():
    """Every mode of :data:`~tplib.parallax.renderer.MODES` under the sliders of
    :func:`parallax_panel`, plus ``layers``, ``mode`` and ``self_shadow``."""
    import ipywidgets as w

    controls = _camera_controls(55.0)
    controls["layers"] = _slider(32, 4, 64, 1, "layers")
    controls["mode"] = w.Dropdown(options=MODES, value="parallax", description="mode")
    controls["self_shadow"] = w.Checkbox(value=False, description="self_shadow")
    return interact(_render_controls, controls)


def cross_section_panel(view=None):
    """One pixel's view ray cut along the relief (:func:`tplib.lessons.diagrams.cross_section.
    cross_section_panel`), following the sliders of ``view``, the picture of
    :func:`modes_panel` (``None``: its own sliders)."""
    from tplib.lessons.diagrams.cross_section import cross_section_panel as panel

    return panel(None if view is None else view.preview.controls)


def triangle_uv_panel(*, vertex: int = 2):
    """Q2's triangle in object space and in UV space, one vertex's UV on sliders:
    :func:`tplib.lessons.diagrams.triangle_uv.triangle_uv_panel`."""
    from tplib.lessons.diagrams.triangle_uv import triangle_uv_panel as panel

    return panel(vertex=vertex)
