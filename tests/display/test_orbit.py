"""tplib.display.orbit: a drag turns the camera and moves its sliders, the sliders move the camera,
the wheel zooms; the picture is the lab's render of the sliders' values."""
from __future__ import annotations

import numpy as np
import pytest

from tplib.display import orbit
from tplib.marching_cubes import extract, render
from tplib.marching_cubes import OrbitCamera

BOUNDS = ((-1.2,) * 3, (1.2,) * 3)


@pytest.fixture(scope="module")
def box():
    # a box, not a sphere: turning it changes the picture
    return extract("0.8 - max(abs(ws.x), max(abs(ws.y), abs(ws.z)))", bounds=BOUNDS, cells=16)


def covered(image: np.ndarray) -> int:
    """Pixels that are not the background (the top-left corner's colour)."""
    return int(np.any(image[..., :3] != image[0, 0, :3], axis=-1).sum())


def test_drag_turns_the_camera_and_the_sliders_follow(box):
    view = orbit.orbit_render(box, size=(96, 96), yaw=10, pitch=20)
    before = view.view.image.copy()
    view.drag(40, -10)  # right and up, in CSS pixels
    assert view.camera["yaw"] == pytest.approx(10 - 40 * orbit.DEGREES_PER_PIXEL)
    assert view.camera["pitch"] == pytest.approx(20 - 10 * orbit.DEGREES_PER_PIXEL)
    assert (view.yaw.value, view.pitch.value) == (-10, 15)
    turned = view.view.image
    assert not np.array_equal(turned, before)
    # zoom 1 is render's own framing (the distance recomputed: a pixel may round otherwise)
    expected = render(box, size=(96, 96), camera=OrbitCamera(yaw=-10, pitch=15))
    assert np.abs(turned.astype(int) - expected.astype(int)).max() <= 1
    view.drag(1, 1)  # less than a slider step: the camera moves, the sliders show it rounded
    assert view.camera["yaw"] == pytest.approx(-10.5) and view.yaw.value in (-10, -11)
    # far drags wrap the yaw and stop the pitch at its limit
    view.drag(400, 1000)
    assert -180 <= view.camera["yaw"] <= 180 and view.pitch.value == orbit.PITCH_LIMIT


def test_the_sliders_turn_the_camera(box):
    view = orbit.orbit_render(box, size=(96, 96), yaw=10, pitch=20)
    view.drag(5, 0)
    view.yaw.value = 60  # a student's move, not an echo of the drag
    assert view.camera["yaw"] == 60
    assert np.abs(view.view.image.astype(int)
                  - render(box, size=(96, 96), camera=OrbitCamera(yaw=60, pitch=20)).astype(int)).max() <= 1


def test_a_key_right_after_a_drag_is_the_students_move(box):
    """Echoes of a drag's values are dropped, in order: once the browser has sent back the
    last one, a key press to a value the drag passed through earlier turns the camera."""
    view = orbit.orbit_render(box, size=(96, 96), yaw=10, pitch=20)
    for _ in range(4):  # 10 -> 5 -> 0 -> -5 -> -10
        view.drag(5 / orbit.DEGREES_PER_PIXEL, 0)
    assert view.yaw.value == -10
    view._on_control("yaw", 0.0)  # a stale echo, older than the last: still an echo
    view._on_control("yaw", -10.0)  # the echo of the last value the drag set
    assert view.camera["yaw"] == -10
    view.yaw.value = -5  # the arrow key: one step back, a value the drag set before
    assert view.camera["yaw"] == -5
    assert np.abs(view.view.image.astype(int)
                  - render(box, size=(96, 96), camera=OrbitCamera(yaw=-5, pitch=20)).astype(int)).max() <= 1


def test_the_wheel_zooms(box):
    view = orbit.orbit_render(box, size=(96, 96), yaw=10, pitch=20)
    area = covered(view.view.image)
    view.drag(0, 0, wheel=orbit.WHEEL_PER_DOUBLING)  # wheel down: twice as far
    assert view.camera["zoom"] == pytest.approx(0.5)
    farther = covered(view.view.image)
    assert 0.15 < farther / area < 0.4, (area, farther)  # about 1 / 2², perspective aside
    view.drag(0, 0, wheel=-2 * orbit.WHEEL_PER_DOUBLING)
    assert view.camera["zoom"] == pytest.approx(2.0) and covered(view.view.image) > area


def test_a_bad_drag_and_a_bad_style_are_refused(box):
    view = orbit.orbit_render(box, size=(32, 32))
    with pytest.raises(ValueError, match="dx must be a finite number"):
        view.drag(float("nan"), 0)
    with pytest.raises(TypeError, match="style must be a Style"):
        orbit.orbit_render(box, style={"texturing": "triplanar"})
