"""The lab's four marching-cubes passes, each its own shaders and its own function.

1. :func:`build_density`  fragment shader → 3D float texture of the corner densities
                          (layered framebuffer, one instanced draw, or a loop of draws for Q6)
2. :func:`list_triangles` geometry shader + transform feedback: one record per triangle
                          (cell ``outtripos``, edges ``outtriedge``), tables in ``isampler2D``
3. :func:`gen_vertices`   geometry shader + transform feedback: each record → one triangle
                          (``outvert``, ``outnorm``, ``outocc``)
4. :func:`render`         the triangles drawn offscreen with the report's lighting and
                          texturing (Q12) → uint8 picture

The public functions take and return numpy (they validate, then run on the GL thread through
:func:`tplib.gl.call`).  The ``*_gl`` functions are the same passes on GL objects, run on the GL
thread, for chaining without read-backs; :func:`surface_gl` is the one chain of passes 1-3
(by the lab's passes or the compute path) that extract, picture, the world and shading run.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

import moderngl
import numpy as np

from .. import gl
from ..validate import finite, in_range, is_integer
from . import noise as _noise
from . import tables
from .grid import Density, Grid, choose, make_density, make_grid, vector3
from .textures import default_texture

RECORD = np.dtype([("cell", "<i4", 3), ("edges", "<i4", 3)])
"""One record of :func:`list_triangles`: the cell (i, j, k) and the edges of one triangle."""

VERTEX = np.dtype([("position", "<f4", 3), ("normal", "<f4", 3), ("occlusion", "<f4")])
"""One vertex of :func:`gen_vertices`; three consecutive vertices make a triangle."""

INTERPOLATIONS = ("midpoint", "linear")
NORMALS = ("face", "gradient")
TEXTURINGS = ("none", "naive", "triplanar", "weights")
MAX_RAYS = 64


# ---------------------------------------------------------------- pass 1: build_density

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
    grid = make_grid(bounds, cells)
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
        texture = ctx.texture3d(grid.corners, 1, spec.volume.transpose(2, 1, 0).tobytes(), dtype="f4")
        texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
        return texture
    program = density_program(ctx, spec, exercise)
    # unused (optimised away) by a constant density
    gl.set_uniforms(program, {"origin": grid.lo, "spacing": grid.spacing})
    _noise.bind(ctx, program, spec.seed)
    set_density_uniforms(program, spec)
    return gl.layered_pass(ctx, program, grid.corners, instanced=instanced)


def set_density_uniforms(program, spec: Density) -> None:
    """Set ``spec.uniforms`` (the weights of the terms, ...) on a program that compiled its code."""
    for name, value in spec.uniforms:
        if name in program:
            # an array the shader indexes only up to k is trimmed to k + 1 by the compiler
            member = program[name]
            data = np.asarray(value, np.float32).ravel()[:member.array_length * member.dimension]
            member.write(data.tobytes())


# ---------------------------------------------------------------- pass 2: list_triangles

def list_triangles(density, *, bounds, cells, library: str = "", seed: int = 1,
                   uniforms: dict | None = None) -> np.ndarray:
    """Pass 2: one record per triangle, made by a geometry shader and transform feedback.

    Parameters
    ----------
    density, bounds, cells, library, seed, uniforms
        As in :func:`build_density` (the density pass runs first, on the GPU).

    Returns
    -------
    ndarray of :data:`RECORD`
        ``cell`` (i, j, k), the lab's ``outtripos``, and ``edges`` (three edge numbers, see
        :mod:`tplib.marching_cubes.tables`), the lab's ``outtriedge``; in grid order (i
        fastest, then j, then k), a cell's triangles in the table's order.

    Raises
    ------
    ShaderError, ValueError, TypeError
        As in :func:`build_density`.
    """
    grid = make_grid(bounds, cells)
    spec = make_density(density, grid, library, seed=seed, uniforms=uniforms)
    return gl.call(_list_triangles_readback, spec, grid)


def _list_triangles_readback(ctx, spec, grid):
    with gl.Scope() as scope:
        volume = scope.track(density_texture_gl(ctx, spec, grid))
        buffer, count = triangle_records_gl(ctx, volume, grid)
        scope.track(buffer)
        return gl.read_records(buffer, count, RECORD)


def table_textures_gl(ctx, scope):
    """The case tables as integer textures (NEAREST: integer texels cannot be filtered)."""
    counts = scope.track(ctx.texture((256, 1), 1, tables.triangle_counts().tobytes(), dtype="i4"))
    table = scope.track(ctx.texture((16, 256), 1, tables.triangle_table().tobytes(), dtype="i4"))
    for t in (counts, table):
        t.filter = (moderngl.NEAREST, moderngl.NEAREST)
    return counts, table


CELLS_PER_POINT = 8
"""Cells one geometry-shader invocation of list_triangles handles (a run along x).  The lab
uses 1; llvmpipe pays per invocation, so runs of 8 are faster (see the benchmark), with the
same records in the same order."""

GROUP = (CELLS_PER_POINT, 4, 4)
"""Cells per group for skipping empty space: a first step lists the groups the surface
crosses, and only their cells run the case step."""


def triangle_records_gl(ctx, volume, grid: Grid, *, capacity: int | None = None,
                        cells_per_point: int = CELLS_PER_POINT, skip_empty: bool = False,
                        exercise: dict | None = None):
    """Pass 2 on the GL thread: (buffer of :data:`RECORD`, count); the caller releases it.

    By default the records come in grid order (cells x fastest, a cell's triangles in table
    order), exactly as the lab's one point per cell gives them (``cells_per_point=1``).
    ``skip_empty`` first lists the active groups of :data:`GROUP` cells (those whose corners
    are neither all inside nor all outside) and runs the cells of those groups only: the same
    records, in group order, about twice as fast at 128³ (see the benchmark); the world uses
    it, where the order of the records does not matter.  It needs ``cells_per_point`` equal
    to ``GROUP[0]``.  ``exercise`` is a student's code for the geometry shader's
    ``case_index`` block (Q5).
    """
    nx, ny, nz = grid.cells
    with gl.Scope() as scope:
        defines = {"CELLS_PER_POINT": cells_per_point, "GROUPS": int(skip_empty),
                   "MAX_RECORDS": tables.MAX_TRIANGLES * cells_per_point}
        if skip_empty:
            if cells_per_point != GROUP[0]:
                raise ValueError(f"skip_empty needs cells_per_point={GROUP[0]}")
            defines["GROUP"] = "ivec3({}, {}, {})".format(*GROUP)
            groups = tuple(-(-n // g) for n, g in zip(grid.cells, GROUP))
            active, n_active = _active_groups_gl(ctx, volume, grid, groups, defines["GROUP"])
            scope.track(active)
            if n_active == 0:
                return ctx.buffer(reserve=RECORD.itemsize), 0
            active.bind_to_storage_buffer(0)
            points = n_active * GROUP[1] * GROUP[2]
        else:
            points = -(-nx // cells_per_point) * ny * nz
        program = gl.program(ctx, vertex="marching_cubes/list_triangles.vert",
                             geometry="marching_cubes/list_triangles.geom", defines=defines,
                             varyings=("outtripos", "outtriedge"), snippets=exercise)
        counts, table = table_textures_gl(ctx, scope)
        volume.use(0)
        counts.use(1)
        table.use(2)
        program["density"].value = 0
        program["case_triangles"].value = 1
        program["triangle_table"].value = 2
        program["cells"].value = (nx, ny, nz)
        if skip_empty:
            program["groups"].value = groups
        vao = scope.track(ctx.vertex_array(program, []))
        if capacity is None:  # a surface crosses about as many cells as a face of the grid has
            capacity = 4 * (nx * ny + ny * nz + nx * nz)
        return gl.transform_feedback(ctx, vao, mode=moderngl.POINTS, vertices=points,
                                     record_dtype=RECORD, capacity=capacity)


def _active_groups_gl(ctx, volume, grid, groups, group_define):
    """The indices of the groups of cells the surface crosses: (int32 buffer, count)."""
    program = gl.program(ctx, vertex="marching_cubes/list_triangles_groups.vert",
                         geometry="marching_cubes/list_triangles_groups.geom",
                         defines={"GROUP": group_define}, varyings=("outgroup",))
    volume.use(0)
    program["density"].value = 0
    program["groups"].value = groups
    program["cells"].value = grid.cells
    total = groups[0] * groups[1] * groups[2]
    with gl.Scope() as scope:
        vao = scope.track(ctx.vertex_array(program, []))
        return gl.transform_feedback(ctx, vao, mode=moderngl.POINTS, vertices=total,
                                     record_dtype=np.int32, capacity=total)


# ---------------------------------------------------------------- pass 3: gen_vertices

@dataclass(frozen=True)
class VertexOptions:
    """How :func:`gen_vertices` places and shades the vertices (validated)."""

    interpolation: str = "linear"
    normals: str = "gradient"
    gradient_step: float = 1.0
    occlusion_rays: int = 0
    occlusion_steps: int = 16
    occlusion_length: float | None = None


def vertex_options(interpolation="linear", normals="gradient", gradient_step=1.0,
                   occlusion_rays=0, occlusion_steps=16, occlusion_length=None) -> VertexOptions:
    """Validate the options of :func:`gen_vertices` (same names and meanings).

    Returns
    -------
    VertexOptions

    Raises
    ------
    ValueError
        An unknown mode, or a number outside its range (the message gives the range).
    """
    choose("interpolation", interpolation, INTERPOLATIONS)
    choose("normals", normals, NORMALS)
    if not 0 < finite("gradient_step", gradient_step) <= 8:
        raise ValueError(f"gradient_step must be a number of cells in (0, 8], got {gradient_step!r}")
    if not (is_integer(occlusion_rays) and 0 <= occlusion_rays <= MAX_RAYS):
        raise ValueError(f"occlusion_rays must be an integer from 0 (off) to {MAX_RAYS}, "
                         f"got {occlusion_rays!r}")
    if not (is_integer(occlusion_steps) and 1 <= occlusion_steps <= 256):
        raise ValueError(f"occlusion_steps must be an integer from 1 to 256, got {occlusion_steps!r}")
    if occlusion_length is not None and not finite("occlusion_length", occlusion_length) > 0:
        raise ValueError(f"occlusion_length must be a positive distance, got {occlusion_length!r}")
    return VertexOptions(interpolation, normals, float(gradient_step), int(occlusion_rays),
                         int(occlusion_steps),
                         None if occlusion_length is None else float(occlusion_length))


def gen_vertices(density, records: np.ndarray | None = None, *, bounds, cells,
                 interpolation: str = "linear", normals: str = "gradient",
                 gradient_step: float = 1.0, occlusion_rays: int = 0, occlusion_steps: int = 16,
                 occlusion_length: float | None = None, library: str = "", seed: int = 1,
                 uniforms: dict | None = None) -> np.ndarray:
    """Pass 3: each record becomes one triangle, by a geometry shader and transform feedback.

    Parameters
    ----------
    density, bounds, cells, library, seed, uniforms
        As in :func:`build_density`.
    records : ndarray of :data:`RECORD`, optional
        The output of :func:`list_triangles`; computed on the GPU when not given.
    interpolation : {"linear", "midpoint"}
        Vertex where the density crosses 0 along the edge, or the edge's middle (Q10).  Each
        edge is interpolated from its lower-index corner, so shared vertices are bit-identical.
    normals : {"gradient", "face"}
        Minus the density gradient by central differences (Q9), or each triangle's own normal.
    gradient_step : float
        Central-difference step, in cells (0 to 8).
    occlusion_rays : int
        Rays per vertex for ambient occlusion, 0 to 64 (Poisson-disc directions over the
        hemisphere above the surface, marched through the density texture); 0 switches it
        off (all 1).
    occlusion_steps : int
        Samples along each ray, 1 to 256.
    occlusion_length : float, optional
        World distance a ray travels (default: 8 cells of the largest spacing).

    Returns
    -------
    ndarray of :data:`VERTEX`, length 3 × number of triangles
        ``position`` (outvert), ``normal`` (outnorm, unit, outward), ``occlusion`` (outocc:
        the fraction of rays that escape, 1 = open sky).

    Raises
    ------
    ValueError, TypeError
        An unknown mode, a number outside its range, records not of :data:`RECORD` or outside
        the grid; and as in :func:`build_density`.
    """
    grid = make_grid(bounds, cells)
    spec = make_density(density, grid, library, seed=seed, uniforms=uniforms)
    options = vertex_options(interpolation, normals, gradient_step, occlusion_rays,
                             occlusion_steps, occlusion_length)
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
        if records is None:
            return surface_gl(ctx, scope, spec, grid, options, read_back=True).vertices
        volume = scope.track(density_texture_gl(ctx, spec, grid))
        buffer = scope.track(ctx.buffer(records.tobytes())) if len(records) else None
        vbo, n = vertices_gl(ctx, volume, grid, buffer, len(records), options)
        if vbo is not None:
            scope.track(vbo)
        return gl.read_records(vbo, n, VERTEX) if n else np.zeros(0, VERTEX)


METHODS = ("transform_feedback", "compute")
"""How passes 2 and 3 run: the lab's geometry shaders with transform feedback, or the compute
path (:mod:`tplib.marching_cubes.compute`, the same triangles; ``compute.auto_method`` picks
by grid size)."""


@dataclass
class Surface:
    """What :func:`surface_gl` made (GL thread; its GL objects belong to the caller's scope).

    Attributes
    ----------
    volume : moderngl.Texture3D or None
        Pass 1, the density at every corner (None where the compute path evaluated the
        density in place: see :func:`surface_gl`).
    buffer : moderngl.Buffer or None
        The vertex buffer of :data:`VERTEX`, to draw (None when there is no triangle, and
        with ``read_back`` on the compute path).
    count : int
        Number of vertices (three per triangle).
    vertices : ndarray of VERTEX or None
        The vertices read back (``read_back=True``).
    records : ndarray of RECORD or None
        Each triangle's cell and edges, read back (``with_records=True``).
    triangles : ndarray of uint32, shape (n_triangles, 3), or None
        With ``welded=True`` on the compute path: each triangle's three indices into
        ``vertices``, which then holds each shared vertex once.
    index_buffer : moderngl.Buffer or None
        With ``indexed=True`` on the compute path: three uint32 indices per triangle into
        ``buffer``, which then holds each shared vertex once (``count`` is still three per
        triangle).
    slabs : tuple
        The compute path's draw order hint (:class:`compute.DrawBuffers`), for ``draw_gl``.
    """

    volume: object
    buffer: object
    count: int
    vertices: np.ndarray | None = None
    records: np.ndarray | None = None
    triangles: np.ndarray | None = None
    index_buffer: object = None
    slabs: tuple = ()


def surface_gl(ctx, scope, spec: Density, grid: Grid, options: VertexOptions, *,
               method: str = "transform_feedback", read_back: bool = False,
               with_records: bool = False, skip_empty: bool = False, instanced: bool = True,
               keep_volume: bool = False, welded: bool = False, indexed: bool = False,
               milliseconds: dict | None = None) -> Surface:
    """Passes 1-3 back to back on the GL thread, every GL object tracked by ``scope``: the one
    chain density → records → vertices that extract, picture, the world and shading run.

    Parameters
    ----------
    method : {"transform_feedback", "compute"}
        See :data:`METHODS`.  The compute path's vertex buffer belongs to its workspace (valid
        until its next call): it is drawn, not tracked.  For a GLSL density with no occlusion
        rays, the compute path skips pass 1: it evaluates the density where it needs a sample
        (the same values), and writing the volume would cost more than the whole extraction.
        It builds the volume with occlusion rays (each ray step would evaluate 8 corners) and
        where :func:`compute.evaluates_in_place` says no.
    read_back : bool
        Read the vertices back as numpy (``Surface.vertices``).
    with_records : bool
        Also read back each triangle's record (needs ``read_back``).
    skip_empty : bool
        As in :func:`triangle_records_gl` (transform feedback; the compute path always skips
        empty space).
    instanced : bool
        As in :func:`build_density`.
    keep_volume : bool
        Make the density texture (``Surface.volume``) on the compute path too.
    welded : bool
        With ``read_back``: what the caller needs to weld the mesh.  The compute path with
        gradient normals reads back its own welded mesh (``Surface.triangles``,
        :func:`compute.mesh_gl`, each vertex once); otherwise the records come back too (as
        with ``with_records``), to weld by grid edge.
    indexed : bool
        Without ``read_back``, on the compute path with gradient normals: leave the welded
        mesh on the GPU (``Surface.index_buffer``), cheaper to make than three vertex records
        per triangle and drawn as fast.  Not for the wireframe, whose barycentric coordinates
        need a vertex per triangle corner.  Otherwise ignored.
    milliseconds : dict, optional
        Filled with each pass's time (``ctx.finish()`` inside the timing): ``build_density``
        (not when the compute path evaluates the density in place), then ``list_triangles``
        and ``gen_vertices``, or one compute entry (which includes its read-back).

    Returns
    -------
    Surface
    """
    from . import compute  # compute builds on this module's records and options

    if (with_records or welded) and not read_back:
        raise ValueError("with_records and welded need read_back=True")
    choose("method", method, METHODS)
    if welded and not (method == "compute" and options.normals == "gradient"):
        with_records = True  # no welded mesh of its own: the caller welds by the records
    clock = _Clock(ctx, milliseconds)
    in_place = (method == "compute" and not keep_volume and options.occlusion_rays == 0
                and compute.evaluates_in_place(spec))
    if in_place:
        try:
            return _compute_surface(ctx, spec, None, grid, options, read_back, with_records,
                                    welded, indexed, clock)
        except gl.ShaderError:
            # a name of the student's that the compute passes use too: take the texture (its
            # pass reports the error on the student's line if the code is wrong)
            compute.refuse_in_place(spec)
    volume = scope.track(density_texture_gl(ctx, spec, grid, instanced=instanced))
    clock("build_density")
    if method == "compute":
        return _compute_surface(ctx, volume, volume, grid, options, read_back, with_records,
                                welded, indexed, clock)
    records, count = triangle_records_gl(ctx, volume, grid, skip_empty=skip_empty)
    scope.track(records)
    clock("list_triangles")
    vbo, n = vertices_gl(ctx, volume, grid, records, count, options)
    if vbo is not None:
        scope.track(vbo)
    clock("gen_vertices")
    if not read_back:
        return Surface(volume, vbo, n)
    vertices = gl.read_records(vbo, n, VERTEX) if n else np.zeros(0, VERTEX)
    table = gl.read_records(records, count, RECORD) if with_records else None
    return Surface(volume, vbo, n, vertices, table)


def _compute_surface(ctx, density, volume, grid, options, read_back, with_records, welded,
                     indexed, clock) -> Surface:
    """The compute path's half of :func:`surface_gl`, from the texture or the formula."""
    from . import compute

    if welded and not with_records:
        vertices, triangles = compute.mesh_gl(ctx, density, grid, options)
        clock("compute (list_triangles + gen_vertices)")
        return Surface(volume, None, 3 * len(triangles), vertices, None, triangles)
    if read_back:
        out = compute.triangles_gl(ctx, density, grid, options, with_records=with_records)
        vertices, records = out if with_records else (out, None)
        clock("compute (list_triangles + gen_vertices)")
        return Surface(volume, None, len(vertices), vertices, records)
    indexed = indexed and options.normals == "gradient"
    drawn = compute.vertex_buffer_gl(ctx, density, grid, options, indexed=indexed)
    clock("compute (list_triangles + gen_vertices)")
    return Surface(volume, drawn.vertices, drawn.count, index_buffer=drawn.indices,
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


def vertices_gl(ctx, volume, grid: Grid, records, count: int, options: VertexOptions,
                exercise: dict | None = None):
    """Pass 3 on the GL thread: (buffer of :data:`VERTEX`, vertex count), or (None, 0) for no
    record.  The caller releases the buffer.  ``exercise`` is a student's code for the
    ``edge_interpolation`` (Q10) or ``gradient_normal`` (Q9) block of ``vertex.glsl``."""
    if count == 0:
        return None, 0
    program = gl.program(ctx, vertex="marching_cubes/gen_vertices.vert",
                         geometry="marching_cubes/gen_vertices.geom",
                         defines=vertex_defines(options),
                         varyings=("outvert", "outnorm", "outocc"), snippets=exercise)
    use_density_texture(program, volume)
    set_grid_uniforms(program, grid)
    set_vertex_uniforms(program, grid, options)
    with gl.Scope() as scope:
        vao = scope.track(ctx.vertex_array(program, [(records, "3i 3i", "in_tripos", "in_triedge")]))
        return gl.transform_feedback(ctx, vao, mode=moderngl.POINTS, vertices=count,
                                     record_dtype=VERTEX, vertices_per_primitive=3,
                                     capacity=3 * count)


def vertex_defines(options: VertexOptions) -> dict:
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


def set_vertex_uniforms(program, grid: Grid, options: VertexOptions) -> None:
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


# ---------------------------------------------------------------- pass 4: render

UPS = ("y", "z")
# world → the camera's frame, whose up axis is y: "z" shows the z axis upward (the composite's
# pillars stand along z), "y" leaves the world as it is (a permutation of the axes)
_TURN = {"y": np.eye(3), "z": np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])}
COLOUR = (0.3, 0.27, 0.24)
BACKGROUND = (0.16, 0.17, 0.2)


