"""Part 1 speed: one 512² frame per mode, and the slider round trip (render + PNG encode).

Run:  python benchmarks/bench_parallax.py
Goals: POM ≤ 16 ms a frame, slider round trip ≤ 50 ms.  The machine may be shared:
the table gives the median and the best of the repeats, and the ratio to the normal-mapped
frame measured in the same run.

A frame is timed on the GL thread (inside ``gl.call``): uniforms, texture binding, draw into a
fresh framebuffer, read back, ``ctx.finish()`` before the clock stops.  The round trip is timed
from the caller, as a slider callback sees it: ``tplib.parallax.render`` (validation, hop to the
GL thread, frame) plus ``tplib.display.image_view.to_png``.  Medians of ``REPEATS`` after ``WARMUP``.
"""
from __future__ import annotations

import statistics
import time

from tplib import gl
from tplib.display import image_view as widgets
import tplib.parallax as px

from tplib.parallax import renderer as _render

SIZE = 512
WARMUP = 3
REPEATS = 15
VIEW = dict(view=px.QuadView(camera_pitch=60.0, camera_yaw=20.0), height_scale=0.08, size=SIZE)


CASES = [(mode, False) for mode in px.MODES] + [("pom", True)]


def _time_frames(ctx, cases, repeats, warmup):
    """Seconds per frame of each case; the cases take turns, so a busy machine slows all alike."""
    params = [_render._params(**{**_render._defaults(), **VIEW, "mode": mode,
                                 "self_shadow": shadow}) for mode, shadow in cases]
    times = [[] for _ in cases]
    for i in range(warmup + repeats):
        for k, p in enumerate(params):
            start = time.perf_counter()
            _render._draw(ctx, p, "f1")
            ctx.finish()
            if i >= warmup:
                times[k].append(time.perf_counter() - start)
    return times


def _round_trips(repeats):
    times = []
    for i in range(WARMUP + repeats):
        start = time.perf_counter()
        widgets.to_png(px.render("pom", **{**VIEW, "height_scale": 0.05 + 0.001 * i}))
        if i >= WARMUP:
            times.append(time.perf_counter() - start)
    return times


def run(repeats: int = REPEATS) -> list[dict]:
    """The benchmark rows: ``{"case", "median_ms", "best_ms", "goal_ms", "vs_normal"}``.

    ``vs_normal`` is the ratio of the median to the median of the "normal" frame, same run.
    """
    rows = []
    frames = gl.call(_time_frames, CASES, repeats, WARMUP)
    for (mode, shadow), samples in zip(CASES, frames):
        rows.append({"case": f"frame {SIZE}² {mode}" + (" + self_shadow" if shadow else ""),
                     "samples": samples, "goal_ms": 16.0 if (mode, shadow) == ("pom", False) else None})
    rows.append({"case": f"slider round trip {SIZE}² pom (render + PNG)",
                 "samples": _round_trips(repeats), "goal_ms": 50.0})
    for row in rows:
        samples = row.pop("samples")
        row["median_ms"] = 1000.0 * statistics.median(samples)
        row["best_ms"] = 1000.0 * min(samples)
    normal = rows[px.MODES.index("normal")]["median_ms"]
    for row in rows:
        row["vs_normal"] = row["median_ms"] / normal
    return rows


def main() -> None:
    print(f"renderer: {gl.limits().renderer}")
    print(f"{'case':44s} {'median ms':>10s} {'best ms':>8s} {'goal ms':>8s} {'x normal':>9s}")
    for row in run():
        goal = f"{row['goal_ms']:.0f}" if row["goal_ms"] else ""
        print(f"{row['case']:44s} {row['median_ms']:10.1f} {row['best_ms']:8.1f} {goal:>8s} "
              f"{row['vs_normal']:9.2f}")


if __name__ == "__main__":
    main()
