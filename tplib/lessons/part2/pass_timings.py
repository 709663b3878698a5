"""What the lab's passes cost: Q6's one instanced draw against a loop of draws, counted in host
calls (:func:`host_calls`, notebook 03) and timed (:func:`instanced_or_loop`, the appendix 07),
and each pass timed on grids of growing size (notebook 11).

These are the measurements of a teaching page (medians of a few runs, on whatever GL the
notebook runs on); ``benchmarks/bench_marching_cubes.py`` is the benchmark.  Nothing here
asserts a time.
"""
from __future__ import annotations

import contextlib
import time

import moderngl
import numpy as np

from tplib import gl
from tplib.i18n import _

from tplib.marching_cubes.passes.build_density import build_density
from tplib.marching_cubes.extraction import extract_passes
from tplib.marching_cubes.passes.render import render
from tplib.marching_cubes.options import SurfaceOptions

PASSES = ("build_density", "list_triangles", "gen_vertices")


def wall_times_ms(fn, repeats: int = 5) -> list[float]:
    """Wall time of each of ``repeats`` calls of ``fn()``, in milliseconds, after one warm-up
    call (programs compiled, caches filled): the one timing loop of tplib and its benchmarks.
    A GL stage must end with ``ctx.finish()`` inside ``fn`` so the clock stops when the GPU is
    done."""
    if not isinstance(repeats, int) or repeats < 1:
        raise ValueError(f"repeats must be an integer of at least 1, got {repeats!r}")
    fn()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(1e3 * (time.perf_counter() - start))
    return times


def median_ms(fn, repeats: int = 5) -> float:
    """The median of :func:`wall_times_ms`."""
    return float(np.median(wall_times_ms(fn, repeats)))


def instanced_or_loop(density, *, bounds, cells, repeats: int = 5) -> dict:
    """Q6: ``build_density`` by one ``glDrawArraysInstanced`` and by a loop of ``glDrawArrays``
    (one per slice), compared and timed.

    Parameters
    ----------
    density, bounds, cells
        As in :func:`tplib.marching_cubes.build_density`.
    repeats : int
        Timed calls of each way (after a warm-up); the medians are returned.

    Returns
    -------
    dict
        ``slices`` (z layers of the texture, one quad each), ``identical`` (the two textures
        read back are equal bit for bit), ``instanced_ms`` and ``loop_ms`` (median times, with
        the read-back), ``per_draw_us`` (the difference per extra draw of the loop, in µs).
    """
    one = build_density(density, bounds=bounds, cells=cells, instanced=True)
    loop = build_density(density, bounds=bounds, cells=cells, instanced=False)
    slices = one.shape[2]
    t_one = median_ms(lambda: build_density(density, bounds=bounds, cells=cells), repeats)
    t_loop = median_ms(lambda: build_density(density, bounds=bounds, cells=cells,
                                             instanced=False), repeats)
    return {"slices": slices, "identical": one.tobytes() == loop.tobytes(),
            "instanced_ms": t_one, "loop_ms": t_loop,
            "per_draw_us": 1e3 * (t_loop - t_one) / max(slices - 1, 1)}


def host_calls(density, *, bounds, cells) -> dict:
    """Q6: the calls the host makes to OpenGL to draw ``build_density``'s slices, by one
    ``glDrawArraysInstanced`` and by a loop of ``glDrawArrays``, counted as the pass runs.

    Every draw (``VertexArray.render``: one ``glDrawArrays*`` call) and every uniform set
    (``Uniform.value = ...``: one ``glUniform*`` call) made while ``build_density`` runs is
    counted, on the GL thread, for each way.

    Parameters
    ----------
    density, bounds, cells
        As in :func:`tplib.marching_cubes.build_density`.

    Returns
    -------
    dict
        ``slices`` (z layers of corners), and for ``"instanced"`` and ``"loop"`` a dict of
        ``draws`` and ``uniform_sets``.
    """
    return gl.call(_host_calls_gl, density, bounds, cells)


def host_calls_text(calls) -> str:
    """:func:`host_calls`' counts as two lines of text, one per way (what notebook 03 prints)."""
    return "\n".join(_("{way:>9}: {draws:2d} draw calls, {sets:2d} uniform sets").format(
        way=way, draws=calls[way]["draws"], sets=calls[way]["uniform_sets"])
        for way in ("instanced", "loop"))


