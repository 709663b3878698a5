"""The fast path: marching cubes in compute shaders, the same triangles as the lab's passes.

The lab's teaching path (``list_triangles`` + ``gen_vertices``, geometry shaders and transform
feedback) visits every cell with a geometry-shader invocation, which llvmpipe runs slowly.
This path does the same work in compute passes (``shaders/marching_cubes/compute/``):

1. ``signs.comp``     classify, part 1: one invocation per 32 samples of a row packs their
                      inside/outside bits into one uint; each density sample is read once,
                      from the density texture or, for a GLSL density, evaluated in place.
2. ``count.comp``     classify, part 2: one invocation per word of sign bits counts, with bit
                      operations, the grid edges the surface cuts there (the vertices) and the
                      triangles of the cut cells of the 32-cell *segment* starting there.
3. ``scan_reduce`` +  compact: exclusive prefix sums of both counts (runs of 64 values summed,
   ``scan_down``      the run sums scanned, each run rewritten from its offset), so each word
                      and segment knows where its vertices and triangles go: no atomic counter.
4. ``records.comp``   one record per cut edge and one per triangle, each at its offset.
5. ``vertices.comp``  one invocation per cut edge computes its vertex once (GPU Gems 3's third
                      method; flying edges does the same): position, gradient normal, occlusion.
6. ``generate.comp``  one invocation per triangle finds its three vertices by their edges and
                      writes the three vertex records ``gen_vertices`` would capture
                      (:func:`triangles_gl`, :func:`vertex_buffer_gl`), or only their three
                      indices: the welded mesh of :func:`mesh_gl`.

The density comes either as build_density's texture or as the GLSL density itself
(``compute/density.glsl``): then no volume is written at all -- each pass that needs a sample
evaluates the function there (the corner values are build_density's, so the triangles are the
same; the trilinear lookups of the gradient are written out over eight corners).  Writing the
float volume can cost more than the whole extraction (``benchmarks/README.md``);
``surface_gl`` takes this way for GLSL densities without occlusion rays (a ray step would
evaluate eight corners).

Passes 5 and 6 give every SIMD lane the same work, which is what makes them fast on llvmpipe
(a 1-invocation-per-cell pass with an atomic counter is much slower: ``benchmarks/README.md``).

The triangles are those of the transform-feedback path: same tables, same case rule
(corner inside when density >= 0), same vertex formulas (``shaders/marching_cubes/include/vertex.glsl``,
which ``gen_vertices.geom`` includes too), in the same order (cells in x-fastest order, a
cell's triangles in table order): positions are bit-identical, normals agree to about 1e-6.

Storage blocks are capped (llvmpipe: 128 MiB), so passes 4 and 6 run in chunks of at most
``chunk_bytes`` of triangles, each chunk read back (or copied) before the next: never
truncated.  The shared vertices must fit one block (4.7 million vertices on llvmpipe, about
9 million triangles); a larger surface is refused with a clear error.

When it pays
------------
:func:`tplib.marching_cubes.chain.auto_method` says which path to use for a grid; the measurement
is in ``benchmarks/README.md``.
"""
from __future__ import annotations

import re
from typing import NamedTuple

import numpy as np

from tplib import gl
from tplib.marching_cubes import tables
from tplib.marching_cubes.passes.build_density import non_finite_counter, raise_if_non_finite, set_density_uniforms
from tplib.marching_cubes.densities import noise as _noise
from tplib.marching_cubes.passes.gen_vertices import (VERTEX, VertexOptions, set_grid_uniforms, set_vertex_uniforms,
                            use_density_texture, vertex_defines)
from tplib.marching_cubes.grid import Density, Grid, too_big_advice
from tplib.marching_cubes.passes import list_triangles as _list_triangles
from tplib.marching_cubes.passes.list_triangles import RECORD, max_triangles

_LOCAL = 64          # invocations per work group of the passes over a flat index
_SCAN_RUN = 64       # values one invocation of the prefix sum adds up
_MAX_GROUPS = 65535  # work groups per dispatch dimension guaranteed by GL
_TRIANGLE_BYTES = 3 * VERTEX.itemsize  # three vertex records
_INDICES_BYTES = 3 * 4  # three uint32 vertex indices
_RECORD_BYTES = 8  # (x | y << 16, case | triangle number << 8 | z << 11)

