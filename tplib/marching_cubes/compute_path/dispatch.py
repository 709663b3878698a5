"""Running a compute pass: its invocations in work groups, its writes made visible to the next."""
from __future__ import annotations

from tplib import gl

LOCAL = 64          # invocations per work group of the passes over a flat index
MAX_GROUPS = 65535  # work groups per dispatch dimension guaranteed by GL


def over_rows(ctx, program, size: tuple[int, int, int], uniforms: dict) -> None:
    """One invocation per (word or segment, y, z) of ``size``, in work groups of 16 (y) x 4 (z),
    then make the pass's storage writes visible to the next pass."""
    gl.set_uniforms(program, uniforms)
    gl.rawgl.dispatch(program, -(-size[1] // 16), -(-size[2] // 4), size[0])  # GIL released
    ctx.memory_barrier()


def dispatch(ctx, program, invocations: int, uniforms: dict) -> None:
    """Run ``invocations`` invocations (rounded up to work groups, folded into y past the
    per-dimension limit), then make their storage writes visible to the next pass."""
    if "invocations" in gl.declared_uniforms(program):  # the passes that guard by it (not scans)
        uniforms = dict(uniforms, invocations=invocations)
    gl.set_uniforms(program, uniforms)
    groups = max(1, -(-invocations // LOCAL))
    gx = min(groups, MAX_GROUPS)
    gl.rawgl.dispatch(program, gx, -(-groups // gx), 1)  # GIL released
    ctx.memory_barrier()