@dataclass(frozen=True)
class Camera:
    """An orbit camera around ``target``: yaw and pitch in degrees, distance in world units,
    ``up`` the world axis drawn upward ("y" or "z")."""

    yaw: float = 30.0
    pitch: float = 25.0
    distance: float | None = None
    target: tuple[float, float, float] | None = None
    fov: float = 40.0
    up: str = "y"

    def matrices(self, lo, hi, aspect):
        """(model-view-projection matrix, eye position in world coordinates) for a picture of
        the box ``lo``..``hi`` (world coordinates) with width / height = ``aspect``."""
        turn = _TURN[self.up]
        lo, hi = turn @ np.asarray(lo, float), turn @ np.asarray(hi, float)
        lo, hi = np.minimum(lo, hi), np.maximum(lo, hi)
        target = (lo + hi) / 2 if self.target is None else turn @ np.asarray(self.target, float)
        radius = max(np.linalg.norm(hi - lo) / 2, 1e-6)
        distance = self.distance or radius / math.sin(math.radians(self.fov) / 2) * 0.9
        yaw, pitch = math.radians(self.yaw), math.radians(self.pitch)
        eye = target + distance * np.array([math.cos(pitch) * math.sin(yaw), math.sin(pitch),
                                            math.cos(pitch) * math.cos(yaw)])
        forward = target - eye
        forward /= np.linalg.norm(forward)
        up = np.array([0.0, 1.0, 0.0]) if abs(forward[1]) < 0.999 else np.array([0.0, 0.0, -1.0])
        right = np.cross(forward, up)
        right /= np.linalg.norm(right)
        up = np.cross(right, forward)
        view = np.eye(4)
        view[0, :3], view[1, :3], view[2, :3] = right, up, -forward
        view[:3, 3] = -view[:3, :3] @ eye
        near, far = max(distance - 2 * radius, distance * 0.01), distance + 2 * radius
        f = 1.0 / math.tan(math.radians(self.fov) / 2)
        proj = np.zeros((4, 4))
        proj[0, 0], proj[1, 1] = f / aspect, f
        proj[2, 2], proj[2, 3] = (far + near) / (near - far), 2 * far * near / (near - far)
        proj[3, 2] = -1.0
        to_camera = np.eye(4)
        to_camera[:3, :3] = turn
        return proj @ view @ to_camera, turn.T @ eye


