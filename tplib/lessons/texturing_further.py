"""What ``13_texturing_further`` calls, in one module: going further with Q12: the rock under the
mouse, the occlusion made visible, stretching measured.

``from tplib.lessons import texturing_further as lesson``; the notebook reads the student's side
through :mod:`tplib.student.answers` and the engine through its package.
"""
from tplib.display.image_view import ImageView, side_by_side
from tplib.lessons.diagrams.occlusion import (convergence, convergence_text, occlusion_figure,
                                              occlusion_panel, rays_view)
from tplib.lessons.diagrams.stretching import stretching, stretching_panel
from tplib.lessons.part2.accuracy import brightness_ratio
from tplib.lessons.part2.panels import rock_panel
from tplib.lessons.part2.views import rock_surface
from tplib.student.checks.shading import triplanar_weights
from tplib.student.needs import waiting_for

__all__ = ['ImageView', 'brightness_ratio', 'convergence', 'convergence_text', 'occlusion_figure',
           'occlusion_panel', 'rays_view', 'rock_panel', 'rock_surface', 'side_by_side', 'stretching',
           'stretching_panel', 'triplanar_weights', 'waiting_for']
