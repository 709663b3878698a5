"""The marching-cubes tables, checked by properties that do not come from the tables:
sign changes of each case, closed and consistently oriented surfaces on whole grids."""
import itertools

import numpy as np
import pytest

from meshes import check_closed_and_oriented
from tplib.marching_cubes import tables


def corner_signs(case):
    return [(case >> c) & 1 for c in range(8)]


def test_corners_and_edges_are_the_unit_cube():
    assert sorted(tables.CORNERS) == sorted(itertools.product((0, 1), repeat=3))
    for (a, b), axis in zip(tables.EDGE_CORNERS, tables.EDGE_AXIS):
        step = np.subtract(tables.CORNERS[b], tables.CORNERS[a])
        assert step.tolist() == np.eye(3, dtype=int)[axis].tolist()  # low to high along axis
    assert len(set(tables.EDGE_CORNERS)) == 12


@pytest.mark.parametrize("case", range(256))
def test_each_case_uses_exactly_the_edges_whose_corners_differ(case):
    signs = corner_signs(case)
    cut = {e for e, (a, b) in enumerate(tables.EDGE_CORNERS) if signs[a] != signs[b]}
    used = {e for t in tables.TRIANGLES[case] for e in t}
    assert used == cut
    assert tables.EDGE_TABLE[case] == sum(1 << e for e in cut)
    for t in tables.TRIANGLES[case]:
        assert len(set(t)) == 3


def test_complementary_cases_cut_the_same_edges_and_inside_out_is_empty():
    assert tables.TRIANGLES[0] == () and tables.TRIANGLES[255] == ()
    for case in range(256):
        assert tables.EDGE_TABLE[case] == tables.EDGE_TABLE[255 - case]


def test_gpu_layout_and_case_index():
    table = tables.triangle_table()
    counts = tables.triangle_counts()
    assert table.shape == (256, 16) and table.dtype == np.int32
    assert ((table >= 0).sum(axis=1) == 3 * counts).all()
    assert counts.max() == tables.MAX_TRIANGLES
    assert tables.cube_case([1, -1, -1, -1, -1, -1, -1, -1]) == 1
    assert tables.cube_case([-1] * 7 + [0.0]) == 128  # zero counts as inside


def cpu_marching_cubes(field):
    """Numpy marching cubes with the tables: (triangles as global edge ids, vertex positions)."""
    n = np.array(field.shape) - 1
    inside = field >= 0
    case = np.zeros(tuple(n), np.int32)
    for c, (x, y, z) in enumerate(tables.CORNERS):
        case |= inside[x:x + n[0], y:y + n[1], z:z + n[2]].astype(np.int32) << c
    pts = np.array(field.shape)
    tris = []
    for cs in np.unique(case):
        cells = np.argwhere(case == cs)
        for t in tables.TRIANGLES[cs]:
            ids = []
            for e in t:
                a, _ = tables.EDGE_CORNERS[e]
                p = cells + tables.CORNERS[a]
                flat = (p[:, 0] * pts[1] + p[:, 1]) * pts[2] + p[:, 2]
                ids.append(flat * 3 + tables.EDGE_AXIS[e])
            tris.append(np.stack(ids, axis=1))
    tris = np.concatenate(tris) if tris else np.zeros((0, 3), np.int64)
    # vertex of each global edge id, linear interpolation
    uniq, inverse = np.unique(tris, return_inverse=True)
    point, axis = np.divmod(uniq, 3)
    a = np.stack(np.unravel_index(point, field.shape), axis=1)
    b = a + np.eye(3, dtype=int)[axis]
    fa, fb = field[tuple(a.T)], field[tuple(b.T)]
    t = fa / (fa - fb)
    verts = a + t[:, None] * (b - a)
    return inverse.reshape(-1, 3), verts


def test_sphere_is_closed_oriented_outward():
    g = np.linspace(-1.3, 1.3, 23)
    x, y, z = np.meshgrid(g, g, g, indexing="ij")
    field = 1.0 - np.sqrt(x * x + y * y + z * z)
    tris, verts = cpu_marching_cubes(field)
    check_closed_and_oriented(tris)
    centre = (np.array(field.shape) - 1) / 2
    v = verts[tris]
    normal = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    assert (np.einsum("ij,ij->i", normal, v.mean(axis=1) - centre) > 0).all()


@pytest.mark.parametrize("seed", range(6))
def test_random_closed_fields_are_watertight(seed):
    # random signs make every ambiguous face configuration appear many times
    rng = np.random.default_rng(seed)
    field = rng.uniform(-1, 1, (14, 13, 12))
    field[[0, -1]] = field[:, [0, -1]] = field[:, :, [0, -1]] = -1.0
    tris, _ = cpu_marching_cubes(field)
    assert len(tris) > 500
    check_closed_and_oriented(tris)


def test_the_generator_writes_the_committed_tables_exactly():
    pytest.importorskip("vtk")
    from pathlib import Path

    from tplib.marching_cubes import make_tables

    generated = make_tables.source()
    assert generated in Path(tables.__file__).read_text(encoding="utf-8")
    assert make_tables.make_edge_table(tables.TRIANGLES) == tables.EDGE_TABLE


def test_the_shaders_cube_constants_are_the_tables():
    import re

    defines = tables.cube_defines()
    corners = [tuple(map(int, c)) for c in re.findall(r"ivec3\((\d), (\d), (\d)\)", defines["CUBE_CORNERS"])]
    assert tuple(corners) == tables.CORNERS
    a = tuple(map(int, re.findall(r"\d+", defines["CUBE_EDGE_A"].split("(", 1)[1])))
    b = tuple(map(int, re.findall(r"\d+", defines["CUBE_EDGE_B"].split("(", 1)[1])))
    assert tuple(zip(a, b)) == tables.EDGE_CORNERS
