"""tplib.display.image_view' live loop: what a slider dragged in the browser gets, driven here without a
browser (the browser's side is played by hand: it acknowledges each frame shown and answers
pings; ``_from_widget_message`` is forced true, as in a widget message's handler).

The real browser runs these in test_browser.py; here the rules themselves are checked:
latest value wins (a value never drawn after a newer one, fewer renders than values), JPEG
frames while moving, and at rest the PNG of the last value, byte for byte ``to_png(render())``.
"""
from __future__ import annotations

import io
import threading
import time

import numpy as np
import pytest
from PIL import Image

from tplib.display import image_view as widgets
from view_rest import wait_until_at_rest


def picture_of(value: int, size: int = 48) -> np.ndarray:
    """A picture that differs with ``value`` (a gradient shifted by it)."""
    y, x = np.mgrid[0:size, 0:size]
    return np.stack([(x * 5 + value * 7) % 256, (y * 3 + value) % 256,
                     np.full_like(x, value % 256)], axis=-1).astype(np.uint8)


@pytest.fixture
def browser_side(monkeypatch):
    """Requests count as widget messages; a view made by ``browser_side(view)`` gets its frames
    acknowledged as they are set and its pings answered, recording every frame's format."""
    monkeypatch.setattr(widgets, "_from_widget_message", lambda: True)

    def attach(view: widgets.ImageView) -> list:
        formats = []

        def shown(change):
            formats.append(view.image_widget.format)
            view.channel.receive({"type": "shown", "frame": view.image_widget.frame})

        view.image_widget.observe(shown, names="value")
        view.image_widget.send = lambda content, buffers=None: threading.Thread(
            target=view.channel.receive, args=({"type": "pong", "id": content["id"]},)).start()
        return formats

    return attach


def test_latest_value_wins_and_the_last_picture_is_the_lossless_render(browser_side):
    view = widgets.ImageView(picture_of(0))
    formats = browser_side(view)
    rendered = []

    def render(value):
        rendered.append(value)
        time.sleep(0.02)  # a picture takes longer than the values take to come
        return picture_of(value)

    for value in range(1, 31):
        view.request(lambda value=value: render(value))
        time.sleep(0.003)
    wait_until_at_rest(view)

    assert rendered[-1] == 30
    assert rendered == sorted(rendered), f"a stale value was drawn after a newer one: {rendered}"
    assert len(rendered) < 30 / 2, f"stale values were queued, not dropped: {rendered}"
    assert formats[0] == "jpeg" and formats[-1] == "png" and formats.count("png") == 1, formats
    # the lossless picture is the draft's own render, encoded as PNG: byte for byte
    assert view.image_widget.value == widgets.to_png(picture_of(30))
    assert np.array_equal(view.image, picture_of(30))
    shown = np.asarray(Image.open(io.BytesIO(view.image_widget.value)))
    assert np.array_equal(shown, picture_of(30))


def test_a_draft_is_shown_while_moving_and_the_full_render_at_rest(browser_side):
    view = widgets.ImageView(picture_of(0))
    browser_side(view)
    frames = []
    view.image_widget.observe(lambda c: frames.append(
        (view.image_widget.format, Image.open(io.BytesIO(c["new"])).size)), names="value")
    done = []
    view.request(lambda: picture_of(5, 64), draft=lambda: picture_of(5, 16),
                 done=lambda: done.append(threading.current_thread().name))
    wait_until_at_rest(view)
    deadline = time.monotonic() + 5
    while not done and time.monotonic() < deadline:
        time.sleep(0.01)
    assert frames == [("jpeg", (16, 16)), ("png", (64, 64))]
    assert view.image_widget.value == widgets.to_png(picture_of(5, 64))
    assert len(done) == 1  # after the lossless picture, once


def test_a_failing_render_keeps_the_last_good_picture(browser_side):
    view = widgets.ImageView(picture_of(1))
    browser_side(view)
    view.request(lambda: picture_of(2))
    wait_until_at_rest(view)
    good = view.image_widget.value

    def broken():
        raise ValueError("height_scale must be from 0 to 0.2, got 9")

    view.request(broken)
    deadline = time.monotonic() + 5
    while "height_scale" not in view.error.value and time.monotonic() < deadline:
        time.sleep(0.01)
    assert "height_scale must be from 0 to 0.2" in view.error.value
    time.sleep(widgets.SETTLE_S * 2)
    assert view.image_widget.value == good and np.array_equal(view.image, picture_of(2))


