"""Pass 1 of the lab, ``build_density``: the density at every corner of the grid, written into a
3D float texture by a fragment shader (``shaders/marching_cubes/build_density.frag``) over a
layered framebuffer, in one instanced draw or a loop of draws (Q6).

:func:`build_density` takes and returns numpy (it validates, then runs on the GL thread through
:func:`tplib.gl.call`); :func:`density_texture_gl` is the same pass on GL objects, run on the GL
thread, for chaining without read-backs (:mod:`tplib.marching_cubes.chain`).

References
----------
.. [1] R. Geiss, "Generating Complex Procedural Terrains Using the GPU", GPU Gems 3, ch. 1,
   Addison-Wesley, 2007.
"""
from __future__ import annotations

import moderngl
import numpy as np

from tplib import gl
from tplib.marching_cubes.densities import noise as _noise
from tplib.marching_cubes.grid import (GLSL_NON_FINITE_FIX, Density, Grid, make_density, make_grid,
                   non_finite_error)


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
        Which noise volumes are bound as ``noiseVol0..3`` (:mod:`tplib.marching_cubes.densities.noise`).
    uniforms : dict, optional
        Uniform values of the density shader, e.g. ``terms.weight_uniforms(weights)``.

    Returns
    -------
    ndarray, shape (nx+1, ny+1, nz+1), float32
        ``volume[i, j, k]`` is the density at corner (i, j, k), read back from the 3D texture.
        NaN and infinite samples of a GLSL density come back as they are, to be counted and
        found; the passes that make a surface from them refuse them (``ValueError`` naming
        how many and where), as every pass refuses a numpy volume that holds them.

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
    volume = density_texture_gl(ctx, spec, grid, instanced=instanced, finite=False)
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
                       exercise: dict | None = None, finite: bool = True):
    """Pass 1 on the GL thread: a Texture3D of size ``grid.corners`` (caller releases).

    The pass binds the noise volumes of ``spec.seed`` and sets ``spec.uniforms`` itself;
    ``exercise`` as for :func:`density_program`.  With ``finite`` (what every pass that makes
    a surface needs), a GLSL density with NaN or infinite samples is refused
    (:func:`check_finite_gl`), as a numpy volume with them is; without it, the samples come
    as they are (:func:`build_density`, which measures them)."""
    if spec.volume is not None:
        return upload_volume(ctx, spec.volume)
    program = density_program(ctx, spec, exercise)
    # unused (optimised away) by a constant density
    gl.set_uniforms(program, {"origin": grid.lo, "spacing": grid.spacing})
    _noise.bind(ctx, program, spec.seed)
    set_density_uniforms(program, spec)
    texture = gl.layered_pass(ctx, program, grid.corners, instanced=instanced)
    if finite and exercise is None:  # an exercise's pass: its check judges it, never raises
        try:
            check_finite_gl(ctx, texture, grid)
        except ValueError:
            texture.release()
            raise
    return texture


_COUNTER = gl.ContextCache("non-finite sample counter")
_RESET = np.array([0, 0xFFFFFFFF], np.uint32).tobytes()  # (count, first flat index)


def non_finite_counter(ctx):
    """The two uints (bad samples, flat index of the first) that ``checks/finite.comp`` and
    the compute path's signs pass fill, reset to (0, none)."""
    buffer = _COUNTER.get_or_make(ctx, "counter", lambda: ctx.buffer(reserve=8))
    buffer.write(_RESET)
    return buffer


def raise_if_non_finite(counter, grid: Grid) -> None:
    """Read the counter back: the ValueError of :func:`~tplib.marching_cubes.grid.non_finite_error`
    if a sample was NaN or infinite (one 8-byte read)."""
    gl.rawgl.finish()  # the wait for the pass that counted, GIL released
    count, first = np.frombuffer(counter.read(), np.uint32).tolist()
    if count:
        nx, ny, _ = grid.corners
        corner = (first % nx, first // nx % ny, first // (nx * ny))
        raise non_finite_error("your density", count, corner, grid, GLSL_NON_FINITE_FIX)


def check_finite_gl(ctx, texture, grid: Grid) -> None:
    """Count pass 1's NaN or infinite samples on the GPU (one invocation per row of samples,
    ``checks/finite.comp``) and refuse them (ValueError naming how many and the first's world
    position), as numpy volumes are refused: one rule for both kinds of density.  Without
    compute shaders (:attr:`tplib.gl.Limits.compute_shaders`) the samples are read back and
    counted with numpy."""
    if not gl.limits().compute_shaders:
        volume = texture_to_volume(texture)
        bad = ~np.isfinite(volume)
        if bad.any():
            first = np.argwhere(bad.transpose(2, 1, 0))[0][::-1]  # x fastest, as the GPU's
            raise non_finite_error("your density", int(bad.sum()), tuple(int(i) for i in first),
                                   grid, GLSL_NON_FINITE_FIX)
        return
    program = gl.compute(ctx, "marching_cubes/checks/finite.comp")
    counter = non_finite_counter(ctx)
    counter.bind_to_storage_buffer(0)
    texture.bind_to_image(0, read=True, write=False)
    program["corners"].value = grid.corners
    rows = grid.corners[1] * grid.corners[2]
    groups = -(-rows // 64)
    gl.rawgl.dispatch(program, min(groups, 65535), -(-groups // 65535), 1)
    ctx.memory_barrier()
    raise_if_non_finite(counter, grid)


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
    """Set ``spec.uniforms`` (the weights of the terms, ...) on a program that compiled its code.

    Raises
    ------
    ValueError
        A value with fewer numbers than its uniform holds (``5.0`` for a ``vec3``), or a
        count that is not whole vectors.
    """
    for name, value in spec.uniforms:
        if name in program:
            # an array the shader indexes only up to k is trimmed to k + 1 by the compiler
            member = program[name]
            data = np.asarray(value, np.float32).ravel()
            needed = member.array_length * member.dimension
            if data.size < needed or data.size % member.dimension:
                what = (f"{member.dimension} numbers" if member.array_length == 1 else
                        f"{member.array_length} × {member.dimension} numbers")
                raise ValueError(f"uniform {name!r} holds {what}, got {data.size} ({value!r})")
            member.write(data[:needed].tobytes())

