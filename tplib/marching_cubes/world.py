"""The lab's world: 3 × 3 × 8 blocks of 32³ cells, each built by the four passes at its own
offset, block by block with a progress bar, then drawn together as one mesh."""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from tplib import gl
from tplib.i18n import _
from tplib.validate import is_integer
from tplib.marching_cubes.densities.shapes import COMPOSITE
from tplib.camera import OrbitCamera
from tplib.marching_cubes.chain import SurfaceRequest, resolve_method, surface_gl
from tplib.marching_cubes.grid import make_density, make_grid, vector3
from tplib.marching_cubes.options import SurfaceOptions, surface_options
from tplib.marching_cubes.passes.gen_vertices import VERTEX
from tplib.marching_cubes.passes.render import Style, render

BLOCKS = (3, 3, 8)
BLOCK_CELLS = 32
BLOCK_SIZE = (2.2, 2.2, 2.0)
WORLD_ORIGIN = (-3.27, -3.27, -8.0)  # no corner on the pillars' axes, where 1/length is infinite
CAMERA = OrbitCamera(yaw=35.0, pitch=15.0, distance=30.0, up="z")
"""Where :meth:`World.picture` looks from: the pillars run along z, so the world stands upright."""


@dataclass
class World:
    """The blocks' triangles together.

    Attributes
    ----------
    vertices : ndarray of VERTEX
        All triangles, block after block.
    triangles_per_block : ndarray, shape ``blocks``
    seconds : float
        Wall time to build every block (GPU passes and read-back, no picture).
    """

    vertices: np.ndarray
    triangles_per_block: np.ndarray
    seconds: float

    @property
    def mesh(self):
        """The world as one pyvista mesh (a triangle soup with Normals and occlusion)."""
        from tplib.marching_cubes.mesh import to_mesh  # pyvista, loaded when asked for
        return to_mesh(None, None, self.vertices, welded=False)

    def picture(self, *, size=(512, 512), camera: OrbitCamera = CAMERA,
                style: Style | None = None) -> np.ndarray:
        """The world drawn by :func:`tplib.marching_cubes.render` (same keywords; the camera
        by default :data:`CAMERA`)."""
        return render(self.vertices, size=size, camera=camera, style=style)


MAX_WORLD_BLOCKS = 4096
"""Most blocks one world may have (the lab's has 72)."""
MAX_WORLD_CELLS = 512 ** 3
"""Most cells all the blocks of a world may have together (the lab's has 2 359 296)."""


def _check_world_size(blocks, block_cells) -> None:
    """Refuse, before any block is made, a world whose work has no bound in practice."""
    if not (is_integer(block_cells) and block_cells >= 1):
        raise ValueError(_("block_cells must be a positive int, got {got!r}").format(got=block_cells))
    count = blocks[0] * blocks[1] * blocks[2]
    cells = count * int(block_cells) ** 3
    if count > MAX_WORLD_BLOCKS or cells > MAX_WORLD_CELLS:
        raise ValueError(_(
            "blocks={blocks} with block_cells={n} is {count:,} blocks and {cells:,} cells; a "
            "world has at most {max_blocks:,} blocks and {max_cells:,} cells in all (the lab's: "
            "3 × 3 × 8 blocks of 32³ cells, 2,359,296 cells): use fewer blocks or smaller "
            "ones").format(blocks=blocks, n=block_cells, count=count, cells=cells,
                           max_blocks=MAX_WORLD_BLOCKS, max_cells=MAX_WORLD_CELLS))


def build_world(density: str = COMPOSITE, *, blocks=BLOCKS, block_cells: int = BLOCK_CELLS,
                block_size=BLOCK_SIZE, origin=WORLD_ORIGIN, progress: bool = True,
                options: SurfaceOptions | None = None) -> World:
    """Build the lab's world block by block.

    Parameters
    ----------
    density : str
        GLSL density in ``ws`` (default: the lab's composite shape).
    blocks : (bx, by, bz)
        Number of blocks along x, y, z (the lab: 3, 3, 8).
    block_cells : int
        Cells along each side of a block (the lab: 32).
    block_size : 3 floats
        World size of one block.
    origin : 3 floats
        World position of the lowest corner of block (0, 0, 0).
    progress : bool
        Show a progress bar (tqdm; a widget bar in a notebook).
    options : SurfaceOptions, optional
        As in :func:`tplib.marching_cubes.extract`; ``method`` "auto" picks the path by a
        block's cells (:func:`tplib.marching_cubes.auto_method`).

    Returns
    -------
    World
    """
    if not isinstance(density, str):
        raise TypeError("the world's density must be GLSL code (a str): each block samples it "
                        "at its own offset")
    if not (np.ndim(blocks) == 1 and len(blocks) == 3
            and all(is_integer(b) and b >= 1 for b in blocks)):
        raise ValueError(f"blocks must be three positive ints, got {blocks!r}")
    blocks = tuple(int(b) for b in blocks)
    _check_world_size(blocks, block_cells)
    size = np.array(vector3("block_size", block_size))
    if not (size > 0).all():
        raise ValueError(f"block_size must be three positive numbers, got {block_size!r}")
    origin = np.array(vector3("origin", origin))
    options = surface_options(options)
    indices = list(np.ndindex(*blocks))
    limit = gl.limits().max_3d_texture_size
    grids = [make_grid((origin + size * b, origin + size * (np.array(b) + 1)), block_cells,
                       texture_limit=limit) for b in indices]
    method = resolve_method(options.method, grids[0])
    spec = make_density(density, grids[0], options.library, seed=options.seed,
                        uniforms=options.uniform_values)
    from tqdm.auto import tqdm

    bar = tqdm(total=len(indices), desc="blocks", unit="block", disable=not progress)
    parts, counts = [], np.zeros(blocks, np.int64)
    start = time.perf_counter()
    for b, grid in zip(indices, grids):
        v = gl.call(_block_gl, SurfaceRequest(grid, spec, options, method))
        parts.append(v)
        counts[b] = len(v) // 3
        bar.update(1)
    seconds = time.perf_counter() - start
    bar.close()
    return World(np.concatenate(parts) if parts else np.zeros(0, VERTEX), counts, seconds)


def _block_gl(ctx, request):
    with gl.Scope() as scope:
        return surface_gl(ctx, scope, request, output="vertices", skip_empty=True).vertices