def test_from_code_a_request_draws_at_once():
    view = widgets.ImageView(picture_of(1))
    done = []
    assert view.request(lambda: picture_of(3), done=lambda: done.append(1)) is True
    assert view.image_widget.value == widgets.to_png(picture_of(3)) and done == [1]
    assert view.image_widget.format == "png"


def _linked_view(browser_side):
    import ipywidgets as w

    angle = w.IntSlider(value=1, min=0, max=100)
    gain = w.FloatSlider(value=0.5, min=0.0, max=1.0)
    drawn = []

    def render(angle, gain):
        drawn.append((angle, gain))
        return picture_of(angle + int(10 * gain))

    box, view = widgets.interact(render, {"angle": angle, "gain": gain})
    drawn.clear()
    return view, angle, gain, drawn, browser_side(view)


def test_the_picture_carries_linked_values_and_the_sliders_trailing_messages_are_not_drawn(
        browser_side):
    view, angle, gain, drawn, _ = _linked_view(browser_side)
    assert view.image_widget.controls == {"angle": angle.model_id, "gain": gain.model_id}
    for v in (5, 9, 14):  # what picture.js sends while the slider is dragged
        view.channel.receive({"type": "values", "values": {"angle": v}})
    wait_until_at_rest(view)
    assert drawn[-1] == (14, 0.5) and isinstance(drawn[-1][0], int)
    assert view.image_widget.value == widgets.to_png(picture_of(14 + 5))
    renders = len(drawn)
    angle.value = 9  # the slider's own message, behind the picture's: not drawn (no step back)
    time.sleep(widgets.SETTLE_S * 2)
    assert len(drawn) == renders, drawn
    angle.value = 14  # its next one: the values drawn last, not drawn again
    wait_until_at_rest(view)
    assert drawn[-1] == (14, 0.5)
    gain.value = 0.8  # a slider the picture did not send (a key press comes first this way)
    wait_until_at_rest(view)
    assert drawn[-1] == (14, 0.8)
    renders = len(drawn)
    view.channel.receive({"type": "values", "values": {"gain": 0.8}})  # the picture's, after
    time.sleep(widgets.SETTLE_S * 2)
    assert len(drawn) == renders, drawn
    assert view.image_widget.value == widgets.to_png(picture_of(14 + 8))


def test_a_linked_slider_set_from_code_redraws_at_once(browser_side, monkeypatch):
    view, angle, gain, drawn, _ = _linked_view(browser_side)
    view.channel.receive({"type": "values", "values": {"angle": 7}})
    wait_until_at_rest(view)
    monkeypatch.setattr(widgets, "_from_widget_message", lambda: False)
    angle.value = 30
    angle.value = 7  # a value the picture sent once, now from code: drawn all the same
    assert drawn[-1] == (7, 0.5)
    assert view.image_widget.value == widgets.to_png(picture_of(7 + 5))
    assert view.image_widget.format == "png"


def test_the_same_values_twice_in_a_row_are_drawn_once(browser_side):
    view, angle, gain, drawn, _ = _linked_view(browser_side)
    view.channel.receive({"type": "values", "values": {"angle": 6}})
    view.channel.receive({"type": "values", "values": {"angle": 6}})  # two views, one page
    wait_until_at_rest(view)
    assert drawn.count((6, 0.5)) == 1, drawn
    view.channel.receive({"type": "values", "values": {"angle": 8}})
    view.channel.receive({"type": "values", "values": {"angle": 6}})  # back: drawn again
    wait_until_at_rest(view)
    assert drawn[-1] == (6, 0.5)
    assert view.image_widget.value == widgets.to_png(picture_of(6 + 5))


def live_widgets() -> int:
    from ipywidgets.widgets.widget import _instances

    return len(_instances)