def triangles_gl(ctx, density, grid: Grid, options: VertexOptions, *,
                 chunk_bytes: int | None = None, with_records: bool = False):
    """Passes 2 and 3 of the lab by the compute path, on the GL thread, read back as numpy.

    The counterpart of ``triangle_records_gl`` followed by ``vertices_gl``
    (:mod:`tplib.marching_cubes.passes.list_triangles`, :mod:`~tplib.marching_cubes.passes.gen_vertices`): the same triangles in the same order, the same
    vertex records.

    Parameters
    ----------
    ctx : moderngl.Context
    density : moderngl.Texture3D or Density
        The density at every corner, size ``grid.corners`` (``density_texture_gl``), or a GLSL
        density (``make_density``), evaluated in place wherever a sample is needed: no volume
        is written.  Both give the same triangles.
    grid : Grid
    options : VertexOptions
        Interpolation, normals, gradient step and occlusion rays, as for ``gen_vertices``.
    chunk_bytes : int, optional
        Largest output buffer; default the context's shader-storage block limit (llvmpipe:
        128 MiB).  A larger output is made in several chunks, never truncated.
    with_records : bool
        Also return each triangle's record (to weld the mesh by grid edge).

    Returns
    -------
    vertices : ndarray of VERTEX, shape (3 * n_triangles,)
        Three consecutive vertices per triangle, counter-clockwise seen from outside.
    records : ndarray of RECORD, shape (n_triangles,)
        Only with ``with_records``: each triangle's cell and edges, as ``list_triangles``
        gives them.
    """
    run = _Extraction(ctx, density, grid, options, chunk_bytes)
    vertices = np.empty(3 * run.total, VERTEX)
    packed = np.empty((run.total, 2), np.uint32)
    for first, n, out, records in run.chunks():
        gl.rawgl.finish()  # the chunk's passes run here, GIL released, not inside read_into
        out.read_into(vertices[3 * first:3 * (first + n)], size=n * _TRIANGLE_BYTES)
        if with_records:
            records.read_into(packed[first:first + n], size=n * _RECORD_BYTES)
    return (vertices, _records(packed)) if with_records else vertices


def vertex_buffer_gl(ctx, density, grid: Grid, options: VertexOptions, *,
                     chunk_bytes: int | None = None, indexed: bool = False):
    """The compute path's vertices left on the GPU, to draw them with no read-back.

    ``density`` as for :func:`triangles_gl`.  With ``indexed`` (gradient normals only), the
    welded mesh of :func:`mesh_gl` instead: each vertex once, and an index buffer of three
    vertex indices per triangle (pass 6 then writes 12 bytes per triangle, not 84).

    Returns
    -------
    DrawBuffers
        The buffers belong to the compute path's workspace, valid until its next call: draw
        them, do not release them.
    """
    if indexed and options.normals != "gradient":
        raise ValueError("indexed=True shares each vertex between triangles, so it needs "
                         f"normals='gradient', got normals={options.normals!r}")
    run = _Extraction(ctx, density, grid, options, chunk_bytes, indices=indexed)
    if run.total == 0:
        return DrawBuffers(None, None, 0, ())
    slabs = run.slabs()
    if run.total <= run.per_chunk:
        (_, _, out, _), = run.chunks()
        whole = out
    else:
        # A vertex or index buffer has no storage-block limit: gather the chunks into one.
        whole = _workspace(ctx, f"whole {'index' if indexed else 'vertex'} buffer",
                           run.total * run.output_bytes)
        for first, n, out, _ in run.chunks():
            ctx.copy_buffer(whole, out, n * run.output_bytes, 0, first * run.output_bytes)
    if indexed:
        return DrawBuffers(run.shared, whole, 3 * run.total, slabs)
    return DrawBuffers(whole, None, 3 * run.total, slabs)


class DrawBuffers(NamedTuple):
    """What :func:`vertex_buffer_gl` leaves on the GPU for ``draw_gl``.

    Attributes
    ----------
    vertices : moderngl.Buffer or None
        :data:`VERTEX` records (None for no surface).
    indices : moderngl.Buffer or None
        Three uint32 vertex indices per triangle (``indexed=True`` only).
    count : int
        Vertices (or indices) to draw, three per triangle.
    slabs : tuple of (z_low, z_high, first, count)
        The triangles come in cell order, z slowest: each slab of :data:`DRAW_SLABS` is a
        range of them (``first`` and ``count`` in vertices, as ``count``) between two world
        z.  Drawing the slabs nearest the eye along z first lets the depth test reject hidden
        fragments before they are shaded (llvmpipe tests depth early): the same picture,
        sooner for the default camera, which looks mostly along z (for a camera looking
        along x or y the order gains nothing, and costs nothing; ``benchmarks/README.md``).
    """

    vertices: object
    indices: object
    count: int
    slabs: tuple


