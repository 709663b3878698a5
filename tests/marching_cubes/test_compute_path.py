"""The compute-shader path gives the transform-feedback path's triangles: same count, same
vertices, chunked outputs whole, no GL object left behind."""
import contextlib

import numpy as np
import pytest

import tplib.gl as gl
from tplib import marching_cubes as mc
from tplib.camera import OrbitCamera
from tplib.marching_cubes import compute_path as compute
from tplib.marching_cubes.densities import shapes
from tplib.marching_cubes import chain as surface_module
from tplib.marching_cubes.passes.gen_vertices import VERTEX
from tplib.marching_cubes.grid import make_density, make_grid
from tplib.marching_cubes.passes.render import Style, _render_gl, camera_view, draw_gl
from tplib.marching_cubes.chain import SurfaceRequest, auto_method, surface_gl

pytestmark = pytest.mark.gl

SPHERE_BOUNDS = ((-1.2, -1.2, -1.2), (1.2, 1.2, 1.2))
CASES = [
    pytest.param(shapes.SPHERE, SPHERE_BOUNDS, 48, id="sphere"),
    pytest.param(shapes.COMPOSITE, ((-3.05, -2.9, -2.0), (3.1, 3.05, 2.2)), (70, 41, 33),
                 id="composite-non-cubic"),
    pytest.param("1.0 - length((ws - vec3(2.0, -1.0, 3.5)) / vec3(1.0, 0.6, 0.8))",
                 ((0.7, -1.8, 2.6), (3.3, -0.1, 4.45)), (31, 17, 22), id="ellipsoid-off-origin"),
]


def sorted_rows(points):
    p = np.asarray(points, np.float64).reshape(-1, 3)
    return p[np.lexsort((p[:, 2], p[:, 1], p[:, 0]))]


def both_paths(density, bounds, cells, chunk_bytes=None, source="texture", **options):
    """The transform-feedback passes on a density texture, and the compute path on the same
    texture (``source="texture"``) or evaluating the formula in place (``"formula"``)."""
    grid = make_grid(bounds, cells, texture_limit=gl.limits().max_3d_texture_size)
    spec = make_density(density, grid)
    opts = mc.SurfaceOptions(**options)

    def run(ctx):
        with gl.Scope() as scope:
            tf = surface_gl(ctx, scope, SurfaceRequest(grid, spec, opts, "transform_feedback"),
                            output="records")
            fast = compute.triangles_gl(ctx, tf.volume if source == "texture" else spec, grid,
                                        opts, chunk_bytes=chunk_bytes, with_records=True)
            return (tf.vertices, tf.records), fast

    return gl.call(run)


@pytest.mark.parametrize("density, bounds, cells", CASES)
def test_same_triangles_as_transform_feedback(density, bounds, cells):
    tf = mc.extract(density, bounds=bounds, cells=cells,
                    options=mc.SurfaceOptions(method="transform_feedback"))
    fast = mc.extract(density, bounds=bounds, cells=cells,
                      options=mc.SurfaceOptions(method="compute"))
    assert tf.n_cells > 500
    assert fast.n_cells == tf.n_cells
    np.testing.assert_allclose(sorted_rows(fast.points), sorted_rows(tf.points), rtol=0, atol=1e-6)
    # each triangle as a whole, not only the vertex set: sort the triangles by their corners
    tri_tf = np.sort(np.asarray(tf.points)[tf.regular_faces].reshape(-1, 9), axis=0)
    tri_fast = np.sort(np.asarray(fast.points)[fast.regular_faces].reshape(-1, 9), axis=0)
    np.testing.assert_allclose(tri_fast, tri_tf, rtol=0, atol=1e-6)


@pytest.mark.parametrize("options", [
    {},
    {"interpolation": "midpoint", "normals": "face"},
    {"normals": "gradient", "gradient_step": 0.5, "occlusion_rays": 8},
], ids=["linear-gradient", "midpoint-face", "occlusion"])
@pytest.mark.parametrize("source", ["texture", "formula"])
def test_same_vertex_records_and_records_for_every_mode(options, source):
    (tf_vertices, tf_records), (vertices, records) = both_paths(
        shapes.COMPOSITE, ((-3.05, -3.05, -2.0), (3.05, 3.05, 2.0)), (36, 30, 22),
        source=source, **options)
    assert len(vertices) == len(tf_vertices) > 1000
    np.testing.assert_array_equal(vertices["position"], tf_vertices["position"])
    # same formulas; the compiler may fuse multiply-adds differently in the two stages
    np.testing.assert_allclose(vertices["normal"], tf_vertices["normal"], rtol=0, atol=1e-5)
    np.testing.assert_allclose(vertices["occlusion"], tf_vertices["occlusion"], rtol=0, atol=1e-6)
    np.testing.assert_array_equal(records["cell"], tf_records["cell"])
    np.testing.assert_array_equal(records["edges"], tf_records["edges"])


