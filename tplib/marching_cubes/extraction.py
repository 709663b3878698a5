"""``extract()``: the four passes run back to back on the GPU, the result as a pyvista mesh;
``extract_passes()``: the same, keeping every pass's output (and its time) for the notebook.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tplib import gl
from tplib.camera import OrbitCamera
from tplib.validate import choice, picture_size
from tplib.marching_cubes.passes.build_density import texture_to_volume
from tplib.marching_cubes.grid import Grid
from tplib.marching_cubes.mesh import to_mesh
from tplib.marching_cubes.passes.render import (TEXTURINGS, Style, camera_numbers, draw_gl, light_direction,
                     no_surface_picture)
from tplib.marching_cubes.chain import surface_arguments, surface_gl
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


def extract_passes(density, *, bounds, cells, interpolation: str = "linear",
                   normals: str = "gradient", gradient_step: float = 1.0,
                   occlusion_rays: int = 0, occlusion_steps: int = 16,
                   occlusion_length: float | None = None, instanced: bool = True,
                   method: str = "auto", library: str = "", seed: int = 1,
                   uniforms: dict | None = None) -> Passes:
    """Run passes 1-3 and keep each one's output and GPU time (see :func:`extract`)."""
    grid, spec, options, method = surface_arguments(density, bounds, cells, library, interpolation,
                                            normals, gradient_step, occlusion_rays,
                                            occlusion_steps, occlusion_length, method, seed,
                                            uniforms)
    return gl.call(_passes_gl, spec, grid, options, bool(instanced), method)


def _passes_gl(ctx, spec, grid, options, instanced, method):
    ms = {}
    with gl.Scope() as scope:
        out = surface_gl(ctx, scope, spec, grid, options, method=method, output="records",
                         instanced=instanced, keep_volume=True, milliseconds=ms)
        return Passes(grid, texture_to_volume(out.volume), out.records, out.vertices, ms)


def extract(density, *, bounds, cells, interpolation: str = "linear", normals: str = "gradient",
            gradient_step: float = 1.0, occlusion_rays: int = 0, occlusion_steps: int = 16,
            occlusion_length: float | None = None, method: str = "auto",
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
    method : {"auto", "transform_feedback", "compute"}
        The lab's geometry-shader path, or the compute-shader path: the same triangles,
        faster on big grids; ``"auto"`` picks by grid size
        (:func:`tplib.marching_cubes.auto_method`).
    welded : bool
        Share vertices between triangles (an indexed mesh, :func:`tplib.marching_cubes.mesh.weld`).
        Vertices are merged by the grid edge they lie on, which is exact: neighbouring cells
        compute each shared vertex from the same corner in the same order; where the density
        is exactly 0 at a corner, the vertices there are merged too and the zero-area
        triangles between them dropped, so STL, PLY and OBJ files read back the same points
        and triangles.  The mesh is closed (every edge in two triangles, consistently
        oriented) where the surface lies inside ``bounds``; where the box cuts the surface it
        has open edges along the box's faces (as a file it is then not watertight).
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
    grid, spec, options, method = surface_arguments(density, bounds, cells, library, interpolation,
                                            normals, gradient_step, occlusion_rays,
                                            occlusion_steps, occlusion_length, method, seed,
                                            uniforms)
    records, vertices, triangles = gl.call(_extract_gl, spec, grid, options, bool(welded), method)
    return to_mesh(grid, records, vertices, welded, triangles)


def _extract_gl(ctx, spec, grid, options, welded, method):
    with gl.Scope() as scope:
        out = surface_gl(ctx, scope, spec, grid, options, method=method,
                         output="mesh" if welded else "vertices")
    return out.records, out.vertices, out.triangles


def picture(density, *, bounds, cells, size=(512, 512), yaw: float = 30.0, pitch: float = 25.0,
            distance: float | None = None, texturing: str = "none", occlusion: bool = True,
            wireframe: bool = False, interpolation: str = "linear", normals: str = "gradient",
            gradient_step: float = 1.0, occlusion_rays: int = 0, library: str = "",
            method: str = "auto", seed: int = 1,
            uniforms: dict | None = None) -> np.ndarray:
    """The lab's program end to end: the four passes on the GPU, the vertex buffer of
    gen_vertices drawn directly (no read-back between passes), one picture.

    The camera looks at the centre of ``bounds``; other parameters as in :func:`extract` and
    :func:`tplib.marching_cubes.render`.  Returns a uint8 picture (height, width, 4).

    Raises
    ------
    ValueError
        As :func:`tplib.marching_cubes.render` for the camera and the size (yaw and pitch
        finite, pitch from -89 to 89 degrees, distance positive and finite, size integers
        from 8 to 4096 each way), and as :func:`extract` for the rest.
    """
    choice("texturing", texturing, TEXTURINGS)
    width, height = picture_size(size)
    yaw, pitch, distance = camera_numbers(yaw, pitch, distance)
    grid, spec, options, method = surface_arguments(density, bounds, cells, library, interpolation,
                                            normals, gradient_step, occlusion_rays, 16, None,
                                            method, seed, uniforms)
    mvp, eye = OrbitCamera(yaw, pitch, distance).matrices(grid.lo, grid.hi, width / height)
    return gl.call(_picture_gl, spec, grid, options, mvp, eye, texturing, bool(occlusion),
                   bool(wireframe), (width, height), method)


def _picture_gl(ctx, spec, grid, options, mvp, eye, texturing, occlusion, wireframe, size,
                method):
    with gl.Scope() as scope:
        out = surface_gl(ctx, scope, spec, grid, options, method=method,
                         output="draw" if wireframe else "draw_indexed")
        if out.buffer is None:
            return no_surface_picture(*size)
        return draw_gl(ctx, scope, out.buffer, out.count, mvp, eye, light_direction(eye), size,
                       Style(texturing, occlusion, wireframe), index_buffer=out.index_buffer,
                       slabs=out.slabs)
