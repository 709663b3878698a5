"""Pass 1 of the lab, ``build_density``: the density at every corner of the grid, written into a
3D float texture by a fragment shader (``shaders/marching_cubes/build_density.frag``) over a
layered framebuffer, in one instanced draw or a loop of draws (Q6).

:func:`build_density` takes and returns numpy (it validates, then runs on the GL thread through
:func:`tplib.gl.call`); :func:`density_texture_gl` is the same pass on GL objects, run on the GL
thread, for chaining without read-backs (:mod:`tplib.marching_cubes.surface`).

References
----------
.. [1] R. Geiss, "Generating Complex Procedural Terrains Using the GPU", GPU Gems 3, ch. 1,
   Addison-Wesley, 2007.
"""
from __future__ import annotations

import moderngl
import numpy as np

from .. import gl
from .densities import noise as _noise
from .grid import Density, Grid, make_density, make_grid


def build_density(density, *, bounds, cells, instanced: bool = True, library: str = "",
                  seed: int = 1, uniforms: dict | None = None) -> np.ndarray:
    """Pass 1: the density at every corner of the grid, evaluated by a fragment shader.

    Parameters
    ----------
    density : str or ndarray
        GLSL in ``ws`` (vec3, world position): an expression such as ``"1.0 - length(ws)"``
        or statements ending with ``return ...;``.  Or a numpy array of corner samples,
        shape ``(nx+1, ny+1, nz+1)`` (float64 and integers are converted to float32), uploaded
        as is.  Surface at 0, solid where the density is positive.
    bounds : ((xmin, ymin, zmin), (xmax, ymax, zmax))
    cells : int or (nx, ny, nz)
        Corner ``(i, j, k)`` is sampled at ``xmin + i * (xmax - xmin) / nx`` (same for y, z).
    instanced : bool
        One ``glDrawArraysInstanced`` call for all slices (True) or one draw per slice (Q6).
    library : str
        GLSL functions placed before the density function (helpers the density calls).
        Code calling the noise lookups (``Noise_MQ(ws, noiseVol0)``, ...) gets
        ``shaders/common/noise.glsl`` as well.
    seed : int
        Which noise volumes are bound as ``noiseVol0..3`` (:mod:`tplib.marching_cubes.noise`).
    uniforms : dict, optional
        Uniform values of the density shader, e.g. ``terms.weight_uniforms(weights)``.

    Returns
    -------
    ndarray, shape (nx+1, ny+1, nz+1), float32
        ``volume[i, j, k]`` is the density at corner (i, j, k), read back from the 3D texture.

    Raises
    ------
    ShaderError
        The GLSL does not compile (the error names the line of your code).
    ValueError, TypeError
        Bad bounds, cells or volume.
    """
    grid = make_grid(bounds, cells, texture_limit=gl.limits().max_3d_texture_size)
    spec = make_density(density, grid, library, seed=seed, uniforms=uniforms)
    return gl.call(_build_density_readback, spec, grid, bool(instanced))


def _build_density_readback(ctx, spec, grid, instanced):
    volume = density_texture_gl(ctx, spec, grid, instanced=instanced)
    try:
        return texture_to_volume(volume)
    finally:
        volume.release()


def texture_to_volume(texture) -> np.ndarray:
    """A density texture as numpy indexed [i, j, k] (GL thread)."""
    return np.ascontiguousarray(gl.read_texture(texture, "f4").transpose(2, 1, 0))


def density_program(ctx, spec: Density, exercise: dict | None = None):
    """The program of pass 1; ``exercise`` is a student's code for the ``#begin snippet``
    blocks of its shaders (``{"slice_layer": ...}``, Q6)."""
    return gl.program(ctx, vertex="common/slice.vert", geometry="common/slice.geom",
                      fragment="marching_cubes/build_density.frag",
                      snippets={"density": spec.glsl, "library": spec.library, **(exercise or {})})


def density_texture_gl(ctx, spec: Density, grid: Grid, *, instanced: bool = True,
                       exercise: dict | None = None):
    """Pass 1 on the GL thread: a Texture3D of size ``grid.corners`` (caller releases).

    The pass binds the noise volumes of ``spec.seed`` and sets ``spec.uniforms`` itself;
    ``exercise`` as for :func:`density_program`."""
    if spec.volume is not None:
        return upload_volume(ctx, spec.volume)
    program = density_program(ctx, spec, exercise)
    # unused (optimised away) by a constant density
    gl.set_uniforms(program, {"origin": grid.lo, "spacing": grid.spacing})
    _noise.bind(ctx, program, spec.seed)
    set_density_uniforms(program, spec)
    return gl.layered_pass(ctx, program, grid.corners, instanced=instanced)


def upload_volume(ctx, volume: np.ndarray):
    """A numpy volume ``[i, j, k]`` (C order, float32) as a density texture (GL thread; the
    caller releases it): texel (i, j, k) holds ``volume[i, j, k]``.

    A 3D texture stores x fastest, numpy's C order k fastest, so the samples are transposed
    on the way.  Done one y-slab at a time (``volume[:, j, :].T``, a 2D transpose whose rows
    stay in cache, written with ``texture.write(viewport=...)``) rather than as one
    ``volume.transpose(2, 1, 0).tobytes()``: at 257³ that copy of 67 MB, strided through the
    whole array, cost more than the upload itself (``benchmarks``: ``upload`` rows).
    """
    nx, ny, nz = volume.shape
    texture = ctx.texture3d((nx, ny, nz), 1, dtype="f4")
    try:
        for j in range(ny):
            texture.write(np.ascontiguousarray(volume[:, j, :].T), viewport=(0, j, 0, nx, 1, nz))
    except BaseException:
        texture.release()
        raise
    texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
    return texture


def set_density_uniforms(program, spec: Density) -> None:
    """Set ``spec.uniforms`` (the weights of the terms, ...) on a program that compiled its code."""
    for name, value in spec.uniforms:
        if name in program:
            # an array the shader indexes only up to k is trimmed to k + 1 by the compiler
            member = program[name]
            data = np.asarray(value, np.float32).ravel()[:member.array_length * member.dimension]
            member.write(data.tobytes())

