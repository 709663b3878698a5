"""What ``03_marching_cubes_passes`` calls, in one module: Q5-Q8: what each of the four passes
writes, the case index, the framebuffer's layers, the slice layer, the texture units, the
integer table; the vertex buffer as a pyvista mesh drawn by the browser, and measured by a
pyvista filter (in a child process: :mod:`tplib.display.pyvista_view`).

``from tplib.lessons import marching_cubes_passes as lesson``; the notebook reads the student's
side through :mod:`tplib.student.answers` and the engine through its package.
"""
from tplib.display.image_view import ImageView
from tplib.display.pyvista_view import in_pyvista, pyvista_view
from tplib.gl.shaders import read_shader
from tplib.lessons.part2.gpu_state import (bound_textures_text, integer_table_filters_text,
                                           layered_draw_source, show_table, texture_units,
                                           texture_units_text)
from tplib.marching_cubes.gpu_state import read_triangle_table
from tplib.lessons.part2.panels import density_slices_panel
from tplib.lessons.part2.pass_figures import integer_vs_filtered
from tplib.lessons.part2.pass_outputs import (cases_figure, lab_start_pictures, layer_errors_text,
                                              pillar_slices, records_count_text, show_vertex_mesh,
                                              vertex_mesh)
from tplib.lessons.part2.pass_timings import host_calls, host_calls_text
from tplib.student.checks.passes import (check_case_index, check_integer_table, check_slice_layer,
                                         check_texture_units)

__all__ = ['ImageView', 'bound_textures_text', 'cases_figure', 'check_case_index',
           'check_integer_table', 'check_slice_layer', 'check_texture_units',
           'density_slices_panel', 'host_calls', 'host_calls_text', 'in_pyvista',
           'integer_table_filters_text', 'integer_vs_filtered', 'lab_start_pictures',
           'layer_errors_text', 'layered_draw_source', 'pillar_slices', 'pyvista_view',
           'read_shader', 'read_triangle_table', 'records_count_text', 'show_table',
           'show_vertex_mesh', 'texture_units', 'texture_units_text', 'vertex_mesh']