DRAW_SLABS = 16


def mesh_gl(ctx, density, grid: Grid, options: VertexOptions, *,
            chunk_bytes: int | None = None):
    """The compute path's welded mesh, read back as numpy: every vertex once, as pass 5 made
    it for all the triangles around its grid edge, and three vertex indices per triangle.

    The same triangles as :func:`triangles_gl` in the same order
    (``vertices[triangles]`` is its output), at a fraction of the read-back: a vertex is
    shared by about six triangles.  ``density`` and ``chunk_bytes`` as for
    :func:`triangles_gl`.

    Returns
    -------
    vertices : ndarray of VERTEX, shape (n_vertices,)
    triangles : ndarray of uint32, shape (n_triangles, 3)
        Counter-clockwise seen from outside.

    Raises
    ------
    ValueError
        ``options.normals`` is not ``"gradient"``: a face normal belongs to one triangle, so
        its vertices cannot be shared (use :func:`triangles_gl`).
    """
    if options.normals != "gradient":
        raise ValueError(f"a welded mesh shares each vertex between triangles, so it needs "
                         f"normals='gradient', got normals={options.normals!r}; use "
                         "triangles_gl for face normals")
    run = _Extraction(ctx, density, grid, options, chunk_bytes, indices=True)
    triangles = np.empty((run.total, 3), np.uint32)
    for first, n, out, _ in run.chunks():
        gl.rawgl.finish()  # the chunk's passes run here, GIL released, not inside read_into
        out.read_into(triangles[first:first + n], size=n * _INDICES_BYTES)
    vertices = np.empty(run.vertices, VERTEX)
    if run.total:
        run.shared.read_into(vertices, size=run.vertices * VERTEX.itemsize)
    return vertices, triangles


