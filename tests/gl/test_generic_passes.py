"""The shared passes, each compared with numpy."""
import numpy as np
import moderngl
import pytest

import tplib.gl as gl

pytestmark = pytest.mark.gl


def _gradient(ctx, size, dtype="f4"):
    prog = gl.program(ctx, vertex="common/fullscreen.vert", fragment="gradient.frag")
    prog["size"].value = size
    return gl.fullscreen_pass(ctx, prog, size, dtype=dtype)


def test_fragment_pass_matches_numpy():
    w, h = 64, 40
    image = gl.call(_gradient, (w, h))
    assert image.shape == (h, w, 4)
    x = (np.arange(w) + 0.5) / w
    y = (np.arange(h) + 0.5) / h
    y = y[::-1]  # render_pass returns rows top to bottom
    X, Y = np.meshgrid(x, y)
    np.testing.assert_allclose(image[..., 0], X, atol=1e-6)
    np.testing.assert_allclose(image[..., 1], Y, atol=1e-6)
    np.testing.assert_allclose(image[..., 2], X * Y, atol=1e-6)


def test_uint8_image_pass_is_normalised():
    image = gl.call(_gradient, (16, 16), "f1")
    assert image.dtype == np.uint8
    expected = np.round((np.arange(16) + 0.5) / 16 * 255)
    np.testing.assert_allclose(image[0, :, 0], expected, atol=1)


def _layered(ctx, size, instanced):
    prog = gl.program(ctx, vertex="common/slice.vert", geometry="common/slice.geom",
                      fragment="layered.frag")
    volume = gl.layered_pass(ctx, prog, size, instanced=instanced)
    try:
        return gl.read_texture(volume, "f4")
    finally:
        volume.release()


@pytest.mark.parametrize("instanced", [True, False])
def test_layered_pass_matches_numpy(instanced):
    nx, ny, nz = 9, 7, 5
    volume = gl.call(_layered, (nx, ny, nz), instanced)
    assert volume.shape == (nz, ny, nx)
    z, y, x = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    expected = np.sin(0.3 * x) + np.cos(0.2 * y) * z + 0.01 * x * y
    np.testing.assert_allclose(volume, expected, atol=1e-5)


def test_instanced_and_loop_layered_passes_are_identical():
    a = gl.call(_layered, (12, 10, 8), True)
    b = gl.call(_layered, (12, 10, 8), False)
    assert np.array_equal(a, b)


TAG = np.dtype([("tag", "<i4", 2)])


def _emit_program(ctx):
    """Each point emits ``per_point`` points tagged (point, k), captured as ``tag``."""
    return gl.program(ctx, vertex="emit_points.vert", geometry="emit_points.geom",
                      varyings=("tag",))


def _emit(ctx, points, per_point, capacity):
    prog = _emit_program(ctx)
    prog["per_point"].value = per_point
    with gl.Scope() as scope:
        vao = scope.track(ctx.vertex_array(prog, []))
        buffer, count = gl.transform_feedback(ctx, vao, mode=moderngl.POINTS, vertices=points,
                                              record_dtype=TAG, capacity=capacity)
        scope.track(buffer)
        return gl.read_records(buffer, count, TAG), buffer.size


def test_transform_feedback_grows_past_initial_buffer():
    points, per_point, capacity = 500, 7, 64  # 3500 records into a buffer made for 64
    records, size = gl.call(_emit, points, per_point, capacity)
    assert len(records) == points * per_point
    assert size >= points * per_point * TAG.itemsize
    got = {tuple(t) for t in records["tag"]}
    assert got == {(i, j) for i in range(points) for j in range(per_point)}


def test_transform_feedback_refuses_to_grow_past_max_records():
    def run(ctx):
        prog = _emit_program(ctx)
        prog["per_point"].value = 4
        with gl.Scope() as scope:
            vao = scope.track(ctx.vertex_array(prog, []))
            gl.transform_feedback(ctx, vao, mode=moderngl.POINTS, vertices=100,
                                  record_dtype=TAG, capacity=10, max_records=50)

    with pytest.raises(MemoryError, match="400 records"):
        gl.call(run)


def test_repeated_passes_keep_live_gl_objects_constant(assert_no_gl_leak):
    def one_round(ctx):
        _gradient(ctx, (32, 32))
        _layered(ctx, (8, 8, 8), True)
        _emit(ctx, 20, 3, 8)

    # the first round compiles and caches the programs
    before = assert_no_gl_leak(lambda _round: gl.call(one_round), rounds=300)
    assert before["Program"] >= 3  # the count sees real objects


def test_leak_counter_sees_a_leak():
    """The driver-level counter is not fooled: an unreleased buffer is counted."""
    def leak(ctx):
        before = gl.live_objects()
        buf = ctx.buffer(reserve=16)
        during = gl.live_objects()
        buf.release()
        return before["Buffer"], during["Buffer"]

    before, during = gl.call(leak)
    assert during == before + 1


def test_calls_from_another_thread_run_on_the_gl_thread():
    import threading

    seen = []
    t = threading.Thread(target=lambda: seen.append(gl.call(lambda ctx: gl.on_gl_thread())))
    t.start()
    t.join()
    assert seen == [True]
    assert not gl.on_gl_thread()


def test_exceptions_on_the_gl_thread_reach_the_caller():
    def boom(ctx):
        raise KeyError("from the GL thread")

    with pytest.raises(KeyError, match="from the GL thread"):
        gl.call(boom)
    assert gl.call(lambda ctx: 41 + 1) == 42  # the thread survives


def test_a_failing_layered_pass_leaves_no_object_behind(assert_no_gl_leak):
    """The loop-of-draws variant needs ``slice_offset``; refusing must not leak the volume."""
    def refused(ctx):
        prog = gl.program(ctx, vertex="common/fullscreen.vert", fragment="gradient.frag")
        with pytest.raises(ValueError, match="needs a 'slice_offset' uniform"):
            gl.layered_pass(ctx, prog, (8, 8, 4), instanced=False)

    assert_no_gl_leak(lambda _round: gl.call(refused), rounds=3)


def test_a_failing_transform_feedback_releases_its_buffer(assert_no_gl_leak):
    """moderngl refuses a draw mode the geometry shader does not take: the buffer goes too."""
    def wrong_mode(ctx):
        prog = _emit_program(ctx)
        with gl.Scope() as scope:
            vao = scope.track(ctx.vertex_array(prog, []))
            with pytest.raises(moderngl.Error, match="expects POINTS"):
                gl.transform_feedback(ctx, vao, mode=moderngl.TRIANGLES, vertices=3,
                                      record_dtype=TAG)

    assert_no_gl_leak(lambda _round: gl.call(wrong_mode), rounds=3)


def test_leak_counter_off_the_gl_thread_is_refused():
    """Off the GL thread no context is current and every count would silently read 0."""
    with pytest.raises(RuntimeError, match=r"run it as tplib.gl.call\(lambda ctx"):
        gl.live_objects()


def test_transform_feedback_refuses_a_primitive_size_the_geometry_shader_does_not_emit():
    def wrong_size(ctx):
        prog = _emit_program(ctx)
        with gl.Scope() as scope:
            vao = scope.track(ctx.vertex_array(prog, []))
            gl.transform_feedback(ctx, vao, mode=moderngl.POINTS, vertices=3, record_dtype=TAG,
                                  vertices_per_primitive=3)

    with pytest.raises(ValueError, match="emits points; pass vertices_per_primitive=1"):
        gl.call(wrong_size)
