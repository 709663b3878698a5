"""The one-cell picture's numbers (tplib.lessons.diagrams.one_cell) against numpy: the sphere's density
at the corners, the sign bits and case, the table row, the cut edges, the midpoint and linear
vertices and the gradient normals."""
import numpy as np
import pytest
from scipy.ndimage import map_coordinates

from tplib.lessons.diagrams import one_cell
from tplib.marching_cubes import tables

pytestmark = pytest.mark.gl

CELLS = [(1, 1, 1), (0, 2, 2), (2, 3, 1), (3, 3, 3), (4, 1, 2)]


def sphere(points):
    return 1.0 - np.linalg.norm(points, axis=-1)


@pytest.mark.parametrize("cell", CELLS)
def test_corners_bits_and_case_are_numpy_signs(cell):
    step = one_cell.step_cell(*cell)
    lo = np.array(one_cell.SPHERE_BOUNDS[0])
    spacing = 2.4 / one_cell.CELLS
    corners = np.array(cell) + np.array([(x, y, z) for x, y, z in tables.CORNERS])
    expected = sphere(lo + corners * spacing)
    np.testing.assert_allclose(step.densities, expected, atol=1e-5)
    bits = (expected >= 0).astype(int)
    assert list(step.bits) == list(bits)
    assert step.case == int("".join(map(str, bits[::-1])), 2)


@pytest.mark.parametrize("cell", CELLS)
def test_records_are_the_table_row_and_cut_edges_change_sign(cell):
    step = one_cell.step_cell(*cell)
    assert [tuple(r) for r in step.records["edges"].tolist()] == [tuple(t) for t in step.table_row]
    assert all(tuple(c) == cell for c in step.records["cell"].tolist())
    sign_change = {e for e, (a, b) in enumerate(tables.EDGE_CORNERS)
                   if (step.densities[a] >= 0) != (step.densities[b] >= 0)}
    assert set(step.cut_edges) == sign_change
    assert {e for t in step.table_row for e in t} == sign_change


@pytest.mark.parametrize("cell", CELLS)
def test_vertices_are_numpy_interpolation(cell):
    step = one_cell.step_cell(*cell)
    points = step.edge_points()
    assert set(points) == set(step.cut_edges)
    for e, (mid, lin, t) in points.items():
        a, b = tables.EDGE_CORNERS[e]
        pa, pb = step.positions[a], step.positions[b]
        da, db = step.densities[a], step.densities[b]
        np.testing.assert_allclose(mid, (pa + pb) / 2, atol=1e-5)
        np.testing.assert_allclose(lin, pa + da / (da - db) * (pb - pa), atol=1e-5)
        assert 0 <= t <= 1


def test_gradient_normals_are_numpy_central_differences():
    step = one_cell.step_cell(1, 1, 1)
    lo, h = np.array(one_cell.SPHERE_BOUNDS[0]), 2.4 / one_cell.CELLS
    n = step.volume.shape[0] - 1
    for p, normal in zip(step.linear["position"], step.linear["normal"]):
        grad = np.zeros(3)
        for axis in range(3):
            up, down = p.astype(float).copy(), p.astype(float).copy()
            up[axis] = min(up[axis] + h, lo[axis] + n * h)
            down[axis] = max(down[axis] - h, lo[axis])
            f = map_coordinates(step.volume, ((np.array([up, down]) - lo) / h).T, order=1)
            grad[axis] = (f[0] - f[1]) / (up[axis] - down[axis])
        expected = -grad / np.linalg.norm(grad)
        assert np.degrees(np.arccos(np.clip(expected @ normal, -1, 1))) < 1.0


def test_a_cell_outside_the_grid_is_refused():
    with pytest.raises(ValueError, match="from 0 to 5"):
        one_cell.step_cell(6, 0, 0)


def test_the_3d_view_turns_and_shows_the_inside_corners_in_red():
    step = one_cell.step_cell(1, 1, 1)
    assert step.bits.any() and not step.bits.all()
    front = one_cell.cell_picture(step, size=(260, 210)).astype(int)
    turned = one_cell.cell_picture(step, yaw=30.0, pitch=60.0, size=(260, 210)).astype(int)
    assert front.shape == (210, 260, 3)
    assert np.abs(front - turned).max(axis=-1).mean() > 5  # another side of the cell
    red = (front[..., 0] > 180) & (front[..., 1] < 80) & (front[..., 2] < 80)  # tab:red corners
    assert red.sum() > 20
    outside = one_cell.step_cell(0, 0, 0)  # the grid's corner: every corner outside the sphere
    assert not outside.bits.any()
    picture = one_cell.cell_picture(outside, size=(260, 210)).astype(int)
    assert ((picture[..., 0] > 180) & (picture[..., 1] < 80) & (picture[..., 2] < 80)).sum() == 0
    view = one_cell.cell_view(step)
    assert view.picture().shape == (420, 520, 3)
