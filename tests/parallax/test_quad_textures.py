"""The procedural tiles and user images."""
import numpy as np
import pytest
from PIL import Image

from tplib.parallax import Surface, decode_normals, normal_map, tiles


def test_same_seed_same_bytes_other_seed_other_colours():
    a, b, c = tiles(128, seed=3), tiles(128, seed=3), tiles(128, seed=4)
    for name in ("colour", "normal", "depth"):
        assert np.array_equal(getattr(a, name), getattr(b, name))
    assert np.array_equal(a.depth, c.depth)          # the relief does not depend on the seed
    assert not np.array_equal(a.colour, c.colour)    # the colours do


def test_each_tile_has_its_own_colour():
    s = tiles(256, count=4, seed=0)
    centres = s.colour[32::64, 32::64].reshape(-1, 3)  # the middle of each of the 16 tiles
    assert len({tuple(c) for c in centres}) == 16


def test_normal_map_agrees_with_the_depth_map():
    s = tiles(256, bump=8.0)
    n = decode_normals(s.normal)
    z = 8.0 * (1 - s.depth / 255.0)
    # slope along u (columns) and along v (up the picture) by central differences
    dz_du = (np.roll(z, -1, 1) - np.roll(z, 1, 1)) / 2
    dz_dv = -(np.roll(z, -1, 0) - np.roll(z, 1, 0)) / 2
    np.testing.assert_allclose(-n[..., 0] / n[..., 2], dz_du, atol=0.03)
    np.testing.assert_allclose(-n[..., 1] / n[..., 2], dz_dv, atol=0.03)
    flat = s.depth == 0
    flat &= np.roll(flat, 1, 0) & np.roll(flat, -1, 0) & np.roll(flat, 1, 1) & np.roll(flat, -1, 1)
    assert flat.mean() > 0.5
    assert (s.normal[flat] == (128, 128, 255)).all()  # flat faces encode exactly


def test_tile_faces_are_high_grout_is_deep():
    s = tiles(128, count=2)
    assert s.depth[32, 32] == 0 and s.depth[0, 32] == 255  # face centre, grout at the border


@pytest.mark.parametrize("size", [16, pytest.param(1024, marks=pytest.mark.full)])  # 1024: ~8 s
def test_sizes(size):
    s = tiles(size, pattern="bricks")
    assert s.colour.shape == (size, size, 3) and s.depth.shape == (size, size)


@pytest.mark.parametrize("kwargs, match", [
    ({"size": 2048}, "16 to 1024"), ({"size": 0}, "16 to 1024"),
    ({"pattern": "hexagons"}, "tiles"), ({"count": 0}, "count"),
    ({"bump": 0.0}, "bump must be a number from 0.01 to 1000"),
    ({"bump": float("nan")}, "bump must be"), ({"bump": "steep"}, "bump must be"),
    ({"seed": -1}, "seed must be a non-negative integer"), ({"seed": 1.5}, "seed must be"),
])
def test_bad_arguments(kwargs, match):
    with pytest.raises(ValueError, match=match):
        tiles(**kwargs)


def test_user_files(tmp_path):
    s = tiles(64)
    Image.fromarray(s.colour).save(tmp_path / "c.png")
    Image.fromarray(s.depth).save(tmp_path / "d.png")
    Image.fromarray(s.colour).save(tmp_path / "c.jpg", quality=95)
    mine = Surface.from_files(tmp_path / "c.png", tmp_path / "d.png")
    assert np.array_equal(mine.colour, s.colour)
    assert np.array_equal(mine.normal, normal_map(s.depth))
    assert Surface.from_files(tmp_path / "c.jpg", tmp_path / "d.png").colour.shape == (64, 64, 3)


def test_user_file_with_wrong_mode(tmp_path):
    s = tiles(64)
    Image.fromarray(s.colour).save(tmp_path / "c.png")
    with pytest.raises(ValueError, match=r"mode 'RGB'; expected 'L'.*convert\('L'\)"):
        Surface.from_files(tmp_path / "c.png", tmp_path / "c.png")


def test_maps_of_different_shapes():
    a, b = tiles(64), tiles(32)
    with pytest.raises(ValueError, match="same height and width"):
        Surface(a.colour, a.normal, b.depth)
    with pytest.raises(ValueError, match=r"shape \(H, W, 3\)"):
        Surface(a.colour[..., :2].copy(), a.normal, a.depth)


def test_surface_keeps_its_own_read_only_copy():
    s = tiles(32)
    colour = s.colour.copy()
    mine = Surface(colour, s.normal, s.depth)
    digest = mine.digest
    colour[:] = 0                                 # changing the caller's array afterwards...
    assert np.array_equal(mine.colour, s.colour)  # ...does not change the surface
    assert mine.digest == digest == Surface(s.colour, s.normal, s.depth).digest
    with pytest.raises(ValueError):
        mine.colour[0, 0] = 1


def test_user_height_map_with_white_high(tmp_path):
    s = tiles(64)
    Image.fromarray(s.colour).save(tmp_path / "c.png")
    Image.fromarray(255 - s.depth).save(tmp_path / "h.png")
    mine = Surface.from_files(tmp_path / "c.png", tmp_path / "h.png", white_is_high=True)
    assert np.array_equal(mine.depth, s.depth) and np.array_equal(mine.normal, s.normal)


def test_user_depth_map_with_a_bad_bump():
    s = tiles(32)
    with pytest.raises(ValueError, match="bump must be a number from 0.01 to 1000"):
        Surface.from_files(s.colour, s.depth, bump=-8.0)
    with pytest.raises(ValueError, match="bump must be"):
        normal_map(s.depth, bump=float("inf"))
