"""The one camera module (tplib.camera), checked against what each matrix must do."""
import math

import numpy as np
import pytest

from tplib import camera


def test_look_at_puts_the_eye_at_the_origin_and_the_target_ahead():
    eye, target = np.array([1.0, 2.0, 3.0]), np.array([-0.5, 0.2, 0.1])
    view = camera.look_at(eye, target)
    assert np.allclose(view @ [*eye, 1], [0, 0, 0, 1])
    ahead = view @ [*target, 1]
    assert np.allclose(ahead[:2], 0) and ahead[2] == pytest.approx(-np.linalg.norm(target - eye))
    assert np.allclose(view[:3, :3] @ view[:3, :3].T, np.eye(3))   # a rotation


def test_perspective_maps_near_and_far_to_the_depth_range():
    proj = camera.perspective(45.0, 1.5, 0.1, 100.0)
    for z, ndc in ((-0.1, -1.0), (-100.0, 1.0)):
        clip = proj @ [0, 0, z, 1]
        assert clip[2] / clip[3] == pytest.approx(ndc)
    top = proj @ [0, 0.1 * math.tan(math.radians(22.5)), -0.1, 1]
    assert top[1] / top[3] == pytest.approx(1.0)


def test_orbit_eye_and_rotations():
    eye = camera.orbit_eye(90.0, 0.0, 2.0, target=np.array([1.0, 0.0, 0.0]))
    assert np.allclose(eye, [3.0, 0.0, 0.0])
    assert np.allclose(camera.orbit_eye(0.0, 90.0, 2.0), [0.0, 2.0, 0.0])
    assert np.allclose(camera.rotation_z(90.0) @ [1, 0, 0, 1], [0, 1, 0, 1])
    axis = np.array([1.0, 2.0, 3.0]) / math.sqrt(14.0)
    r = camera.axis_rotation(axis, 1.1)
    assert np.allclose(r @ r.T, np.eye(3)) and np.allclose(r @ axis, axis)
    assert np.linalg.det(r) == pytest.approx(1.0)


def test_orbit_camera_frames_the_box_and_shows_z_up():
    mvp, eye = camera.OrbitCamera(yaw=0.0, pitch=0.0, up="z").matrices((-1, -1, -1), (1, 1, 1), 1.0)
    top, bottom = mvp @ [0, 0, 1, 1], mvp @ [0, 0, -1, 1]
    assert top[1] / top[3] > 0 > bottom[1] / bottom[3]       # world +z drawn upward
    for corner in np.array(np.meshgrid(*[[-1, 1]] * 3)).reshape(3, -1).T:
        clip = mvp @ [*corner, 1]
        assert np.all(np.abs(clip[:3] / clip[3]) <= 1)        # the whole box in the picture