def light_direction(eye, up: str = "y") -> np.ndarray:
    """The unit direction towards the light of :func:`render`: above (along ``up``) and behind
    the eye."""
    eye = np.asarray(eye, float)
    light = eye + _TURN[up].T @ np.array([0.3, 1.0, 0.2]) * np.linalg.norm(eye)
    return light / np.linalg.norm(light)


@dataclass(frozen=True)
class Style:
    """How :func:`draw_gl` shades the triangles (the keywords of :func:`render`, validated;
    ``texture`` None: :func:`tplib.marching_cubes.textures.default_texture`)."""

    texturing: str = "none"
    occlusion: bool = True
    wireframe: bool = False
    texture: np.ndarray | None = None
    texture_scale: float = 1.0
    sharpness: float = 1.0
    colour: tuple[float, float, float] = COLOUR
    background: tuple[float, float, float] = BACKGROUND


def render(vertices, *, size=(512, 512), yaw: float = 30.0, pitch: float = 25.0,
           distance: float | None = None, target=None, up: str = "y", texturing: str = "none",
           occlusion: bool = True, wireframe: bool = False, texture: np.ndarray | None = None,
           texture_scale: float = 1.0, sharpness: float = 1.0, colour=COLOUR,
           background=BACKGROUND) -> np.ndarray:
    """Pass 4: draw the triangles offscreen with the report's shading (Q12).

    ``colour = occ² · (texture · 0.8 + 0.6 · diffuse + 0.3 · specular)``, the texture being
    the plain ``colour``, one projection of ``texture`` or three blended
    (``shaders/marching_cubes/render.frag``); a white light above and behind the eye.

    Parameters
    ----------
    vertices : ndarray of :data:`VERTEX` or pyvista.PolyData
        Triangles as :func:`gen_vertices` makes them (3 vertices each), or a mesh from
        :func:`tplib.marching_cubes.extract`.
    size : (width, height)
        8 to 4096 pixels each.
    yaw, pitch : float
        Camera angles in degrees around the target (yaw about the up axis, pitch above it,
        from -89 to 89).
    distance : float, optional
        Camera distance in world units (default: the mesh fills the picture).
    target : 3 floats, optional
        The point looked at (default: the centre of the mesh's bounding box).
    up : {"y", "z"}
        The world axis drawn upward (the composite's pillars stand along z).
    texturing : {"none", "naive", "triplanar", "weights"}
        Plain ``colour``; the texture at ``(x, y)`` (the naive projection along z: it stretches
        on steep faces); the three projections ``yz``, ``xz``, ``xy`` blended by the triplanar
        weights ``|n|^k / Σ|n|^k`` (Q12); or those weights shown as RGB (red: the yz
        projection, green: xz, blue: xy; unlit).
    occlusion : bool
        Multiply by occ² (the vertices' ambient occlusion; 1 where it was not computed).
    wireframe : bool
        Draw the triangle edges.
    texture : ndarray (h, w, 3 or 4) uint8, optional
        The picture tiled over the surface (default:
        :func:`tplib.marching_cubes.textures.default_texture`, a procedural rock).
    texture_scale : float
        World units per texture tile (positive).
    sharpness : float
        Exponent k of the triplanar weights, 1 (the lab's ``|n| / Σ|n|``) to 64; larger values
        narrow the blend zones.
    colour, background : 3 floats in 0..1
        The surface's colour without texture, and the background's.

    Returns
    -------
    ndarray (height, width, 4), uint8
        A picture saying "no surface" when there is no triangle.

    Raises
    ------
    ValueError, TypeError
        An unknown texturing or up axis, a size outside 8 to 4096, pitch outside -89 to 89, a
        number or colour outside its range, a texture that is not a uint8 image, vertices not
        from :func:`gen_vertices` or a mesh.
    """
    choose("texturing", texturing, TEXTURINGS)
    choose("up", up, UPS)
    width, height = picture_size(size)
    data = _as_vertices(vertices)
    yaw, pitch, distance, texture_scale, sharpness = view_numbers(yaw, pitch, distance,
                                                                  texture_scale, sharpness)
    if target is not None:
        target = vector3("target", target)
    style = Style(texturing, bool(occlusion), bool(wireframe),
                  None if texture is None else _check_texture(texture), texture_scale, sharpness,
                  vector3("colour", colour, 0.0, 1.0), vector3("background", background, 0.0, 1.0))
    if len(data) == 0:
        return no_surface_picture(width, height)
    lo, hi = data["position"].min(axis=0), data["position"].max(axis=0)
    mvp, eye = Camera(yaw, pitch, distance, target, up=up).matrices(lo, hi, width / height)
    return gl.call(_render_gl, np.ascontiguousarray(data), mvp, eye, light_direction(eye, up),
                   (width, height), style)


