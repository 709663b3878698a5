"""``extract()``: the four passes run back to back on the GPU, the result as a pyvista mesh;
``extract_passes()``: the same, keeping every pass's output (and its time) for the notebook.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import gl
from . import tables
from .grid import Grid, choose, make_density, make_grid
from .passes import (METHODS, TEXTURINGS, VERTEX, Camera, Style, draw_gl, light_direction,
                     no_surface_picture, picture_size, surface_gl, texture_to_volume,
                     vertex_options)


@dataclass
class Passes:
    """What each pass produced, as numpy.

    Attributes
    ----------
    grid : Grid
    volume : ndarray (nx+1, ny+1, nz+1) float32
        Pass 1, the density at every corner.
    records : ndarray of RECORD
        Pass 2, one (cell, edges) record per triangle.
    vertices : ndarray of VERTEX
        Pass 3, three vertices per triangle.
    milliseconds : dict
        GPU time of each pass (``ctx.finish()`` inside the timing), read-backs excluded.
    """

    grid: Grid
    volume: np.ndarray
    records: np.ndarray
    vertices: np.ndarray
    milliseconds: dict = field(default_factory=dict)

    @property
    def cases(self) -> np.ndarray:
        """The case (0-255) of every cell, shape (nx, ny, nz), from the volume (same rule as
        the geometry shader: bit c set when corner c has density >= 0)."""
        return cell_cases(self.volume)

    @property
    def cells_per_case(self) -> np.ndarray:
        """How many cells fall in each of the 256 cases, shape (256,)."""
        return np.bincount(self.cases.ravel(), minlength=256)


def cell_cases(volume: np.ndarray) -> np.ndarray:
    """The marching-cubes case of every cell of a corner volume, in numpy."""
    volume = np.asarray(volume)
    n = np.array(volume.shape) - 1
    inside = volume >= 0
    case = np.zeros(tuple(n), np.int32)
    for c, (x, y, z) in enumerate(tables.CORNERS):
        case |= inside[x:x + n[0], y:y + n[1], z:z + n[2]].astype(np.int32) << c
    return case


def surface_arguments(density, bounds, cells, library, interpolation, normals, gradient_step,
                      occlusion_rays, occlusion_steps, occlusion_length, method, seed, uniforms):
    """The validated (grid, density, vertex options) of extract, picture and shading.surface."""
    grid = make_grid(bounds, cells)
    spec = make_density(density, grid, library, seed=seed, uniforms=uniforms)
    options = vertex_options(interpolation, normals, gradient_step, occlusion_rays,
                             occlusion_steps, occlusion_length)
    choose("method", method, METHODS)
    return grid, spec, options


def extract_passes(density, *, bounds, cells, interpolation: str = "linear",
                   normals: str = "gradient", gradient_step: float = 1.0,
                   occlusion_rays: int = 0, occlusion_steps: int = 16,
                   occlusion_length: float | None = None, instanced: bool = True,
                   method: str = "transform_feedback", library: str = "", seed: int = 1,
                   uniforms: dict | None = None) -> Passes:
    """Run passes 1-3 and keep each one's output and GPU time (see :func:`extract`)."""
    grid, spec, options = surface_arguments(density, bounds, cells, library, interpolation,
                                            normals, gradient_step, occlusion_rays,
                                            occlusion_steps, occlusion_length, method, seed,
                                            uniforms)
    return gl.call(_passes_gl, spec, grid, options, bool(instanced), method)


def _passes_gl(ctx, spec, grid, options, instanced, method="transform_feedback"):
    ms = {}
    with gl.Scope() as scope:
        out = surface_gl(ctx, scope, spec, grid, options, method=method, read_back=True,
                         with_records=True, instanced=instanced, keep_volume=True,
                         milliseconds=ms)
        return Passes(grid, texture_to_volume(out.volume), out.records, out.vertices, ms)


def extract(density, *, bounds, cells, interpolation: str = "linear", normals: str = "gradient",
            gradient_step: float = 1.0, occlusion_rays: int = 0, occlusion_steps: int = 16,
            occlusion_length: float | None = None, method: str = "transform_feedback",
            welded: bool = False, library: str = "", seed: int = 1, uniforms: dict | None = None):
    """The surface where the density is 0, by the lab's GPU passes, as a pyvista mesh.

    Parameters
    ----------
    density : str or ndarray
        GLSL expression or body in ``ws``, or corner samples (nx+1, ny+1, nz+1); see
        :func:`tplib.marching_cubes.build_density`.
    bounds : ((xmin, ymin, zmin), (xmax, ymax, zmax))
    cells : int or (nx, ny, nz)
    interpolation, normals, gradient_step, occlusion_rays, occlusion_steps, occlusion_length
        As in :func:`tplib.marching_cubes.gen_vertices` (occlusion is off by default: it costs
        rays × steps texture reads per vertex).
    method : {"transform_feedback", "compute"}
        The lab's geometry-shader path, or the compute-shader path
        (:mod:`tplib.marching_cubes.compute`): the same triangles, faster on big grids
        (:func:`tplib.marching_cubes.compute.auto_method` picks by grid size).
    welded : bool
        Share vertices between triangles (an indexed, watertight mesh).  Vertices are merged
        by the grid edge they lie on, which is exact: neighbouring cells compute each shared
        vertex from the same corner in the same order.
    library, seed, uniforms
        GLSL helper functions for the density, the noise volumes it reads and its uniform
        values: see :func:`tplib.marching_cubes.build_density`.

    Returns
    -------
    pyvista.PolyData
        Triangles, with point data ``Normals`` (unit, outward) and ``occlusion`` (1 = open).
        No surface gives an empty mesh (0 points, 0 cells).  Save with ``mesh.save("x.stl")``
        (or .ply, .obj).
    """
    grid, spec, options = surface_arguments(density, bounds, cells, library, interpolation,
                                            normals, gradient_step, occlusion_rays,
                                            occlusion_steps, occlusion_length, method, seed,
                                            uniforms)
    records, vertices, triangles = gl.call(_extract_gl, spec, grid, options, bool(welded), method)
    return to_mesh(grid, records, vertices, welded, triangles)


