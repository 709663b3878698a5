"""What ``11_marching_cubes_further`` calls, in one module: going further with Part 2's passes: one
cell stepped through, the 15 classes, the host's calls, the world.

``from tplib.lessons import marching_cubes_further as lesson``; the notebook reads the student's
side through :mod:`tplib.student.answers` and the engine through its package.
"""
from tplib.display.image_view import ImageView
from tplib.display.orbit import orbit_render
from tplib.lessons.diagrams.case_classes import ambiguous_faces, case_classes, case_classes_figure
from tplib.lessons.diagrams.host_calls import host_calls_picture, host_calls_table
from tplib.lessons.diagrams.one_cell import cell_view, one_cell_panel, step_cell
from tplib.lessons.part2.pass_outputs import (composite_error, cut_cell_percent, empty_blocks,
                                              show_vertex_mesh, world_layers_text)
from tplib.lessons.part2.pass_timings import pass_table
from tplib.student.needs import waiting_for

__all__ = ['ImageView', 'ambiguous_faces', 'case_classes', 'case_classes_figure', 'cell_view',
           'composite_error', 'cut_cell_percent', 'empty_blocks', 'host_calls_picture',
           'host_calls_table', 'one_cell_panel', 'orbit_render', 'pass_table', 'show_vertex_mesh',
           'step_cell', 'waiting_for', 'world_layers_text']
