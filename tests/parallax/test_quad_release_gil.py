"""Part 1's quad is drawn with the GIL released (tplib.gl.rawgl.draw, as Part 2's passes are):
llvmpipe turns a program's fragment shader into machine code at its first draw, and a long
student block keeps the driver there for a while, during which the kernel's other threads must
run.  The pictures are the same bytes as when moderngl draws them."""
import time

import moderngl
import pytest

import tplib.gl as gl
import tplib.parallax as px
from ticker import ticking
from tplib.gl import rawgl
from tplib.parallax.renderer import _defaults, _draw, _params

pytestmark = pytest.mark.gl

CASES = [dict(mode="normal"), dict(view=px.QuadView(camera_pitch=50.0), mode="pom",
                                   height_scale=0.08, self_shadow=True),
         dict(view=px.QuadView(rotation=30.0), mode="parallax", size=(96, 64)), dict(mode="flat")]


def _pictures():
    return ([px.render(**{"size": 128, **case}) for case in CASES]
            + [px.read_varying("tangent_view_dir", view=px.QuadView(camera_yaw=20.0), size=64),
               px.shifted_text_coords("steep", view=px.QuadView(camera_pitch=40.0), size=64)])


def test_pictures_are_byte_identical_to_modernglls_own_draw(monkeypatch):
    drawn = []
    draw = rawgl.draw

    def counted(vao, mode, vertices, **kwargs):
        drawn.append((mode, vertices))
        draw(vao, mode, vertices, **kwargs)

    monkeypatch.setattr(rawgl, "draw", counted)
    ours = _pictures()
    assert drawn == [(moderngl.TRIANGLES, 6)] * len(ours), "the quad is drawn by rawgl.draw"
    monkeypatch.setattr(rawgl, "draw", lambda vao, mode, vertices, first=0, instances=1:
                        vao.render(mode, vertices, first=first, instances=instances))
    theirs = _pictures()
    for a, b in zip(ours, theirs):
        assert a.dtype == b.dtype and a.shape == b.shape
        assert a.tobytes() == b.tobytes()


def _long_block(terms: int, salt: float) -> str:
    """Q1's block lighting with a long sum of sines, distinct for each ``salt`` (no cache has
    its machine code)."""
    body = " + ".join(f"{1e-5 * (i + 1):.5f}*sin(uv.x*{i % 7 + 1}.0+uv.y*{i % 5}.0+{salt})"
                      for i in range(terms))
    return ("vec3 n = normalize(texture(normal_tex, uv).rgb * 2.0 - 1.0);\n"
            f"colour = phong(base, n, light_dir, view_dir, 32.0) * (1.0 + {body});")


def test_another_thread_runs_while_the_quads_first_draw_compiles(monkeypatch):
    draws = []  # (start, end) of each draw call on the GL thread, moderngl's or rawgl's

    def timed(draw):
        def call(*args, **kwargs):
            start = time.perf_counter()
            draw(*args, **kwargs)
            draws.append((start, time.perf_counter()))
        return call

    monkeypatch.setattr(rawgl, "draw", timed(rawgl.draw))
    monkeypatch.setattr(moderngl.VertexArray, "render", timed(moderngl.VertexArray.render))
    params = _params(**{**_defaults(), "mode": "normal", "size": 32})
    block = {"normal_lighting": _long_block(150, time.time() % 1)}
    with ticking(0.001) as ticks:  # the kernel's message threads
        image = gl.call(_draw, params, "f1", block)
    assert image.shape == (32, 32, 4) and image[..., 3].max() == 255
    (start, end), = draws
    if end - start < 0.05:
        pytest.skip(f"the first draw took {1e3 * (end - start):.0f} ms: too fast to tell")
    during = sum(start < t < end for t in ticks)
    # with moderngl's vao.render (the GIL held) the ticker cannot wake up during the draw: 1
    # tick in 2.3 s, against thousands with rawgl.draw (a loaded machine's ticker ticks less)
    assert during >= max(5, 0.05 * (end - start) / 0.001), \
        f"{during} ticks during a {1e3 * (end - start):.0f} ms draw"
