"""What the compute path gives back: the triangles read back as numpy (:func:`triangles_gl`),
left on the GPU to draw (:func:`vertex_buffer_gl`), or as a welded mesh (:func:`mesh_gl`)."""
from __future__ import annotations

import numpy as np

from tplib import gl
from tplib.marching_cubes import tables
from tplib.marching_cubes.compute_path.passes import (INDICES_BYTES, RECORD_BYTES, TRIANGLE_BYTES,
                                                      Extraction)
from tplib.marching_cubes.compute_path.workspace import workspace
from tplib.marching_cubes.grid import Grid
from tplib.marching_cubes.options import SurfaceOptions
from tplib.marching_cubes.passes.gen_vertices import VERTEX
from tplib.marching_cubes.passes.list_triangles import RECORD
from tplib.marching_cubes.passes.render import DrawBuffers


def triangles_gl(ctx, density, grid: Grid, options: SurfaceOptions, *,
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
    options : SurfaceOptions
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
    run = Extraction(ctx, density, grid, options, chunk_bytes)
    vertices = np.empty(3 * run.total, VERTEX)
    packed = np.empty((run.total, 2), np.uint32)
    for first, n, out, records in run.chunks():
        gl.rawgl.finish()  # the chunk's passes run here, GIL released, not inside read_into
        out.read_into(vertices[3 * first:3 * (first + n)], size=n * TRIANGLE_BYTES)
        if with_records:
            records.read_into(packed[first:first + n], size=n * RECORD_BYTES)
    return (vertices, unpack_records(packed)) if with_records else vertices


def vertex_buffer_gl(ctx, density, grid: Grid, options: SurfaceOptions, *,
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
    run = Extraction(ctx, density, grid, options, chunk_bytes, indices=indexed)
    if run.total == 0:
        return DrawBuffers(None, None, 0, ())
    slabs = run.slabs()
    if run.total <= run.per_chunk:
        (_, _, out, _), = run.chunks()
        whole = out
    else:
        # A vertex or index buffer has no storage-block limit: gather the chunks into one.
        whole = workspace(ctx, f"whole {'index' if indexed else 'vertex'} buffer",
                           run.total * run.output_bytes)
        for first, n, out, _ in run.chunks():
            ctx.copy_buffer(whole, out, n * run.output_bytes, 0, first * run.output_bytes)
    if indexed:
        return DrawBuffers(run.shared, whole, 3 * run.total, slabs)
    return DrawBuffers(whole, None, 3 * run.total, slabs)




def mesh_gl(ctx, density, grid: Grid, options: SurfaceOptions, *,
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
    run = Extraction(ctx, density, grid, options, chunk_bytes, indices=True)
    triangles = np.empty((run.total, 3), np.uint32)
    for first, n, out, _ in run.chunks():
        gl.rawgl.finish()  # the chunk's passes run here, GIL released, not inside read_into
        out.read_into(triangles[first:first + n], size=n * INDICES_BYTES)
    vertices = np.empty(run.vertices, VERTEX)
    if run.total:
        run.shared.read_into(vertices, size=run.vertices * VERTEX.itemsize)
    return vertices, triangles


def unpack_records(packed: np.ndarray) -> np.ndarray:
    """The compute path's packed records as :data:`RECORD` (cell, edges)."""
    x, y = packed[:, 0], packed[:, 1]
    out = np.empty(len(packed), RECORD)
    out["cell"] = np.stack([x & 0xFFFF, x >> 16, y >> 11], axis=1)
    case, triangle = y & 0xFF, (y >> 8) & 7
    edges = tables.triangle_table()[case[:, None], 3 * triangle[:, None] + np.arange(3)]
    out["edges"] = edges
    return out
