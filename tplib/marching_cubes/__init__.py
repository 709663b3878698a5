"""Part 2 of the lab's engine (Q5-Q12): marching cubes on the GPU in four passes.

``import tplib.marching_cubes as mc``; :data:`__all__` holds the engine only:

* the lab's passes, each on its own (numpy in and out), one module each under :mod:`.passes`:
  :func:`build_density`, :func:`list_triangles`, :func:`gen_vertices`, :func:`render`;
* the passes chained: :func:`extract` (a pyvista mesh), :func:`extract_passes` (every pass's
  output kept for inspection), :func:`picture`, :func:`build_world` (the lab's 3 × 3 × 8 blocks
  of 32³ cells), and the cached density → surface → picture of :mod:`.surface_cache`;
* what those take as objects: :class:`SurfaceOptions` (how a density becomes a surface, and
  which path makes it), :class:`OrbitCamera` (where a picture looks from) and :class:`Style`
  (how pass 4 shades it);
* the lab's shapes and their boxes, the rock texture.

What the notebooks show of these passes (listings, measurements, panels) lives in
:mod:`tplib.lessons`, the checks of the students' answers in :mod:`tplib.student.checks`.

>>> mesh = extract("1.0 - length(ws)", bounds=((-1.2,) * 3, (1.2,) * 3), cells=64)  # doctest: +SKIP
>>> image = picture(SPHERE, bounds=SPHERE_BOUNDS, cells=32,
...                 options=SurfaceOptions(normals="face"),
...                 style=Style(texturing="triplanar"))  # doctest: +SKIP

References
----------
.. [1] R. Geiss, "Generating Complex Procedural Terrains Using the GPU", GPU Gems 3, ch. 1,
   Addison-Wesley, 2007.
.. [2] W. E. Lorensen and H. E. Cline, "Marching cubes: A high resolution 3D surface
   construction algorithm", SIGGRAPH Computer Graphics 21(4), 163-169, 1987.
"""
from tplib.camera import OrbitCamera
from tplib.marching_cubes.chain import COMPUTE_ABOVE_CELLS, auto_method
from tplib.marching_cubes.densities.shapes import (COMPOSITE, COMPOSITE_BOUNDS, SPHERE,
                                                   SPHERE_BOUNDS)
from tplib.marching_cubes.densities.terms import SHAPE_BOUNDS
from tplib.marching_cubes.extraction import Passes, extract, extract_passes, picture
from tplib.marching_cubes.grid import Grid
from tplib.marching_cubes.passes.build_density import build_density
from tplib.marching_cubes.passes.gen_vertices import VERTEX, gen_vertices, ray_directions
from tplib.marching_cubes.passes.list_triangles import RECORD, list_triangles
from tplib.marching_cubes.options import METHODS, SurfaceOptions
from tplib.marching_cubes.passes.render import Style, render
from tplib.marching_cubes.surface_cache import picture as shading_picture
from tplib.marching_cubes.surface_cache import surface as shading_surface
from tplib.marching_cubes.tables import cell_cases
from tplib.marching_cubes.textures import rock_texture
from tplib.marching_cubes.world import World, build_world

__all__ = ["COMPOSITE", "COMPOSITE_BOUNDS", "COMPUTE_ABOVE_CELLS", "Grid", "METHODS",
           "OrbitCamera", "Passes", "RECORD", "SHAPE_BOUNDS", "SPHERE", "SPHERE_BOUNDS",
           "Style", "SurfaceOptions", "VERTEX", "World", "auto_method",
           "build_density", "build_world", "cell_cases", "extract", "extract_passes",
           "gen_vertices", "list_triangles", "picture", "ray_directions", "render",
           "rock_texture", "shading_picture", "shading_surface"]
