"""The compute path: marching cubes in compute shaders, the same triangles as the lab's passes.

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
from tplib.marching_cubes.compute_path.density import (IN_PLACE_MAX_CHARS, evaluates_in_place,
                                                       refuse_in_place)
from tplib.marching_cubes.compute_path.outputs import mesh_gl, triangles_gl, vertex_buffer_gl
from tplib.marching_cubes.compute_path.passes import DRAW_SLABS, compute_holds
from tplib.marching_cubes.compute_path.workspace import release_workspace

__all__ = ["DRAW_SLABS", "IN_PLACE_MAX_CHARS", "compute_holds", "evaluates_in_place", "mesh_gl",
           "refuse_in_place", "release_workspace", "triangles_gl", "vertex_buffer_gl"]
