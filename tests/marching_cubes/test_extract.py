"""The whole pipeline against VTK's flying edges on the same corner samples, against the exact
sphere, and its refusals."""
import numpy as np
import pytest
import pyvista as pv
from scipy.spatial import cKDTree

from meshes import check_closed_and_oriented
import tplib.gl as gl
from tplib import marching_cubes as mc
from tplib.marching_cubes import tables
from tplib.marching_cubes.densities import shapes
from tplib.marching_cubes.mesh import edge_ids
from tplib.marching_cubes.passes.render import TEXTURINGS
from tplib.marching_cubes.gpu_state import read_triangle_table

pytestmark = pytest.mark.gl

SPHERE_BOUNDS = ((-1.2, -1.2, -1.2), (1.2, 1.2, 1.2))
COMPOSITE_BOUNDS = shapes.COMPOSITE_BOUNDS


def vtk_contour(volume, bounds, cells):
    lo, hi = np.array(bounds[0]), np.array(bounds[1])
    image = pv.ImageData(dimensions=np.array(cells) + 1, origin=lo, spacing=(hi - lo) / cells)
    image.point_data["density"] = volume.ravel(order="F")
    return image.contour([0.0], scalars="density", method="flying_edges")


def areas(mesh):
    tri = mesh.faces.reshape(-1, 4)[:, 1:]
    p = mesh.points.astype(np.float64)[tri]
    return 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)


@pytest.mark.parametrize("density, bounds, cells", [
    (shapes.SPHERE, SPHERE_BOUNDS, 24),
    (shapes.COMPOSITE, COMPOSITE_BOUNDS, (40, 40, 26)),
    ("1.0 - length((ws - vec3(2.0, -1.0, 3.5)) / vec3(1.0, 0.6, 0.8))",
     ((0.7, -1.8, 2.6), (3.3, -0.1, 4.45)), (31, 17, 22)),
])
def test_same_triangles_and_area_as_vtk_flying_edges(density, bounds, cells):
    passes = mc.extract_passes(density, bounds=bounds, cells=cells)
    mesh = mc.extract(density, bounds=bounds, cells=cells)
    reference = vtk_contour(passes.volume, bounds, np.array(passes.grid.cells))
    assert reference.n_cells > 100
    assert mesh.n_cells == reference.n_cells == len(passes.records)
    assert areas(mesh).sum() == pytest.approx(areas(reference.triangulate()).sum(), rel=1e-4)
    # the vertices are VTK's vertices (VTK shares them, the triangle soup repeats them)
    gap, _ = cKDTree(reference.points).query(mesh.points)
    assert gap.max() < 1e-5 * np.ptp(np.array(bounds))
    assert len(np.unique(mesh.points, axis=0)) == len(np.unique(reference.points, axis=0))


def test_records_are_the_tables_applied_to_each_cell():
    passes = mc.extract_passes(shapes.COMPOSITE, bounds=COMPOSITE_BOUNDS, cells=(20, 20, 13))
    cases = passes.cases
    counts = tables.triangle_counts()
    assert len(passes.records) == counts[cases].sum() == passes.cells_per_case @ counts
    expected = {(i, j, k, tuple(t)) for (i, j, k), c in np.ndenumerate(cases)
                for t in tables.TRIANGLES[c]}
    got = {tuple(r["cell"]) + (tuple(r["edges"]),) for r in passes.records}
    assert got == expected


