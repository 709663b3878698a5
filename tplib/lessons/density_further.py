"""What ``12_density_further`` calls, in one module: going further with Q9-Q11: the sphere under
sliders, noise volumes, the report's steps, the gradient step, an STL of the composite.

``from tplib.lessons import density_further as lesson``; the notebook reads the student's side
through :mod:`tplib.student.answers` and the engine through its package.
"""
from tplib.display.image_view import ImageView
from tplib.display.view3d import show
from tplib.lessons.part2.accuracy import sphere_errors
from tplib.lessons.part2.density_builder import DensityBuilder
from tplib.lessons.part2.density_study import falloff_weight_effect, pillars_without_horizontal
from tplib.lessons.part2.panels import sphere_panel
from tplib.lessons.part2.shape_figures import composite_body
from tplib.lessons.part2.views import builder_panel, report_steps_view
from tplib.marching_cubes.densities import noise
from tplib.marching_cubes.densities import terms
from tplib.marching_cubes.mesh import read_stl, welded_mesh
from tplib.marching_cubes.surface_cache import surface, volume
from tplib.student.needs import waiting_for

__all__ = ['DensityBuilder', 'ImageView', 'builder_panel', 'composite_body',
           'falloff_weight_effect', 'noise', 'pillars_without_horizontal', 'read_stl',
           'report_steps_view', 'show', 'sphere_errors', 'sphere_panel', 'surface', 'terms',
           'volume', 'waiting_for', 'welded_mesh']
