"""Part 2 of the lab (Q5-Q12): marching cubes on the GPU in four passes.

``import tplib.marching_cubes as mc``: the names of :data:`__all__` are what the notebooks
call, in sections (each section's names are added to ``__all__`` where it is imported):

* the lab's passes — :func:`build_density`, :func:`list_triangles`, :func:`gen_vertices`,
  :func:`render`, each on its own (numpy in and out), one module each under :mod:`.passes`;
* the passes chained — :func:`extract` (a pyvista mesh), :func:`extract_passes` (every
  pass's output kept for inspection), :func:`picture`, :func:`build_world` (the lab's
  3 × 3 × 8 blocks of 32³ cells);
* the lab's shapes — :data:`SPHERE`, :data:`COMPOSITE` and their boxes;
* notebooks 03 and 11 (Q5-Q8) — the listings, the checks, and what the page measures of each
  pass;
* notebooks 04-06 (Q9-Q12).

No name of ``__all__`` is a module, and no function carries the name of a module of this
package: the pass modules live under :mod:`.passes` (``tplib.marching_cubes.passes.render``
is the module, ``mc.render`` the pass).  The modules below (``shading``, ``tables``, ...) stay
importable by their full path for the library and the tests; the appendix ``07`` reads
:mod:`.lab.appendix`.

>>> mesh = extract("1.0 - length(ws)", bounds=((-1.2,) * 3, (1.2,) * 3), cells=64)  # doctest: +SKIP

References
----------
.. [1] R. Geiss, "Generating Complex Procedural Terrains Using the GPU", GPU Gems 3, ch. 1,
   Addison-Wesley, 2007.
.. [2] W. E. Lorensen and H. E. Cline, "Marching cubes: A high resolution 3D surface
   construction algorithm", SIGGRAPH Computer Graphics 21(4), 163-169, 1987.
"""
from tplib.marching_cubes import tables, textures
from tplib.marching_cubes import surface_cache as shading  # noqa: F401  (modules: by full path, not in __all__)
from tplib.marching_cubes.densities import noise, shapes, terms  # noqa: F401

__all__: list[str] = []

# ---- the lab's passes
from tplib.marching_cubes.grid import Grid
from tplib.marching_cubes.passes.build_density import build_density
from tplib.marching_cubes.passes.gen_vertices import VERTEX, gen_vertices, ray_directions
from tplib.marching_cubes.passes.list_triangles import RECORD, list_triangles
from tplib.marching_cubes.passes.render import render

__all__ += ["Grid", "RECORD", "VERTEX", "build_density", "gen_vertices", "list_triangles",
            "ray_directions", "render"]

# ---- the passes chained
from tplib.marching_cubes.extraction import Passes, extract, extract_passes, picture
from tplib.marching_cubes.chain import COMPUTE_ABOVE_CELLS, METHODS, auto_method
from tplib.marching_cubes.tables import cell_cases
from tplib.marching_cubes.world import World, build_world

__all__ += ["COMPUTE_ABOVE_CELLS", "METHODS", "Passes", "World", "auto_method", "build_world",
            "cell_cases", "extract", "extract_passes", "picture"]

# ---- the lab's shapes
from tplib.marching_cubes.densities.shapes import COMPOSITE, COMPOSITE_BOUNDS, SPHERE
from tplib.lessons.part2.pass_figures import SPHERE_BOUNDS

__all__ += ["COMPOSITE", "COMPOSITE_BOUNDS", "SPHERE", "SPHERE_BOUNDS"]

# ---- notebooks 03 and 11 (Q5-Q8): listings, checks, what the page measures
from tplib.gl.shaders import read_shader, shader_lines
from tplib.student.checks.passes import (check_case_index, check_integer_table, check_slice_layer,
                            check_texture_units)
from tplib.lessons.part2.pass_figures import density_slices_figure, integer_vs_filtered
from tplib.lessons.part2.gpu_state import (bound_textures, bound_textures_text, layered_draw_source,
                            read_triangle_table, show_table, table_html, texture_units,
                            texture_units_text)
from tplib.lessons.part2.panels import density_slices_panel
from tplib.lessons.part2.pass_outputs import (PILLAR_SLICES, cases_figure, composite_error, cut_cell_percent,
                               empty_blocks, lab_start_pictures, pillar_slices,
                               records_count_text, show_vertex_mesh, world_layers_text)
from tplib.lessons.part2.pass_timings import host_calls, host_calls_text, pass_table

__all__ += ["PILLAR_SLICES", "bound_textures", "bound_textures_text", "cases_figure",
            "check_case_index", "check_integer_table", "check_slice_layer",
            "check_texture_units", "composite_error", "cut_cell_percent",
            "density_slices_figure", "density_slices_panel", "empty_blocks", "host_calls",
            "host_calls_text", "pass_table", "world_layers_text",
            "integer_vs_filtered", "lab_start_pictures", "layered_draw_source",
            "pillar_slices", "read_shader", "read_triangle_table", "records_count_text",
            "shader_lines", "show_table", "show_vertex_mesh", "table_html", "texture_units",
            "texture_units_text"]

# ---- notebooks 04-06 (Q9-Q12)
from tplib.marching_cubes.densities.terms import SHAPE_BOUNDS
from tplib.lessons.part2.accuracy import (brightness_ratio, distance_falls, gradient_direction_on_sphere,
                           interpolation_weights, naive_stretch_share, signed_weights,
                           sphere_error_table, weights_outside_share,
                           what_rounds_the_outline)
from tplib.lessons.part2.density_builder import DensityBuilder
from tplib.lessons.part2.density_study import (basic_shapes, cone_solid_side, falloff_weight_effect,
                                noise_in_colour_or_density,
                                noise_only_adds, pillars_without_horizontal, report_steps,
                                terms_table)
from tplib.lessons.part2.panels import rock_panel, sphere_panel
from tplib.lessons.part2.views import (basic_shapes_view, builder_panel, gradient_direction_text,
                               interpolation_weights_text, naive_and_triplanar,
                               noise_in_colour_or_density_view, report_steps_view,
                               rock_surface, signed_weights_text, smoothing_steps,
                               target_views, terms_view)
from tplib.student.checks.shading import (check_edge_interpolation, check_gradient_glsl,
                                    check_triplanar_blend)
from tplib.student.checks.shapes import check_density_shape, target_picture
from tplib.lessons.part2.shape_figures import composite_body
from tplib.marching_cubes.surface_cache import picture as shading_picture
from tplib.marching_cubes.surface_cache import surface as shading_surface
from tplib.marching_cubes.textures import rock_texture

__all__ += ["SHAPE_BOUNDS", "DensityBuilder", "basic_shapes", "brightness_ratio",
            "check_density_shape", "check_edge_interpolation", "check_gradient_glsl",
            "check_triplanar_blend", "composite_body", "cone_solid_side", "distance_falls",
            "falloff_weight_effect",
            "gradient_direction_on_sphere", "interpolation_weights", "naive_stretch_share",
            "noise_in_colour_or_density", "noise_only_adds", "pillars_without_horizontal",
            "report_steps", "rock_panel", "rock_texture", "shading_picture", "shading_surface",
            "signed_weights", "sphere_error_table", "sphere_panel", "target_picture",
            "terms_table", "weights_outside_share", "what_rounds_the_outline",
            "basic_shapes_view", "builder_panel", "gradient_direction_text",
            "interpolation_weights_text", "naive_and_triplanar", "noise_in_colour_or_density_view",
            "report_steps_view", "rock_surface", "signed_weights_text", "smoothing_steps",
            "target_views", "terms_view"]