def test_overflowing_record_buffer_grows_and_loses_nothing():
    from tplib.marching_cubes.passes.build_density import density_texture_gl
    from tplib.marching_cubes.grid import make_density, make_grid
    from tplib.marching_cubes.passes.list_triangles import RECORD, triangle_records_gl
    grid = make_grid(SPHERE_BOUNDS, (21, 18, 13), texture_limit=gl.limits().max_3d_texture_size)  # partial groups and runs at the far ends
    spec = make_density(shapes.SPHERE, grid)

    def run(ctx, capacity, cells_per_point, skip_empty):
        with gl.Scope() as scope:
            volume = scope.track(density_texture_gl(ctx, spec, grid))
            buffer, count = triangle_records_gl(ctx, volume, grid, capacity=capacity,
                                                  cells_per_point=cells_per_point,
                                                  skip_empty=skip_empty)
            scope.track(buffer)
            return gl.read_records(buffer, count, RECORD)

    small = gl.call(run, 1, 8, True)
    large = gl.call(run, 100_000, 8, True)
    assert len(small) > 1000
    assert small.tobytes() == large.tobytes()
    # the lab's one point per cell over every cell: the same records, in grid order
    lab = gl.call(run, 100_000, 1, False)
    runs = gl.call(run, 1, 8, False)
    assert lab.tobytes() == runs.tobytes()

    def key(r):
        return sorted(map(tuple, np.concatenate([r["cell"], r["edges"]], axis=1).tolist()))
    assert key(small) == key(lab)


def test_sphere_128_area_watertight_and_outward():
    mesh = mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=128, welded=True)
    assert areas(mesh).sum() == pytest.approx(4 * np.pi, rel=1e-3)
    tri = mesh.faces.reshape(-1, 4)[:, 1:]
    check_closed_and_oriented(tri)
    p = mesh.points[tri].astype(np.float64)
    normal = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    assert (np.einsum("ij,ij->i", normal, p.mean(axis=1)) > 0).all()  # outward
    assert (np.einsum("ij,ij->i", mesh.point_data["Normals"], mesh.points) > 0).all()


def test_welded_mesh_saves_and_loads(tmp_path):
    mesh = mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=13, welded=True)  # no corner on the sphere
    for suffix in (".stl", ".ply", ".obj"):
        mesh.save(tmp_path / f"sphere{suffix}")
        again = pv.read(tmp_path / f"sphere{suffix}")
        assert again.n_cells == mesh.n_cells
        assert areas(again.triangulate()).sum() == pytest.approx(areas(mesh).sum(), rel=1e-5)


def test_linear_interpolation_is_closer_to_the_sphere_than_midpoint():
    dist = {}
    for mode in ("midpoint", "linear"):
        v = mc.gen_vertices(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=32,
                            options=mc.SurfaceOptions(interpolation=mode))
        dist[mode] = np.abs(np.linalg.norm(v["position"], axis=1) - 1).max()
    assert dist["linear"] < 0.3 * dist["midpoint"]
    assert dist["linear"] < 0.01


def test_gradient_normals_follow_the_sphere_and_face_normals_less():
    angle = {}
    for mode in ("face", "gradient"):
        v = mc.gen_vertices(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=64,
                            options=mc.SurfaceOptions(normals=mode))
        exact = v["position"] / np.linalg.norm(v["position"], axis=1, keepdims=True)
        cos = np.clip(np.einsum("ij,ij->i", v["normal"], exact), -1, 1)
        angle[mode] = np.degrees(np.arccos(cos)).mean()
    assert angle["gradient"] < 2.0
    assert angle["face"] > angle["gradient"]


def test_occlusion_darkens_the_inside_of_a_hollow_and_zero_rays_switches_it_off():
    # a slab with a narrow well: vertices at the bottom of the well see little sky
    well = "return min(0.5 - ws.z, length(ws.xy) - 0.3);"
    bounds = ((-1.0, -1.0, -1.0), (1.0, 1.0, 0.9))
    v = mc.gen_vertices(well, bounds=bounds, cells=24,
                        options=mc.SurfaceOptions(occlusion_rays=32, occlusion_length=1.0))
    top = v["occlusion"][(v["position"][:, 2] > 0.45) & (np.hypot(*v["position"][:, :2].T) > 0.6)]
    deep = v["occlusion"][v["position"][:, 2] < -0.5]
    assert top.mean() > 0.9 and deep.mean() < 0.5 * top.mean()
    off = mc.gen_vertices(well, bounds=bounds, cells=24,
                          options=mc.SurfaceOptions(occlusion_rays=0))
    assert (off["occlusion"] == 1).all()
    rays = mc.ray_directions(32)
    assert np.allclose(np.linalg.norm(rays, axis=1), 1)
    cos = rays @ rays.T - 2 * np.eye(32)
    assert np.degrees(np.arccos(cos.max())) > 15  # spread out: no two rays close together


