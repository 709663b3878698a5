"""The density volumes the checks run on, made without any exercise block: a check judges one
answer, never the student's other answers (pass 1's layered draw needs Q6's lines, so a
check's density is drawn one z slice at a time instead)."""
from __future__ import annotations

import numpy as np

from tplib import gl
from tplib.marching_cubes.densities import noise as _noise
from tplib.marching_cubes.grid import Grid, make_density, make_grid
from tplib.marching_cubes.passes.build_density import set_density_uniforms

SLICE_SHADER = "marching_cubes/checks/density_slice.frag"


def density_volume_gl(ctx, code: str, grid: Grid, library: str = "") -> np.ndarray:
    """The GLSL density ``code`` at the corners of ``grid`` (GL thread): float32 ``[i, j, k]``.

    Raises
    ------
    tplib.gl.ShaderError
        The code does not compile (the error names the line of the student's code).
    """
    spec = make_density(code, grid, library)
    program = gl.program(ctx, vertex="common/fullscreen.vert", fragment=SLICE_SHADER,
                         snippets={"density": spec.glsl, "library": spec.library})
    gl.set_uniforms(program, {"origin": grid.lo, "spacing": grid.spacing})
    _noise.bind(ctx, program, spec.seed)
    set_density_uniforms(program, spec)
    nx, ny, nz = grid.corners
    volume = np.empty((nx, ny, nz), np.float32)
    for k in range(nz):
        gl.set_uniforms(program, {"slice": k})
        image = gl.fullscreen_pass(ctx, program, (nx, ny), dtype="f4", components=1,
                                   depth=False, flip=False)
        volume[:, :, k] = image[..., 0].T
    return volume


def density_volume(code: str, *, bounds, cells: int) -> np.ndarray:
    """:func:`density_volume_gl` on the grid of ``bounds`` and ``cells``, from any thread."""
    grid = make_grid(bounds, cells, texture_limit=gl.limits().max_3d_texture_size)
    return gl.call(density_volume_gl, code, grid)
