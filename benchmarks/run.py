"""All of tplib's benchmarks in one command, and the marching-cubes speed table.

    python -m benchmarks                      # or: python benchmarks/run.py
    python benchmarks/run.py --sizes 32,64,128,256 --json out.json
    python benchmarks/run.py --quick          # fewer sizes and repeats (about 2 minutes)

The table compares, for the lab's sphere and composite at each grid size, on the same corner
samples and in the same run:

* tplib's passes: ``density`` (the fragment-shader pass, a 3D texture); ``extraction`` from
  that texture to numpy, by the lab's transform-feedback passes (``tf``, three vertex records
  per triangle), by the compute path giving the same records (``compute soup``) and by the
  compute path giving the welded mesh (``compute welded``: each vertex once and three indices
  per triangle, what VTK gives; ``compute / FE`` compares these two); ``render`` (512², Phong
  + triplanar, the compute path's welded mesh drawn as pictures draw it, picture read back);
  ``picture`` (what a slider costs: density + extraction + render 512² + read-back, one
  ``mc.picture`` call) for both methods -- the compute path evaluates the formula in place
  instead of writing the density texture;
* the peers on the volume read back from the GPU: VTK flying edges and VTK marching cubes
  (pyvista ``contour``), scikit-image ``marching_cubes`` (if installed);
* formula → mesh as numpy: tplib (the compute path evaluating the formula in place, welded
  mesh read back: points, normals, triangles) against numpy evaluation of the same formula +
  VTK flying edges (points, triangles).

GPU work is timed on the GL thread, inside ``gl.call``, with ``ctx.finish()`` before the clock
stops.  Every time is the median of ``repeats`` runs after one warm-up.  ``peak RSS`` is the
process's peak resident memory so far (``resource.getrusage``); the sizes run in increasing
order, so the value on a row is the peak up to that grid.  VTK's flying edges runs without
normals (pyvista's default); tplib computes gradient normals: the ratios favour VTK.

Peak memory of each way of going from formula to mesh is also measured alone, in a fresh
process per way (``--peak-rss``), at the largest grid: the table's column mixes all stages.

Other benchmark modules (``benchmarks/bench_*.py``, each with ``run()`` returning rows) are run
too and their rows printed after the table, so this is the one command for all benchmarks.
"""
from __future__ import annotations

import argparse
import importlib.util
import inspect
import json
import resource
import subprocess
import sys
from pathlib import Path

import numpy as np

from tplib.lessons.part2.pass_timings import median_ms
from tplib import gl
from tplib import marching_cubes as mc
from tplib.camera import OrbitCamera
from tplib.marching_cubes import compute_path as compute
from tplib.marching_cubes.densities import shapes
from tplib.marching_cubes.passes.build_density import density_texture_gl, texture_to_volume
from tplib.marching_cubes.passes.gen_vertices import VERTEX, vertices_gl
from tplib.marching_cubes.grid import make_density, make_grid
from tplib.marching_cubes.passes.list_triangles import triangle_records_gl
from tplib.marching_cubes.passes.render import Style, camera_view, draw_gl
from tplib.marching_cubes.chain import SurfaceRequest, surface_gl

SIZES = (32, 64, 128, 256)
QUICK_SIZES = (32, 64, 128)
REPEATS = 5
QUICK_REPEATS = 3
RENDER = (512, 512)


def composite_numpy_fast(x, y, z):
    """The composite as a careful numpy user writes it: each term on the open-grid axes it
    depends on (most need x and y only), broadcast once at the end.  The fair peer for the
    formula → mesh comparison; equal to :func:`shapes.composite_numpy` (checked in
    :func:`measure`), which builds full 3D arrays and is several times slower."""
    def inv_length(a, b):  # the terms' guard: the length clamped to 0.001
        return 1.0 / np.maximum(np.sqrt(a * a + b * b), 0.001)

    xy = sum(inv_length(x - cx, y - cy) - 1.0 for cx, cy in ((1, 1), (-1, 1), (-1, -1), (1, -1)))
    xy = xy - (inv_length(x, y) - 2.5) - (x * x + y * y)
    return xy + (inv_length(x - 1.0, z + 1.0) - 1.0) + (np.cos(z) * x + np.sin(z) * y)


