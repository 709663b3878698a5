"""The browser's messages (tplib.display.messages, static/messages.json): one table that both
sides read, and each view's boundary, driven without a browser: a malformed message (not an
object, an unknown type, a missing, extra or mistyped field, NaN, out of range, a control value
out of its slider's range) is ignored and logged once per type, never raised in the handler,
and the view still works after it."""
from __future__ import annotations

import logging
import re
from pathlib import Path

import numpy as np
import pytest

from tplib.display import image_view as widgets
from tplib.display import messages, orbit
from view_rest import wait_until_at_rest

STATIC = Path(messages.__file__).parent / "static"
NAN, INF = float("nan"), float("inf")

# one of each way a message can be malformed, for each message the browser sends
MALFORMED = [
    None, [1, 2], "shown", 3, {}, {"type": None}, {"type": 3}, {"type": ["shown"]},
    {"type": "nonsense"}, {"type": "ping", "id": "a"},  # a kernel's message, from the browser
    {"type": "shown"}, {"type": "shown", "frame": "7"}, {"type": "shown", "frame": NAN},
    {"type": "shown", "frame": -1}, {"type": "shown", "frame": 1.5}, {"type": "shown", "frame": True},
    {"type": "shown", "frame": 10 ** 400}, {"type": "shown", "frame": 1, "extra": 0},
    {"type": "pong"}, {"type": "pong", "id": ["unhashable"]}, {"type": "pong", "id": "x" * 65},
    {"type": "orbit", "dx": NAN, "dy": 0, "wheel": 0}, {"type": "orbit", "dx": INF, "dy": 0, "wheel": 0},
    {"type": "orbit", "dx": "1", "dy": 0, "wheel": 0}, {"type": "orbit", "dx": 1e9, "dy": 0, "wheel": 0},
    {"type": "orbit", "dx": 1, "dy": 1}, {"type": "orbit", "dx": 1, "dy": None, "wheel": 0},
    {"type": "values", "values": [0.5]}, {"type": "values", "values": {"x": "abc"}},
    {"type": "values", "values": {"x": None}}, {"type": "values", "values": {"x": NAN}},
    {"type": "values", "values": {"x": [1.0]}}, {"type": "values", "values": {"x": -INF}},
    {"type": "values"}, {"type": "values", "values": {str(i): 1 for i in range(65)}},
    {"type": "rest", "values": "x=1"}, {"type": "rest", "values": {"x": {"nested": 1}}},
    {"type": "need", "keys": "abc"}, {"type": "need", "keys": [1]}, {"type": "need", "keys": None},
    {"type": "preview", "ok": "yes", "id": "a"}, {"type": "preview", "ok": True, "id": 3},
    {"type": "preview", "ok": True}, {"type": "preview", "ok": 1, "id": "a"},
]


@pytest.mark.parametrize("content", MALFORMED, ids=repr)
def test_each_malformed_message_is_named(content):
    assert messages.problem(content) is not None


def test_well_formed_messages_pass():
    for content in ({"type": "shown", "frame": 0}, {"type": "pong", "id": "ab12"},
                    {"type": "orbit", "dx": -3, "dy": 2.5, "wheel": 0},
                    {"type": "values", "values": {"x": 0.5, "self_shadow": True}},
                    {"type": "rest", "values": {}}, {"type": "need", "keys": ["a", "b"]},
                    {"type": "preview", "ok": False, "id": "a", "error": "no WebGL2"},
                    {"type": "preview", "ok": True, "id": "a"}):
        assert messages.problem(content) is None, content


def test_the_javascript_sends_and_handles_exactly_the_tables_messages():
    """picture.js sends each message of to_kernel (through the table: ``send(model, name)``)
    and handles each of to_browser, by the names the table gives them; no string literal
    names a message outside it."""
    js = (STATIC / "picture.js").read_text()
    sent = set(re.findall(r"\bsend\(model, \"(\w+)\"", js))
    handled = set(re.findall(r"^\s*(\w+): \(msg\b", js, re.M))  # receiver({name: (msg) => ...})
    assert sent == set(messages.TO_KERNEL), sent ^ set(messages.TO_KERNEL)
    assert handled == set(messages.TO_BROWSER), handled ^ set(messages.TO_BROWSER)
    assert js.count("model.send(") == 1, "a message sent by hand, not through send()"


def test_the_kernel_sends_only_the_tables_messages():
    channel = messages.Channel(_Widget())
    channel.send("ping", id="ab")
    with pytest.raises(ValueError, match="unknown message type"):
        channel.send("pingg", id="ab")
    with pytest.raises(ValueError, match="id must be a string"):
        channel.send("ping", id=3)
    with pytest.raises(ValueError, match="buffers"):
        channel.send("blob", key="k")
    with pytest.raises(ValueError, match="not a message the browser sends"):
        channel.on("blob", lambda key: None)