def test_closing_views_returns_the_live_widget_count_to_where_it_was():
    """ImageView.close() and an interact's view.close() close every widget they made or hold
    (layouts and styles too): the kernel's live widget count comes back (before close(),
    each ImageView left about 8 widgets alive)."""
    import ipywidgets as w

    before = live_widgets()
    views = [widgets.ImageView(picture_of(i)) for i in range(20)]
    views += [widgets.interact(lambda a: picture_of(a), {"a": w.IntSlider(value=i, max=9)})[1]
              for i in range(5)]
    assert live_widgets() - before >= 20 * 5, "the views made fewer widgets than expected"
    for view in views:
        view.close()
    assert live_widgets() == before


def test_closing_an_orbit_view_closes_its_sliders_too():
    from tplib.display import orbit

    before = live_widgets()
    view = orbit.OrbitView(lambda yaw, pitch, zoom, size: picture_of(int(yaw)), size=(16, 16))
    assert live_widgets() > before
    view.close()
    assert live_widgets() == before


def test_a_value_the_browser_previews_is_drawn_exactly_once_the_hand_rests(browser_side):
    """While the browser's preview follows a control, the kernel makes no frame for its moves
    (no JPEG, no PNG even after SETTLE_S); the browser's "rest" brings the last values and
    their exact PNG follows at once."""
    view, angle, gain, drawn, formats = _linked_view(browser_side)
    view.preview.ready, view.preview.follows = True, ["angle"]
    for v in (5, 6, 7):
        view.channel.receive({"type": "values", "values": {"angle": v}})
    time.sleep(widgets.SETTLE_S * 4)
    assert drawn == [] and formats == [], (drawn, formats)
    view.channel.receive({"type": "rest", "values": {"angle": 9}})
    wait_until_at_rest(view)
    assert drawn == [(9, 0.5)] and formats == ["png"], (drawn, formats)
    assert view.image_widget.value == widgets.to_png(picture_of(9 + 5))
    angle.value = 9  # the slider's own message, trailing: drawn already
    gain.value = 0.8  # a control the preview does not follow: drawn as before
    wait_until_at_rest(view)
    assert drawn[-1] == (9, 0.8) and formats[-2:] == ["jpeg", "png"], formats


def test_a_control_drawn_at_rest_gets_no_draft_while_it_moves(browser_side):
    """interact(at_rest=...): a panel that follows another picture's slider (10's cross-section
    beside the preview) draws no JPEG while that slider moves, only the PNG once it rests, of
    the last value; its own sliders still draw live."""
    import ipywidgets as w

    angle, gain, drawn = w.IntSlider(value=0, max=40), w.FloatSlider(value=0.5), []

    def render(angle, gain):
        drawn.append((angle, gain))
        return picture_of(angle + int(10 * gain))

    _, view = widgets.interact(render, {"angle": angle, "gain": gain}, at_rest=["gain", "nothing"])
    formats = browser_side(view)
    assert view.at_rest == {"gain"}
    for g in (0.6, 0.7, 0.8):  # the followed slider dragged
        view.channel.receive({"type": "values", "values": {"gain": g}})
        time.sleep(0.01)
    wait_until_at_rest(view)
    assert formats == ["png"] and drawn[1:] == [(0, 0.8)], (formats, drawn)
    assert view.image_widget.value == widgets.to_png(picture_of(8))
    view.channel.receive({"type": "values", "values": {"angle": 3}})  # its own: live
    wait_until_at_rest(view)
    assert formats[1:] == ["jpeg", "png"], formats


@pytest.mark.parametrize("shape", [(9, 13), (9, 13, 1), (9, 13, 3), (9, 13, 4), (1, 1, 4)])
def test_the_exact_picture_png_decodes_to_the_same_pixels(shape):
    """tplib's own PNG encoder (the "up" filter, zlib's fastest level) against Pillow's
    decoder, for every shape a view takes, a picture read through a strided view too."""
    rng = np.random.default_rng(len(shape) * 10 + shape[-1])
    image = rng.integers(0, 256, shape, dtype=np.uint8)
    smooth = np.cumsum(image, axis=0, dtype=np.uint8)  # rows that look alike, as a render's
    for picture in (image, smooth, np.ascontiguousarray(smooth[::-1])[::-1]):
        back = np.asarray(Image.open(io.BytesIO(widgets.to_png(picture))))
        assert np.array_equal(back, picture.reshape(back.shape))