def test_welding_ids_join_neighbouring_cells():
    records = np.zeros(2, mc.RECORD)
    records[0] = ((0, 0, 0), (2, 6, 10))  # edge 2 of cell (0,0,0) ...
    records[1] = ((0, 1, 0), (0, 4, 9))   # ... is edge 0 of cell (0,1,0); 6 is 4, 10 is 9
    grid = mc.Grid((0, 0, 0), (1, 1, 1), (2, 2, 2))
    ids = edge_ids(grid, records)
    np.testing.assert_array_equal(ids[0], ids[1])


def test_empty_surface_gives_an_empty_mesh_and_a_picture_that_says_so():
    mesh = mc.extract("-1.0", bounds=SPHERE_BOUNDS, cells=8)
    assert mesh.n_cells == 0 and mesh.n_points == 0
    image = mc.render(mesh, size=(160, 120))
    assert image.shape == (120, 160, 4) and image.dtype == np.uint8
    background = image[0, 0]
    text = (np.abs(image.astype(int) - background).sum(axis=2) > 100)
    rows, cols = np.nonzero(text)
    assert 20 < text.sum() < 2000  # some pixels of lettering, centred
    assert abs(cols.mean() - 80) < 15 and abs(rows.mean() - 60) < 10
    assert mc.render(mc.gen_vertices("-1.0", bounds=SPHERE_BOUNDS, cells=8), size=(160, 120)).tobytes() == image.tobytes()


def test_render_draws_the_sphere_where_the_camera_sees_it():
    v = mc.gen_vertices(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=24)
    image = mc.render(v, size=(128, 128),
                      camera=mc.OrbitCamera(yaw=0, pitch=0, distance=4.0, target=(0, 0, 0)),
                      style=mc.Style(background=(0, 0, 0)))
    covered = image[..., :3].max(axis=2) > 12  # unlit, the colour alone: 0.8 x 0.24 x 255
    # the sphere of radius 1 seen from 4 units with a 40 degree field of view
    expected_radius = 64 / np.tan(np.radians(20)) * np.tan(np.arcsin(1 / 4))
    area = covered.sum()
    assert area == pytest.approx(np.pi * expected_radius ** 2, rel=0.05)
    rows, cols = np.nonzero(covered)
    assert abs(rows.mean() - 63.5) < 1.5 and abs(cols.mean() - 63.5) < 1.5
    modes = {m: mc.render(v, size=(64, 64), style=mc.Style(texturing=m)).tobytes() for m in TEXTURINGS}
    assert len(set(modes.values())) == 4  # none, naive, triplanar, weights: four pictures
    assert mc.render(v, size=(64, 64), style=mc.Style(wireframe=True)).tobytes() != modes["none"]


@pytest.mark.parametrize("kwargs, words", [
    (dict(interpolation="cubic"), "interpolation must be one of 'midpoint', 'linear'"),
    (dict(normals="smooth"), "normals must be one of"),
    (dict(method="compute_shader"), "method must be one of"),
    (dict(occlusion_rays=1000), "occlusion_rays must be an integer from 0"),
    (dict(gradient_step=0), "gradient_step"),
])
def test_unknown_modes_are_refused(kwargs, words):
    with pytest.raises(ValueError, match=words):
        mc.SurfaceOptions(**kwargs)
    with pytest.raises(TypeError, match="options must be a SurfaceOptions"):
        mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=4, options=kwargs)