def test_output_larger_than_one_chunk_is_complete():
    # 1000 triangles and a bit per chunk: the sphere at 40^3 (~10 000 triangles) needs 10 chunks
    chunk = 1000 * 3 * VERTEX.itemsize + 5
    (tf_vertices, _), (vertices, records) = both_paths(shapes.SPHERE, SPHERE_BOUNDS, 40,
                                                       chunk_bytes=chunk)
    assert len(tf_vertices) // 3 > 9000
    np.testing.assert_array_equal(vertices["position"], tf_vertices["position"])
    np.testing.assert_allclose(vertices["normal"], tf_vertices["normal"], rtol=0, atol=1e-5)
    assert len(records) == len(tf_vertices) // 3


def test_chunk_too_small_for_a_triangle_is_refused():
    with pytest.raises(ValueError, match="at least one triangle"):
        both_paths(shapes.SPHERE, SPHERE_BOUNDS, 8, chunk_bytes=10)


def test_welded_mesh_and_picture_equal_the_teaching_path():
    tf = mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=30, welded=True)
    fast = mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=30, welded=True,
                      options=mc.SurfaceOptions(method="compute"))
    # the compute path shares its vertices itself (compute.mesh_gl), in its own order: the same
    # points, and the same triangles in the same order with the same corners
    assert fast.n_points == tf.n_points and fast.n_cells == tf.n_cells
    np.testing.assert_array_equal(sorted_rows(fast.points), sorted_rows(tf.points))
    np.testing.assert_array_equal(fast.points[fast.regular_faces], tf.points[tf.regular_faces])
    np.testing.assert_allclose(fast.point_data["Normals"][fast.regular_faces],
                               tf.point_data["Normals"][tf.regular_faces], rtol=0, atol=1e-5)
    assert fast.is_manifold
    a = mc.picture(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=30, size=(96, 96))
    b = mc.picture(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=30, size=(96, 96),
                   options=mc.SurfaceOptions(method="compute"))
    assert a.std() > 10  # a sphere was drawn, not a blank picture
    # normals agree to 1e-5, so a pixel may round one level apart
    assert np.abs(a.astype(int) - b).max() <= 1


def test_extract_passes_by_the_compute_path_keeps_the_same_outputs():
    tf = mc.extract_passes(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=20)
    fast = mc.extract_passes(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=20,
                             options=mc.SurfaceOptions(method="compute"))
    np.testing.assert_array_equal(fast.volume, tf.volume)
    np.testing.assert_array_equal(fast.records, tf.records)
    np.testing.assert_array_equal(fast.vertices["position"], tf.vertices["position"])
    assert "compute (list_triangles + gen_vertices)" in fast.milliseconds


def test_no_surface_gives_an_empty_mesh():
    mesh = mc.extract("1.0", bounds=SPHERE_BOUNDS, cells=16,
                      options=mc.SurfaceOptions(method="compute"))
    assert mesh.n_cells == 0 and mesh.n_points == 0


def test_no_gl_object_leak_over_repeated_calls(assert_no_gl_leak):
    def extract_twice(_round=0):
        mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=20,
                   options=mc.SurfaceOptions(method="compute"))
        mc.picture(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=20, size=(32, 32),
                   options=mc.SurfaceOptions(method="compute"))

    # the first call compiles the programs and makes the workspace buffers
    before = assert_no_gl_leak(extract_twice, rounds=5)
    # the workspace is all the compute path keeps: releasing it frees its buffers
    gl.call(compute.release_workspace)
    released = gl.call(lambda ctx: gl.live_objects())
    assert released["Buffer"] < before["Buffer"]
    extract_twice()
    gl.call(compute.release_workspace)
    assert gl.call(lambda ctx: gl.live_objects()) == released


