"""Widget change → new picture, at 64³ (goal ≤ 100 ms on llvmpipe).

What a change of each kind of widget costs in ``05_density_functions`` / ``06_triplanar``:

* a weight slider: the weights are uniforms (``compose(..., uniform=True)``), so every pass
  runs again and the render, but nothing is compiled;
* a term checkbox: a new density shader, compiled the first time (then cached);
* a noise octave's frequency: a uniform too (``octaves_glsl(..., uniform=True)``);
* the same weight change with the weights written into the GLSL as numbers (each new value a
  new shader to compile), for comparison;
* a shading widget (texturing, sharpness, occlusion toggle, camera): the render alone, the
  surface comes from the cache.

Run: ``python benchmarks/bench_shapes.py`` (medians of 7 runs after a warm-up).
"""
from __future__ import annotations

import time

from tplib.lessons.part2.pass_timings import median_ms
from tplib.marching_cubes import render
from tplib.marching_cubes.densities import noise
from tplib.marching_cubes.densities import terms
from tplib.marching_cubes import surface_cache as shading
from tplib.marching_cubes import OrbitCamera, Style, SurfaceOptions

CELLS = 64
BOUNDS = terms.SHAPE_BOUNDS
SIZE = (384, 384)
REPEATS = 7


def _surface(weights, rays=0, fresh=False, uniform=True, method="transform_feedback"):
    body, _ = terms.compose(weights, noise=terms.noise_term(**terms.REPORT_NOISE), uniform=uniform)
    if fresh:
        shading.clear_cache()
    options = SurfaceOptions(occlusion_rays=rays, method=method,
                             uniforms=terms.weight_uniforms(weights) if uniform else None)
    return shading.surface(body, bounds=BOUNDS, cells=CELLS, options=options)


def _picture(weights, rays=0, fresh=False, uniform=True, method="transform_feedback",
             texturing="none", yaw=30.0):
    return render(_surface(weights, rays, fresh, uniform, method), size=SIZE,
                  camera=OrbitCamera(yaw=yaw, up="z"), style=Style(texturing=texturing))


COLUMNS = ("widget change → new picture", "median ms", "triangles")


def run():
    """Rows of (what changes, milliseconds, triangles)."""
    rows = []
    full = {name: 1.0 for name in terms.COMPOSITE}
    no_noise = {name: 1.0 for name in terms.COMPOSITE[:-1]}
    for label, weights, rays in (("sphere", {"sphere": 1.0}, 0),
                                 ("composite, no noise", no_noise, 0),
                                 ("composite + noise", full, 0),
                                 ("composite + noise, occlusion 16 rays", full, 16)):
        for method in ("transform_feedback", "compute"):  # the notebooks' 64³: compute
            ms = median_ms(lambda: _picture(weights, rays, fresh=True, method=method), REPEATS)
            rows.append((f"weight slider: {label} ({method})", ms,
                         len(_surface(weights, rays, method=method)) // 3))
    counter = iter(range(10_000))

    def written_weight():
        # a value never seen, not even by Mesa's on-disk shader cache in an earlier run
        weights = dict(full, helix=1.0 + 1e-4 * next(counter) + 1e-12 * time.time_ns() % 1e-5)
        _picture(weights, fresh=True, uniform=False)
    rows.append(("weight slider, weights written in the GLSL (compile each move)",
                 median_ms(written_weight, REPEATS), None))
    rows.append(("term checkbox, shader seen before (cached program)",
                 median_ms(lambda: _picture(no_noise, fresh=True), REPEATS), None))

    def noise_frequency():  # the octaves are uniforms: nothing compiles
        octaves = [(0.5 + 1e-3 * next(counter), 1.0)]
        body, _ = terms.compose(full, noise=terms.noise_term(octaves, uniform=True), uniform=True)
        shading.clear_cache()
        v = shading.surface(body, bounds=BOUNDS, cells=CELLS,
                            options=SurfaceOptions(uniforms={**terms.weight_uniforms(full),
                                                             **noise.octave_uniforms(octaves)}))
        render(v, size=SIZE, camera=OrbitCamera(up="z"))
    rows.append(("noise frequency slider: composite + noise",
                 median_ms(noise_frequency, REPEATS), None))
    for label, style in (("shading change: triplanar", dict(texturing="triplanar")),
                         ("shading change: naive", dict(texturing="naive")),
                         ("shading change: weights RGB", dict(texturing="weights")),
                         ("camera change", dict(texturing="triplanar", yaw=80.0))):
        rows.append((label, median_ms(lambda: _picture(full, **style), REPEATS), None))
    return rows


def main():
    from tplib import gl

    rows = run()
    print(f"bench_shapes: {CELLS}³ cells, picture {SIZE[0]}x{SIZE[1]}, {gl.limits().renderer}")
    print(f"{'widget change → new picture':72s} {'ms':>8s} {'triangles':>10s}")
    for label, ms, triangles in rows:
        print(f"{label:72s} {ms:8.1f} {'' if triangles is None else triangles:>10}")


if __name__ == "__main__":
    main()