def test_render_refuses_bad_modes():
    with pytest.raises(ValueError, match="texturing must be one of 'none', 'naive', 'triplanar', 'weights'"):
        mc.render(np.zeros(0, mc.VERTEX), style=mc.Style(texturing="planar"))
    with pytest.raises(ValueError, match="pitch"):
        mc.render(np.zeros(0, mc.VERTEX), camera=mc.OrbitCamera(pitch=120))
    with pytest.raises(TypeError, match="gen_vertices"):
        mc.render(np.zeros((3, 3)))


def test_glsl_error_in_the_density_names_the_students_line_and_nothing_breaks():
    with pytest.raises(gl.ShaderError, match="your density, line 3"):
        mc.extract("float f = 1.0;\nf -= length(ws);\nreturn f +;", bounds=SPHERE_BOUNDS, cells=8)
    assert mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=8).n_cells > 0


def test_end_to_end_picture_equals_render_of_the_extracted_vertices():
    style = mc.Style(texturing="triplanar")
    direct = mc.picture(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=20, size=(96, 80),
                        camera=mc.OrbitCamera(yaw=20.0, pitch=10.0), style=style)
    v = mc.gen_vertices(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=20)
    # render() aims at the mesh's own box; aim it at the grid's centre like picture() does
    lo, hi = np.array(SPHERE_BOUNDS)
    from tplib.camera import OrbitCamera
    import math
    radius = np.linalg.norm(hi - lo) / 2
    distance = radius / math.sin(math.radians(OrbitCamera.fov) / 2) * 0.9
    via_numpy = mc.render(v, size=(96, 80), style=style,
                          camera=mc.OrbitCamera(yaw=20.0, pitch=10.0, distance=distance,
                                                target=(0, 0, 0)))
    assert np.abs(direct.astype(int) - via_numpy).max() <= 1
    assert mc.picture("-1.0", bounds=SPHERE_BOUNDS, cells=4, size=(64, 64)).tobytes() == \
        mc.render(np.zeros(0, mc.VERTEX), size=(64, 64)).tobytes()


def test_passes_release_every_gl_object(assert_no_gl_leak):
    def everything(_round):
        mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=12, welded=True,
                   options=mc.SurfaceOptions(occlusion_rays=4))
        mc.extract_passes(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=12, instanced=False)
        mc.picture(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=12, size=(32, 32))
        mc.picture("-1.0", bounds=SPHERE_BOUNDS, cells=12, size=(32, 32))
        mc.render(mc.gen_vertices(np.random.default_rng(0).normal(size=(13, 13, 13)),
                                  bounds=SPHERE_BOUNDS, cells=12), size=(32, 32))
        read_triangle_table(filtered=True)
        read_triangle_table(filtered=True, half_texel=True)
        records = mc.list_triangles(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=12)
        mc.gen_vertices(shapes.SPHERE, records, bounds=SPHERE_BOUNDS, cells=12)
        mc.build_world(blocks=(1, 1, 2), block_cells=8, progress=False)

    assert_no_gl_leak(everything, rounds=3)


def test_a_numpy_volume_gives_the_mesh_of_the_same_glsl_density():
    bounds, cells = ((0.3, -1.1, -0.9), (1.4, 1.0, 1.2)), (11, 20, 17)
    from_glsl = mc.extract_passes(shapes.SPHERE, bounds=bounds, cells=cells)
    from_numpy = mc.extract_passes(from_glsl.volume.astype(np.float64), bounds=bounds, cells=cells)
    assert from_numpy.volume.tobytes() == from_glsl.volume.tobytes()
    assert from_numpy.vertices.tobytes() == from_glsl.vertices.tobytes()


def test_faceted_sphere_matches_the_stored_reference_picture():
    from reference_images import check_reference
    image = mc.picture(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=16, size=(128, 128),
                       options=mc.SurfaceOptions(interpolation="midpoint", normals="face"))
    assert np.ptp(image[..., :3]) > 100  # a picture, not a blank
    # llvmpipe is deterministic; a GPU driver may round differently: at most 2 levels in 99.5 %
    check_reference("mc_faceted_sphere_128", image, level=2, fraction=0.005)