def test_auto_method_switches_above_the_measured_crossover():
    assert auto_method(16) == "transform_feedback"
    assert auto_method((16, 16, 17)) == "compute"
    assert auto_method(128) == "compute"
    assert auto_method((300, 300, 2)) == "compute"
    with pytest.raises(ValueError, match="positive"):
        auto_method(0)


def test_unknown_method_is_refused():
    with pytest.raises(ValueError, match="compute"):
        mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=8,
                   options=mc.SurfaceOptions(method="cuda"))


def test_world_and_shading_surface_by_the_compute_path_equal_the_teaching_path(monkeypatch):
    from tplib.marching_cubes import world
    from tplib.marching_cubes import surface_cache as shading

    calls = []
    original = compute.triangles_gl
    monkeypatch.setattr(compute, "triangles_gl",
                        lambda *a, **k: calls.append(1) or original(*a, **k))
    kwargs = dict(blocks=(2, 1, 1), block_cells=12, block_size=(2.2, 2.2, 2.0), progress=False)
    tf = world.build_world(**kwargs)
    fast = world.build_world(options=mc.SurfaceOptions(method="compute"), **kwargs)
    np.testing.assert_array_equal(fast.triangles_per_block, tf.triangles_per_block)
    assert tf.triangles_per_block.sum() > 100
    # the world skips empty groups on the teaching path, so the order differs: compare as sets
    np.testing.assert_array_equal(sorted_rows(fast.vertices["position"]),
                                  sorted_rows(tf.vertices["position"]))
    a = shading.surface(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=18,
                        options=mc.SurfaceOptions(method="transform_feedback"))
    b = shading.surface(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=18,
                        options=mc.SurfaceOptions(method="compute"))
    assert len(a) > 100
    np.testing.assert_array_equal(b["position"], a["position"])
    np.testing.assert_allclose(b["normal"], a["normal"], atol=1e-5)
    assert len(calls) == 2 + 1  # the two blocks and the surface went through the compute path
    with pytest.raises(ValueError, match="compute"):
        world.build_world(progress=False, options=mc.SurfaceOptions(method="fast"))


@contextlib.contextmanager
def density_texture_spy():
    """Lists the density textures built while the block runs."""
    made = []
    original = surface_module.density_texture_gl
    surface_module.density_texture_gl = lambda *a, **k: made.append(a[2]) or original(*a, **k)
    try:
        yield made
    finally:
        surface_module.density_texture_gl = original


def test_formula_in_place_uses_the_seed_and_the_weight_uniforms():
    # the compute path evaluates this density in place (no volume): it must bind the noise
    # volumes of the seed and set the weights, as build_density does
    from tplib.marching_cubes.densities import terms

    body, _ = terms.compose({"sphere": 1.0, "noise": 1.0}, uniform=True)
    bounds, cells = ((-1.5,) * 3, (1.5,) * 3), 40

    def mesh(method, seed, weights):
        return mc.extract(body, bounds=bounds, cells=cells,
                          options=mc.SurfaceOptions(method=method, seed=seed,
                                                    library=terms.WEIGHT_UNIFORM,
                                                    uniforms=terms.weight_uniforms(weights)))

    for seed, weights in [(5, {"sphere": 1.0, "noise": 0.7}), (2, {"sphere": 1.0, "noise": 1.3})]:
        tf = mesh("transform_feedback", seed, weights)
        with density_texture_spy() as textures:
            fast = mesh("compute", seed, weights)
        assert textures == []  # evaluated in place: no density texture
        assert fast.n_cells == tf.n_cells > 1000
        np.testing.assert_allclose(sorted_rows(fast.points), sorted_rows(tf.points),
                                   rtol=0, atol=1e-6)
    other = mesh("compute", 6, {"sphere": 1.0, "noise": 0.7})
    assert other.n_cells != mesh("compute", 5, {"sphere": 1.0, "noise": 0.7}).n_cells


