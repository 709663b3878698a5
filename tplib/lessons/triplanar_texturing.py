"""What ``06_triplanar_texturing`` calls, in one module: Q12: naive against triplanar texturing,
the blend weights, the occlusion, the rock.

``from tplib.lessons import triplanar_texturing as lesson``; the notebook reads the student's
side through :mod:`tplib.student.answers` and the engine through its package.
"""
from tplib.lessons.part2.accuracy import (naive_stretch_share, occlusion_by_zone_text,
                                         signed_weights)
from tplib.lessons.part2.views import naive_and_triplanar, rock_surface, signed_weights_text
from tplib.student.checks.shading import check_triplanar_blend

__all__ = ['check_triplanar_blend', 'naive_and_triplanar', 'naive_stretch_share',
           'occlusion_by_zone_text', 'rock_surface', 'signed_weights', 'signed_weights_text']