def test_render_of_the_welded_mesh_equals_render_of_the_triangle_soup():
    soup = mc.gen_vertices(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=14,
                           options=mc.SurfaceOptions(occlusion_rays=8))
    mesh = mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=14, welded=True,
                      options=mc.SurfaceOptions(occlusion_rays=8))
    assert mesh.n_points < len(soup) / 4  # shared vertices
    a = mc.render(mesh, size=(96, 96))
    b = mc.render(soup, size=(96, 96))
    assert np.abs(a.astype(int) - b).max() <= 1


def test_triplanar_sharpness_changes_only_the_blend():
    v = mc.gen_vertices(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=16)
    soft = mc.render(v, size=(64, 64), style=mc.Style(texturing="triplanar", sharpness=1))
    sharp = mc.render(v, size=(64, 64), style=mc.Style(texturing="triplanar", sharpness=16))
    plain = mc.render(v, size=(64, 64), style=mc.Style(texturing="none", sharpness=16))
    assert soft.tobytes() != sharp.tobytes()
    assert plain.tobytes() == mc.render(v, size=(64, 64), style=mc.Style(texturing="none")).tobytes()
    with pytest.raises(ValueError, match="sharpness must be from 1 to 64"):
        mc.render(v, style=mc.Style(sharpness=0))


def test_ray_directions_depend_on_the_seed_and_refuse_a_bad_count():
    a, b = mc.ray_directions(16, seed=1), mc.ray_directions(16, seed=2)
    assert a.shape == (16, 3) and not np.allclose(a, b)   # the seed is part of the cache key
    np.testing.assert_array_equal(a, mc.ray_directions(16, seed=1))
    with pytest.raises(ValueError, match="count must be an integer from 1 to 64"):
        mc.ray_directions(0)


def test_numpy_numbers_are_accepted_and_bools_refused():
    v = mc.gen_vertices(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=6,
                        options=mc.SurfaceOptions(gradient_step=np.float32(0.5),
                                                  occlusion_rays=np.int64(4)))
    assert len(v) > 0
    with pytest.raises(ValueError, match="occlusion_rays must be an integer"):
        mc.gen_vertices(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=6,
                        options=mc.SurfaceOptions(occlusion_rays=True))
    image = mc.render(v, size=(16, 16), camera=mc.OrbitCamera(distance=np.float64(5.0)),
                      style=mc.Style(sharpness=np.float32(2.0)))
    assert image.shape == (16, 16, 4)


@pytest.mark.parametrize("kwargs, words", [
    (dict(colour=(1.0, 0.5)), "colour must be three numbers from 0 to 1"),
    (dict(background=(0, 0, 2)), "background must be three numbers from 0 to 1"),
    (dict(target=(0, 0)), "target must be three finite numbers"),
    (dict(distance="far"), "distance must be a number"),
    (dict(distance=-2.0), "distance must be positive"),
    (dict(yaw=float("nan")), "yaw must be a finite number"),
])
def test_render_refuses_bad_colours_target_and_distance(kwargs, words):
    made = mc.Style if set(kwargs) <= {"colour", "background"} else mc.OrbitCamera
    with pytest.raises(ValueError, match=words):
        made(**kwargs)


def test_up_z_draws_the_z_axis_upward():
    # a column along z, radius 0.3, 2 long: upright with up="z", lying along the picture's
    # width when y is up and the camera looks along -x
    v = mc.gen_vertices("0.3 - length(ws.xy)", bounds=((-1, -1, -1), (1, 1, 1)), cells=12)

    def extent(**view):
        image = mc.render(v, size=(96, 96), camera=mc.OrbitCamera(pitch=0.0, **view),
                          style=mc.Style(background=(0, 0, 0)))
        rows, cols = np.nonzero(image[..., :3].max(axis=2) > 12)
        return np.ptp(rows), np.ptp(cols)

    tall, wide = extent(up="z", yaw=0.0)
    assert tall > 2 * wide
    tall, wide = extent(up="y", yaw=90.0)
    assert wide > 2 * tall
    with pytest.raises(ValueError, match="up must be one of 'y', 'z'"):
        mc.render(v, camera=mc.OrbitCamera(up="x"))