class _Extraction:
    """One extraction: passes 1-3 run at construction (``total`` triangles, ``vertices``
    shared vertices), passes 4-6 in :meth:`chunks`, chunk by chunk.  With ``indices``, pass 6
    writes each triangle's three vertex indices into the shared vertices (``shared``) instead
    of its three vertex records."""

    def __init__(self, ctx, density, grid: Grid, options: VertexOptions, chunk_bytes,
                 indices: bool = False):
        cells, samples = grid.cells, grid.corners
        block_limit = gl.limits().max_shader_storage_block_size
        chunk_bytes = block_limit if chunk_bytes is None else min(int(chunk_bytes), block_limit)
        self.output_bytes = _INDICES_BYTES if indices else _TRIANGLE_BYTES
        per_triangle = max(self.output_bytes, _RECORD_BYTES)  # the larger of pass 6's buffers
        self.chunk_triangles = chunk_bytes // per_triangle
        if self.chunk_triangles < 1:
            raise ValueError(f"chunk_bytes must hold at least one triangle ({per_triangle} "
                             f"bytes), got {chunk_bytes}")
        words = (samples[0] + 31) // 32
        segments = (cells[0] + 31) // 32
        n_words = words * samples[1] * samples[2]
        n_segments = segments * cells[1] * cells[2]
        if 4 * max(n_words, n_segments) > block_limit:
            raise ValueError(f"a grid of {cells} cells is too large for the compute path "
                             f"(its bookkeeping exceeds a storage block of {block_limit} "
                             "bytes); use method='transform_feedback' or fewer cells")
        vertex_pass = {"LOCAL_SIZE": _LOCAL, **vertex_defines(options)}
        # the passes that read the density (compute/density.glsl) take it as a texture or as
        # the formula itself
        if isinstance(density, Density):
            snippets = {"density": density.glsl, "library": density.library}
            source_defines = {"DENSITY_FORMULA": 1}
        else:
            snippets, source_defines = _NO_FORMULA, {}
        programs = {name: gl.compute(ctx, f"marching_cubes/compute/{name}.comp")
                    for name in ("count", "records")}
        for name in ("scan_reduce", "scan_down"):
            programs[name] = gl.compute(ctx, f"marching_cubes/compute/{name}.comp",
                                        defines={"LOCAL_SIZE": _LOCAL, "SCAN_RUN": _SCAN_RUN})
        programs["signs"] = gl.compute(ctx, "marching_cubes/compute/signs.comp",
                                       snippets=snippets,
                                       defines={"LOCAL_SIZE": _LOCAL, **source_defines})
        for name, extra in (("vertices", {}), ("generate", {"OUTPUT_INDICES": int(indices)})):
            programs[name] = gl.compute(ctx, f"marching_cubes/compute/{name}.comp",
                                        snippets=snippets,
                                        defines={**vertex_pass, **source_defines, **extra})
        self.ctx, self.density, self.grid, self.options = ctx, density, grid, options
        self.programs = programs
        self.word_rows = (words, samples[1], samples[2])
        self.uniforms = {"cells": cells, "words": words, "segments": segments,
                         "corner_offset": tables.CORNERS}
        self.signs = _workspace(ctx, "signs", 4 * n_words)
        self.counts = _workspace(ctx, "triangle counts", 4 * n_segments)
        self.vertex_counts = _workspace(ctx, "vertex counts", 4 * n_words)
        self.count_table = _table(ctx, "triangle count table", tables.triangle_counts())
        self.edge_table = _table(ctx, "triangle table", tables.triangle_table())

        _bind_density(ctx, programs["signs"], density, grid)
        self.signs.bind_to_storage_buffer(0)
        if isinstance(density, Density):  # evaluated here first: count NaN/inf samples here
            counter = non_finite_counter(ctx)
            counter.bind_to_storage_buffer(1)
        _dispatch(ctx, programs["signs"], n_words, self.uniforms)
        if isinstance(density, Density):
            raise_if_non_finite(counter, grid)
        self.counts.bind_to_storage_buffer(1)
        self.count_table.bind_to_storage_buffer(2)
        self.vertex_counts.bind_to_storage_buffer(7)
        _over_rows(ctx, programs["count"], self.word_rows, self.uniforms)
        self.total = _prefix_sum(ctx, programs, self.counts, n_segments)
        self.vertices = _prefix_sum(ctx, programs, self.vertex_counts, n_words)
        self.per_chunk = max(1, min(self.total, self.chunk_triangles))
        self.segments_per_slice = segments * cells[1]
        if self.vertices * VERTEX.itemsize > block_limit:
            other = "transform_feedback" if self.total <= max_triangles(grid) else None
            held = block_limit // VERTEX.itemsize
            raise ValueError(f"the surface has {self.vertices} vertices, more than one storage "
                             f"block of {block_limit} bytes holds ({held}); "
                             + too_big_advice(grid, self.vertices, held, other))

    def slabs(self) -> tuple:
        """Split the triangles into :data:`DRAW_SLABS` slabs of cell slices along z (read
        from the prefix sum of the triangle counts): ``(z_low, z_high, first vertex,
        vertices)``."""
        count = DRAW_SLABS
        nz, lo, step = self.grid.cells[2], self.grid.lo[2], self.grid.spacing[2]
        cuts = sorted({round(i * nz / count) for i in range(count + 1)})
        firsts = []
        gl.rawgl.finish()  # the wait for the passes, GIL released (moderngl's read keeps it)
        for z in cuts[:-1]:  # the exclusive prefix sum at each slab's first segment
            at = 4 * z * self.segments_per_slice
            firsts.append(int(np.frombuffer(self.counts.read(size=4, offset=at), np.uint32)[0]))
        firsts.append(self.total)
        return tuple((lo + z0 * step, lo + z1 * step, 3 * a, 3 * (b - a))
                     for z0, z1, a, b in zip(cuts, cuts[1:], firsts, firsts[1:]) if b > a)

    def chunks(self):
        """Yield ``(first triangle, triangles, vertex buffer, record buffer)`` per chunk; the
        buffers are overwritten by the next chunk."""
        ctx, programs = self.ctx, self.programs
        records = _workspace(ctx, "records", self.per_chunk * _RECORD_BYTES)
        out = _workspace(ctx, "vertices", self.per_chunk * self.output_bytes)
        vertex_records = _workspace(ctx, "vertex records", self.vertices * _RECORD_BYTES)
        shared = self.shared = _workspace(ctx, "shared vertices",
                                          self.vertices * VERTEX.itemsize)
        for name in ("vertices", "generate"):
            _bind_density(ctx, programs[name], self.density, self.grid)
            set_vertex_uniforms(programs[name], self.grid, self.options)
        gl.set_uniforms(programs["generate"], dict(self.uniforms, edge_corners=tables.EDGE_CORNERS,
                                        edge_axis=tables.EDGE_AXIS))
        for first in range(0, self.total, self.per_chunk):
            n = min(self.per_chunk, self.total - first)
            self.signs.bind_to_storage_buffer(0)
            self.counts.bind_to_storage_buffer(1)
            self.count_table.bind_to_storage_buffer(2)
            records.bind_to_storage_buffer(3)
            vertex_records.bind_to_storage_buffer(6)
            self.vertex_counts.bind_to_storage_buffer(7)  # now the vertex offsets
            _over_rows(ctx, programs["records"], self.word_rows,
                       dict(self.uniforms, first_triangle=first, chunk_triangles=self.per_chunk,
                            total_triangles=self.total, total_vertices=self.vertices,
                            write_vertices=first == 0))
            if first == 0:
                shared.bind_to_storage_buffer(4)
                _dispatch(ctx, programs["vertices"], self.vertices, {})
            out.bind_to_storage_buffer(4)
            self.edge_table.bind_to_storage_buffer(5)
            shared.bind_to_storage_buffer(6)
            _dispatch(ctx, programs["generate"], n, {})
            yield first, n, out, records


