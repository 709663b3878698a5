"""Binary STL without VTK (tplib.marching_cubes.mesh: WeldedMesh.save, read_stl), against VTK's
own STL reader and writer on the same welded mesh, and its refusals."""
import numpy as np
import pytest
import pyvista as pv

from tplib import marching_cubes as mc
from tplib.marching_cubes.densities import shapes
from tplib.marching_cubes.mesh import STL_TRIANGLE, read_stl, welded_mesh

pytestmark = pytest.mark.gl

BOUNDS = ((-1.2,) * 3, (1.2,) * 3)


@pytest.fixture(scope="module")
def sphere():
    passes = mc.extract_passes(shapes.SPHERE, bounds=BOUNDS, cells=13)  # no corner on the sphere
    return welded_mesh(passes.grid, passes.records, passes.vertices)


def test_vtk_reads_back_the_points_and_triangles_written(sphere, tmp_path):
    path = sphere.save(tmp_path / "sphere.stl")
    assert path.stat().st_size == 84 + 50 * sphere.n_cells
    again = pv.read(path)  # VTK's reader merges the corners by position: the welded points
    assert (again.n_points, again.n_cells) == (sphere.n_points, sphere.n_cells)
    corners = again.points[again.faces.reshape(-1, 4)[:, 1:]]
    np.testing.assert_array_equal(corners, sphere.points[sphere.triangles].astype(np.float32))


def test_read_stl_reads_what_vtk_wrote(sphere, tmp_path):
    vtk_mesh = pv.PolyData.from_regular_faces(sphere.points.astype(np.float32), sphere.triangles)
    vtk_mesh.save(tmp_path / "vtk.stl", binary=True)
    records = read_stl(tmp_path / "vtk.stl")
    assert records.dtype == STL_TRIANGLE and len(records) == sphere.n_cells
    np.testing.assert_array_equal(records["corners"], sphere.points[sphere.triangles].astype(np.float32))
    ours = read_stl(sphere.save(tmp_path / "ours.stl"))
    # the same facet normals as VTK's writer (outward: the sphere's triangles turn anticlockwise)
    np.testing.assert_allclose(ours["normal"], records["normal"], atol=1e-5)
    assert (np.einsum("ij,ij->i", ours["normal"], ours["corners"].mean(axis=1)) > 0).all()


def test_refusals_name_the_problem(sphere, tmp_path):
    with pytest.raises(ValueError, match=r"\*\.stl"):
        sphere.save(tmp_path / "sphere.ply")
    (tmp_path / "short.stl").write_bytes(b"solid x\n")
    with pytest.raises(ValueError, match="shorter than a binary STL header"):
        read_stl(tmp_path / "short.stl")
    path = sphere.save(tmp_path / "cut.stl")
    path.write_bytes(path.read_bytes()[:-10])
    with pytest.raises(ValueError, match="not a binary STL file"):
        read_stl(path)