@pytest.mark.parametrize("method", ["transform_feedback", "compute"])
@pytest.mark.parametrize("step", [1.0, 2.0])
def test_gradient_normals_are_right_in_the_outermost_cells(method, step):
    """Next to the box's faces the central differences would sample outside the grid: the
    sample points are clamped to it and the difference divided by their real distance, so
    a plane's gradient normals are its normal everywhere, edge vertices included."""
    n = np.array([0.48, 0.6, 0.64])  # a unit normal, tilted against every axis
    bounds, cells = ((-0.9, -1.2, -0.7), (1.1, 0.8, 1.4)), (9, 11, 7)
    mesh = mc.extract(f"0.05 - dot(ws, vec3({n[0]}, {n[1]}, {n[2]}))", bounds=bounds, cells=cells,
                      options=mc.SurfaceOptions(gradient_step=step, method=method))
    points, normals = np.asarray(mesh.points), np.asarray(mesh.point_data["Normals"])
    lo, hi = np.array(bounds)
    spacing = (hi - lo) / np.array(cells)
    edge = ((points - lo < step * spacing) | (hi - points < step * spacing)).any(axis=1)
    assert edge.sum() > 20 and (~edge).sum() > 20
    angle = np.degrees(np.arccos(np.clip(normals @ n, -1.0, 1.0)))
    assert angle[edge].max() < 1.0, angle[edge].max()
    assert angle[~edge].max() < 1.0


# -- the transform-feedback path's memory cap ---------------------------------

def _numpy_triangle_count(volume):
    """Triangles of marching cubes on ``volume`` by the case table, in numpy (independent of GL)."""
    n = tuple(s - 1 for s in volume.shape)
    inside, case = volume >= 0, np.zeros(n, np.int64)
    for c, (dx, dy, dz) in enumerate(tables.CORNERS):
        case |= inside[dx:dx + n[0], dy:dy + n[1], dz:dz + n[2]].astype(np.int64) << c
    return int(tables.triangle_counts()[case].sum())


def test_the_default_budget_refuses_a_random_volume_at_160_cubed():
    """What crashed (4.8 GB by transform feedback at 160³, a segfault at 200³) is over the
    stated budget, so it is refused before any buffer is made; a 128³ sphere is far under."""
    from tplib.marching_cubes.passes.gen_vertices import VERTEX
    from tplib.marching_cubes.grid import make_grid
    from tplib.marching_cubes.passes.list_triangles import RECORD, TRIANGLE_BYTES, max_triangles
    assert TRIANGLE_BYTES == RECORD.itemsize + 3 * VERTEX.itemsize
    rng = np.random.default_rng(0)
    volume = rng.choice(np.array([-1.0, 1.0], np.float32), size=(161,) * 3)
    grid = make_grid(SPHERE_BOUNDS, 160, texture_limit=2048)
    assert _numpy_triangle_count(volume) > max_triangles(grid)
    assert 4 * np.pi * 128 ** 2 < max_triangles(make_grid(SPHERE_BOUNDS, 128, texture_limit=2048))


_OVER_BUDGET = """
import sys, numpy as np, tplib.marching_cubes as mc
# the module (the package's attribute of that name is the pass's function)
sys.modules["tplib.marching_cubes.passes.list_triangles"].TRANSFORM_FEEDBACK_BYTES = 1 << 20   # 9709 triangles: a small grid is over it
B = ((-1.2,) * 3, (1.2,) * 3)
volume = np.random.default_rng(0).choice(np.array([-1.0, 1.0], np.float32), size=(25,) * 3)
lab = mc.SurfaceOptions(method="transform_feedback")
for call in (lambda: mc.extract(volume, bounds=B, cells=24, options=lab),
             lambda: mc.picture(volume, bounds=B, cells=24, size=(16, 16), options=lab)):
    try:
        call()
        print("no refusal")
    except ValueError as error:
        print("refused:", error)
print("compute:", mc.extract(volume, bounds=B, cells=24,
                             options=mc.SurfaceOptions(method="compute")).n_cells)
print("sphere:", mc.extract("1.0 - length(ws)", bounds=B, cells=24, options=lab).n_cells)
"""


