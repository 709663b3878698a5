"""The pipeline above the lab's passes: density → records → vertices in one chain on the GL
thread (:func:`surface_gl`), by the lab's passes or the compute path, with what it makes a
surface from (:class:`SurfaceRequest`, :func:`surface_request`), the choice of path (:data:`METHODS`, :func:`auto_method`) and the
pass clock.  extract, picture, the world and shading all run it.
"""
from __future__ import annotations

import time
import warnings
from dataclasses import dataclass

import numpy as np

from tplib import gl
from tplib.validate import choice
from tplib.marching_cubes import compute_path
from tplib.marching_cubes.passes.build_density import density_texture_gl
from tplib.marching_cubes.passes.gen_vertices import VERTEX, vertices_gl
from tplib.marching_cubes.grid import Density, Grid, make_density, make_grid
from tplib.marching_cubes.options import METHODS, SurfaceOptions, surface_options
from tplib.marching_cubes.passes.list_triangles import RECORD, triangle_records_gl
from tplib.marching_cubes.passes.render import DrawBuffers

OUTPUTS = ("draw", "draw_indexed", "vertices", "records", "mesh")
"""What :func:`surface_gl` leaves: a vertex buffer to draw (``"draw"``), the same or, where the
compute path welds the mesh, shared vertices and an index buffer (``"draw_indexed"``); the
vertices read back (``"vertices"``), with each triangle's record (``"records"``), or what it
takes to weld the mesh (``"mesh"``)."""

COMPUTE_ABOVE_CELLS = 16 ** 3
"""Grids with more cells than this are drawn faster by the compute path (see auto_method)."""


def auto_method(cells) -> str:
    """The extraction method that gives a grid of ``cells`` its mesh or picture sooner.

    ``"compute"`` above :data:`COMPUTE_ABOVE_CELLS` (16³) cells in all, else
    ``"transform_feedback"`` (the lab's passes, which the notebooks show pass by pass).  The
    measurement behind the threshold is in ``benchmarks/README.md``.

    Parameters
    ----------
    cells : int or (nx, ny, nz)
        Cells per axis.

    Returns
    -------
    str
        ``"compute"`` or ``"transform_feedback"``.
    """
    n = np.broadcast_to(np.asarray(cells, dtype=np.int64), (3,))
    if np.any(n <= 0):
        raise ValueError(f"cells must be positive, got {cells!r}")
    return "compute" if int(np.prod(n)) > COMPUTE_ABOVE_CELLS else "transform_feedback"


class NoComputeWarning(UserWarning):
    """The context has no compute shaders: the marching cubes take the transform-feedback
    path (said once per process)."""


_said_no_compute = []


def resolve_method(method: str, grid: Grid) -> str:
    """``method`` checked against :data:`METHODS`, ``"auto"`` replaced by :func:`auto_method`;
    ``"transform_feedback"`` wherever the context has no compute shaders, said once
    (:class:`NoComputeWarning`, naming the cause: :func:`tplib.gl.environment.compute_advice`)."""
    choice("method", method, METHODS)
    method = auto_method(grid.cells) if method == "auto" else method
    if method == "compute" and not gl.limits().compute_shaders:
        if not _said_no_compute:
            _said_no_compute.append(True)
            warnings.warn(gl.environment.compute_advice(), NoComputeWarning, stacklevel=3)
        return "transform_feedback"
    return method


@dataclass(frozen=True)
class SurfaceRequest:
    """What :func:`surface_gl` makes a surface from, validated (:func:`surface_request`).

    Attributes
    ----------
    grid : Grid
    density : Density
    options : SurfaceOptions
    method : {"transform_feedback", "compute"}
        ``options.method`` with ``"auto"`` resolved for the grid.
    """

    grid: Grid
    density: Density
    options: SurfaceOptions
    method: str


def surface_request(density, bounds, cells, options) -> SurfaceRequest:
    """The validated grid, density, options and method of extract, picture and
    shading.surface (``"auto"`` resolved for the grid)."""
    options = surface_options(options)
    grid = make_grid(bounds, cells, texture_limit=gl.limits().max_3d_texture_size)
    spec = make_density(density, grid, options.library, seed=options.seed,
                        uniforms=options.uniform_values)
    return SurfaceRequest(grid, spec, options, resolve_method(options.method, grid))


