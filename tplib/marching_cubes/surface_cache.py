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
from dataclasses import replace

import numpy as np

from tplib import gl
from tplib.marching_cubes.passes.build_density import build_density
from tplib.marching_cubes.densities import noise as _noise
from tplib.marching_cubes.densities import terms
from tplib.marching_cubes.passes.render import render
from tplib.marching_cubes.chain import surface_gl, surface_request
from tplib.marching_cubes.options import SurfaceOptions, surface_options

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


def surface(density, *, bounds, cells, options: SurfaceOptions | None = None) -> np.ndarray:
    """The triangles where ``density`` is 0, by the GPU passes, with the noise volumes bound.

    Parameters
    ----------
    density : str or ndarray
        GLSL in ``ws`` (an expression, or statements ending with ``return ...;``, e.g. the body
        :func:`tplib.marching_cubes.densities.terms.compose` makes), or corner samples.
    bounds, cells
        As in :func:`tplib.marching_cubes.extract`.
    options : SurfaceOptions, optional
        As in :func:`tplib.marching_cubes.extract` (the path gives the same triangles); the
        options' ``library`` comes after this module's :func:`library`, ``seed`` says which
        noise volumes ``noiseVol0..3`` hold (:func:`tplib.marching_cubes.densities.noise.bind`),
        ``uniforms`` are the density shader's, e.g. ``terms.weight_uniforms(weights)``.

    Returns
    -------
    ndarray of :data:`tplib.marching_cubes.VERTEX`
        Three vertices per triangle (the same inputs give the cached array back: do not
        modify it).
    """
    options = surface_options(options)
    request = surface_request(density, bounds, cells,
                              replace(options, library=library() + options.library))
    spec = request.density
    key = (spec.glsl, None if spec.volume is None else spec.volume.tobytes(), request.grid,
           request.options, request.method,
           gl.shaders.block_generation())  # a passed answer now fills the exercise blocks
    if key in _surfaces:
        _surfaces.move_to_end(key)
        return _surfaces[key]
    vertices = gl.call(_surface_gl, request)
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


def _surface_gl(ctx, request):
    with gl.Scope() as scope:
        return surface_gl(ctx, scope, request, output="vertices").vertices


def picture(density, *, bounds, cells, options: SurfaceOptions | None = None,
            **view) -> np.ndarray:
    """:func:`surface` then :func:`tplib.marching_cubes.render` (``view`` holds render's
    keywords: ``size``, ``camera``, ``style``)."""
    return render(surface(density, bounds=bounds, cells=cells, options=options), **view)
