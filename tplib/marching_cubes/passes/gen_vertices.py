"""Pass 3 of the lab, ``gen_vertices``: each record of pass 2 becomes one triangle (``outvert``,
``outnorm``, ``outocc``), by a geometry shader and transform feedback
(``shaders/marching_cubes/gen_vertices.*``), with what both extraction paths share of the
surface's options (vertex placement, normals, ambient-occlusion rays: :mod:`.options`).

References
----------
.. [1] R. Geiss, "Generating Complex Procedural Terrains Using the GPU", GPU Gems 3, ch. 1,
   Addison-Wesley, 2007.
"""
from __future__ import annotations

import math

import moderngl
import numpy as np

from tplib import gl
from tplib.validate import is_integer
from tplib.marching_cubes import tables
from tplib.marching_cubes.options import (INTERPOLATIONS, MAX_RAYS, NORMALS, SurfaceOptions,
                                          surface_options)
from tplib.marching_cubes.passes.build_density import density_texture_gl
from tplib.marching_cubes.grid import Grid, make_density, make_grid
from tplib.marching_cubes.passes.list_triangles import RECORD, triangle_records_gl

VERTEX = np.dtype([("position", "<f4", 3), ("normal", "<f4", 3), ("occlusion", "<f4")])
"""One vertex of :func:`gen_vertices`; three consecutive vertices make a triangle."""

def gen_vertices(density, records: np.ndarray | None = None, *, bounds, cells,
                 options: SurfaceOptions | None = None) -> np.ndarray:
    """Pass 3: each record becomes one triangle, by a geometry shader and transform feedback.

    Parameters
    ----------
    density, bounds, cells
        As in :func:`build_density`.
    records : ndarray of :data:`RECORD`, optional
        The output of :func:`list_triangles`; computed on the GPU when not given.
    options : SurfaceOptions, optional
        Vertex placement (Q10), normals (Q9), ambient-occlusion rays, and the density's
        library, seed and uniforms (:class:`tplib.marching_cubes.SurfaceOptions`; default:
        its defaults).  This is the lab's pass by transform feedback: ``method`` may not be
        ``"compute"``.

    Returns
    -------
    ndarray of :data:`VERTEX`, length 3 × number of triangles
        ``position`` (outvert), ``normal`` (outnorm, unit, outward), ``occlusion`` (outocc:
        the fraction of rays that escape, 1 = open sky).

    Raises
    ------
    ValueError, TypeError
        Options not a :class:`SurfaceOptions` or asking for the compute path, records not of
        :data:`RECORD` or outside the grid; and as in :func:`build_density`.
    """
    options = surface_options(options)
    if options.method == "compute":
        raise ValueError("gen_vertices is the lab's pass 3 by transform feedback: its options "
                         "take method='auto' or 'transform_feedback', got 'compute' (extract "
                         "and picture run the compute path)")
    grid = make_grid(bounds, cells, texture_limit=gl.limits().max_3d_texture_size)
    spec = make_density(density, grid, options.library, seed=options.seed,
                        uniforms=options.uniform_values)
    if records is not None:
        records = np.asarray(records)
        if records.dtype != RECORD:
            raise TypeError(f"records must be the structured array list_triangles returns "
                            f"(dtype {RECORD}), got {records.dtype}")
        if len(records) and not ((records["cell"] >= 0).all()
                                 and (records["cell"] < np.array(grid.cells)).all()
                                 and ((records["edges"] >= 0) & (records["edges"] < 12)).all()):
            raise ValueError("records hold cells outside the grid or edges outside 0..11")
    return gl.call(_gen_vertices_readback, spec, grid, records, options)


def _gen_vertices_readback(ctx, spec, grid, records, options):
    with gl.Scope() as scope:
        volume = scope.track(density_texture_gl(ctx, spec, grid))
        if records is None:  # pass 2 on the GPU, its records left there
            buffer, count = triangle_records_gl(ctx, volume, grid)
            scope.track(buffer)
        else:
            buffer = scope.track(ctx.buffer(records.tobytes())) if len(records) else None
            count = len(records)
        vbo, n = vertices_gl(ctx, volume, grid, buffer, count, options)
        if vbo is not None:
            scope.track(vbo)
        return gl.read_records(vbo, n, VERTEX) if n else np.zeros(0, VERTEX)





_RAYS: dict[tuple[int, int], np.ndarray] = {}