@dataclass
class SurfaceBuffers:
    """What :func:`surface_gl` made (GL thread; its GL objects belong to the caller's scope).

    Attributes
    ----------
    volume : moderngl.Texture3D or None
        Pass 1, the density at every corner (None where the compute path evaluated the
        density in place: see :func:`surface_gl`).
    buffer : moderngl.Buffer or None
        The vertex buffer of :data:`VERTEX`, to draw (None when there is no triangle, and
        when the compute path read its output back).
    count : int
        Number of vertices (three per triangle).
    vertices : ndarray of VERTEX or None
        The vertices read back (``output`` "vertices", "records" or "mesh").
    records : ndarray of RECORD or None
        Each triangle's cell and edges, read back (``output="records"``, and ``"mesh"`` where
        the mesh is welded by grid edge).
    triangles : ndarray of uint32, shape (n_triangles, 3), or None
        ``output="mesh"`` on the compute path with gradient normals: each triangle's three
        indices into ``vertices``, which then holds each shared vertex once.
    index_buffer : moderngl.Buffer or None
        ``output="draw_indexed"`` on the compute path with gradient normals: three uint32
        indices per triangle into ``buffer``, which then holds each shared vertex once
        (``count`` is still three per triangle).
    slabs : tuple
        The compute path's draw order hint, for ``draw_gl`` (:class:`DrawBuffers`).
    """

    volume: object
    buffer: object
    count: int
    vertices: np.ndarray | None = None
    records: np.ndarray | None = None
    triangles: np.ndarray | None = None
    index_buffer: object = None
    slabs: tuple = ()

    @property
    def draw_buffers(self) -> DrawBuffers:
        """What pass 4 draws of these buffers (:func:`tplib.marching_cubes.passes.render.draw_gl`)."""
        return DrawBuffers(self.buffer, self.index_buffer, self.count, self.slabs)


_TRIANGLE_COUNTS = gl.ContextCache("triangle count by path", maxsize=64)
# (GLSL density, grid) -> {method: triangles}: the count each path gave, to compare them


def warn_if_paths_disagree(ctx, spec: Density, grid: Grid, method: str, triangles: int) -> None:
    """Warn when the two paths gave different triangle counts for the same GLSL density and
    grid (each compared with the other's last count, which costs nothing when both ran).

    The paths make the same triangles from the same samples, so a difference means the
    density is not the same function in both: a loop that never ends (llvmpipe cuts every
    loop at 65 535 iterations and the stages differ in what that leaves; on a GPU such a
    shader may hang the driver), or a texture lookup whose level of detail depends on the
    stage.  Numpy volumes are the same samples on both paths and are not compared.
    """
    if spec.glsl is None:
        return
    key = (spec.glsl, spec.library, spec.seed, spec.uniforms, grid.lo, grid.hi, grid.cells)
    counts = _TRIANGLE_COUNTS.get_or_make(ctx, key, dict)
    counts[method] = triangles
    if len(set(counts.values())) > 1:
        tf, cs = counts["transform_feedback"], counts["compute"]
        warnings.warn(f"the transform-feedback path gave {tf} triangles and the compute path "
                      f"{cs} for the same density and grid: the density is not the same "
                      "function on both. Does every loop in it end? (llvmpipe cuts a loop at "
                      "65 535 iterations, silently; a GPU may hang.)", UserWarning, stacklevel=2)
        _TRIANGLE_COUNTS.discard(ctx, key)  # once per disagreement