class _Widget:
    def __init__(self):
        self.sent = []

    def on_msg(self, callback):
        self.callback = callback

    def send(self, content, buffers=None):
        self.sent.append(content)


def test_a_malformed_message_is_logged_once_per_type(caplog):
    channel = messages.Channel(_Widget())
    got = []
    channel.on("shown", lambda frame: got.append(frame))
    with caplog.at_level(logging.WARNING, logger="tplib.display.messages"):
        for _ in range(3):
            assert channel.receive({"type": "shown", "frame": NAN}) is False
        assert channel.receive({"type": "orbit", "dx": "1"}) is False
        assert channel.receive({"type": "nonsense"}) is False
        assert channel.receive({"type": "shown", "frame": 4}) is True
    assert got == [4]
    assert channel.ignored == {"shown": 3, "orbit": 1, "unknown": 1}
    lines = [r.getMessage() for r in caplog.records]
    assert len(lines) == 3, lines
    assert "frame must be finite" in lines[0] and "unknown message type 'nonsense'" in lines[2]


def picture_of(x: float, y: float, z: float, size: int = 24) -> np.ndarray:
    """A picture that differs with the three values (a light panel's sliders)."""
    base = np.full((size, size, 3), 0, np.uint8)
    base[..., 0], base[..., 1], base[..., 2] = (np.uint8(int((v + 2) * 60)) for v in (x, y, z))
    return base


@pytest.fixture
def light_like_panel(monkeypatch):
    """An interact() of three light sliders (as 01's light_panel), its frames acknowledged and
    its pings answered as the browser would, requests handled as in a widget message."""
    import ipywidgets as w

    monkeypatch.setattr(widgets, "_from_widget_message", lambda: True)
    controls = {axis: w.FloatSlider(value=value, min=low, max=2.0, step=0.05)
                for axis, value, low in (("x", 0.5, -2.0), ("y", 1.0, -2.0), ("z", 0.6, 0.05))}
    box, view = widgets.interact(picture_of, controls)
    view.image_widget.observe(lambda _c: view.channel.receive(
        {"type": "shown", "frame": view.image_widget.frame}), names="value")
    view.image_widget.send = lambda content, buffers=None: view.channel.receive(
        {"type": "pong", "id": content["id"]})
    yield view
    view.close()


def test_an_image_view_ignores_malformed_messages_and_still_draws(light_like_panel):
    view = light_like_panel
    before = view.image.copy()
    for content in MALFORMED:
        assert view.channel.receive(content) is False, content
    # well-formed, but no values of this view's sliders: ignored by the view's own check
    for content in ({"type": "values", "values": {"x": 50.0}},  # beyond the slider
                    {"type": "values", "values": {"w": 1.0}},  # no such slider
                    {"type": "rest", "values": {"z": -1.0}}):  # below its min
        view.channel.receive(content)
    assert view._job is None and view._unsettled is None
    assert np.array_equal(view.image, before) and view.error.value == ""
    assert sum(view.channel.ignored.values()) == len(MALFORMED) + 3
    assert view.channel.receive({"type": "values", "values": {"x": 1.5}}) is True
    wait_until_at_rest(view)
    assert np.array_equal(view.image, picture_of(1.5, 1.0, 0.6))


@pytest.fixture(scope="module")
def cube():
    from tplib.marching_cubes import extract

    return extract("0.8 - max(abs(ws.x), max(abs(ws.y), abs(ws.z)))",
                   bounds=((-1.2,) * 3, (1.2,) * 3), cells=12)


def test_an_orbit_view_ignores_malformed_drags_and_still_turns(cube):
    view = orbit.orbit_render(cube, size=(48, 48), yaw=10, pitch=20)
    try:
        camera = dict(view.camera)
        for content in MALFORMED:
            assert view.view.channel.receive(content) is False, content
        assert view.camera == camera and view.view.error.value == ""
        assert view.view.channel.receive({"type": "orbit", "dx": 20, "dy": 0, "wheel": 0})
        assert view.camera["yaw"] == pytest.approx(10 - 20 * orbit.DEGREES_PER_PIXEL)
    finally:
        view.close()


def test_the_preview_link_ignores_malformed_answers():
    import tplib.parallax as px
    from tplib.display import preview

    view = widgets.ImageView()
    try:
        with preview.recording() as calls:
            px.render(height_scale=0.05, size=16)
        view.preview.drawn(calls, {"height_scale": 0.05})
        sent = []
        view.image_widget.send = lambda content, buffers=None: sent.append(content["key"])
        for content in MALFORMED:
            view.channel.receive(content)
        assert not view.preview.ready and sent == []
        scene = view.image_widget.scene
        assert view.channel.receive({"type": "preview", "ok": True, "id": scene["id"]})
        assert view.preview.ready
        assert view.channel.receive({"type": "need", "keys": [scene["vertices"]["key"], "?"]})
        assert sent == [scene["vertices"]["key"]]  # the blob it has, not the one it lacks
    finally:
        view.close()
