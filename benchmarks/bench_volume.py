"""numpy volume → mesh: the upload, and ``extract`` against VTK.

    python benchmarks/bench_volume.py            # 256³ (about a minute)
    python benchmarks/bench_volume.py 64,128

For the sphere's corner samples at n³ cells (float32, C order, indexed ``[i, j, k]``):

* ``upload``: the volume into a density texture on the GL thread (``ctx.finish()`` inside
  the clock), ``after`` = :func:`tplib.marching_cubes.passes.build_density.upload_volume` (one
  y-slab at a time), ``before`` = the one-copy ``volume.transpose(2, 1, 0).tobytes()`` then
  ``ctx.texture3d`` it replaced;
* ``extract``: ``mc.extract(volume, method="compute", welded=True)``, numpy in, pyvista mesh
  out, as a user calls it, with either upload;
* ``VTK FE``: pyvista's flying edges on the same samples (``ImageData`` + ``contour``), the
  peer, and each tplib time over it.

Medians of ``repeats`` after a warm-up; the two uploads take turns in one run.  Nothing here
is asserted; compare rows of one run only.
"""
from __future__ import annotations

import statistics
import sys
import time

import numpy as np

from tplib import gl
from tplib import marching_cubes as mc
from tplib.marching_cubes.grid import make_grid

# the module (the package exports its function of the same name)
build_density = sys.modules["tplib.marching_cubes.passes.build_density"]

SIZES = (256,)
REPEATS = 5
BOUNDS = ((-1.2,) * 3, (1.2,) * 3)
COLUMNS = ("cells", "way", "upload before ms", "upload after ms", "after / before",
           "extract before ms", "extract after ms", "VTK FE ms", "extract after / VTK FE")


def _old_upload(ctx, volume):
    import moderngl

    texture = ctx.texture3d(volume.shape, 1, volume.transpose(2, 1, 0).tobytes(), dtype="f4")
    texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
    return texture


def _upload_ms(ctx, upload, volume):
    start = time.perf_counter()
    upload(ctx, volume).release()
    ctx.finish()
    return 1e3 * (time.perf_counter() - start)


def run(repeats: int = REPEATS, sizes=SIZES) -> list[tuple]:
    import pyvista as pv

    new = build_density.upload_volume
    rows = []
    for n in sizes:
        grid = make_grid(BOUNDS, n, texture_limit=gl.limits().max_3d_texture_size)
        x, y, z = np.meshgrid(*grid.axes(), indexing="ij", sparse=True)
        volume = (1.0 - np.sqrt(x * x + y * y + z * z)).astype(np.float32)
        times = {k: [] for k in ("up_old", "up_new", "ex_old", "ex_new", "vtk")}

        def extract():
            return mc.extract(volume, bounds=BOUNDS, cells=n, welded=True,
                              options=mc.SurfaceOptions(method="compute"))

        def vtk():
            image = pv.ImageData(dimensions=grid.corners, origin=grid.lo, spacing=grid.spacing)
            image.point_data["density"] = volume.ravel(order="F")
            return image.contour([0.0], scalars="density", method="flying_edges")

        extract(), vtk()  # warm-up: compile, caches
        for _ in range(repeats):
            for key, upload in (("old", _old_upload), ("new", new)):
                times["up_" + key].append(gl.call(_upload_ms, upload, volume))
                build_density.upload_volume = upload
                try:
                    start = time.perf_counter()
                    extract()
                    times["ex_" + key].append(1e3 * (time.perf_counter() - start))
                finally:
                    build_density.upload_volume = new
            start = time.perf_counter()
            vtk()
            times["vtk"].append(1e3 * (time.perf_counter() - start))
        m = {k: statistics.median(v) for k, v in times.items()}
        rows.append((f"{n}³", "sphere, numpy → welded mesh", round(m["up_old"], 1),
                     round(m["up_new"], 1), round(m["up_new"] / m["up_old"], 2),
                     round(m["ex_old"], 1), round(m["ex_new"], 1), round(m["vtk"], 1),
                     round(m["ex_new"] / m["vtk"], 2)))
    return rows


if __name__ == "__main__":
    sizes = tuple(int(s) for s in sys.argv[1].split(",")) if len(sys.argv) > 1 else SIZES
    print(f"{gl.limits().renderer}; medians of {REPEATS}; ms\n")
    print("| " + " | ".join(COLUMNS) + " |")
    print("|" + "---|" * len(COLUMNS))
    for row in run(sizes=sizes):
        print("| " + " | ".join(str(c) for c in row) + " |")
