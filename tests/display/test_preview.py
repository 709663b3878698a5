"""The live preview (tplib.display.preview, preview.js): the lab's GLSL drawn by WebGL2 in headless
Chromium against the offscreen moderngl picture, and the kernel's side of it.

Parity: for every Part 1 mode at 02's camera and for Part 2's render of an
extracted surface at 06's camera, the preview's pixels against ``render()`` of the same
values, at three slider values each: mean |difference| ≤ 2/255 and ≥ 99 % of the pixels within
8/255.  The preview runs in a plain page here (``preview.js`` alone, the scene and blobs as the
kernel sends them); ``test_browser.py`` drives it through JupyterLab.
"""
from __future__ import annotations

import base64
from pathlib import Path

import numpy as np
import pytest

import browser_harness as bh
from view_rest import wait_until_at_rest
from tplib.display import preview
from tplib.display import messages
from tplib.display import preview_scene
from tplib.parallax import QuadView

reason = bh.skip_reason()
browser_only = pytest.mark.skipif(reason is not None, reason=reason or "")
pytestmark = [pytest.mark.gl]

PREVIEW_JS = (Path(preview.__file__).parent / "static" / "preview.js").read_text()
MEAN_LIMIT, NEAR, NEAR_SHARE = 2.0, 8, 0.99


@pytest.fixture(scope="module")
def page():
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        chromium = p.chromium.launch(executable_path=bh.CHROMIUM, args=bh.CHROMIUM_FLAGS)
        try:
            tab = chromium.new_page()
            tab.set_content("<html><body></body></html>")
            tab.add_script_tag(content=PREVIEW_JS + "\nwindow.tplibPreview = { createPreview };",
                               type="module")
            tab.wait_for_function("window.tplibPreview")
            yield tab
        finally:
            chromium.close()


def preview_picture(page, scene, blobs, swap=None) -> np.ndarray:
    """The scene drawn by preview.js in the page, read back (H, W, 4) uint8, rows top down;
    with ``swap`` (a scene of the same program, and its blobs), the vertex records and box of
    that scene swapped in first, its values drawn (a surface changed while a slider moves)."""
    swapped, packed = (None, {}) if swap is None else (swap[0], dict(swap[1]))
    packed = {key: base64.b64encode(np.ascontiguousarray(a).view(np.uint8).tobytes()).decode()
              for key, a in {**blobs, **packed}.items()}
    data = page.evaluate(
        """([scene, swapped, packed]) => {
             const blobs = new Map(Object.entries(packed).map(
               ([k, s]) => [k, Uint8Array.from(atob(s), (c) => c.charCodeAt(0))]));
             const canvas = document.createElement('canvas');
             const p = window.tplibPreview.createPreview(canvas, scene, blobs);
             if (swapped) p.swap(swapped, blobs);
             p.draw((swapped || scene).values);
             const px = p.read(); p.dispose();
             let s = ''; for (let i = 0; i < px.length; i += 0x8000)
               s += String.fromCharCode.apply(null, px.subarray(i, i + 0x8000));
             return btoa(s); }""", [scene, swapped, packed])
    width, height = scene["size"]
    return np.frombuffer(base64.b64decode(data), np.uint8).reshape(height, width, 4)


def scene_and_picture(render):
    """``render()``'s picture and the scene it drew (as a view records it)."""
    with preview.recording() as calls:
        expected = render()
    made = preview_scene.scene_of(calls, {})
    assert made is not None, f"the render recorded {len(calls)} previewed passes, expected 1"
    scene, blobs, _ = made
    return expected, scene, blobs


def assert_parity(got, expected):
    diff = np.abs(got.astype(int) - expected.astype(int))
    mean = diff.mean()
    near = (diff <= NEAR).all(axis=-1).mean()
    assert mean <= MEAN_LIMIT and near >= NEAR_SHARE, (
        f"preview vs offscreen: mean |difference| {mean:.2f}/255 (limit {MEAN_LIMIT}), "
        f"{near:.2%} of the pixels within {NEAR}/255 (at least {NEAR_SHARE:.0%})")


# 02's view: pitch 55, 400², height_scale 0.1 (its slider runs 0 to 0.2)
QUAD = dict(view=QuadView(camera_pitch=55.0, camera_yaw=0.0), size=400, layers=32)
MODES = ("flat", "normal", "parallax", "offset_limited", "steep", "pom")
QUAD_CASES = [pytest.param(mode, h, marks=() if (mode, h) == ("pom", 0.1) else pytest.mark.full)
              for mode in MODES for h in (0.03, 0.1, 0.2)]


@browser_only
@pytest.mark.parametrize("mode, height_scale", QUAD_CASES)
def test_quad_preview_matches_the_offscreen_picture(page, mode, height_scale):
    import tplib.parallax as px

    expected, scene, blobs = scene_and_picture(
        lambda: px.render(mode=mode, height_scale=height_scale, **QUAD))
    assert_parity(preview_picture(page, scene, blobs), expected)


