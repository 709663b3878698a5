"""What the appendix ``07_under_the_hood`` calls, in one module: the constants of tplib's
machinery it quotes, the measurements it runs and its pictures.  The lesson (01-06) never needs these.
"""
from __future__ import annotations

from tplib.gl.context import GL_THREAD_STACK
from tplib.gl.student_code import MAX_SNIPPET_CHARS
from tplib.marching_cubes.densities import terms
from tplib.marching_cubes.passes.list_triangles import CELLS_PER_POINT
from tplib.marching_cubes.surface_cache import surface
from tplib.marching_cubes.chain import COMPUTE_ABOVE_CELLS, auto_method
from tplib.lessons.part2.accuracy import sphere_errors
from tplib.lessons.part2.density_builder import DensityBuilder
from tplib.lessons.part2.pass_timings import instanced_or_loop
from tplib.lessons.part2.paths import compare_cells_per_point, compare_paths
from tplib.display.image_view import side_by_side
from tplib.display.view3d import describe, show
from tplib.lessons.start_here import first_picture
from tplib.student.needs import waiting_for

__all__ = ["CELLS_PER_POINT", "COMPUTE_ABOVE_CELLS", "DensityBuilder", "GL_THREAD_STACK",
           "MAX_SNIPPET_CHARS", "auto_method", "compare_cells_per_point", "compare_paths",
           "instanced_or_loop", "report_body", "sphere_errors", "surface", "SHAPE_BOUNDS",
           "describe", "first_picture", "show", "side_by_side", "waiting_for"]

SHAPE_BOUNDS = terms.SHAPE_BOUNDS
"""The box of notebook 05's shapes."""


def report_body() -> str:
    """The report's composite before its noise term, as notebook 05 builds it (GLSL)."""
    return terms.compose({name: 1.0 for name in terms.REPORT_STEPS["falloff"]})[0]
