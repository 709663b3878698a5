"""What ``04_normals_and_interpolation`` calls, in one module: Q9-Q10: face against gradient
normals, midpoint against linear vertices.

``from tplib.lessons import normals_and_interpolation as lesson``; the notebook reads the
student's side through :mod:`tplib.student.answers` and the engine through its package.
"""
from tplib.lessons.part2.accuracy import (distance_falls, sphere_error_table,
                                          what_rounds_the_outline)
from tplib.lessons.part2.views import (gradient_direction_text, interpolation_weights_text,
                                       smoothing_steps)
from tplib.student.checks.shading import check_edge_interpolation, check_gradient_glsl

__all__ = ['check_edge_interpolation', 'check_gradient_glsl', 'distance_falls',
           'gradient_direction_text', 'interpolation_weights_text', 'smoothing_steps',
           'sphere_error_table', 'what_rounds_the_outline']