_NO_FORMULA = {"density": "return 0.0;  // not called: the samples come from the texture",
               "library": ""}


_IMPLICIT_LOD = re.compile(r"\btexture(?:Proj)?(?:Offset)?\s*\(")
_NOT_IN_PLACE: dict = {}  # (code, library) -> why, for densities refused in place (LRU)


IN_PLACE_MAX_CHARS = 4000
"""Longer densities take pass 1's texture on the compute path: in place, 15 kB compiled in 26 s
against 2.7 s for pass 1 (benchmarks/bench_limits.py); the lab's longest density is 1.2 kB."""


def compute_holds(grid: Grid, triangles: int) -> bool:
    """Whether the compute path holds a surface of ``triangles`` on ``grid`` for certain: its
    bookkeeping fits a storage block, and so would every vertex unwelded (three a triangle)."""
    block_limit = gl.limits().max_shader_storage_block_size
    words = (grid.corners[0] + 31) // 32 * grid.corners[1] * grid.corners[2]
    segments = (grid.cells[0] + 31) // 32 * grid.cells[1] * grid.cells[2]
    return (4 * max(words, segments) <= block_limit
            and 3 * triangles * VERTEX.itemsize <= block_limit)


_list_triangles.compute_path_holds = compute_holds


def evaluates_in_place(spec: Density) -> bool:
    """Whether the compute passes can evaluate this GLSL density themselves, with the values
    build_density would write.

    Not when its code samples a texture with an implicit level of detail (``texture(...)``:
    in build_density's fragment shader the mip level comes from the screen derivatives
    between neighbouring corners, in a compute shader it is level 0, so the values differ;
    tplib's noise uses ``textureLod``), nor when its code failed to compile among the compute
    passes' own names before (:func:`refuse_in_place`), nor when it is longer than
    :data:`IN_PLACE_MAX_CHARS` (it would compile several times over), nor when it holds a loop: llvmpipe
    stops an invocation's loops after 65 535 iterations *in all*, and a compute invocation
    evaluates the density at many corners, so a loop of 4 000 iterations was cut there (a wrong
    surface, silently) where build_density's one evaluation per sample runs it whole.
    """
    if spec.glsl is None:
        return False
    if len(spec.glsl) + len(spec.library) > IN_PLACE_MAX_CHARS:
        return False
    if gl.loops.loops_in(gl.strip_comments(spec.library + "\n" + spec.glsl)):
        return False
    key = (spec.glsl, spec.library)
    if key in _NOT_IN_PLACE:
        return False
    return not (_IMPLICIT_LOD.search(spec.glsl) or _IMPLICIT_LOD.search(spec.library))


def refuse_in_place(spec: Density) -> None:
    """Remember that ``spec``'s code does not compile in the compute passes (a name of the
    student's that they use too, such as ``cells``): it then takes the density texture."""
    _NOT_IN_PLACE[(spec.glsl, spec.library)] = True
    while len(_NOT_IN_PLACE) > 64:
        _NOT_IN_PLACE.pop(next(iter(_NOT_IN_PLACE)))


