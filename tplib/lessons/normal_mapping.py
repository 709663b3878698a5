"""What ``01_normal_mapping`` calls, in one module: Q1-Q3: the colour and normal maps lit, the
tangent frame (TBN), the varyings' spaces.

``from tplib.lessons import normal_mapping as lesson``; the notebook reads the student's side
through :mod:`tplib.student.answers` and the engine through its package.
"""
from tplib.display.image_view import ImageView
from tplib.lessons.part1.measurements import quad_texture_units_text, space_correction
from tplib.lessons.part1.pictures import tbn_image
from tplib.lessons.part1.tables import (cast_shadow_seen, glsl_function, shader_frame_report,
                                        shading_report, varying_lines, when_turned)
from tplib.lessons.part1.views import colour_normal_result, light_panel, rotation_panel
from tplib.student.checks.quad import (check_normal_lighting, check_tangent_frame,
                                       check_varying_spaces)

__all__ = ['ImageView', 'cast_shadow_seen', 'check_normal_lighting', 'check_tangent_frame',
           'check_varying_spaces', 'colour_normal_result', 'glsl_function', 'light_panel',
           'quad_texture_units_text', 'rotation_panel', 'shader_frame_report', 'shading_report',
           'space_correction', 'tbn_image', 'varying_lines', 'when_turned']