SHAPES = {
    "sphere": (shapes.SPHERE, ((-1.2,) * 3, (1.2,) * 3),
               lambda x, y, z: 1.0 - np.sqrt(x * x + y * y + z * z)),
    "composite": (shapes.COMPOSITE, ((-3.05, -3.05, -2.0), (3.05, 3.05, 2.0)),
                  composite_numpy_fast),
}
COLUMNS = [  # (key, heading, format)
    ("shape", "shape", "{}"), ("cells", "cells", "{}³"), ("triangles", "triangles", "{}"),
    ("density_ms", "density", "{:.1f}"),
    ("extract_tf_ms", "extract tf", "{:.1f}"),
    ("extract_compute_ms", "extract compute soup", "{:.1f}"),
    ("extract_welded_ms", "extract compute welded", "{:.1f}"),
    ("vtk_flying_edges_ms", "VTK FE", "{:.1f}"), ("vtk_marching_cubes_ms", "VTK MC", "{:.1f}"),
    ("skimage_ms", "skimage", "{:.1f}"),
    ("compute_vs_fe", "compute / FE", "{:.2f}×"), ("tf_vs_fe", "tf / FE", "{:.1f}×"),
    ("render_ms", "render 512²", "{:.1f}"),
    ("picture_tf_ms", "picture tf", "{:.1f}"), ("picture_compute_ms", "picture compute", "{:.1f}"),
    ("formula_tplib_ms", "formula→mesh tplib", "{:.1f}"),
    ("formula_numpy_vtk_ms", "numpy + VTK FE", "{:.1f}"),
    ("formula_speedup", "speed-up", "{:.1f}×"), ("peak_rss_mib", "peak RSS MiB", "{:.0f}"),
]


def _gpu_stages(ctx, spec, grid, repeats):
    """The GL-thread stages, each timed with ctx.finish() inside the clock."""
    options = mc.SurfaceOptions()

    def timed(fn):
        def run():
            fn()
            ctx.finish()
        return median_ms(run, repeats)

    row = {"density_ms": timed(lambda: density_texture_gl(ctx, spec, grid).release())}
    with gl.Scope() as scope:
        volume = scope.track(density_texture_gl(ctx, spec, grid))

        def transform_feedback():
            with gl.Scope() as inner:
                records, count = triangle_records_gl(ctx, volume, grid)
                inner.track(records)
                vbo, n = vertices_gl(ctx, volume, grid, records, count, options)
                if vbo is not None:
                    inner.track(vbo)
                    gl.read_records(vbo, n, VERTEX)

        row["extract_tf_ms"] = timed(transform_feedback)
        row["extract_compute_ms"] = timed(lambda: compute.triangles_gl(ctx, volume, grid, options))
        row["extract_welded_ms"] = timed(lambda: compute.mesh_gl(ctx, volume, grid, options))
        row["triangles"] = len(compute.triangles_gl(ctx, volume, grid, options)) // 3
        # drawn as pictures are: the welded mesh through its index buffer, slabs nearest first
        drawn = compute.vertex_buffer_gl(ctx, volume, grid, options, indexed=True)
        view = camera_view(OrbitCamera(), grid.lo, grid.hi, RENDER)
        style = Style(texturing="triplanar")

        def render():
            with gl.Scope() as inner:
                draw_gl(ctx, inner, drawn, view, RENDER, style)

        row["render_ms"] = timed(render) if drawn.count else float("nan")
        return row, texture_to_volume(volume)


def _formula_to_mesh(ctx, spec, grid, options, method="compute"):
    """(points, normals, triangles or None): the compute path evaluates the formula in place
    and reads back the welded mesh; the lab's passes write the volume and read back records."""
    if method == "compute":
        vertices, triangles = compute.mesh_gl(ctx, spec, grid, options)
        return vertices["position"], vertices["normal"], triangles
    with gl.Scope() as scope:
        request = SurfaceRequest(grid, spec, options, "transform_feedback")
        vertices = surface_gl(ctx, scope, request, output="vertices").vertices
        return vertices["position"], vertices["normal"], None


def _vtk_image(volume, grid):
    import pyvista as pv

    image = pv.ImageData(dimensions=grid.corners, origin=grid.lo, spacing=grid.spacing)
    image.point_data["density"] = volume.ravel(order="F")
    return image