def ray_directions(count: int, seed: int = 7) -> np.ndarray:
    """Directions for the ambient-occlusion rays, spread over the sphere like a Poisson disc.

    Dart throwing: a random candidate is kept when it is farther than a minimum angle from all
    kept ones; the angle shrinks until ``count`` are kept.  The shader flips each direction
    into the hemisphere above the surface.

    Parameters
    ----------
    count : int
        Number of directions, 1 to ``MAX_RAYS`` (64).
    seed : int
        Seed of the random candidates: the same seed gives the same directions.

    Returns
    -------
    ndarray, shape (count, 3), float32
        Unit vectors.
    """
    if not (is_integer(count) and 1 <= count <= MAX_RAYS):
        raise ValueError(f"count must be an integer from 1 to {MAX_RAYS}, got {count!r}")
    if not is_integer(seed):
        raise ValueError(f"seed must be an integer, got {seed!r}")
    key = (int(count), int(seed))
    if key not in _RAYS:
        rng = np.random.default_rng(seed)
        min_angle = math.sqrt(4 * math.pi / count)  # about the spacing of a packing
        kept: list[np.ndarray] = []
        while len(kept) < count:
            for _ in range(2000):
                d = rng.normal(size=3)
                d /= np.linalg.norm(d)
                if all(np.dot(d, k) < math.cos(min_angle) for k in kept):
                    kept.append(d)
                    if len(kept) == count:
                        break
            min_angle *= 0.95
        _RAYS[key] = np.array(kept, np.float32).reshape(count, 3)
    return _RAYS[key].copy()


def vertices_gl(ctx, volume, grid: Grid, records, count: int, options: SurfaceOptions,
                exercise: dict | None = None):
    """Pass 3 on the GL thread: (buffer of :data:`VERTEX`, vertex count), or (None, 0) for no
    record.  The caller releases the buffer.  ``exercise`` is a student's code for the
    ``edge_interpolation`` (Q10) or ``gradient_normal`` (Q9) block of ``include/vertex.glsl``."""
    if count == 0:
        return None, 0
    program = gl.program(ctx, vertex="marching_cubes/gen_vertices.vert",
                         geometry="marching_cubes/gen_vertices.geom",
                         defines={**vertex_defines(options), **tables.cube_defines()},
                         varyings=("outvert", "outnorm", "outocc"), snippets=exercise)
    use_density_texture(program, volume)
    set_grid_uniforms(program, grid)
    set_vertex_uniforms(program, grid, options)
    with gl.Scope() as scope:
        vao = scope.track(ctx.vertex_array(program, [(records, "3i 3i", "in_tripos", "in_triedge")]))
        return gl.transform_feedback(ctx, vao, mode=moderngl.POINTS, vertices=count,
                                     record_dtype=VERTEX, vertices_per_primitive=3,
                                     capacity=3 * count)


def vertex_defines(options: SurfaceOptions) -> dict:
    """The ``#define`` values of ``vertex.glsl`` for ``options``: both extraction paths compile
    their vertex passes with them, so both place and shade vertices alike."""
    return {"INTERPOLATION": INTERPOLATIONS.index(options.interpolation),
            "NORMALS": NORMALS.index(options.normals), "MAX_RAYS": MAX_RAYS,
            "OCCLUSION": int(options.occlusion_rays > 0)}


def use_density_texture(program, volume) -> None:
    """Bind the density texture on unit 0 for ``density_texture.glsl``: trilinear for the
    gradients and rays (``texelFetch`` ignores the filter), clamped to the grid."""
    volume.filter = (moderngl.LINEAR, moderngl.LINEAR)
    volume.repeat_x = volume.repeat_y = volume.repeat_z = False
    volume.use(0)
    gl.set_uniforms(program, {"density": 0})


def set_grid_uniforms(program, grid: Grid) -> None:
    """``origin``, ``spacing`` and ``corners``: where the density's samples lie."""
    gl.set_uniforms(program, {"origin": grid.lo, "spacing": grid.spacing,
                              "corners": tuple(float(n) for n in grid.corners)})


def set_vertex_uniforms(program, grid: Grid, options: SurfaceOptions) -> None:
    """The uniforms of ``vertex.glsl``: gradient step and occlusion rays (the ray length
    defaults to 8 cells)."""
    gl.set_uniforms(program, {
        "gradient_step": options.gradient_step, "occlusion_rays": options.occlusion_rays,
        "occlusion_steps": options.occlusion_steps,
        "occlusion_length": options.occlusion_length or 8.0 * max(grid.spacing)})
    if options.occlusion_rays and "ray_directions" in program:
        rays = np.zeros((MAX_RAYS, 3), np.float32)
        rays[:options.occlusion_rays] = ray_directions(options.occlusion_rays)
        program["ray_directions"].write(rays.tobytes())

