"""The one timing loop of the benchmarks: wall times after a warm-up call, tplib's own
(:mod:`tplib.marching_cubes.lab.pass_timings`, which notebook 03 times with), so that the
benchmarks and the notebook measure the same way.

The benchmark files import each other by plain name (``from timing import wall_times_ms``),
as when one is run as a script; ``python -m benchmarks`` puts this folder on ``sys.path``.
"""
from tplib.marching_cubes.lab.pass_timings import median_ms, wall_times_ms

__all__ = ["median_ms", "wall_times_ms"]