def surface_gl(ctx, scope, request: SurfaceRequest, *, output: str = "draw",
               skip_empty: bool = False, instanced: bool = True, keep_volume: bool = False,
               milliseconds: dict | None = None) -> SurfaceBuffers:
    """Passes 1-3 back to back on the GL thread, every GL object tracked by ``scope``: the one
    chain density → records → vertices that extract, picture, the world and shading run.

    Parameters
    ----------
    request : SurfaceRequest
        The grid, the density, the options and the path (:data:`METHODS`).  The compute
        path's vertex buffer belongs to its workspace (valid until its next call): it is
        drawn, not tracked.  For a GLSL density with no occlusion rays, the compute path
        skips pass 1: it evaluates the density where it needs a sample (the same values), and
        writing the volume would cost more than the whole extraction.  It builds the volume
        with occlusion rays (each ray step would evaluate 8 corners) and where
        :func:`compute_path.evaluates_in_place` says no.
    output : {"draw", "draw_indexed", "vertices", "records", "mesh"}
        What to leave (:data:`OUTPUTS`).  ``"draw"``: the vertex buffer, three vertices per
        triangle.  ``"draw_indexed"``: on the compute path with gradient normals, the welded
        mesh left on the GPU (``index_buffer``), cheaper to make than three vertex records
        per triangle and drawn as fast (not for the wireframe, whose barycentric coordinates
        need a vertex per triangle corner); otherwise as ``"draw"``.  ``"vertices"``: the
        vertices read back as numpy.  ``"records"``: the vertices and each triangle's record.
        ``"mesh"``: what the caller needs to weld the mesh: the compute path with gradient
        normals reads back its own welded mesh (``triangles``, :func:`compute_path.mesh_gl`, each
        vertex once); otherwise the vertices and records, to weld by grid edge.
    skip_empty : bool
        As in :func:`tplib.marching_cubes.passes.list_triangles.triangle_records_gl` (transform
        feedback; the compute path always skips empty space).
    instanced : bool
        As in :func:`tplib.marching_cubes.build_density`.
    keep_volume : bool
        Make the density texture (``volume``) on the compute path too.
    milliseconds : dict, optional
        Filled with each pass's time (``ctx.finish()`` inside the timing): ``build_density``
        (not when the compute path evaluates the density in place), then ``list_triangles``
        and ``gen_vertices``, or one compute entry (which includes its read-back).

    Returns
    -------
    SurfaceBuffers

    Warns
    -----
    UserWarning
        When the other path gave this GLSL density and grid a different number of triangles
        (:func:`warn_if_paths_disagree`).
    """
    spec, grid, options, method = request.density, request.grid, request.options, request.method
    out = _surface_gl(ctx, scope, spec, grid, options, method, output, skip_empty, instanced,
                      keep_volume, milliseconds)
    warn_if_paths_disagree(ctx, spec, grid, method, out.count // 3)
    return out


def _surface_gl(ctx, scope, spec, grid, options, method, output, skip_empty, instanced,
                keep_volume, milliseconds) -> SurfaceBuffers:
    choice("output", output, OUTPUTS)
    if output == "mesh" and not (method == "compute" and options.normals == "gradient"):
        output = "records"  # no welded mesh of its own: the caller welds by the records
    clock = _Clock(ctx, milliseconds)
    in_place = (method == "compute" and not keep_volume and options.occlusion_rays == 0
                and compute_path.evaluates_in_place(spec))
    if in_place:
        try:
            return _compute_surface(ctx, spec, None, grid, options, output, clock)
        except gl.ShaderError:
            # a name of the student's that the compute passes use too: take the texture (its
            # pass reports the error on the student's line if the code is wrong)
            compute_path.refuse_in_place(spec)
    volume = scope.track(density_texture_gl(ctx, spec, grid, instanced=instanced))
    clock("build_density")
    if method == "compute":
        return _compute_surface(ctx, volume, volume, grid, options, output, clock)
    records, count = triangle_records_gl(ctx, volume, grid, skip_empty=skip_empty)
    scope.track(records)
    clock("list_triangles")
    vbo, n = vertices_gl(ctx, volume, grid, records, count, options)
    if vbo is not None:
        scope.track(vbo)
    clock("gen_vertices")
    if output in ("draw", "draw_indexed"):
        return SurfaceBuffers(volume, vbo, n)
    vertices = gl.read_records(vbo, n, VERTEX) if n else np.zeros(0, VERTEX)
    table = gl.read_records(records, count, RECORD) if output == "records" else None
    return SurfaceBuffers(volume, vbo, n, vertices, table)


def _compute_surface(ctx, density, volume, grid, options, output, clock) -> SurfaceBuffers:
    """The compute path's half of :func:`surface_gl`, from the texture or the formula."""
    if output == "mesh":
        vertices, triangles = compute_path.mesh_gl(ctx, density, grid, options)
        clock("compute (list_triangles + gen_vertices)")
        return SurfaceBuffers(volume, None, 3 * len(triangles), vertices, None, triangles)
    if output in ("vertices", "records"):
        with_records = output == "records"
        out = compute_path.triangles_gl(ctx, density, grid, options, with_records=with_records)
        vertices, records = out if with_records else (out, None)
        clock("compute (list_triangles + gen_vertices)")
        return SurfaceBuffers(volume, None, len(vertices), vertices, records)
    indexed = output == "draw_indexed" and options.normals == "gradient"
    drawn = compute_path.vertex_buffer_gl(ctx, density, grid, options, indexed=indexed)
    clock("compute (list_triangles + gen_vertices)")
    return SurfaceBuffers(volume, drawn.vertices, drawn.count, index_buffer=drawn.indices,
                          slabs=drawn.slabs)


class _Clock:
    """Times the passes into ``milliseconds`` (when given): each call finishes the GL work and
    records the time since the previous call."""

    def __init__(self, ctx, milliseconds):
        self.ctx, self.milliseconds = ctx, milliseconds
        self.start = time.perf_counter()

    def __call__(self, name):
        if self.milliseconds is not None:
            self.ctx.finish()
            now = time.perf_counter()
            self.milliseconds[name] = 1e3 * (now - self.start)
            self.start = now
