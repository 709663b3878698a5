"""The lab's world: blocks built separately join into the surface of one big grid."""
import numpy as np
import pytest

from tplib import marching_cubes as mc
from tplib.marching_cubes import world

pytestmark = pytest.mark.gl


def soup_area(v):
    p = v["position"].astype(np.float64).reshape(-1, 3, 3)
    return 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1).sum()


def test_blocks_together_equal_one_grid_over_the_whole_world():
    blocks, cells, size = (2, 3, 2), 8, (1.1, 1.0, 1.3)
    origin = np.array((-1.07, -1.52, -1.31))
    w = world.build_world(world.COMPOSITE, blocks=blocks, block_cells=cells, block_size=size,
                          origin=origin, progress=False)
    hi = origin + np.array(size) * blocks
    whole = mc.gen_vertices(world.COMPOSITE, bounds=(origin, hi), cells=np.multiply(blocks, cells).tolist())
    assert w.triangles_per_block.shape == blocks
    assert w.triangles_per_block.sum() == len(whole) // 3 == len(w.vertices) // 3
    assert (w.triangles_per_block > 0).sum() >= 6
    assert soup_area(w.vertices) == pytest.approx(soup_area(whole), rel=1e-5)
    mesh = w.mesh
    assert mesh.n_cells == len(whole) // 3 and "occlusion" in mesh.point_data
    picture = w.picture(size=(64, 48))
    assert picture.shape == (48, 64, 4) and np.ptp(picture[..., :3]) > 50


def test_world_refuses_bad_blocks_and_numpy_density():
    with pytest.raises(ValueError, match="blocks must be three positive ints"):
        world.build_world(blocks=(3, 0, 8), progress=False)
    with pytest.raises(TypeError, match="GLSL"):
        world.build_world(np.zeros((33, 33, 33)), progress=False)


def test_world_refuses_a_bad_origin_or_block_size():
    with pytest.raises(ValueError, match="origin must be three finite numbers"):
        world.build_world(origin=(0, 0), progress=False)
    with pytest.raises(ValueError, match="block_size must be three"):
        world.build_world(block_size=(1, 1, float("nan")), progress=False)
    with pytest.raises(ValueError, match="blocks must be three positive ints"):
        world.build_world(blocks=(3, 3, 2.5), progress=False)