def test_the_transform_feedback_path_refuses_a_surface_over_its_budget_in_a_fresh_process():
    """With a 1 MiB budget (to keep the test cheap), a random ±1 volume at 24³ is refused with
    a ValueError naming the limit and the fix, never a crash; the compute path makes the same
    surface, and a sphere under the budget is unchanged."""
    import os
    import subprocess
    import sys
    volume = np.random.default_rng(0).choice(np.array([-1.0, 1.0], np.float32), size=(25,) * 3)
    expected = _numpy_triangle_count(volume)
    run = subprocess.run([sys.executable, "-c", _OVER_BUDGET], capture_output=True, text=True,
                         timeout=300, env=os.environ)
    assert run.returncode == 0, run.stderr[-2000:]
    lines = run.stdout.splitlines()
    refusals = [line for line in lines if line.startswith("refused:")]
    assert len(refusals) == 2, run.stdout
    for line in refusals:
        assert f"the surface has {expected} triangles" in line
        assert "at most 9709 in TRANSFORM_FEEDBACK_BYTES = 1048576 bytes" in line
        # the compute path holds it, so it is named (only then)
        assert "use method='compute', which holds this surface" in line and "fewer cells" in line
    assert f"compute: {expected}" in lines
    sphere = mc.extract("1.0 - length(ws)", bounds=SPHERE_BOUNDS, cells=24,
                        options=mc.SurfaceOptions(method="transform_feedback")).n_cells
    assert f"sphere: {sphere}" in lines


# -- exact zeros at grid corners -----------------------------------------------

@pytest.mark.parametrize("method", ["transform_feedback", "compute"])
def test_a_welded_mesh_with_zeros_at_corners_has_no_degenerate_triangle_and_survives_files(
        method, tmp_path):
    """At 12³ over ±1.2 the corners (±1, 0, 0), ... lie on the unit sphere: density exactly 0.
    The welded mesh holds each position once, no zero-area triangle, is closed and oriented,
    and STL (which merges points by position), PLY and OBJ read back the same counts."""
    mesh = mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=12, welded=True,
                      options=mc.SurfaceOptions(method=method))
    soup = mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=12,
                      options=mc.SurfaceOptions(method=method))
    points = np.asarray(mesh.points)
    assert len(np.unique(points, axis=0)) == len(points)
    assert len(points) == len(np.unique(np.asarray(soup.points), axis=0))  # every position once
    assert soup.n_cells > mesh.n_cells  # the soup keeps the collapsed triangles
    assert (areas(mesh) > 0).all()
    check_closed_and_oriented(mesh.faces.reshape(-1, 4)[:, 1:])
    assert np.allclose(np.linalg.norm(mesh.point_data["Normals"], axis=1), 1, atol=1e-5)
    for suffix in (".stl", ".ply", ".obj"):
        mesh.save(tmp_path / f"sphere{suffix}")
        again = pv.read(tmp_path / f"sphere{suffix}")
        assert (again.n_points, again.n_cells) == (mesh.n_points, mesh.n_cells), suffix


