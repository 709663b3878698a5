"""Speed of the marching-cubes passes (Q5-Q8), with VTK and numpy as peers in the same run.

    python benchmarks/bench_marching_cubes.py          # prints a table

Every number is the median (and the minimum) of ``REPEATS`` runs after one warm-up; the
minimum is the better estimate on a machine shared with other work.  GPU passes are timed on the
GL thread with ``ctx.finish()`` inside the timed region (so the work is done, not queued).
"""
from __future__ import annotations

import statistics
import time

import numpy as np

from tplib.lessons.part2.pass_timings import wall_times_ms
from tplib import gl
from tplib import marching_cubes as mc
from tplib.camera import OrbitCamera
from tplib.marching_cubes.densities import shapes
from tplib.marching_cubes.passes.build_density import density_texture_gl
from tplib.marching_cubes.passes.gen_vertices import vertices_gl
from tplib.marching_cubes.grid import make_density, make_grid
from tplib.marching_cubes.passes.list_triangles import CELLS_PER_POINT, triangle_records_gl
from tplib.marching_cubes.passes.render import DrawBuffers, Style, camera_view, draw_gl
from tplib.marching_cubes.world import build_world

REPEATS = 7
SIZES = (32, 64, 128)
SHAPES = {
    "sphere": (shapes.SPHERE, ((-1.2,) * 3, (1.2,) * 3)),
    "composite": (shapes.COMPOSITE, shapes.COMPOSITE_BOUNDS),
}


def median_and_min_ms(fn, repeats=REPEATS):
    """(median, minimum) wall time of ``fn()`` in ms, after one warm-up call."""
    times = wall_times_ms(fn, repeats)
    return statistics.median(times), min(times)


VARIANTS = {  # list_triangles: (cells per geometry-shader point, skip empty groups)
    "list_triangles (lab: 1 cell/point, every cell)": (1, False),
    "list_triangles (default: 8 cells/point, every cell)": (CELLS_PER_POINT, False),
    "list_triangles (active groups only, as the world)": (CELLS_PER_POINT, True),
}


def _pass_times(ctx, spec, grid, cells_per_point, skip_empty):
    """Each pass once, finished, on the GL thread: {pass: ms}."""
    out = {}
    options = mc.SurfaceOptions()
    with gl.Scope() as scope:
        t = time.perf_counter()
        volume = scope.track(density_texture_gl(ctx, spec, grid))
        ctx.finish()
        out["build_density"] = time.perf_counter() - t
        t = time.perf_counter()
        records, count = triangle_records_gl(ctx, volume, grid, cells_per_point=cells_per_point,
                                               skip_empty=skip_empty)
        scope.track(records)
        ctx.finish()
        out["list_triangles"] = time.perf_counter() - t
        t = time.perf_counter()
        vbo, n = vertices_gl(ctx, volume, grid, records, count, options)
        scope.track(vbo)
        ctx.finish()
        out["gen_vertices"] = time.perf_counter() - t
        view = camera_view(OrbitCamera(), grid.lo, grid.hi, (512, 512))
        t = time.perf_counter()
        draw_gl(ctx, scope, DrawBuffers(vbo, None, n), view, (512, 512),
                Style(texturing="triplanar"))
        out["render 512² + read-back"] = time.perf_counter() - t
    return {k: 1e3 * v for k, v in out.items()}, count


COLUMNS = ("shape", "cells", "stage", "median / min ms", "triangles")


def run(sizes=SIZES, repeats=REPEATS):
    """Rows of (shape, cells, stage, (median ms, min ms), triangles)."""
    import pyvista as pv

    rows = []
    for name, (code, bounds) in SHAPES.items():
        for n in sizes:
            grid = make_grid(bounds, n, texture_limit=gl.limits().max_3d_texture_size)
            spec = make_density(code, grid)
            for variant, (k, skip) in VARIANTS.items():
                gl.call(_pass_times, spec, grid, k, skip)  # warm-up
                samples = [gl.call(_pass_times, spec, grid, k, skip) for _ in range(repeats)]
                triangles = samples[0][1]
                for stage in samples[0][0]:
                    if stage == "list_triangles":
                        label = variant
                    elif (k, skip) == (CELLS_PER_POINT, False):  # the default
                        label = stage
                    else:
                        continue
                    times = [s[0][stage] for s in samples]
                    rows.append((name, n, label, (statistics.median(times), min(times)),
                                 triangles))
            rows.append((name, n, "end to end: picture() 512²", median_and_min_ms(
                lambda: mc.picture(code, bounds=bounds, cells=n,
                                   style=mc.Style(texturing="triplanar")), repeats),
                triangles))
            rows.append((name, n, "extract() → pyvista mesh", median_and_min_ms(
                lambda: mc.extract(code, bounds=bounds, cells=n), repeats), triangles))
            volume = mc.build_density(code, bounds=bounds, cells=n)
            lo, hi = np.array(bounds)
            image = pv.ImageData(dimensions=(n + 1,) * 3, origin=lo, spacing=(hi - lo) / n)
            image.point_data["d"] = volume.ravel(order="F")
            rows.append((name, n, "peer: VTK flying edges (same samples)", median_and_min_ms(
                lambda: image.contour([0.0], scalars="d", method="flying_edges"), repeats),
                image.contour([0.0], scalars="d", method="flying_edges").n_cells))
            if name == "sphere":
                g = grid.points()
                rows.append((name, n, "peer: numpy density evaluation", median_and_min_ms(
                    lambda: 1.0 - np.linalg.norm(g, axis=-1), repeats), ""))
    worlds = [build_world(progress=False) for _ in range(repeats + 1)][1:]  # after a warm-up
    world = [1e3 * w.seconds for w in worlds]
    rows.append(("world", "3×3×8 × 32³", "build_world (72 blocks)",
                 (statistics.median(world), min(world)),
                 int(worlds[-1].triangles_per_block.sum())))
    return rows


def main():
    rows = run()
    print(f"{gl.limits().renderer}; median and minimum of {REPEATS} runs after a warm-up\n")
    print("| shape | cells | stage | median ms | min ms | triangles |\n|---|---|---|---|---|---|")
    for shape, n, stage, (median, fastest), tri in rows:
        print(f"| {shape} | {n} | {stage} | {median:.1f} | {fastest:.1f} | {tri} |")


if __name__ == "__main__":
    main()
