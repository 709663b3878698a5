"""The compute passes of one extraction (:class:`Extraction`): classify, count, prefix sums,
records, vertices, generate (the package's docstring says what each does), and the storage
limits they keep to (:func:`compute_holds`)."""
from __future__ import annotations

import numpy as np

from tplib import gl
from tplib.marching_cubes import tables
from tplib.marching_cubes.compute_path.density import NO_FORMULA, bind_density
from tplib.marching_cubes.compute_path.dispatch import LOCAL, dispatch, over_rows
from tplib.marching_cubes.compute_path.prefix_sum import SCAN_RUN, prefix_sum
from tplib.marching_cubes.compute_path.workspace import constant_table, workspace
from tplib.marching_cubes.grid import Density, Grid, too_big_advice
from tplib.marching_cubes.options import SurfaceOptions
from tplib.marching_cubes.passes import list_triangles as _list_triangles
from tplib.marching_cubes.passes.build_density import non_finite_counter, raise_if_non_finite
from tplib.marching_cubes.passes.gen_vertices import VERTEX, set_vertex_uniforms, vertex_defines
from tplib.marching_cubes.passes.list_triangles import max_triangles

TRIANGLE_BYTES = 3 * VERTEX.itemsize  # three vertex records
INDICES_BYTES = 3 * 4  # three uint32 vertex indices
RECORD_BYTES = 8  # (x | y << 16, case | triangle number << 8 | z << 11)
DRAW_SLABS = 16
"""Slabs along z of the triangles drawn from a vertex buffer (:class:`tplib.marching_cubes.passes.render.DrawBuffers`)."""


class Extraction:
    """One extraction: passes 1-3 run at construction (``total`` triangles, ``vertices``
    shared vertices), passes 4-6 in :meth:`chunks`, chunk by chunk.  With ``indices``, pass 6
    writes each triangle's three vertex indices into the shared vertices (``shared``) instead
    of its three vertex records."""

    def __init__(self, ctx, density, grid: Grid, options: SurfaceOptions, chunk_bytes,
                 indices: bool = False):
        cells, samples = grid.cells, grid.corners
        block_limit = gl.limits().max_shader_storage_block_size
        chunk_bytes = block_limit if chunk_bytes is None else min(int(chunk_bytes), block_limit)
        self.output_bytes = INDICES_BYTES if indices else TRIANGLE_BYTES
        per_triangle = max(self.output_bytes, RECORD_BYTES)  # the larger of pass 6's buffers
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
        vertex_pass = {"LOCAL_SIZE": LOCAL, **vertex_defines(options)}
        # the passes that read the density (compute/density.glsl) take it as a texture or as
        # the formula itself
        if isinstance(density, Density):
            snippets = {"density": density.glsl, "library": density.library}
            source_defines = {"DENSITY_FORMULA": 1}
        else:
            snippets, source_defines = NO_FORMULA, {}
        programs = {name: gl.compute(ctx, f"marching_cubes/compute/{name}.comp")
                    for name in ("count", "records")}
        for name in ("scan_reduce", "scan_down"):
            programs[name] = gl.compute(ctx, f"marching_cubes/compute/{name}.comp",
                                        defines={"LOCAL_SIZE": LOCAL, "SCAN_RUN": SCAN_RUN})
        programs["signs"] = gl.compute(ctx, "marching_cubes/compute/signs.comp",
                                       snippets=snippets,
                                       defines={"LOCAL_SIZE": LOCAL, **source_defines})
        for name, extra in (("vertices", {}), ("generate", {"OUTPUT_INDICES": int(indices)})):
            programs[name] = gl.compute(ctx, f"marching_cubes/compute/{name}.comp",
                                        snippets=snippets,
                                        defines={**vertex_pass, **source_defines, **extra})
        self.ctx, self.density, self.grid, self.options = ctx, density, grid, options
        self.programs = programs
        self.word_rows = (words, samples[1], samples[2])
        self.uniforms = {"cells": cells, "words": words, "segments": segments,
                         "corner_offset": tables.CORNERS}
        self.signs = workspace(ctx, "signs", 4 * n_words)
        self.counts = workspace(ctx, "triangle counts", 4 * n_segments)
        self.vertex_counts = workspace(ctx, "vertex counts", 4 * n_words)
        self.count_table = constant_table(ctx, "triangle count table", tables.triangle_counts())
        self.edge_table = constant_table(ctx, "triangle table", tables.triangle_table())

        bind_density(ctx, programs["signs"], density, grid)
        self.signs.bind_to_storage_buffer(0)
        if isinstance(density, Density):  # evaluated here first: count NaN/inf samples here
            counter = non_finite_counter(ctx)
            counter.bind_to_storage_buffer(1)
        dispatch(ctx, programs["signs"], n_words, self.uniforms)
        if isinstance(density, Density):
            raise_if_non_finite(counter, grid)
        self.counts.bind_to_storage_buffer(1)
        self.count_table.bind_to_storage_buffer(2)
        self.vertex_counts.bind_to_storage_buffer(7)
        over_rows(ctx, programs["count"], self.word_rows, self.uniforms)
        self.total = prefix_sum(ctx, programs, self.counts, n_segments)
        self.vertices = prefix_sum(ctx, programs, self.vertex_counts, n_words)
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
        records = workspace(ctx, "records", self.per_chunk * RECORD_BYTES)
        out = workspace(ctx, "vertices", self.per_chunk * self.output_bytes)
        vertex_records = workspace(ctx, "vertex records", self.vertices * RECORD_BYTES)
        shared = self.shared = workspace(ctx, "shared vertices",
                                          self.vertices * VERTEX.itemsize)
        for name in ("vertices", "generate"):
            bind_density(ctx, programs[name], self.density, self.grid)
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
            over_rows(ctx, programs["records"], self.word_rows,
                       dict(self.uniforms, first_triangle=first, chunk_triangles=self.per_chunk,
                            total_triangles=self.total, total_vertices=self.vertices,
                            write_vertices=first == 0))
            if first == 0:
                shared.bind_to_storage_buffer(4)
                dispatch(ctx, programs["vertices"], self.vertices, {})
            out.bind_to_storage_buffer(4)
            self.edge_table.bind_to_storage_buffer(5)
            shared.bind_to_storage_buffer(6)
            dispatch(ctx, programs["generate"], n, {})
            yield first, n, out, records


def compute_holds(grid: Grid, triangles: int) -> bool:
    """Whether the compute path holds a surface of ``triangles`` on ``grid`` for certain: its
    bookkeeping fits a storage block, and so would every vertex unwelded (three a triangle)."""
    block_limit = gl.limits().max_shader_storage_block_size
    words = (grid.corners[0] + 31) // 32 * grid.corners[1] * grid.corners[2]
    segments = (grid.cells[0] + 31) // 32 * grid.cells[1] * grid.cells[2]
    return (4 * max(words, segments) <= block_limit
            and 3 * triangles * VERTEX.itemsize <= block_limit)


_list_triangles.compute_path_holds = compute_holds
