"""Part 1 of the lab (Q1–Q4): normal mapping and parallax mapping on a textured quad, the one
module notebooks 01 and 02 import (``from tplib import parallax as p1``).

* :func:`render` — the quad drawn by the lab's shaders (``shaders/parallax/``), in every mode.
* :func:`tiles`, :class:`Surface` — the colour, normal and depth maps (made here, or yours).
* the exercises' checks (:mod:`.exercises`), the measurements under the pictures
  (:mod:`.measurements`), the lesson's tables (:mod:`.lesson`), its pictures and slider panels
  (:mod:`.lesson_views`) and the going-further notebook 10's measurements (:mod:`.further`).
"""
from tplib.student.checks.quad import (check_normal_lighting, check_parallax_offset, check_tangent_frame,
                        check_varying_spaces)
from tplib.lessons.part1.pictures import modes_image, panels, tbn_image
from tplib.lessons.part1.further import (discarded_table, least_accurate_mode, mode_error_picture,
                      mode_error_table, mode_errors, most_accurate_mode, steep_against_pom)
from tplib.lessons.part1.tables import (TURNED, VIEW_01, VIEW_02, brightness_table, cast_shadow_seen,
                     flat_colour_count, glsl_function, offset_growth, offset_table,
                     parts_that_move, shader_frame_report, shading_report, symmetry_report,
                     tangent_near_a_line, turned_varyings, varying_lines, varying_pictures,
                     varyings_table, when_turned, where_the_relief_shows)
from tplib.lessons.part1.views import (colour_normal_result, cross_section_panel, height_and_maps, light_panel,
                           modes_panel, normal_against_parallax, parallax_panel, rotation_panel,
                           triangle_uv_panel)
from tplib.lessons.part1.measurements import (normal_map_effect_table, shader_frame_difference, shading_not_shadow,
                           space_correction, varying_space_errors)
from tplib.parallax.quad import TangentFrame, tangent_frame, triangles
from tplib.parallax.renderer import (MODES, SHOW, TEXTURE_UNITS, default_surface, matrices, read_varying, render,
                       shader_frame, shifted_text_coords, texels_shown)
from tplib.parallax.textures import Surface, decode_normals, encode_normals, normal_map, tiles

__all__ = [
    "MODES", "SHOW", "Surface", "TEXTURE_UNITS", "TURNED", "TangentFrame", "VIEW_01", "VIEW_02",
    "brightness_table", "cast_shadow_seen", "check_normal_lighting", "check_parallax_offset",
    "check_tangent_frame", "check_varying_spaces", "colour_normal_result", "cross_section_panel",
    "decode_normals", "discarded_table", "default_surface", "encode_normals", "flat_colour_count", "glsl_function",
    "height_and_maps", "least_accurate_mode", "light_panel", "matrices", "mode_error_table", "mode_error_picture",
    "mode_errors", "modes_image", "modes_panel", "most_accurate_mode", "normal_against_parallax",
    "normal_map", "normal_map_effect_table", "offset_growth", "offset_table", "panels",
    "parallax_panel", "parts_that_move", "read_varying", "render", "rotation_panel",
    "shader_frame", "shader_frame_difference", "shader_frame_report", "shading_not_shadow",
    "shading_report", "shifted_text_coords", "space_correction", "steep_against_pom",
    "symmetry_report", "tangent_frame", "tangent_near_a_line", "tbn_image", "texels_shown",
    "tiles", "triangle_uv_panel", "triangles", "turned_varyings", "varying_lines",
    "varying_pictures", "varying_space_errors", "varyings_table", "when_turned",
    "where_the_relief_shows",
]
