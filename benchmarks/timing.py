"""The one timing loop of the benchmarks: wall times after a warm-up call.

The benchmark files import each other by plain name (``from timing import wall_times_ms``),
as when one is run as a script; ``python -m benchmarks`` puts this folder on ``sys.path``.
"""
from __future__ import annotations

import statistics
import time


def wall_times_ms(fn, repeats: int) -> list[float]:
    """Wall time of each of ``repeats`` calls of ``fn()``, in ms, after one warm-up call
    (which compiles programs and fills caches).  A GL stage must end with ``ctx.finish()``
    inside ``fn`` so the clock stops when the GPU is done."""
    fn()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(1e3 * (time.perf_counter() - start))
    return times


def median_ms(fn, repeats: int) -> float:
    """Median of :func:`wall_times_ms`."""
    return statistics.median(wall_times_ms(fn, repeats))