def view_numbers(yaw, pitch, distance, texture_scale, sharpness):
    """Validate the numbers of a view (the keywords of :func:`render`).

    Returns
    -------
    (yaw, pitch, distance or None, texture_scale, sharpness) as floats

    Raises
    ------
    ValueError
        A value that is not a finite number; pitch outside -89 to 89 degrees; distance or
        texture_scale not positive; sharpness outside 1 to 64.
    """
    yaw = finite("yaw", yaw)
    pitch = in_range("pitch", pitch, -89.0, 89.0, " degrees")
    texture_scale = finite("texture_scale", texture_scale)
    if texture_scale <= 0:
        raise ValueError(f"texture_scale must be positive, got {texture_scale}")
    if distance is not None:
        distance = finite("distance", distance)
        if distance <= 0:
            raise ValueError(f"distance must be positive (world units), got {distance!r}")
    sharpness = in_range("sharpness", sharpness, 1.0, 64.0)
    return yaw, pitch, distance, texture_scale, sharpness


def picture_size(size) -> tuple[int, int]:
    """Validate a picture size: (width, height), 8 to 4096 pixels each.

    Raises
    ------
    ValueError
        Not two integers, or one outside 8 to 4096.
    """
    try:
        width, height = (int(s) for s in size)
    except (TypeError, ValueError):
        raise ValueError(f"size must be (width, height), got {size!r}") from None
    if not (8 <= width <= 4096 and 8 <= height <= 4096):
        raise ValueError(f"size must be from 8 to 4096 pixels each way, got {size!r}")
    return width, height


