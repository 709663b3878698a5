"""What ``05_density_functions`` calls, in one module: Q11: the basic shapes, the composite built
term by term, noise, the target shape.

``from tplib.lessons import density_functions as lesson``; the notebook reads the student's side
through :mod:`tplib.student.answers` and the engine through its package.
"""
from tplib.lessons.part2.density_builder import DensityBuilder
from tplib.lessons.part2.density_study import cone_solid_side, noise_only_adds
from tplib.lessons.part2.views import (basic_shapes_view, builder_panel,
                                       target_views, terms_view, unsigned_or_signed_noise_view)
from tplib.student.checks.shapes import check_density_shape

__all__ = ['DensityBuilder', 'basic_shapes_view', 'builder_panel', 'check_density_shape',
           'cone_solid_side', 'noise_only_adds', 'target_views', 'terms_view',
           'unsigned_or_signed_noise_view']
