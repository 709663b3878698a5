"""Pass 2 of the lab, ``list_triangles``: one record per triangle (cell ``outtripos``, edges
``outtriedge``), made by a geometry shader and transform feedback, the case tables read from
``isampler2D`` textures (``shaders/marching_cubes/list_triangles.*``).

References
----------
.. [1] R. Geiss, "Generating Complex Procedural Terrains Using the GPU", GPU Gems 3, ch. 1,
   Addison-Wesley, 2007.
.. [2] W. E. Lorensen and H. E. Cline, "Marching cubes: A high resolution 3D surface
   construction algorithm", SIGGRAPH Computer Graphics 21(4), 163-169, 1987.
"""
from __future__ import annotations

import moderngl
import numpy as np

from tplib import gl
from tplib.marching_cubes import tables
from tplib.marching_cubes.passes.build_density import density_texture_gl
from tplib.marching_cubes.grid import Grid, make_density, make_grid, too_big_advice

RECORD = np.dtype([("cell", "<i4", 3), ("edges", "<i4", 3)])
"""One record of :func:`list_triangles`: the cell (i, j, k) and the edges of one triangle."""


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
    grid = make_grid(bounds, cells, texture_limit=gl.limits().max_3d_texture_size)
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


TEXTURE_UNITS = {"case_triangles": 0, "triangle_table": 1, "density": 2}
"""The texture unit the host binds each of pass 2's textures to, and sets its sampler to: the
host's choice (the lab's C++ makes the same one)."""

CELLS_PER_POINT = 8
"""Cells one geometry-shader invocation of list_triangles handles (a run along x).  The lab
uses 1; llvmpipe pays per invocation, so runs of 8 are faster (``benchmarks/README.md``), with the
same records in the same order."""

GROUP = (CELLS_PER_POINT, 4, 4)
"""Cells per group for skipping empty space: a first step lists the groups the surface
crosses, and only their cells run the case step."""


TRANSFORM_FEEDBACK_BYTES = 1 << 30
"""The most memory (bytes) the transform-feedback path's two captures may hold together: one
:data:`RECORD` (24 bytes) and three vertices (84 bytes) per triangle, so 1 GiB is about 9.9
million triangles.  A surface with more is refused before its buffers are made (a random ±1
volume at 160³ has 13 million triangles: 1.3 GiB; a failed allocation of that size may crash
the driver, llvmpipe included).  The compute path makes the same triangles in chunks of one
storage block."""

TRIANGLE_BYTES = RECORD.itemsize + 3 * 28  # a record and three VERTEX records of 28 bytes


compute_path_holds = None
"""``compute_path_holds(grid, triangles)``: whether the compute path holds that surface, so
that this path's refusal names it only then; set by :mod:`tplib.marching_cubes.compute_path` when
it is imported (it imports this module, so this one cannot import it)."""


def max_triangles(grid: Grid) -> int:
    """The most triangles the transform-feedback path captures for ``grid``: what
    :data:`TRANSFORM_FEEDBACK_BYTES` holds, and never more than the grid can have
    (:data:`~tplib.marching_cubes.tables.MAX_TRIANGLES` per cell)."""
    cells = grid.cells[0] * grid.cells[1] * grid.cells[2]
    return min(TRANSFORM_FEEDBACK_BYTES // TRIANGLE_BYTES, tables.MAX_TRIANGLES * cells)


def triangle_records_gl(ctx, volume, grid: Grid, *, capacity: int | None = None,
                        cells_per_point: int = CELLS_PER_POINT, skip_empty: bool = False,
                        exercise: dict | None = None, after_draw=None):
    """Pass 2 on the GL thread: (buffer of :data:`RECORD`, count); the caller releases it.

    By default the records come in grid order (cells x fastest, a cell's triangles in table
    order), exactly as the lab's one point per cell gives them (``cells_per_point=1``).
    ``skip_empty`` first lists the active groups of :data:`GROUP` cells (those whose corners
    are neither all inside nor all outside) and runs the cells of those groups only: the same
    records, in group order, sooner (``benchmarks/README.md``); the world uses
    it, where the order of the records does not matter.  It needs ``cells_per_point`` equal
    to ``GROUP[0]``.  ``exercise`` is a student's code for the geometry shader's
    ``case_index`` block (Q5).  ``after_draw(ctx)``, when given, runs after the draw while
    the pass's textures are still bound (Q7's probe of the units).
    """
    nx, ny, nz = grid.cells
    with gl.Scope() as scope:
        defines = {"CELLS_PER_POINT": cells_per_point, "GROUPS": int(skip_empty),
                   "MAX_RECORDS": tables.MAX_TRIANGLES * cells_per_point, **tables.cube_defines()}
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
        units = TEXTURE_UNITS
        for sampler, texture in (("case_triangles", counts), ("triangle_table", table),
                                 ("density", volume)):
            texture.use(units[sampler])
            program[sampler].value = units[sampler]
        program["cells"].value = (nx, ny, nz)
        if skip_empty:
            program["groups"].value = groups
        vao = scope.track(ctx.vertex_array(program, []))
        if capacity is None:  # a surface crosses about as many cells as a face of the grid has
            capacity = 4 * (nx * ny + ny * nz + nx * nz)
        limit = max_triangles(grid)
        try:
            captured = gl.transform_feedback(ctx, vao, mode=moderngl.POINTS, vertices=points,
                                             record_dtype=RECORD, capacity=capacity,
                                             max_records=limit)
        except MemoryError as error:
            holds = compute_path_holds
            other = "compute" if holds is not None and holds(grid, error.records) else None
            raise ValueError(
                f"the surface has {error.records} triangles, more than the transform-feedback "
                f"path holds: at most {limit} in TRANSFORM_FEEDBACK_BYTES = "
                f"{TRANSFORM_FEEDBACK_BYTES} bytes ({TRIANGLE_BYTES} bytes each); "
                + too_big_advice(grid, error.records, limit, other)) from None
        if after_draw is not None:
            after_draw(ctx)
        return captured


def _active_groups_gl(ctx, volume, grid, groups, group_define):
    """The indices of the groups of cells the surface crosses: (int32 buffer, count)."""
    program = gl.program(ctx, vertex="marching_cubes/skip_empty/active_groups.vert",
                         geometry="marching_cubes/skip_empty/active_groups.geom",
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