def _as_vertices(vertices) -> np.ndarray:
    if isinstance(vertices, np.ndarray):
        if vertices.dtype != VERTEX:
            raise TypeError(f"vertices must be the array gen_vertices returns (dtype {VERTEX}), "
                            f"got {vertices.dtype}")
        if len(vertices) % 3:
            raise ValueError(f"vertices come in threes (one triangle each), got {len(vertices)}")
        return vertices
    if hasattr(vertices, "faces") and hasattr(vertices, "point_data"):  # a pyvista mesh
        from .extract import mesh_vertices
        return mesh_vertices(vertices)
    raise TypeError(f"render needs gen_vertices' array or an extracted pyvista mesh, "
                    f"got {type(vertices).__name__}")


def _check_texture(texture):
    texture = np.asarray(texture)
    if texture.dtype != np.uint8 or texture.ndim != 3 or texture.shape[2] not in (3, 4):
        raise ValueError(f"texture must be a uint8 image (h, w, 3 or 4), got {texture.dtype} "
                         f"{texture.shape}")
    return np.ascontiguousarray(texture[..., :3])


def no_surface_picture(width: int, height: int) -> np.ndarray:
    """The picture of an empty mesh: grey with the words "no surface"."""
    from PIL import Image, ImageDraw

    image = Image.new("RGBA", (width, height), (40, 40, 48, 255))
    draw = ImageDraw.Draw(image)
    text = "no surface"
    box = draw.textbbox((0, 0), text)
    draw.text(((width - box[2]) / 2, (height - box[3]) / 2), text, fill=(230, 230, 230, 255))
    return np.asarray(image)




