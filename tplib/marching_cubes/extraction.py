"""``extract()``: the four passes run back to back on the GPU, the result as a pyvista mesh;
``extract_passes()``: the same, keeping every pass's output (and its time) for the notebook.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tplib import gl
from tplib.camera import OrbitCamera
from tplib.validate import picture_size
from tplib.marching_cubes.chain import surface_gl, surface_request
from tplib.marching_cubes.grid import Grid
from tplib.marching_cubes.mesh import to_mesh
from tplib.marching_cubes.options import SurfaceOptions
from tplib.marching_cubes.passes.build_density import texture_to_volume
from tplib.marching_cubes.passes.render import (Style, camera_view, draw_gl, no_surface_picture,
                                                orbit_camera, render_style)
from tplib.marching_cubes.tables import cell_cases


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


def extract_passes(density, *, bounds, cells, options: SurfaceOptions | None = None,
                   instanced: bool = True) -> Passes:
    """Run passes 1-3 and keep each one's output and GPU time (see :func:`extract`;
    ``instanced`` as in :func:`tplib.marching_cubes.build_density`)."""
    request = surface_request(density, bounds, cells, options)
    return gl.call(_passes_gl, request, bool(instanced))


def _passes_gl(ctx, request, instanced):
    ms = {}
    with gl.Scope() as scope:
        out = surface_gl(ctx, scope, request, output="records", instanced=instanced,
                         keep_volume=True, milliseconds=ms)
        return Passes(request.grid, texture_to_volume(out.volume), out.records, out.vertices, ms)


def extract(density, *, bounds, cells, options: SurfaceOptions | None = None,
            welded: bool = False):
    """The surface where the density is 0, by the lab's GPU passes, as a pyvista mesh.

    Parameters
    ----------
    density : str or ndarray
        GLSL expression or body in ``ws``, or corner samples (nx+1, ny+1, nz+1); see
        :func:`tplib.marching_cubes.build_density`.
    bounds : ((xmin, ymin, zmin), (xmax, ymax, zmax))
    cells : int or (nx, ny, nz)
    options : SurfaceOptions, optional
        Vertex placement, normals, occlusion rays (off by default: they cost rays × steps
        texture reads per vertex), the path (the lab's geometry shaders or the compute path:
        the same triangles, faster on big grids; by default picked by grid size), and the
        density's library, seed and uniforms (:class:`tplib.marching_cubes.SurfaceOptions`).
    welded : bool
        Share vertices between triangles (an indexed mesh, :func:`tplib.marching_cubes.mesh.weld`).
        Vertices are merged by the grid edge they lie on, which is exact: neighbouring cells
        compute each shared vertex from the same corner in the same order; where the density
        is exactly 0 at a corner, the vertices there are merged too and the zero-area
        triangles between them dropped, so STL, PLY and OBJ files read back the same points
        and triangles.  The mesh is closed (every edge in two triangles, consistently
        oriented) where the surface lies inside ``bounds``; where the box cuts the surface it
        has open edges along the box's faces (as a file it is then not watertight).

    Returns
    -------
    pyvista.PolyData
        Triangles, with point data ``Normals`` (unit, outward) and ``occlusion`` (1 = open).
        No surface gives an empty mesh (0 points, 0 cells).  Save with ``mesh.save("x.stl")``
        (or .ply, .obj).
    """
    request = surface_request(density, bounds, cells, options)
    records, vertices, triangles = gl.call(_extract_gl, request, bool(welded))
    return to_mesh(request.grid, records, vertices, welded, triangles)


def _extract_gl(ctx, request, welded):
    with gl.Scope() as scope:
        out = surface_gl(ctx, scope, request, output="mesh" if welded else "vertices")
    return out.records, out.vertices, out.triangles


def picture(density, *, bounds, cells, options: SurfaceOptions | None = None, size=(512, 512),
            camera: OrbitCamera | None = None, style: Style | None = None) -> np.ndarray:
    """The lab's program end to end: the four passes on the GPU, the vertex buffer of
    gen_vertices drawn directly (no read-back between passes), one picture.

    The camera frames ``bounds`` (by default it looks at their centre); ``options`` as in
    :func:`extract`, ``size``, ``camera`` and ``style`` as in
    :func:`tplib.marching_cubes.render`.  Returns a uint8 picture (height, width, 4).

    Raises
    ------
    ValueError, TypeError
        As :func:`tplib.marching_cubes.render` for the size, the camera and the style, and as
        :func:`extract` for the rest.
    """
    size, camera, style = picture_size(size), orbit_camera(camera), render_style(style)
    request = surface_request(density, bounds, cells, options)
    view = camera_view(camera, request.grid.lo, request.grid.hi, size)
    return gl.call(_picture_gl, request, view, size, style)


def _picture_gl(ctx, request, view, size, style):
    with gl.Scope() as scope:
        out = surface_gl(ctx, scope, request, output="draw" if style.wireframe else "draw_indexed")
        if out.buffer is None:
            return no_surface_picture(*size)
        return draw_gl(ctx, scope, out.draw_buffers, view, size, style)