def _extract_gl(ctx, spec, grid, options, welded, method="transform_feedback"):
    with gl.Scope() as scope:
        out = surface_gl(ctx, scope, spec, grid, options, method=method, read_back=True,
                         welded=welded)
    return out.records, out.vertices, out.triangles


def edge_ids(grid: Grid, records: np.ndarray) -> np.ndarray:
    """The grid edge of each triangle vertex, shape (triangles, 3): one integer per edge of the
    whole grid (its lower corner's index times 3 plus its axis)."""
    a = np.array([tables.EDGE_CORNERS[e][0] for e in range(12)])
    corner_offset = np.array(tables.CORNERS)[a]            # (12, 3)
    axis = np.array(tables.EDGE_AXIS)
    p = records["cell"][:, None, :] + corner_offset[records["edges"]]
    nx1, ny1, nz1 = grid.corners
    flat = (p[..., 2].astype(np.int64) * ny1 + p[..., 1]) * nx1 + p[..., 0]
    return flat * 3 + axis[records["edges"]]


def to_mesh(grid: Grid | None, records, vertices, welded: bool, triangles=None):
    """Build the pyvista mesh from gen_vertices' output (and the grid and records, to weld),
    or from a welded mesh's shared vertices and ``triangles`` (:func:`compute.mesh_gl`)."""
    import pyvista as pv

    if len(vertices) == 0:
        return pv.PolyData()
    n_tri = len(vertices) // 3 if triangles is None else len(triangles)
    if welded and triangles is None:
        ids = edge_ids(grid, records).ravel()
        unique, first, inverse = np.unique(ids, return_index=True, return_inverse=True)
        points = vertices["position"][first]
        normals = np.zeros((len(unique), 3))
        np.add.at(normals, inverse, vertices["normal"])  # face normals: averaged; gradient: equal
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        occlusion = vertices["occlusion"][first]
        connectivity = inverse.reshape(n_tri, 3)
    else:  # already welded (triangles given), or a soup of three vertices per triangle
        points, normals, occlusion = vertices["position"], vertices["normal"], vertices["occlusion"]
        connectivity = np.arange(3 * n_tri).reshape(n_tri, 3) if triangles is None else triangles
    faces = np.hstack([np.full((n_tri, 1), 3), connectivity]).ravel()
    mesh = pv.PolyData(np.asarray(points, np.float32), faces)
    mesh.point_data["Normals"] = np.asarray(normals, np.float32)
    mesh.point_data["occlusion"] = np.asarray(occlusion, np.float32)
    return mesh


def mesh_vertices(mesh) -> np.ndarray:
    """A pyvista mesh as a triangle soup of :data:`VERTEX` (for :func:`render`)."""
    if mesh.n_cells == 0:
        return np.zeros(0, VERTEX)
    if not mesh.is_all_triangles:
        mesh = mesh.triangulate()
    tri = mesh.faces.reshape(-1, 4)[:, 1:].ravel()
    out = np.zeros(len(tri), VERTEX)
    out["position"] = mesh.points[tri]
    if "Normals" in mesh.point_data:
        out["normal"] = np.asarray(mesh.point_data["Normals"])[tri]
    else:
        out["normal"] = np.asarray(mesh.compute_normals(cell_normals=False).point_data["Normals"])[tri]
    out["occlusion"] = np.asarray(mesh.point_data["occlusion"])[tri] if "occlusion" in mesh.point_data else 1.0
    return out


def picture(density, *, bounds, cells, size=(512, 512), yaw: float = 30.0, pitch: float = 25.0,
            distance: float | None = None, texturing: str = "none", occlusion: bool = True,
            wireframe: bool = False, interpolation: str = "linear", normals: str = "gradient",
            gradient_step: float = 1.0, occlusion_rays: int = 0, library: str = "",
            method: str = "transform_feedback", seed: int = 1,
            uniforms: dict | None = None) -> np.ndarray:
    """The lab's program end to end: the four passes on the GPU, the vertex buffer of
    gen_vertices drawn directly (no read-back between passes), one picture.

    The camera looks at the centre of ``bounds``; other parameters as in :func:`extract` and
    :func:`tplib.marching_cubes.render`.  Returns a uint8 picture (height, width, 4).
    """
    grid, spec, options = surface_arguments(density, bounds, cells, library, interpolation,
                                            normals, gradient_step, occlusion_rays, 16, None,
                                            method, seed, uniforms)
    choose("texturing", texturing, TEXTURINGS)
    width, height = picture_size(size)
    mvp, eye = Camera(float(yaw), float(pitch), distance).matrices(grid.lo, grid.hi, width / height)
    return gl.call(_picture_gl, spec, grid, options, mvp, eye, texturing, bool(occlusion),
                   bool(wireframe), (width, height), method)


def _picture_gl(ctx, spec, grid, options, mvp, eye, texturing, occlusion, wireframe, size,
                method="transform_feedback"):
    with gl.Scope() as scope:
        out = surface_gl(ctx, scope, spec, grid, options, method=method, indexed=not wireframe)
        if out.buffer is None:
            return no_surface_picture(*size)
        return draw_gl(ctx, scope, out.buffer, out.count, mvp, eye, light_direction(eye), size,
                       Style(texturing, occlusion, wireframe), index_buffer=out.index_buffer,
                       slabs=out.slabs)