def render_program(ctx, texturing: str, exercise: dict | None = None):
    """The program of pass 4; ``exercise`` is a student's code for its ``triplanar_blend``
    block (Q12)."""
    return gl.program(ctx, vertex="marching_cubes/render.vert", fragment="marching_cubes/render.frag",
                      defines={"TEXTURING": TEXTURINGS.index(texturing)}, snippets=exercise)


def _render_gl(ctx, data, mvp, eye, light, size, style):
    with gl.Scope() as scope:
        vbo = scope.track(ctx.buffer(data.tobytes()))
        return draw_gl(ctx, scope, vbo, len(data), mvp, eye, light, size, style)


def draw_gl(ctx, scope, vbo, count, mvp, eye, light, size, style: Style = Style(),
            index_buffer=None, slabs=(), exercise: dict | None = None):
    """Draw ``count`` vertices of :data:`VERTEX` from ``vbo`` (GL thread) → picture.

    With ``index_buffer`` (uint32, three per triangle), ``count`` indices into ``vbo``; the
    wireframe needs a vertex per triangle corner, so it refuses an index buffer.  With
    ``slabs`` (``(z_low, z_high, first, count)`` ranges covering the ``count`` vertices,
    :class:`compute.DrawBuffers`), the ranges nearest the eye along z are drawn first: the
    same picture, sooner.

    ``mvp`` and ``eye`` from :meth:`Camera.matrices`, ``light`` from :func:`light_direction`;
    the GL objects made here are tracked by ``scope``; ``exercise`` as for
    :func:`render_program`.
    """
    if index_buffer is not None and style.wireframe:
        raise ValueError("the wireframe takes its barycentric coordinates from the vertex "
                         "order: draw three vertices per triangle, not an index buffer")
    program = render_program(ctx, style.texturing, exercise)
    if "surface_texture" in program:  # "none" and "weights" sample no texture
        tile = default_texture() if style.texture is None else style.texture
        texture = scope.track(ctx.texture((tile.shape[1], tile.shape[0]), 3,
                                          np.ascontiguousarray(tile).tobytes()))
        texture.build_mipmaps()  # trilinear filtering
        texture.use(0)
        program["surface_texture"].value = 0
    gl.set_uniforms(program, {
        "mvp": tuple(np.asarray(mvp, np.float32).T.ravel()), "eye": tuple(map(float, eye)),
        "light_dir": tuple(map(float, light)), "base_colour": style.colour,
        "texture_scale": style.texture_scale, "sharpness": style.sharpness,
        "use_occlusion": style.occlusion, "wireframe": style.wireframe})
    # an attribute a texturing does not read (the occlusion of "weights") is optimised away:
    # skip its bytes instead
    layout = (("in_vert", "3f", "12x"), ("in_norm", "3f", "12x"), ("in_occ", "1f", "4x"))
    used = [name for name, _, _ in layout if name in program]
    fmt = " ".join(kind if name in used else skip for name, kind, skip in layout)
    vao = scope.track(ctx.vertex_array(program, [(vbo, fmt, *used)], index_buffer=index_buffer,
                                       index_element_size=4))

    ranges = [(0, count)]
    if slabs:
        def distance(slab):  # from the eye to the slab, along z
            z_low, z_high = slab[0], slab[1]
            return max(z_low - eye[2], eye[2] - z_high, 0.0)
        ranges = [(first, n) for _, _, first, n in sorted(slabs, key=distance)]

    def draw():
        ctx.enable(moderngl.DEPTH_TEST)
        try:
            for first, n in ranges:
                vao.render(moderngl.TRIANGLES, vertices=n, first=first)
        finally:
            ctx.disable(moderngl.DEPTH_TEST)

    return gl.render_pass(ctx, draw, size, clear=tuple(style.background) + (1.0,))