@pytest.mark.parametrize("chunk_bytes", [None, 1000 * 3 * VERTEX.itemsize + 5])
def test_welded_mesh_indexes_the_triangles_of_the_soup(chunk_bytes):
    grid = make_grid(SPHERE_BOUNDS, 40, texture_limit=gl.limits().max_3d_texture_size)
    spec = make_density(shapes.SPHERE, grid)
    opts = mc.SurfaceOptions()

    def run(ctx):
        return (compute.triangles_gl(ctx, spec, grid, opts),
                compute.mesh_gl(ctx, spec, grid, opts, chunk_bytes=chunk_bytes))

    soup, (vertices, triangles) = gl.call(run)
    assert len(triangles) == len(soup) // 3 > 9000  # several chunks with the small chunk_bytes
    assert len(vertices) < len(soup) / 5  # each vertex shared by about six triangles
    np.testing.assert_array_equal(vertices[triangles].ravel(), soup)
    assert len(np.unique(vertices["position"], axis=0)) == len(vertices)  # each vertex once


def test_welded_mesh_needs_gradient_normals():
    grid = make_grid(SPHERE_BOUNDS, 8, texture_limit=gl.limits().max_3d_texture_size)
    spec = make_density(shapes.SPHERE, grid)
    with pytest.raises(ValueError, match="normals='gradient'"):
        gl.call(compute.mesh_gl, spec, grid, mc.SurfaceOptions(normals="face"))


@pytest.mark.parametrize("wireframe", [False, True])
def test_picture_of_the_welded_mesh_equals_the_teaching_path(wireframe, monkeypatch):
    # the compute path draws its welded mesh through an index buffer, the wireframe (which
    # needs a vertex per triangle corner) three vertex records per triangle
    calls = []
    original = compute.vertex_buffer_gl
    monkeypatch.setattr(compute, "vertex_buffer_gl",
                        lambda *a, **k: calls.append(k.get("indexed")) or original(*a, **k))
    kwargs = dict(bounds=((-3.05, -3.05, -2.0), (3.05, 3.05, 2.0)), cells=(40, 36, 24),
                  size=(128, 128), style=mc.Style(wireframe=wireframe))
    a = mc.picture(shapes.COMPOSITE, options=mc.SurfaceOptions(method="transform_feedback"),
                   **kwargs)
    b = mc.picture(shapes.COMPOSITE, options=mc.SurfaceOptions(method="compute"), **kwargs)
    assert calls == [not wireframe]
    assert a.std() > 10
    assert (np.abs(a.astype(int) - b) > 1).mean() < 0.001


def test_wireframe_refuses_an_index_buffer():
    grid = make_grid(SPHERE_BOUNDS, 12, texture_limit=gl.limits().max_3d_texture_size)
    spec = make_density(shapes.SPHERE, grid)

    def run(ctx):
        drawn = compute.vertex_buffer_gl(ctx, spec, grid, mc.SurfaceOptions(), indexed=True)
        assert drawn.indices is not None
        view = camera_view(OrbitCamera(), grid.lo, grid.hi, (16, 16))
        with gl.Scope() as scope:
            draw_gl(ctx, scope, drawn, view, (16, 16), Style(wireframe=True))

    with pytest.raises(ValueError, match="wireframe"):
        gl.call(run)


@pytest.mark.parametrize("indexed", [False, True])
@pytest.mark.parametrize("chunk_bytes", [None, 2000 * 3 * VERTEX.itemsize])
def test_slabs_cover_the_triangles_in_z_order_and_keep_the_picture(indexed, chunk_bytes):
    # the compute path's triangles come in cell order, z slowest: each slab is the range of
    # triangles whose cells lie between its two z, and drawing the slabs nearest the eye first
    # changes the speed, not the picture (compared with the soup drawn in one call)

    grid = make_grid(((-3.05, -3.05, -2.0), (3.05, 3.05, 2.0)), (40, 36, 30),
                     texture_limit=gl.limits().max_3d_texture_size)
    spec = make_density(shapes.COMPOSITE, grid)
    opts = mc.SurfaceOptions()

    def run(ctx):
        view = (camera_view(OrbitCamera(), grid.lo, grid.hi, (160, 160)), (160, 160),
                Style("triplanar"))
        soup = compute.triangles_gl(ctx, spec, grid, opts)
        reference = _render_gl(ctx, soup, *view)
        # the buffers belong to the workspace until the next compute call: use them first
        drawn = compute.vertex_buffer_gl(ctx, spec, grid, opts, indexed=indexed,
                                         chunk_bytes=chunk_bytes)
        with gl.Scope() as scope:
            by_slabs = draw_gl(ctx, scope, drawn, *view)
        return drawn, soup, reference, by_slabs

    drawn, soup, reference, by_slabs = gl.call(run)
    assert 8 <= len(drawn.slabs) <= compute.DRAW_SLABS
    firsts = [first for _, _, first, _ in drawn.slabs]
    ends = [first + n for _, _, first, n in drawn.slabs]
    assert firsts[0] == 0 and ends[-1] == drawn.count == len(soup)
    assert firsts[1:] == ends[:-1]  # contiguous, in order
    z = soup["position"][:, 2]
    for z_low, z_high, first, n in drawn.slabs:
        # a triangle's corners lie in its cell, so within its slab's z
        assert z[first:first + n].min() >= z_low - 1e-5
        assert z[first:first + n].max() <= z_high + 1e-5
    assert reference.std() > 10
    assert (np.abs(reference.astype(int) - by_slabs) > 1).mean() < 1e-3