def _host_calls_gl(ctx, density, bounds, cells):
    out = {}
    for way, instanced in (("instanced", True), ("loop", False)):
        with _counting() as counts:
            volume = build_density(density, bounds=bounds, cells=cells, instanced=instanced)
        out[way] = dict(counts)
    out["slices"] = volume.shape[2]
    return out


@contextlib.contextmanager
def _counting():
    """Count the draw calls (moderngl's and :func:`tplib.gl.rawgl.draw`) and uniform sets
    while the block runs (on the GL thread, where every GL call of tplib runs: nothing else
    draws meanwhile)."""
    counts = {"draws": 0, "uniform_sets": 0}
    render, value, draw = moderngl.VertexArray.render, moderngl.Uniform.value, gl.rawgl.draw

    def counted_render(self, *args, **kwargs):
        counts["draws"] += 1
        return render(self, *args, **kwargs)

    def counted_draw(*args, **kwargs):  # the passes' own glDrawArrays* (GIL released)
        counts["draws"] += 1
        return draw(*args, **kwargs)

    def counted_set(self, v):
        counts["uniform_sets"] += 1
        value.fset(self, v)

    moderngl.VertexArray.render = counted_render
    moderngl.Uniform.value = property(value.fget, counted_set)
    gl.rawgl.draw = counted_draw
    try:
        yield counts
    finally:
        moderngl.VertexArray.render, moderngl.Uniform.value, gl.rawgl.draw = render, value, draw


def pass_milliseconds(density, *, bounds, cells, repeats: int = 3,
                      size=(512, 512)) -> dict:
    """Each pass of the lab (geometry shaders and transform feedback) timed on one grid.

    Parameters
    ----------
    density, bounds, cells
        As in :func:`tplib.marching_cubes.extract_passes`.
    repeats : int
        Runs after a warm-up; the medians are returned.
    size : (int, int)
        The picture ``render`` draws.

    Returns
    -------
    dict
        ``cells`` (cell count), ``triangles``, the GPU milliseconds of ``build_density``,
        ``list_triangles`` and ``gen_vertices`` (``ctx.finish()`` inside, read-backs
        excluded), ``render`` (wall time of :func:`tplib.marching_cubes.render`, read-back
        included), and the work units: ``list_triangles_us_per_1000_cells``,
        ``gen_vertices_us_per_1000_triangles``.
    """
    if not isinstance(repeats, int) or repeats < 1:
        raise ValueError(f"repeats must be an integer of at least 1, got {repeats!r}")

    def run():
        return extract_passes(density, bounds=bounds, cells=cells,
                              options=SurfaceOptions(method="transform_feedback"))

    run()  # warm-up
    first = run()  # the one run kept whole (its vertices are drawn); of the others, the times:
    times = [first.milliseconds] + [run().milliseconds for _ in range(repeats - 1)]
    out = {name: float(np.median([ms[name] for ms in times])) for name in PASSES}
    out["render"] = median_ms(lambda: render(first.vertices, size=size), repeats)
    n_cells, triangles = first.grid.cell_count, len(first.records)
    out.update(cells=n_cells, triangles=triangles,
               list_triangles_us_per_1000_cells=1e6 * out["list_triangles"] / n_cells,
               gen_vertices_us_per_1000_triangles=1e6 * out["gen_vertices"] / max(triangles, 1))
    return out


def pass_table(density, *, bounds, grids=(32, 64, 128), repeats: int = 3,
               size=(512, 512)) -> str:
    """:func:`pass_milliseconds` for each grid of ``grids`` (cells per side), as a text table."""
    lines = [f"{'cells':>7} {'triangles':>9} " + " ".join(f"{p:>15}" for p in PASSES)
             + f" {'render ' + 'x'.join(map(str, size)):>13}"
             + "  list_triangles per 1000 cells, gen_vertices per 1000 triangles"]
    for n in grids:
        m = pass_milliseconds(density, bounds=bounds, cells=n, repeats=repeats, size=size)
        lines.append(f"{n:>6}³ {m['triangles']:>9} "
                     + " ".join(f"{m[p]:>12.1f} ms" for p in PASSES)
                     + f" {m['render']:>10.1f} ms  {m['list_triangles_us_per_1000_cells']:>6.0f} µs"
                     + f" {m['gen_vertices_us_per_1000_triangles']:>20.0f} µs")
    return "\n".join(lines)
