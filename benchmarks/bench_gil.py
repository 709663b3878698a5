"""Does the kernel's other threads run while the GL thread draws? (the GIL)

    python benchmarks/bench_gil.py

moderngl keeps the GIL for the whole of each call, and a read-back (``texture.read()``,
``buffer.read()``, ``query.primitives``) first waits for every queued draw: on llvmpipe the
frame's whole render.  tplib's passes call ``glFinish`` through ctypes just before each
read-back (:func:`tplib.gl.rawgl.finish`), which waits with the GIL released.

For each picture below, drawn in a loop as a live view's worker draws it (``gl.call`` from
another thread), a third thread stands for the kernel's message threads: it sleeps 1 ms and
counts a tick, again and again.  The rows give its ticks per second while the pictures are
drawn, against the same thread with nothing drawn, and the pictures per second:

* ``after``: tplib as it is (``glFinish`` through ctypes before the read-back);
* ``before``: the same with :func:`tplib.gl.rawgl.finish` replaced by a no-op for the row,
  so moderngl's read-back does the wait, GIL held (the code before the change).

The two take turns in one run, ``ROUNDS`` times; the machine may be shared, so compare rows
of one run only.  Nothing here is asserted.
"""
from __future__ import annotations

import statistics
import threading
import time

import tplib.marching_cubes as mc
import tplib.parallax as px
from tplib.gl import rawgl

SECONDS = 1.5
ROUNDS = 2
COLUMNS = ("picture", "read-back wait", "pictures/s", "other thread ticks/s", "idle ticks/s",
           "ticks vs idle")

CASES = {  # what a live view draws: 02's height_scale picture, a 05-like Part 2 picture
    "02 POM 400²": lambda i: px.render("pom",
                                        view=px.QuadView(camera_pitch=50.0, camera_yaw=15.0, camera_distance=3.3),
                                        height_scale=0.05 + 0.0005 * (i % 100), size=400),
    "Part 2 picture 64³ 384²": lambda i: mc.picture(mc.COMPOSITE,
                                                   bounds=((-3.05, -3.05, -2.0), (3.05, 3.05, 2.0)),
                                                   cells=64, size=(384, 384),
                                                   camera=mc.OrbitCamera(yaw=30.0 + i)),
}


def _ticks_per_s(work, seconds: float) -> tuple[float, float]:
    """(ticks/s of a 1 ms sleeper, pictures/s of ``work``) while ``work(i)`` loops in a thread
    (``work`` None: the sleeper alone)."""
    stop = threading.Event()
    pictures = [0]

    def drawer():
        i = 0
        while not stop.is_set():
            work(i)
            i += 1
            pictures[0] = i

    thread = threading.Thread(target=drawer) if work else None
    if thread:
        thread.start()
        time.sleep(0.2)  # past the first call's compile
        pictures[0] = 0
    ticks, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        time.sleep(0.001)
        ticks += 1
    elapsed = time.perf_counter() - start
    drawn = pictures[0]
    stop.set()
    if thread:
        thread.join()
    return ticks / elapsed, drawn / elapsed


def run(repeats: int = ROUNDS) -> list[tuple]:
    """The benchmark rows (see :data:`COLUMNS`), medians over ``repeats`` rounds."""
    finish = rawgl.finish
    rows = []
    for name, work in CASES.items():
        work(0)  # compile and cache
        results = {"before": [], "after": []}
        for _ in range(repeats):
            for variant in ("before", "after"):
                rawgl.finish = (lambda: None) if variant == "before" else finish
                try:
                    idle, _ = _ticks_per_s(None, 0.5)
                    busy, rate = _ticks_per_s(work, SECONDS)
                finally:
                    rawgl.finish = finish
                results[variant].append((rate, busy, idle))
        for variant, label in (("before", "moderngl, GIL held (before)"),
                               ("after", "glFinish via ctypes (after)")):
            rate, busy, idle = (statistics.median(v) for v in zip(*results[variant]))
            rows.append((name, label, round(rate, 1), round(busy), round(idle),
                         round(busy / idle, 2)))
    return rows


if __name__ == "__main__":
    print("| " + " | ".join(COLUMNS) + " |")
    print("|" + "---|" * len(COLUMNS))
    for row in run():
        print("| " + " | ".join(str(c) for c in row) + " |")
