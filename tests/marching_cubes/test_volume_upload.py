"""A numpy volume reaches the GPU unchanged: ``upload_volume`` (one y-slab at a time) gives the
texture the one-copy transpose gave, texel for texel, and the same mesh."""
import numpy as np
import pytest

import tplib.gl as gl
from tplib.marching_cubes import compute_path as compute
from tplib.marching_cubes.passes.build_density import texture_to_volume, upload_volume
from tplib.marching_cubes.options import SurfaceOptions
from tplib.marching_cubes.grid import make_grid

pytestmark = pytest.mark.gl

BOUNDS = ((-1.3, -1.0, -0.9), (1.2, 1.1, 0.8))
CELLS = (23, 17, 12)  # three different sizes: a swapped axis cannot go unnoticed


def _ellipsoid():
    grid = make_grid(BOUNDS, CELLS, texture_limit=gl.limits().max_3d_texture_size)
    x, y, z = np.meshgrid(*grid.axes(), indexing="ij")
    return grid, (1.0 - np.sqrt((x / 1.1) ** 2 + (y / 0.9) ** 2 + (z / 0.7) ** 2)).astype(np.float32)


def _both(ctx, volume, grid):
    """(read-back, mesh) from the slab upload and from the one-copy transpose of before."""
    old = ctx.texture3d(grid.corners, 1, volume.transpose(2, 1, 0).tobytes(), dtype="f4")
    new = upload_volume(ctx, volume)
    options = SurfaceOptions()
    try:
        return [(texture_to_volume(t), gl.read_texture(t, "f4"), compute.mesh_gl(ctx, t, grid, options))
                for t in (new, old)]
    finally:
        old.release()
        new.release()


def test_the_slab_upload_is_the_volume_texel_for_texel_and_gives_the_same_mesh():
    grid, volume = _ellipsoid()
    assert volume.shape == tuple(n + 1 for n in CELLS)
    (new_volume, new_texels, (new_v, new_t)), (_, old_texels, (old_v, old_t)) = gl.call(
        _both, volume, grid)
    assert np.array_equal(new_volume, volume)  # read back, indexed [i, j, k] again
    assert new_texels.tobytes() == old_texels.tobytes()
    assert len(new_t) > 100
    assert new_v.tobytes() == old_v.tobytes() and np.array_equal(new_t, old_t)
    # and the texel at (i, j, k) is volume[i, j, k] (the texture is x fastest)
    i, j, k = 5, 11, 3
    assert new_texels[k, j, i] == volume[i, j, k]
