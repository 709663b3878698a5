"""What ``10_parallax_further`` calls, in one module: going further with Part 1: the parallax modes
against the ray, the tangent frame's limits.

``from tplib.lessons import parallax_further as lesson``; the notebook reads the student's side
through :mod:`tplib.student.answers` and the engine through its package.
"""
from tplib.display.image_view import ImageView, side_by_side
from tplib.lessons.part1.further import (discarded_table, least_accurate_mode, mode_error_picture,
                                         mode_errors,
                                         mode_error_table, most_accurate_mode, steep_against_pom)
from tplib.lessons.part1.measurements import normal_map_effect_table
from tplib.lessons.part1.pictures import modes_image
from tplib.lessons.part1.tables import (brightness_table, flat_colour_count, glsl_function,
                                        symmetry_report, tangent_near_a_line, varying_pictures,
                                        varyings_table, where_the_relief_shows)
from tplib.lessons.part1.views import cross_section_panel, modes_panel, triangle_uv_panel

__all__ = ['ImageView', 'brightness_table', 'cross_section_panel', 'discarded_table',
           'flat_colour_count', 'glsl_function', 'least_accurate_mode', 'mode_error_picture',
           'mode_error_table', 'mode_errors', 'modes_image', 'modes_panel', 'most_accurate_mode',
           'normal_map_effect_table', 'side_by_side', 'steep_against_pom', 'symmetry_report',
           'tangent_near_a_line', 'triangle_uv_panel', 'varying_pictures', 'varyings_table',
           'where_the_relief_shows']