@pytest.mark.parametrize("density, library, why", [
    # texture() takes its mip level from screen derivatives in build_density's fragment
    # shader, level 0 in a compute shader: the values would differ
    ("return 1.0 - length(ws) + 0.5 * (texture(noiseVol0, ws).x - 0.5);", "", "implicit LOD"),
    # a student's function named like one of the compute passes' uniforms
    ("return 1.0 - cells(ws);", "float cells(vec3 p) { return length(p); }", "name clash"),
])
def test_densities_the_compute_passes_cannot_evaluate_take_the_texture(density, library, why):
    kwargs = dict(bounds=SPHERE_BOUNDS, cells=30)
    tf = mc.extract(density, options=mc.SurfaceOptions(method="transform_feedback", library=library),
                    **kwargs)
    with density_texture_spy() as textures:
        fast = mc.extract(density, options=mc.SurfaceOptions(method="compute", library=library),
                          **kwargs)
    assert len(textures) == 1, why
    assert fast.n_cells == tf.n_cells > 1000
    np.testing.assert_allclose(sorted_rows(fast.points), sorted_rows(tf.points), rtol=0, atol=1e-6)


def test_a_wrong_density_still_points_at_the_students_line_on_the_compute_path():
    with pytest.raises(gl.ShaderError, match="your density, line 2"):
        mc.extract("float r = length(ws);\nreturn 1.0 - r +;", bounds=SPHERE_BOUNDS, cells=20,
                   options=mc.SurfaceOptions(method="compute"))


# -- the two paths compared where both ran ------------------------------------

def test_two_paths_that_disagree_on_the_triangle_count_warn_once():
    """The counts each path gave one GLSL density and grid are compared (stated counts here,
    as a cut endless loop gives them: 128 by transform feedback, 0 by compute): the second
    path to disagree says so, once; equal counts, and the other path run again alone, stay
    quiet."""
    import warnings as warnings_module
    grid = make_grid(SPHERE_BOUNDS, 4, texture_limit=gl.limits().max_3d_texture_size)
    spec = make_density("float x = 0.0;\nwhile (true) { x += 1.0; }\nreturn x - 1.0;", grid)

    def report(*counts, grid=grid):
        with warnings_module.catch_warnings(record=True) as caught:
            warnings_module.simplefilter("always")
            gl.call(lambda ctx: [surface_module.warn_if_paths_disagree(ctx, spec, grid, m, n)
                                 for m, n in counts])
        return [str(w.message) for w in caught if w.category is UserWarning]

    warned = report(("transform_feedback", 128), ("compute", 0))
    assert len(warned) == 1 and warned[0].startswith(
        "the transform-feedback path gave 128 triangles and the compute path 0 "), warned
    assert "Does every loop in it end?" in warned[0]
    assert report(("compute", 0)) == []  # the disagreement was said once: alone again, quiet
    other = make_grid(SPHERE_BOUNDS, 5, texture_limit=gl.limits().max_3d_texture_size)
    assert report(("transform_feedback", 7), ("compute", 7), ("transform_feedback", 7),
                  grid=other) == []


def test_a_density_that_is_the_same_function_on_both_paths_stays_quiet():
    import warnings as warnings_module
    with warnings_module.catch_warnings():
        warnings_module.simplefilter("error")
        for method in ("transform_feedback", "compute", "transform_feedback"):
            mc.extract(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=4,
                       options=mc.SurfaceOptions(method=method))
