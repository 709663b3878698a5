"""The appendix's comparison of the two paths (tplib.lessons.part2.paths) reports what
numpy finds on the passes' own outputs."""
import numpy as np
import pytest

from tplib.marching_cubes.densities import shapes
from tplib.lessons.part2 import paths

pytestmark = pytest.mark.gl

SPHERE_BOUNDS = ((-1.2, -1.2, -1.2), (1.2, 1.2, 1.2))


@pytest.mark.parametrize("density, bounds, cells", [
    (shapes.SPHERE, SPHERE_BOUNDS, 24),
    (shapes.COMPOSITE, shapes.COMPOSITE_BOUNDS, (30, 26, 20)),
], ids=["sphere", "composite"])
def test_both_paths_give_the_triangles_numpy_counts(density, bounds, cells):
    m = paths.compare_paths(density, bounds=bounds, cells=cells)
    assert m["numpy_triangles"] > 500
    assert m["triangles"] == {"transform_feedback": m["numpy_triangles"],
                              "compute": m["numpy_triangles"]}
    assert m["same_records"]
    assert m["position_difference"] == 0.0
    assert m["normal_difference"] < 1e-5
    assert set(m["milliseconds"]) == {"transform_feedback", "compute"}


def test_a_count_mismatch_is_an_infinite_difference():
    assert paths._largest_difference(np.zeros((3, 3)), np.zeros((6, 3))) == float("inf")
    assert paths._largest_difference(np.ones(4), np.full(4, 1.5)) == 0.5


def test_runs_of_cells_give_the_records_of_one_cell_per_invocation():
    m = paths.compare_cells_per_point(shapes.COMPOSITE, bounds=shapes.COMPOSITE_BOUNDS,
                                      cells=(37, 30, 22))  # 37: the last run is short
    assert m["records"][1] == m["records"][8] > 1000
    assert m["same_records"]
