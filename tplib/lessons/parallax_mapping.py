"""What ``02_parallax_mapping`` calls, in one module: Q4: the height map, `height_scale` and the
parallax offset.

``from tplib.lessons import parallax_mapping as lesson``; the notebook reads the student's side
through :mod:`tplib.student.answers` and the engine through its package.
"""
from tplib.lessons.part1.tables import (deep_texels_shift_text, offset_growth, offset_table,
                                        parts_that_move)
from tplib.lessons.part1.views import height_and_maps, normal_against_parallax, parallax_panel
from tplib.student.checks.quad import check_parallax_offset

__all__ = ['check_parallax_offset', 'deep_texels_shift_text', 'height_and_maps', 'normal_against_parallax', 'offset_growth',
           'offset_table', 'parallax_panel', 'parts_that_move']