def measure(name: str, n: int, repeats: int) -> dict:
    """One row of the table: one shape at n³ cells."""
    code, bounds, numpy_density = SHAPES[name]
    grid = make_grid(bounds, n, texture_limit=gl.limits().max_3d_texture_size)
    spec = make_density(code, grid)
    row, volume = gl.call(_gpu_stages, spec, grid, repeats)
    row = {"shape": name, "cells": n, **row}
    image = _vtk_image(volume, grid)
    row["vtk_flying_edges_ms"] = median_ms(
        lambda: image.contour([0.0], scalars="density", method="flying_edges"), repeats)
    row["vtk_marching_cubes_ms"] = median_ms(
        lambda: image.contour([0.0], scalars="density", method="marching_cubes"), repeats)
    try:
        from skimage.measure import marching_cubes
    except ImportError:  # the optional 'bench' extra
        row["skimage_ms"] = float("nan")
    else:
        row["skimage_ms"] = median_ms(
            lambda: marching_cubes(volume, 0.0, spacing=grid.spacing, method="lewiner"), repeats)
    row["compute_vs_fe"] = row["extract_welded_ms"] / row["vtk_flying_edges_ms"]
    row["tf_vs_fe"] = row["extract_tf_ms"] / row["vtk_flying_edges_ms"]
    for method in ("transform_feedback", "compute"):
        key = "picture_tf_ms" if method == "transform_feedback" else "picture_compute_ms"
        row[key] = median_ms(lambda: mc.picture(code, bounds=bounds, cells=n, size=RENDER,
                                                options=mc.SurfaceOptions(method=method),
                                                style=mc.Style(texturing="triplanar")), repeats)
    options = mc.SurfaceOptions()
    row["formula_tplib_ms"] = median_ms(
        lambda: gl.call(_formula_to_mesh, spec, grid, options), repeats)
    axes = grid.axes()

    if name == "composite":  # the fast peer computes the same volume as the terms' twins
        check = np.meshgrid(*(a[:: max(1, n // 16)] for a in axes), indexing="ij", sparse=True)
        np.testing.assert_allclose(composite_numpy_fast(*check), shapes.composite_numpy(*check),
                                   rtol=1e-9, atol=1e-9)

    def numpy_and_vtk():
        x, y, z = np.meshgrid(*axes, indexing="ij", sparse=True)
        with np.errstate(divide="ignore"):  # the composite's pillars are 1/0 on their axes
            volume = np.asarray(numpy_density(x, y, z), np.float32)
        image = _vtk_image(volume, grid)
        mesh = image.contour([0.0], scalars="density", method="flying_edges")
        return np.asarray(mesh.points), np.asarray(mesh.faces)

    row["formula_numpy_vtk_ms"] = median_ms(numpy_and_vtk, repeats)
    row["formula_speedup"] = row["formula_numpy_vtk_ms"] / row["formula_tplib_ms"]
    row["peak_rss_mib"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return row


def marching_cubes_table(sizes, repeats) -> list[dict]:
    rows = []
    for n in sizes:
        for name in SHAPES:
            rows.append(measure(name, n, repeats))
            print(f"  measured {name} {n}³", file=sys.stderr, flush=True)
    return rows


def format_table(rows: list[dict]) -> str:
    lines = ["| " + " | ".join(h for _, h, _ in COLUMNS) + " |",
             "|" + "---|" * len(COLUMNS)]
    for row in rows:
        cells = []
        for key, _, fmt in COLUMNS:
            value = row.get(key)
            cells.append("–" if value is None or (isinstance(value, float) and np.isnan(value))
                         else fmt.format(value))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


PEAK_RSS_WAYS = ("compute", "transform_feedback", "numpy + VTK FE")


def peak_rss_alone(way: str, shape: str, n: int) -> None:
    """Formula to mesh as numpy, three times, one way; print the peak RSS in MiB.

    Run in a fresh process (``--peak-rss``) so no other stage's memory counts."""
    code, bounds, numpy_density = SHAPES[shape]
    grid = make_grid(bounds, n, texture_limit=gl.limits().max_3d_texture_size)
    if way == "numpy + VTK FE":
        for _ in range(3):
            x, y, z = np.meshgrid(*grid.axes(), indexing="ij", sparse=True)
            with np.errstate(divide="ignore"):
                volume = np.asarray(numpy_density(x, y, z), np.float32)
            points = np.asarray(_vtk_image(volume, grid).contour(
                [0.0], scalars="density", method="flying_edges").points)
    else:
        spec = make_density(code, grid)
        options = mc.SurfaceOptions()
        for _ in range(3):
            points = gl.call(_formula_to_mesh, spec, grid, options, way)[0]
    assert len(points) > 0
    # VmHWM, not ru_maxrss: Linux carries ru_maxrss over from the parent through fork + exec
    status = Path("/proc/self/status")
    if status.exists():
        hwm = next(line for line in status.read_text().splitlines() if line.startswith("VmHWM"))
        print(int(hwm.split()[1]) / 1024)
    else:
        print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)


def peak_rss_table(n: int) -> list[dict]:
    rows = []
    for shape in SHAPES:
        for way in PEAK_RSS_WAYS:
            out = subprocess.run([sys.executable, str(Path(__file__).resolve()), "--peak-rss",
                                  way, shape, str(n)], capture_output=True, text=True, check=True)
            rows.append({"shape": shape, "cells": n, "formula → mesh": way,
                         "peak RSS MiB": float(out.stdout.split()[-1])})
    return rows


def other_modules(quick: bool, summaries: dict | None = None) -> dict[str, list]:
    """Rows of every ``benchmarks/bench_*.py`` ``run()``; with ``quick``, fewer repeats and
    sizes where the function takes them.  A module's ``summary(rows)``, if any, goes into
    ``summaries`` under the module's name."""
    results = {}
    for path in sorted(Path(__file__).parent.glob("bench_*.py")):
        spec = importlib.util.spec_from_file_location(f"benchmarks_{path.stem}", path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        if not callable(getattr(module, "run", None)):
            continue
        kwargs = {}
        if quick:
            accepted = inspect.signature(module.run).parameters
            if "repeats" in accepted:
                kwargs["repeats"] = 2
            if "sizes" in accepted:
                kwargs["sizes"] = (32, 64)
        print(f"  running {path.name}", file=sys.stderr, flush=True)
        columns = getattr(module, "COLUMNS", None)  # names of the fields of tuple rows
        if summaries is not None and callable(getattr(module, "summary", None)):
            summaries[path.stem] = module.summary
        results[path.stem] = [r if isinstance(r, dict) else dict(zip(columns, r))
                              for r in module.run(**kwargs)]
    return results


def format_rows(rows: list[dict]) -> str:
    keys = list(rows[0]) if rows else []
    lines = ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    lines += ["| " + " | ".join(_cell(r.get(k)) for k in keys) + " |" for r in rows]
    return "\n".join(lines)


def _cell(value) -> str:
    if isinstance(value, (tuple, list)):
        return " / ".join(map(_cell, value))
    return f"{value:.2f}" if isinstance(value, float) else str(value)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sizes", help="comma-separated cells per axis (default 32,64,128,256)")
    parser.add_argument("--repeats", type=int, help=f"timed runs per median (default {REPEATS})")
    parser.add_argument("--json", help="also write every row to this JSON file")
    parser.add_argument("--quick", action="store_true",
                        help=f"sizes {','.join(map(str, QUICK_SIZES))}, {QUICK_REPEATS} repeats")
    parser.add_argument("--only-marching-cubes", action="store_true",
                        help="skip the other benchmarks/bench_*.py modules")
    parser.add_argument("--peak-rss", nargs=3, metavar=("WAY", "SHAPE", "CELLS"),
                        help="internal: one formula-to-mesh way alone, print its peak RSS")
    args = parser.parse_args(argv)
    if args.peak_rss:
        way, shape, n = args.peak_rss
        return peak_rss_alone(way, shape, int(n))
    sizes = (tuple(int(s) for s in args.sizes.split(",")) if args.sizes
             else QUICK_SIZES if args.quick else SIZES)
    repeats = args.repeats or (QUICK_REPEATS if args.quick else REPEATS)
    if min(sizes) < 2 or repeats < 1:
        raise SystemExit("--sizes must be integers >= 2 and --repeats >= 1")
    limits = gl.limits()
    print(f"{limits.renderer} ({limits.version}); medians of {repeats} after a warm-up; ms\n")
    rows = marching_cubes_table(sorted(sizes), repeats)
    print("## Marching cubes: tplib (transform feedback, compute) and peers, same samples\n")
    print(format_table(rows))
    memory = peak_rss_table(max(sizes))
    print(f"\n## Peak memory, formula → mesh as numpy at {max(sizes)}³, each way alone\n")
    print(format_rows(memory))
    summaries = {}
    others = {} if args.only_marching_cubes else other_modules(args.quick, summaries)
    for name, module_rows in others.items():
        print(f"\n## {name}\n")
        print(format_rows(module_rows))
        if name in summaries:  # a module's own words under its table (bench_class: the sizing)
            print("\n" + summaries[name](module_rows))
    if args.json:
        Path(args.json).write_text(json.dumps(
            {"renderer": limits.renderer, "repeats": repeats, "marching_cubes": rows,
             "peak_rss": memory, **others},
            indent=1, default=str))


if __name__ == "__main__":
    main()
