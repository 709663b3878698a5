"""Naive vs triplanar stretching (tplib.lessons.diagrams.stretching): texels per pixel measured from the
render pass against the footprint of a pixel in numpy, and the grid texture."""
import math

import numpy as np
import pytest

from tplib.camera import OrbitCamera
from tplib.lessons.diagrams import stretching
from tplib.marching_cubes.textures import grid_texture

pytestmark = pytest.mark.gl


def test_texels_per_pixel_match_the_pixel_footprint():
    numbers = stretching.stretching()
    camera = stretching.CLOSE_CAMERA
    # the wall faces the camera: a pixel covers 2 d tan(fov/2) / height world units
    half_fov = math.radians(OrbitCamera.fov) / 2
    world_per_pixel = 2 * camera.distance * math.tan(half_fov) / stretching.SIZE[1]
    expected = world_per_pixel / stretching.TEXTURE_SCALE * 256
    nx, ny = numbers["naive"]
    tx, ty = numbers["triplanar"]
    assert ty == pytest.approx(expected, rel=0.25)
    assert tx == pytest.approx(expected, rel=0.25)
    assert nx == pytest.approx(expected, rel=0.25)     # along the wall: as triplanar
    assert ny < 0.4 * nx                              # down the wall: stretched
    assert numbers["wall_pixels"] > 10000


def test_ramp_texture_decodes_to_the_coordinates():
    ramp = stretching.ramp_texture(256).astype(float) / 255 / stretching.RAMP_TOP
    teeth = stretching.TEETH
    expected = (np.arange(256) * teeth % 256) / 256
    np.testing.assert_allclose(ramp[0, :, 0], expected, atol=1 / 255 / stretching.RAMP_TOP)
    np.testing.assert_allclose(ramp[:, 0, 1], expected, atol=1 / 255 / stretching.RAMP_TOP)


def test_grid_texture_is_a_periodic_grid():
    t = grid_texture(256, 8)
    assert t.shape == (256, 256, 3) and t.dtype == np.uint8
    assert np.array_equal(t[:32], t[64:96])          # period of two squares
    assert (t[0] == 30).all() and (t[:, 0] == 30).all()  # a dark line at each square's start
    with pytest.raises(ValueError, match="dividing"):
        grid_texture(256, 7)
