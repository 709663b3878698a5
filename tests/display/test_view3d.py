"""tplib.display.view3d: the notebooks' 3D views drawn by the lab's pass 4, without VTK.

The numpy sphere is checked against its analytic surface and against VTK's own sphere source
drawn the same way; the welded mesh in numpy against the pyvista mesh ``to_mesh`` builds; and a
kernel that shows 00's sphere and 03's vertex mesh loads no VTK at all.
"""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tplib.display import view3d

REPO = Path(__file__).resolve().parents[2]


def test_the_sphere_lies_on_its_radius_with_outward_normals():
    v = view3d.sphere(radius=2.0, resolution=24)
    assert len(v) == 3 * 2 * 24 * 24
    np.testing.assert_allclose(np.linalg.norm(v["position"], axis=1), 2.0, rtol=1e-6)
    np.testing.assert_allclose(v["normal"], v["position"] / 2.0, atol=1e-6)
    p = v["position"].reshape(-1, 3, 3).astype(float)
    face = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    area = np.linalg.norm(face, axis=1)
    real = area > 1e-9  # the triangles at the poles collapse to segments
    assert real.sum() >= 2 * 24 * 23
    outward = (face[real] * p[real].mean(axis=1)).sum(axis=1)
    assert (outward > 0).all()  # wound counter-clockwise seen from outside
    with pytest.raises(ValueError, match="resolution"):
        view3d.sphere(resolution=2)


def test_flat_shading_gives_each_triangle_its_plane_normal():
    v = view3d.surface_vertices(view3d.sphere(resolution=12), smooth=False)
    p = v["position"].reshape(-1, 3, 3).astype(float)
    n = v["normal"].reshape(-1, 3, 3).astype(float)
    real = np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1) > 1e-9
    for edge in (p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]):
        assert np.abs((edge[real] * n[real, 0]).sum(axis=1)).max() < 1e-5
    assert ((n[real, 0] * p[real].mean(axis=1)).sum(axis=1) > 0).all()  # outward
    assert (n[:, 0] == n[:, 1]).all() and (n[:, 1] == n[:, 2]).all()


def test_the_welded_mesh_in_numpy_is_the_pyvista_one():
    import tplib.marching_cubes as mc
    from tplib.lessons.part2.pass_outputs import vertex_mesh
    from tplib.marching_cubes.mesh import mesh_vertices, to_mesh

    passes = mc.extract_passes(mc.SPHERE, bounds=mc.SPHERE_BOUNDS, cells=12)
    mesh, sharing = vertex_mesh(passes)
    vtk = to_mesh(passes.grid, passes.records, passes.vertices, welded=True)
    assert (mesh.n_points, mesh.n_cells) == (vtk.n_points, vtk.n_cells)
    assert sharing == pytest.approx(len(passes.vertices) / vtk.n_points)
    np.testing.assert_array_equal(mesh.points.astype(np.float32), vtk.points)
    np.testing.assert_array_equal(mesh.triangles, vtk.faces.reshape(-1, 4)[:, 1:])
    soup = view3d.surface_vertices(mesh)
    np.testing.assert_allclose(soup["position"], mesh_vertices(vtk)["position"])
    np.testing.assert_allclose(soup["normal"], mesh_vertices(vtk)["normal"], atol=1e-6)


def test_the_numpy_sphere_draws_as_vtks_sphere_source():
    pv = pytest.importorskip("pyvista")
    import tplib.marching_cubes as mc

    ours = mc.render(view3d.sphere(resolution=48), size=(96, 96))
    theirs = mc.render(view3d.surface_vertices(pv.Sphere(radius=1.0, theta_resolution=48,
                                                         phi_resolution=48)), size=(96, 96))
    difference = np.abs(ours.astype(int) - theirs)[..., :3].max(axis=-1)
    assert ours[..., :3].std() > 20  # a picture, not a blank
    assert np.mean(difference > 24) < 0.02, np.mean(difference > 24)  # the outline's pixels


PROBE = """
import sys
import tplib.marching_cubes as mc
from tplib.lessons import start_here as start
from tplib.display import view3d
from tplib.lessons.part2.pass_outputs import vertex_mesh
view = start.sphere_3d()
passes = mc.extract_passes(mc.SPHERE, bounds=mc.SPHERE_BOUNDS, cells=16)
mesh, _ = vertex_mesh(passes)
shown = view3d.show(mesh, color="tan", show_edges=True, title="welded")   # 03's view
pictures = [view.picture(), shown.picture()]
print("std", min(round(float(p[..., :3].std())) for p in pictures))
print("vtk", sorted(m for m in sys.modules if m.split(".")[0] in ("pyvista", "vtk", "vtkmodules"))[:3])
"""


def test_00s_sphere_and_03s_vertex_mesh_load_no_vtk():
    out = subprocess.run([sys.executable, "-c", PROBE], cwd=REPO, capture_output=True, text=True,
                         timeout=300, env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin",
                                           "LP_NUM_THREADS": "1",
                                           "TPLIB_DRAW_WITH_KEY": "1"})  # the finished lab
    assert out.returncode == 0, out.stderr[-2000:]
    std, vtk = out.stdout.strip().splitlines()[-2:]
    assert int(std.split()[1]) > 20, std  # both views drew a surface
    assert vtk == "vtk []", vtk


def test_a_bad_colour_or_mesh_is_named():
    with pytest.raises(ValueError, match="color must be"):
        view3d.show(view3d.sphere(resolution=8), color=(1.0, 2.0, 0.0))
    with pytest.raises(TypeError, match="show needs a mesh"):
        view3d.show([[0.0, 0.0, 0.0]])