@pytest.fixture(scope="module")
def rock():
    """06's rock, at a coarser grid (32³ cells, 8 occlusion rays: the same shading)."""
    from tplib import marching_cubes as mc
    from tplib.marching_cubes.densities import terms
    from tplib.marching_cubes import surface_cache as shading
    from tplib.lessons.part2.shape_figures import composite_body

    return shading.surface(composite_body("noise"), bounds=terms.SHAPE_BOUNDS, cells=32,
                           options=mc.SurfaceOptions(occlusion_rays=8))


SURFACE_CASES = [pytest.param(texturing, yaw, marks=() if (texturing, yaw) == ("triplanar", 35)
                              else pytest.mark.full)
                 for texturing, yaws in (("triplanar", (35, 95, -60)), ("naive", (35,)),
                                         ("weights", (35,)), ("none", (35,)))
                 for yaw in yaws]


@browser_only
@pytest.mark.parametrize("texturing, yaw", SURFACE_CASES)
def test_surface_preview_matches_the_offscreen_picture(page, rock, texturing, yaw):
    from tplib import marching_cubes as mc
    from tplib.marching_cubes import textures

    camera = mc.OrbitCamera(up="z", yaw=yaw, pitch=20)
    style = mc.Style(texturing=texturing, texture=textures.rock_texture(256), texture_scale=1.5)
    expected, scene, blobs = scene_and_picture(
        lambda: mc.render(rock, size=(384, 384), camera=camera, style=style))
    assert_parity(preview_picture(page, scene, blobs), expected)


# 05's builder as the notebook makes it (pillars, 64³ cells, 320²): the browser draws the
# surface of a weight it did not start from, its records swapped in (picture.js does so while
# a weight slider moves)
BUILDER = dict(step="pillars", cells=64, size=(320, 320))


@browser_only
@pytest.mark.parametrize("weight", [0.5, 1.6, 2.5])
def test_the_density_builder_swaps_a_new_surface_in_and_matches(page, weight):
    from tplib.lessons.part2.density_builder import DensityBuilder
    from tplib.marching_cubes.passes.render import render_arguments

    builder = DensityBuilder(**BUILDER)
    _, scene, blobs = scene_and_picture(builder.picture)
    builder.sliders["pillars"].value = weight
    expected, swapped, new_blobs = scene_and_picture(builder.picture)
    assert swapped["box"] != scene["box"]
    assert swapped["vertices"]["key"] != scene["vertices"]["key"]
    params = render_arguments(builder.vertices(), **builder._view())
    made, _ = preview_scene.surface_scene(params)  # what Link.swap sends: the same records
    assert made["vertices"] == swapped["vertices"] and made["box"] == swapped["box"]
    got = preview_picture(page, scene, blobs, swap=(swapped, new_blobs))
    assert_parity(got, expected)


@browser_only
def test_a_shader_the_browser_cannot_compile_throws(page):
    """preview.js refuses a scene whose GLSL does not compile (the view then keeps the
    kernel's pictures): the error names the shader."""
    import tplib.parallax as px

    _, scene, blobs = scene_and_picture(lambda: px.render(size=32))
    scene["sources"]["fragment"] = scene["sources"]["fragment"].replace("void main()", "void main(")
    with pytest.raises(Exception, match="preview shader"):
        preview_picture(page, scene, blobs)


# -- the kernel's side, no browser --------------------------------------------------------

def test_es300_header_and_what_es_lacks():
    source = "#version 430\n#line 10001\nnoperspective out vec3 bary;\nvoid main() {}\n"
    text = preview.es300(source)
    assert text.startswith("#version 300 es\nprecision highp float;")
    assert "#line" not in text and "noperspective" not in text and "out vec3 bary;" in text
    with pytest.raises(ValueError, match="#version"):
        preview.es300("void main() {}")


def test_the_scene_uses_the_loaders_expanded_source():
    """The preview's GLSL is the loader's as the pass compiles it (includes expanded, the
    exercise blocks filled by the teacher's key), not the files nor load_source's blanks: the
    phong() of the include and Q1's key lines are in the fragment stage, no directive is left."""
    import tplib.parallax as px
    from tplib.student import key as _key
    from tplib.gl.shaders import _compiled_source
    from tplib.parallax import renderer

    _, scene, _ = scene_and_picture(lambda: px.render(size=16))
    fragment = scene["sources"]["fragment"]
    assert "vec3 phong(" in fragment and "#include" not in fragment and "#begin" not in fragment
    assert all(line.strip() in fragment for line in _key.answer("q01").splitlines() if line.strip())
    expanded = _compiled_source(renderer.FRAGMENT).text
    body = [line for line in expanded.splitlines()[1:] if line.strip() and not line.startswith("#line")]
    assert [line for line in fragment.splitlines()[4:] if line.strip()] == body


def test_followed_controls_are_those_named_as_drawn():
    import tplib.parallax as px

    with preview.recording() as calls:
        px.render(view=px.QuadView(camera_pitch=40.0), mode="pom", height_scale=0.05, size=16)
    _, _, names = preview_scene.scene_of(calls, {"height_scale": 0.05, "camera_pitch": 40.0,
                                           "camera_yaw": 12.0, "brightness": 3.0})
    assert names == ["height_scale", "camera_pitch"]  # yaw drawn 0, not 12; no brightness
    with preview.recording() as calls:
        px.render(size=16), px.render(size=16)
    assert preview_scene.scene_of(calls, {}) is None  # two passes in one picture: no preview