def _bind_density(ctx, program, density, grid: Grid) -> None:
    """Give ``program`` the density of compute/density.glsl: the texture on unit 0, or the
    formula's uniforms and noise volumes, and the grid's uniforms."""
    set_grid_uniforms(program, grid)
    if isinstance(density, Density):
        _noise.bind(ctx, program, density.seed)
        set_density_uniforms(program, density)
        return
    use_density_texture(program, density)
    density.bind_to_image(0, read=True, write=False)  # signs.comp reads it as an image


def _records(packed: np.ndarray) -> np.ndarray:
    """The compute path's packed records as :data:`RECORD` (cell, edges)."""
    x, y = packed[:, 0], packed[:, 1]
    out = np.empty(len(packed), RECORD)
    out["cell"] = np.stack([x & 0xFFFF, x >> 16, y >> 11], axis=1)
    case, triangle = y & 0xFF, (y >> 8) & 7
    edges = tables.triangle_table()[case[:, None], 3 * triangle[:, None] + np.arange(3)]
    out["edges"] = edges
    return out


# Buffers kept from one call to the next, by role: a slider that re-extracts the surface every
# frame would otherwise allocate (and fault in) tens of MiB per frame.
_WORKSPACE = gl.ContextCache("compute path workspace")


def _workspace(ctx, role: str, size: int):
    """The buffer for ``role``, at least ``size`` bytes (grown by half when too small)."""
    buffer = _WORKSPACE.get(ctx, role)
    if buffer is None or buffer.size < size:
        grown = max(size, 4) if buffer is None else max(size, buffer.size * 3 // 2)
        buffer = _WORKSPACE.put(ctx, role, ctx.buffer(reserve=grown))
    return buffer


def _table(ctx, role: str, table: np.ndarray):
    """A constant table (int32) as a storage buffer, made once per context."""
    data = np.ascontiguousarray(table, np.int32).tobytes()
    return _WORKSPACE.get_or_make(ctx, role, lambda: ctx.buffer(data))


def release_workspace(ctx) -> None:
    """Release the buffers the compute path keeps between calls (GL thread), e.g. after a
    big grid: at 256³ they hold about 55 MiB for the sphere."""
    _WORKSPACE.clear(ctx)


def _over_rows(ctx, program, size: tuple[int, int, int], uniforms: dict) -> None:
    """One invocation per (word or segment, y, z) of ``size``, in work groups of 16 (y) x 4 (z),
    then make the pass's storage writes visible to the next pass."""
    gl.set_uniforms(program, uniforms)
    gl.rawgl.dispatch(program, -(-size[1] // 16), -(-size[2] // 4), size[0])  # GIL released
    ctx.memory_barrier()


def _dispatch(ctx, program, invocations: int, uniforms: dict) -> None:
    """Run ``invocations`` invocations (rounded up to work groups, folded into y past the
    per-dimension limit), then make their storage writes visible to the next pass."""
    if "invocations" in gl.declared_uniforms(program):  # the passes that guard by it (not scans)
        uniforms = dict(uniforms, invocations=invocations)
    gl.set_uniforms(program, uniforms)
    groups = max(1, -(-invocations // _LOCAL))
    gx = min(groups, _MAX_GROUPS)
    gl.rawgl.dispatch(program, gx, -(-groups // gx), 1)  # GIL released
    ctx.memory_barrier()


def _prefix_sum(ctx, programs, values, count: int, level: int = 0) -> int:
    """Exclusive prefix sum of ``count`` uints of ``values`` in place; returns their total.

    Runs of :data:`_SCAN_RUN` values are summed (one invocation each), the run sums scanned
    the same way (recursively, until one run is left), then each run rewritten from its offset.
    """
    runs = max(1, -(-count // _SCAN_RUN))
    sums = _workspace(ctx, f"run sums {level}", 4 * runs)
    uniforms = {"count": count, "runs": runs}
    values.bind_to_storage_buffer(1)
    sums.bind_to_storage_buffer(5)
    _dispatch(ctx, programs["scan_reduce"], runs, uniforms)
    if runs == 1:
        gl.rawgl.finish()  # the wait for the scan, GIL released (moderngl's read keeps it)
        total = int(np.frombuffer(sums.read(size=4), np.uint32)[0])
        sums.write(bytes(4))  # the only run starts at 0
    else:
        total = _prefix_sum(ctx, programs, sums, runs, level + 1)
    values.bind_to_storage_buffer(1)
    sums.bind_to_storage_buffer(5)
    _dispatch(ctx, programs["scan_down"], runs, uniforms)
    return total
