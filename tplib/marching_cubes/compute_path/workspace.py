"""The buffers the compute path keeps from one call to the next, by role."""
from __future__ import annotations

import numpy as np

from tplib import gl

# Buffers kept from one call to the next, by role: a slider that re-extracts the surface every
# frame would otherwise allocate (and fault in) tens of MiB per frame.
WORKSPACE = gl.ContextCache("compute path workspace")


def workspace(ctx, role: str, size: int):
    """The buffer for ``role``, at least ``size`` bytes (grown by half when too small)."""
    buffer = WORKSPACE.get(ctx, role)
    if buffer is None or buffer.size < size:
        grown = max(size, 4) if buffer is None else max(size, buffer.size * 3 // 2)
        buffer = WORKSPACE.put(ctx, role, ctx.buffer(reserve=grown))
    return buffer


def constant_table(ctx, role: str, table: np.ndarray):
    """A constant table (int32) as a storage buffer, made once per context."""
    data = np.ascontiguousarray(table, np.int32).tobytes()
    return WORKSPACE.get_or_make(ctx, role, lambda: ctx.buffer(data))


def release_workspace(ctx) -> None:
    """Release the buffers the compute path keeps between calls (GL thread), e.g. after a
    big grid: at 256³ they hold about 55 MiB for the sphere."""
    WORKSPACE.clear(ctx)