def test_link_previews_only_what_the_browser_drew_and_follows():
    import tplib.parallax as px
    from tplib.display.image_view import Picture

    picture = Picture()
    channel = messages.Channel(picture)
    link = preview_scene.Link(picture, channel)
    with preview.recording() as calls:
        px.render(height_scale=0.05, size=16)
    values = link.drawn(calls, {"height_scale": 0.05, "mode": "normal"})
    assert values["height_scale"] == 0.05 and picture.scene["pass"] == "quad"
    before, after = {"height_scale": 0.05, "mode": "normal"}, {"height_scale": 0.07, "mode": "normal"}
    assert not link.previews(before, after)  # the browser has not said it drew the scene
    channel.receive({"type": "preview", "ok": True, "id": "another scene"})
    assert not link.previews(before, after)
    channel.receive({"type": "preview", "ok": True, "id": picture.scene["id"]})
    assert link.previews(before, after)
    assert not link.previews(before, {"height_scale": 0.07, "mode": "pom"})  # mode: not followed
    channel.receive({"type": "preview", "ok": False, "id": picture.scene["id"]})  # no WebGL2
    assert not link.previews(before, after)


def test_a_picture_that_is_not_the_pass_own_gets_no_scene():
    """A figure that draws the quad among other things (02's cross-section) is not the quad."""
    import tplib.parallax as px

    with preview.recording() as calls:
        quad = px.render(size=16)
    assert preview_scene.scene_of(calls, {}, quad) is not None
    assert preview_scene.scene_of(calls, {}, quad.copy()) is None


def test_a_weight_dragged_in_05_sends_surfaces_not_pictures(monkeypatch):
    """While a weight slider of the density builder moves and the browser draws its scene, the
    kernel extracts each surface and sends its vertex records (one binary message each, the
    scene's ``frame`` acknowledged as a picture is), renders no draft, and once the browser
    says the hand rests (not before) ends on the exact PNG of the last weight; the last records
    sent are that weight's surface, and the scene names the controls that make surfaces."""
    import threading
    import time

    from tplib.display import image_view as widgets
    from tplib.lessons.part2.density_builder import DensityBuilder

    from tplib.lessons.part2 import density_builder

    monkeypatch.setattr(density_builder, "SURFACE_BUDGET_S", 60.0)  # the grid kept, however busy
    builder = DensityBuilder(step="pillars", cells=24, size=(96, 96))
    view, sent, formats = builder.view, {}, []
    first = view.image_widget.scene["id"]
    view.channel.receive({"type": "preview", "ok": True, "id": first})
    assert view.preview.ready and "pillars weight" not in view.preview.follows
    surfaces = view.image_widget.scene["surfaces"]
    assert surfaces["pillars weight"] == builder.sliders["pillars"].model_id
    assert "yaw" not in surfaces and "yaw" in view.image_widget.scene["controls"]

    def browser(content, buffers=None):  # the page: keeps blobs, answers pings
        if content["type"] == "blob":
            sent[content["key"]] = bytes(buffers[0])
        elif content["type"] == "ping":
            threading.Thread(target=view.channel.receive,
                             args=({"type": "pong", "id": content["id"]},)).start()

    def drawn(change):  # a swapped surface, drawn at once
        scene = change["new"]
        view.channel.receive({"type": "preview", "ok": True, "id": scene.get("id")})
        if scene.get("frame"):
            view.channel.receive({"type": "shown", "frame": scene["frame"]})

    def shown(_change):
        formats.append(view.image_widget.format)
        view.channel.receive({"type": "shown", "frame": view.image_widget.frame})

    view.image_widget.send = browser
    view.image_widget.observe(drawn, names="scene")
    view.image_widget.observe(shown, names="value")
    monkeypatch.setattr(widgets, "_from_widget_message", lambda: True)
    for weight in (1.3, 1.9, 2.4):  # what picture.js sends while the slider is dragged
        view.channel.receive({"type": "values", "values": {"pillars weight": weight}})
        time.sleep(0.05)
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline and view._job is not None:
        time.sleep(0.02)
    time.sleep(widgets.SETTLE_S * 3)  # the hand holds still, the button still down
    assert "final" not in [t[0] for t in view.timings]  # the exact picture waits for the rest
    view.channel.receive({"type": "rest", "values": {"pillars weight": 2.4}})
    wait_until_at_rest(view, timeout=20)
    kinds = [t[0] for t in view.timings]
    assert "surface" in kinds and "draft" not in kinds and kinds[-1] == "final", kinds
    assert formats == ["png"], formats  # no JPEG: the browser drew the surfaces
    expected = DensityBuilder(step="pillars", cells=24, size=(96, 96))
    expected.sliders["pillars"].value = 2.4
    assert view.image_widget.value == widgets.to_png(expected.picture())
    last = view.image_widget.scene["vertices"]["key"]
    assert sent[last] == np.ascontiguousarray(expected.vertices()).tobytes()
    assert view.preview.ready
