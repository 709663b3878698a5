"""Surfaces and their shading (Q9–Q12): a density → its surface → a picture, for the notebooks.

:func:`surface` runs the lab's first three passes (:func:`tplib.marching_cubes.chain.surface_gl`,
by transform feedback or the compute path), whose density pass binds the noise volumes, so a
density may call ``Noise_MQ(ws, noiseVol0)`` and friends (``shaders/common/noise.glsl`` is
placed before it).  Its vertices are cached: a widget that only changes the shading or the
camera re-runs the render alone (:func:`tplib.marching_cubes.render`, the lab's pass 4, which
draws the report's shading of Q12), a change of density re-runs every pass.  :func:`picture`
is the two in one call.
"""
from __future__ import annotations

from collections import OrderedDict

import numpy as np

from tplib import gl
from tplib.marching_cubes.passes.build_density import build_density
from tplib.marching_cubes.densities import noise as _noise
from tplib.marching_cubes.densities import terms
from tplib.marching_cubes.passes.render import render
from tplib.marching_cubes.chain import surface_arguments, surface_gl

CACHE_SIZE = 16
_surfaces: OrderedDict = OrderedDict()


def library() -> str:
    """The GLSL placed before every density here: the term weights and noise octaves read from
    uniforms (``uniform=True`` of :func:`tplib.marching_cubes.densities.terms.compose` and
    :func:`tplib.marching_cubes.densities.noise.octaves_glsl`); the noise functions come with any
    density that calls them (:func:`tplib.marching_cubes.grid.make_density`)."""
    return "\n".join([terms.WEIGHT_UNIFORM, _noise.OCTAVE_UNIFORM, ""])


def clear_cache() -> None:
    """Forget the cached surfaces (the next :func:`surface` call runs the passes again)."""
    _surfaces.clear()


def surface(density, *, bounds, cells, seed: int = 1, interpolation: str = "linear",
            normals: str = "gradient", gradient_step: float = 1.0, occlusion_rays: int = 0,
            occlusion_steps: int = 16, uniforms: dict | None = None,
            method: str = "auto") -> np.ndarray:
    """The triangles where ``density`` is 0, by the GPU passes, with the noise volumes bound.

    Parameters
    ----------
    density : str or ndarray
        GLSL in ``ws`` (an expression, or statements ending with ``return ...;``, e.g. the body
        :func:`tplib.marching_cubes.densities.terms.compose` makes), or corner samples.
    bounds, cells, interpolation, normals, gradient_step, occlusion_rays, occlusion_steps
        As in :func:`tplib.marching_cubes.extract`.
    seed : int
        Which noise volumes ``noiseVol0..3`` hold (:func:`tplib.marching_cubes.densities.noise.bind`).
    uniforms : dict, optional
        Uniform values of the density shader, e.g. ``terms.weight_uniforms(weights)``.
    method : {"auto", "transform_feedback", "compute"}
        As in :func:`tplib.marching_cubes.extract` (the same triangles).

    Returns
    -------
    ndarray of :data:`tplib.marching_cubes.VERTEX`
        Three vertices per triangle (the same inputs give the cached array back: do not
        modify it).
    """
    grid, spec, options, method = surface_arguments(density, bounds, cells, library(), interpolation,
                                            normals, gradient_step, occlusion_rays,
                                            occlusion_steps, None, method, seed, uniforms)
    key = (spec.glsl, None if spec.volume is None else spec.volume.tobytes(), grid, options,
           spec.seed, spec.uniforms, method,
           gl.shaders.block_generation())  # a passed answer now fills the exercise blocks
    if key in _surfaces:
        _surfaces.move_to_end(key)
        return _surfaces[key]
    vertices = gl.call(_surface_gl, spec, grid, options, method)
    vertices.setflags(write=False)
    _surfaces[key] = vertices
    while len(_surfaces) > CACHE_SIZE:
        _surfaces.popitem(last=False)
    return vertices


def volume(density, *, bounds, cells, seed: int = 1, uniforms: dict | None = None) -> np.ndarray:
    """Pass 1 alone, with this module's :func:`library`: the density at every corner, numpy.

    ``seed`` and ``uniforms`` as in :func:`surface`.

    Returns
    -------
    ndarray, shape (nx+1, ny+1, nz+1), float32
        ``volume[i, j, k]`` at ``lo + (i, j, k) * spacing`` (see :mod:`tplib.marching_cubes.grid`).
    """
    return build_density(density, bounds=bounds, cells=cells, library=library(), seed=seed,
                         uniforms=uniforms)


def _surface_gl(ctx, spec, grid, options, method):
    with gl.Scope() as scope:
        return surface_gl(ctx, scope, spec, grid, options, method=method, output="vertices").vertices


def picture(density, *, bounds, cells, seed: int = 1, interpolation: str = "linear",
            normals: str = "gradient", gradient_step: float = 1.0, occlusion_rays: int = 0,
            uniforms: dict | None = None, method: str = "auto",
            **style) -> np.ndarray:
    """:func:`surface` then :func:`tplib.marching_cubes.render` (``style`` holds render's
    keywords: ``texturing``, ``up``, the camera, ...)."""
    vertices = surface(density, bounds=bounds, cells=cells, seed=seed,
                       interpolation=interpolation, normals=normals,
                       gradient_step=gradient_step, occlusion_rays=occlusion_rays,
                       uniforms=uniforms, method=method)
    return render(vertices, **style)
