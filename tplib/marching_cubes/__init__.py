"""Part 2 of the lab (Q5-Q12): marching cubes on the GPU in four passes.

* :func:`build_density`, :func:`list_triangles`, :func:`gen_vertices`, :func:`render` — the
  lab's passes, one module each, each on its own (numpy in and out).
* :func:`extract` — the passes chained on the GPU, a pyvista mesh; :func:`extract_passes`
  keeps every pass's output for inspection; :func:`picture` draws them straight away.
* :func:`build_world` — the lab's 3 × 3 × 8 blocks of 32³ cells.
* ``method="auto"`` (the default) takes the lab's passes on small grids and the compute path
  above :data:`COMPUTE_ABOVE_CELLS` (:func:`auto_method`).

Subpackages: :mod:`.densities` (terms, noise, shapes), :mod:`.lab` (what the notebooks read:
exercises, figures, the density builder, the GPU state); ``_compute`` is private machinery.

>>> mesh = extract("1.0 - length(ws)", bounds=((-1.2,) * 3, (1.2,) * 3), cells=64)  # doctest: +SKIP

References
----------
.. [1] R. Geiss, "Generating Complex Procedural Terrains Using the GPU", GPU Gems 3, ch. 1,
   Addison-Wesley, 2007.
.. [2] W. E. Lorensen and H. E. Cline, "Marching cubes: A high resolution 3D surface
   construction algorithm", SIGGRAPH Computer Graphics 21(4), 163-169, 1987.
"""
from . import shading, tables, textures
from .build_density import build_density
from .densities import noise, shapes, terms
from .extract import Passes, extract, extract_passes, picture
from .gen_vertices import VERTEX, gen_vertices, ray_directions
from .grid import Grid
from .lab.gpu_state import read_triangle_table, texture_units
from .list_triangles import RECORD, list_triangles
from .render import render
from .surface import COMPUTE_ABOVE_CELLS, METHODS, auto_method
from .tables import cell_cases
from .world import World, build_world

__all__ = ["COMPUTE_ABOVE_CELLS", "Grid", "METHODS", "Passes", "RECORD", "VERTEX", "World",
           "auto_method", "build_density", "build_world", "cell_cases", "extract",
           "extract_passes", "gen_vertices", "list_triangles", "noise", "picture",
           "ray_directions", "read_triangle_table", "render", "shading", "shapes", "tables", "terms",
           "texture_units", "textures"]

# ---- notebooks 04-06 (issue 19, path2b helper): the names their lessons call -----------------
from .densities.terms import SHAPE_BOUNDS  # noqa: E402
from .lab.accuracy import (brightness_ratio, distance_falls, gradient_direction_on_sphere,  # noqa: E402
                           interpolation_weights, naive_stretch_share, signed_weights,
                           sphere_error_table, weights_outside_share,
                           what_rounds_the_outline)
from .lab.density_builder import DensityBuilder  # noqa: E402
from .lab.density_study import (basic_shapes, cone_solid_side, falloff_weight_effect,  # noqa: E402
                                noise_in_colour_or_density,
                                noise_only_adds, pillars_without_horizontal, report_steps,
                                terms_table)
from .lab.lesson_panels import rock_panel, sphere_panel  # noqa: E402
from .lab.shading_exercises import (check_edge_interpolation, check_gradient_glsl,  # noqa: E402
                                    check_triplanar_blend)
from .lab.shape_exercises import check_density_shape, target_picture  # noqa: E402
from .lab.shape_figures import composite_body  # noqa: E402
from .shading import picture as shading_picture  # noqa: E402
from .shading import surface as shading_surface  # noqa: E402
from .textures import rock_texture  # noqa: E402

__all__ += ["SHAPE_BOUNDS", "DensityBuilder", "basic_shapes", "brightness_ratio",
            "check_density_shape", "check_edge_interpolation", "check_gradient_glsl",
            "check_triplanar_blend", "composite_body", "cone_solid_side", "distance_falls",
            "falloff_weight_effect",
            "gradient_direction_on_sphere", "interpolation_weights", "naive_stretch_share",
            "noise_in_colour_or_density", "noise_only_adds", "pillars_without_horizontal",
            "report_steps", "rock_panel", "rock_texture", "shading_picture", "shading_surface",
            "signed_weights", "sphere_error_table", "sphere_panel", "target_picture",
            "terms_table", "weights_outside_share", "what_rounds_the_outline"]
# ---- end of notebooks 04-06's block -----------------------------------------------------------
