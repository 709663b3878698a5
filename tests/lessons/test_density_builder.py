"""The term-by-term builder of 05_density_functions: each control changes what it should."""
import pytest
import numpy as np

from tplib.gl import programs
from tplib.marching_cubes.densities import terms
from tplib.lessons.part2.density_builder import DensityBuilder
from view_rest import wait_until_at_rest

pytestmark = pytest.mark.gl


def test_each_report_picture_is_one_preset():
    b = DensityBuilder(step="pillars", cells=24, size=(96, 96))
    assert b.weights() == {"pillars": 1.0, "horizontal_pillar": 1.0}
    seen = {}
    for step, names in terms.REPORT_STEPS.items():
        b.preset.value = step
        assert tuple(b.weights()) == names
        seen[step] = b.view.image.copy()
    steps = list(seen)
    for i, a in enumerate(steps):
        for c in steps[i + 1:]:
            assert np.abs(seen[a].astype(int) - seen[c]).mean() > 0.5, (a, c)


def test_checkbox_and_weight_slider_redraw_in_place():
    b = DensityBuilder(step="helix", cells=24, size=(96, 96))
    before = b.view.image.copy()
    b.checkboxes["helix"].value = False
    assert "helix" not in b.weights() and "cos(ws.z)" not in b.body()
    without = b.view.image.copy()
    assert np.abs(without.astype(int) - before).mean() > 0.5
    b.checkboxes["helix"].value = True  # the shader of before, from the cache
    compiled = programs.cached_count()
    b.sliders["helix"].value = 0.25  # a uniform: nothing new to compile
    assert programs.cached_count() == compiled
    assert np.abs(b.view.image.astype(int) - before).mean() > 0.5
    assert b.view.error.value == ""


def test_noise_controls_change_the_noise_term():
    b = DensityBuilder(step="noise", cells=24, size=(96, 96))
    b.octaves.value = 3
    b.quality.value = "HQ"
    body = b.body()
    assert "Noise_HQ" in body and "noiseVol2" in body and "noiseVol3" not in body
    before = b.view.image.copy()
    b.seed.value = 5
    assert np.abs(b.view.image.astype(int) - before).mean() > 0.2
    compiled, body = programs.cached_count(), b.body()
    b.frequencies[1].value = 2.0  # a uniform: the same shader, a new picture
    b.amplitudes[2].value = 0.9
    assert b.body() == body and programs.cached_count() == compiled
    assert b.view.error.value == ""


def test_the_mesh_is_shared_vertices_of_the_surface():
    b = DensityBuilder(step="pillars", cells=24, size=(96, 96))
    mesh = b.mesh()
    assert mesh.n_cells == len(b.vertices()) // 3
    assert mesh.n_points < len(b.vertices()) / 4  # welded: about 6 triangles per vertex
    b.checkboxes["pillars"].value = b.checkboxes["horizontal_pillar"].value = False
    assert b.mesh().n_cells == 0 and b.view.error.value == ""


def test_on_surface_is_called_when_the_surface_changes_only():
    b = DensityBuilder(step="pillars", cells=16, size=(64, 64))
    seen = []
    b.on_surface(lambda builder: seen.append(len(builder.vertices())))
    first = b.view.image.copy()
    b.yaw.value = 90.0          # the camera: a new picture, the same surface
    b.pitch.value = 80.0
    b.texturing.value = "weights"
    assert seen == [] and np.abs(b.view.image.astype(int) - first).mean() > 0.5
    b.preset.value = "helix"    # several controls move: one new surface, one call
    assert len(seen) == 1 and seen[0] == len(b.vertices()) > 0
    b.sliders["helix"].value = 0.5
    assert len(seen) == 2


def test_the_picture_carries_a_dragged_weight_and_draws_it(monkeypatch):
    """A weight the picture sends from the browser (ImageView.link) is drawn before the slider's
    own message comes: the last picture is the PNG of a builder whose slider was set to it."""
    import threading

    from tplib.display import image_view as widgets

    b = DensityBuilder(step="pillars", cells=24, size=(96, 96))
    view = b.view
    assert "pillars weight" in view.image_widget.controls
    monkeypatch.setattr(widgets, "_from_widget_message", lambda: True)  # as in a comm handler
    view.image_widget.observe(lambda _c: view.channel.receive({"type": "shown", "frame": view.image_widget.frame}), names="value")
    view.image_widget.send = lambda content, buffers=None: threading.Thread(
        target=view.channel.receive, args=({"type": "pong", "id": content["id"]},)).start()
    for weight in (1.3, 1.9, 2.4):  # what picture.js sends while the slider is dragged
        view.channel.receive({"type": "values", "values": {"pillars weight": weight}})
    wait_until_at_rest(view, timeout=20)
    assert b.sliders["pillars"].value == 1.0  # the kernel's slider has not moved
    expected = DensityBuilder(step="pillars", cells=24, size=(96, 96))
    expected.sliders["pillars"].value = 2.4
    assert view.image_widget.value == widgets.to_png(expected.picture())
    assert view.image_widget.value != widgets.to_png(b.picture())  # not the weight at 1.0
    assert "pillars" in b.info.value
