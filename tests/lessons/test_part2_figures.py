"""Part 2's figures: pictures of the right kind, drawn without touching the notebook's
matplotlib backend (a figure that switched it to Agg made every later ``plt.show()`` of the
notebook show nothing)."""
import matplotlib
import numpy as np
import pytest

from tplib import marching_cubes as mc
from tplib.lessons.part2 import pass_figures as figures

pytestmark = pytest.mark.gl

BOUNDS = ((-1.2, -1.2, -1.2), (1.2, 1.2, 1.2))


def sphere_volume(cells=16):
    x, y, z = mc.Grid(*BOUNDS, (cells,) * 3).points().transpose(3, 0, 1, 2)
    return (1.0 - np.sqrt(x * x + y * y + z * z)).astype(np.float32)


def test_figures_leave_the_notebook_backend_alone():
    before = matplotlib.get_backend()
    matplotlib.use("svg")  # stands in for the notebook's inline backend
    try:
        figures.density_slices_figure(sphere_volume(), BOUNDS, [8])
        figures.integer_vs_filtered()
        assert matplotlib.get_backend() == "svg"
    finally:
        matplotlib.use(before)


def test_density_slice_is_red_inside_blue_outside():
    image = figures.density_slices_figure(sphere_volume(), BOUNDS, [8]).astype(int)
    assert image.ndim == 3 and image.shape[2] == 3
    redness = image[..., 0] - image[..., 2]
    rows, cols = np.nonzero(np.abs(redness) > 10)   # the coloured square of the slice
    top, bottom, left, right = rows.min(), rows.max(), cols.min(), cols.max()
    assert redness[(top + bottom) // 2, (left + right) // 2] > 50   # centre: solid
    for y, x in ((top + 2, left + 2), (bottom - 2, right - 2)):
        assert redness[y, x] < -50                                  # corners: empty


def test_density_slices_refuse_a_slice_outside_the_volume():
    with pytest.raises(ValueError, match="from 0 to 16"):
        figures.density_slices_figure(sphere_volume(), BOUNDS, [17])