def test_both_paths_weld_to_the_same_mesh_with_zeros_at_corners():
    tf = mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=12, welded=True,
                    options=mc.SurfaceOptions(method="transform_feedback"))
    cs = mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=12, welded=True,
                    options=mc.SurfaceOptions(method="compute"))
    assert (tf.n_points, tf.n_cells) == (cs.n_points, cs.n_cells)
    key = lambda m: np.sort(np.sort(np.asarray(m.points)[m.faces.reshape(-1, 4)[:, 1:]],
                                    axis=1).reshape(len(m.faces) // 4, -1), axis=0)
    assert np.allclose(key(tf), key(cs), atol=1e-6)


def test_a_surface_cut_by_the_box_has_open_edges_and_one_inside_it_has_none():
    """What the ``welded`` docstring says: closed only where the surface lies inside the box."""
    def boundary_edges(mesh):
        return mesh.extract_feature_edges(boundary_edges=True, feature_edges=False,
                                          manifold_edges=False, non_manifold_edges=False).n_cells
    inside = mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=13, welded=True)
    cut = mc.extract(shapes.SPHERE, bounds=((-1.2, -1.2, 0.0), (1.2, 1.2, 1.2)), cells=13,
                     welded=True)
    assert boundary_edges(inside) == 0 and boundary_edges(cut) > 0


# -- the weld's way without duplicates (numpy volume → mesh) ---------------------------

def _weld_by_sorting(vertices, triangles):
    """The weld as np.unique on positions does it, every time (the reference)."""
    positions = np.ascontiguousarray(vertices["position"])
    _, first, inverse = np.unique(positions, axis=0, return_index=True, return_inverse=True)
    inverse = inverse.ravel()
    normals = vertices["normal"][first].astype(np.float64)
    merged = np.bincount(inverse, minlength=len(first)) > 1
    if merged.any():
        total = np.zeros((len(first), 3))
        np.add.at(total, inverse, vertices["normal"])
        normals[merged] = total[merged] / np.linalg.norm(total[merged], axis=1, keepdims=True)
    tri = inverse[np.asarray(triangles, np.int64)]
    tri = tri[(tri[:, 0] != tri[:, 1]) & (tri[:, 1] != tri[:, 2]) & (tri[:, 0] != tri[:, 2])]
    used = np.unique(tri)
    remap = np.full(len(first), -1, np.int64)
    remap[used] = np.arange(len(used))
    order = np.argsort(first[used], kind="stable")
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    index = first[used][order]
    return positions[index], normals[used][order], vertices["occlusion"][index], rank[remap[tri]]


def _welded_vertices(mesh):
    from tplib.marching_cubes.passes.gen_vertices import VERTEX

    out = np.zeros(mesh.n_points, VERTEX)
    out["position"] = mesh.points
    out["normal"] = mesh.point_data["Normals"]
    out["occlusion"] = mesh.point_data["occlusion"]
    return out, mesh.faces.reshape(-1, 4)[:, 1:].astype(np.uint32)


@pytest.mark.parametrize("change", ["none", "a duplicate", "-0.0 and 0.0", "an unused vertex"])
def test_weld_is_byte_identical_to_sorting_the_positions(change):
    from tplib.marching_cubes.mesh import weld

    vertices, triangles = _welded_vertices(
        mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=24, welded=True,
                   options=mc.SurfaceOptions(method="compute")))
    if change == "a duplicate":
        vertices["position"][7] = vertices["position"][3]
    elif change == "-0.0 and 0.0":
        vertices["position"][7] = vertices["position"][3] = (0.0, 0.5, 0.25)
        vertices["position"][7, 0] = -0.0
    elif change == "an unused vertex":
        triangles = triangles[np.all(triangles != 11, axis=1)]
    got, want = weld(vertices, triangles), _weld_by_sorting(vertices, triangles)
    for a, b in zip(got, want):
        assert a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def test_to_mesh_cells_are_the_legacy_faces_array():
    """from_regular_faces gives the same cells as pyvista's [3, a, b, c, ...] array."""
    mesh = mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=24, welded=True,
                      options=mc.SurfaceOptions(method="compute"))
    vertices, triangles = _welded_vertices(mesh)
    legacy = pv.PolyData(np.asarray(mesh.points),
                         np.hstack([np.full((len(triangles), 1), 3), triangles]).ravel())
    assert np.array_equal(mesh.faces, legacy.faces) and mesh.faces.dtype == legacy.faces.dtype
    assert mesh.is_all_triangles and mesh.n_cells == legacy.n_cells
