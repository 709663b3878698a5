"""The GL thread waits for the driver with the GIL released (tplib.gl.rawgl.finish before each
read-back), and the pictures read back are the same bytes as when moderngl's read does the wait."""
import time

import numpy as np
import pytest

import tplib.gl as gl
from ticker import ticking
import tplib.marching_cubes as mc
import tplib.parallax as px
from tplib.gl import rawgl

pytestmark = pytest.mark.gl

VERTEX = """#version 430
void main() { vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2); gl_Position = vec4(2.0 * p - 1.0, 0.0, 1.0); }"""
# a slow fragment shader: each pixel iterates a few thousand times (llvmpipe: tenths of a second)
SLOW = """#version 430
uniform int steps;
out vec4 colour;
void main() {
    vec2 z = gl_FragCoord.xy / 256.0;
    for (int i = 0; i < steps; i++) z = vec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) * 0.5 + 0.25;
    colour = vec4(fract(z * 7.0), 0.5, 1.0);
}"""


def _pictures():
    """What live views draw: Part 1's POM and a Part 2 picture (render_pass, transform
    feedback and the compute path's read-backs)."""
    return [px.render("pom", view=px.QuadView(camera_pitch=50.0), height_scale=0.08, size=200),
            mc.picture(mc.SPHERE, bounds=((-1.2,) * 3, (1.2,) * 3), cells=24, size=(160, 160),
                       options=mc.SurfaceOptions(method="transform_feedback")),
            mc.picture(mc.SPHERE, bounds=((-1.2,) * 3, (1.2,) * 3), cells=24, size=(160, 160),
                       options=mc.SurfaceOptions(method="compute"))]


def test_pictures_are_byte_identical_with_and_without_the_wait_outside_moderngl(monkeypatch):
    after = _pictures()
    monkeypatch.setattr(rawgl, "finish", lambda: None)  # moderngl's read-back waits instead
    before = _pictures()
    for a, b in zip(after, before):
        assert a.dtype == b.dtype and a.shape == b.shape
        assert a.tobytes() == b.tobytes()


def _slow_picture(ctx, steps):
    prog = ctx.program(vertex_shader=VERTEX, fragment_shader=SLOW)
    prog["steps"].value = steps
    vao = ctx.vertex_array(prog, [])
    try:
        return gl.render_pass(ctx, lambda: vao.render(vertices=3), (256, 256), depth=False)
    finally:
        vao.release()
        prog.release()


def test_another_thread_runs_while_the_gl_thread_waits_for_a_render(monkeypatch):
    waits = []  # (start, end) of each wait for the driver on the GL thread
    finish = rawgl.finish

    def timed_finish():
        start = time.perf_counter()
        finish()
        waits.append((start, time.perf_counter()))

    monkeypatch.setattr(rawgl, "finish", timed_finish)
    with ticking(0.001) as ticks:  # the kernel's message threads
        image = gl.call(_slow_picture, 4000)
    assert image.shape == (256, 256, 4)
    assert len(waits) == 1, "render_pass waits for the draw once, before its read-back"
    start, end = waits[0]
    if end - start < 0.05:
        pytest.skip(f"the render took {1e3 * (end - start):.0f} ms: too fast to tell")
    during = sum(start < t < end for t in ticks)
    # with the GIL held for the wait this is 0 (the ticker cannot even wake up)
    assert during >= 5, f"{during} ticks during a {1e3 * (end - start):.0f} ms wait"
