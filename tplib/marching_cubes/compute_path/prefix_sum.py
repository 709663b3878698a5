"""The exclusive prefix sum on the GPU (``scan_reduce.comp``, ``scan_down.comp``): where each
word's vertices and each segment's triangles go, with no atomic counter."""
from __future__ import annotations

import numpy as np

from tplib import gl
from tplib.marching_cubes.compute_path.dispatch import dispatch
from tplib.marching_cubes.compute_path.workspace import workspace

SCAN_RUN = 64       # values one invocation of the prefix sum adds up


def prefix_sum(ctx, programs, values, count: int, level: int = 0) -> int:
    """Exclusive prefix sum of ``count`` uints of ``values`` in place; returns their total.

    Runs of :data:`SCAN_RUN` values are summed (one invocation each), the run sums scanned
    the same way (recursively, until one run is left), then each run rewritten from its offset.
    """
    runs = max(1, -(-count // SCAN_RUN))
    sums = workspace(ctx, f"run sums {level}", 4 * runs)
    uniforms = {"count": count, "runs": runs}
    values.bind_to_storage_buffer(1)
    sums.bind_to_storage_buffer(5)
    dispatch(ctx, programs["scan_reduce"], runs, uniforms)
    if runs == 1:
        gl.rawgl.finish()  # the wait for the scan, GIL released (moderngl's read keeps it)
        total = int(np.frombuffer(sums.read(size=4), np.uint32)[0])
        sums.write(bytes(4))  # the only run starts at 0
    else:
        total = prefix_sum(ctx, programs, sums, runs, level + 1)
    values.bind_to_storage_buffer(1)
    sums.bind_to_storage_buffer(5)
    dispatch(ctx, programs["scan_down"], runs, uniforms)
    return total
