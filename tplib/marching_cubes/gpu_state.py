"""Looking inside the passes on the GPU: the texture units the live programs read, what the host
bound on each unit, and the triangle table read back by a shader (Q7, Q8)."""
from __future__ import annotations

import moderngl
import numpy as np

from tplib import gl
from tplib.marching_cubes import tables
from tplib.marching_cubes.grid import make_density, make_grid
from tplib.marching_cubes.passes.build_density import density_texture_gl
from tplib.marching_cubes.passes.list_triangles import table_textures_gl, triangle_records_gl


_GLSL_TYPES = {0x8B5E: "sampler2D", 0x8B5F: "sampler3D", 0x8DCA: "isampler2D",
               0x8DCB: "isampler3D", 0x8DD2: "usampler2D"}


PASS_FILES = {
    "build_density": "marching_cubes/build_density.frag",
    "list_triangles": "marching_cubes/list_triangles.geom",
    "gen_vertices": "marching_cubes/gen_vertices.geom",
    "render": "marching_cubes/render.frag",
}


def _live_units() -> list[dict]:
    """:func:`texture_units`' rows with every unit shown, Q7's included: private to Q7's check
    and the tests (no public call hands out Q7's answer before its check passed)."""
    return gl.call(units_gl)


def live_units(pass_name: str) -> dict[str, int]:
    """``{sampler: unit}`` of one pass's live program: what Q7's check compares with."""
    return {r["sampler"]: r["unit"] for r in _live_units() if r["pass"] == pass_name}


PROBE_UNITS = 4  #: the texture units :func:`bound_textures` asks about (0-3)


def bound_textures() -> list[dict]:
    """Run pass 2 (``list_triangles``) on an 8³-cell sphere and ask GL, unit by unit, what the
    host bound there for the pass's draw (Q7).

    Right after the draw, while the pass's textures are still bound, a probe shader reads
    ``textureSize`` on each of units 0-3, once through a ``sampler3D`` (the unit's 3D target)
    and once through an ``isampler2D`` (its 2D target).  Before the pass every unit is given a
    1-texel placeholder on both targets, so a size of 1 means "nothing of the pass's".

    Returns
    -------
    list of dict
        One row per unit, keys ``unit`` (int), ``texture_3d`` and ``texture_2d`` (the size of
        the texture bound on that target, a tuple, or None for the placeholder).
    """
    return gl.call(_bound_textures_gl)


def _bound_textures_gl(ctx):
    grid = make_grid(((-1.2,) * 3, (1.2,) * 3), 8, texture_limit=gl.limits().max_3d_texture_size)
    spec = make_density("1.0 - length(ws)", grid)
    found = {}
    with gl.Scope() as scope:
        volume = scope.track(density_texture_gl(ctx, spec, grid))
        flat = scope.track(ctx.texture3d((1, 1, 1), 1, dtype="f4"))
        flat_2d = scope.track(ctx.texture((1, 1), 1, dtype="i4"))
        for unit in range(PROBE_UNITS):
            flat.use(unit)
            flat_2d.use(unit)
        buffer, _count = triangle_records_gl(ctx, volume, grid,
                                             after_draw=lambda c: found.update(_probe_gl(c)))
        scope.track(buffer)
    return [{"unit": u, "texture_3d": found[u, True], "texture_2d": found[u, False]}
            for u in range(PROBE_UNITS)]


def _probe_gl(ctx):
    out = {}
    size = np.dtype([("size", "<i4", 3)])
    for three_d in (True, False):
        prog = gl.program(ctx, vertex="marching_cubes/tools/unit_probe.vert",
                          defines={"THREE_D": int(three_d)}, varyings=("size",))
        with gl.Scope() as scope:
            vao = scope.track(ctx.vertex_array(prog, []))
            for unit in range(PROBE_UNITS):
                prog["probe"].value = unit
                buffer, count = gl.transform_feedback(ctx, vao, mode=moderngl.POINTS, vertices=1,
                                                      record_dtype=size, capacity=1)
                scope.track(buffer)
                got = tuple(int(v) for v in gl.read_records(buffer, count, size)["size"][0])
                got = got if three_d else got[:2]
                out[unit, three_d] = None if all(v == 1 for v in got) else got
    return out


def units_gl(ctx):
    rows = []
    for stages, prog in gl.live_programs(ctx):
        files = set(stages.values())
        name = next((p for p, f in PASS_FILES.items() if f in files), None)
        if name is None:
            continue
        for member_name in prog:
            member = prog[member_name]
            gl_type = getattr(member, "gl_type", None)
            if isinstance(member, moderngl.Uniform) and gl_type in _GLSL_TYPES:
                row = {"pass": name, "sampler": member_name, "type": _GLSL_TYPES[gl_type],
                       "unit": member.value}
                if row not in rows:
                    rows.append(row)
    return rows


def read_triangle_table(filtered: bool = False, *, half_texel: bool = False,
                        integer_filter: str = "nearest") -> np.ndarray:
    """The triangle table read back through the GPU by a shader (Q8).

    Parameters
    ----------
    filtered : bool
        False: ``texelFetch`` on the integer texture and ``isampler2D`` the passes use.
        True: the same numbers in a float texture with LINEAR filtering, read with
        ``texture()`` at ``(column, case) / (16, 256)``: texel corners, as a careless lookup
        would.
    half_texel : bool
        With ``filtered``: add the half texel, ``(column + 0.5, case + 0.5) / (16, 256)``, so
        that the lookup lands on texel centres.
    integer_filter : {"nearest", "linear"}
        Unfiltered: the filter set on the integer texture that ``texelFetch`` reads (pass 2
        sets NEAREST; LINEAR makes an integer texture incomplete, and every read returns 0).

    Returns
    -------
    ndarray, shape (256, 16), float32
        Row = case, column = entry.  Unfiltered it equals :func:`tables.triangle_table`
        exactly; filtered, neighbouring entries of neighbouring cases are averaged into edge
        numbers that do not exist; with ``half_texel`` the lookup lands on texel centres,
        where the bilinear weights are 1 and 0, and the numbers come out right again.
    """
    if half_texel and not filtered:
        raise ValueError("half_texel is for the filtered lookup (filtered=True); texelFetch "
                         "takes integer texel indices")
    if integer_filter not in ("nearest", "linear"):
        raise ValueError(f"integer_filter must be 'nearest' or 'linear', got {integer_filter!r}")
    if filtered and integer_filter != "nearest":
        raise ValueError("integer_filter is for the integer texture (filtered=False)")
    return gl.call(_readback_gl, bool(filtered), bool(half_texel), integer_filter == "linear")


def _readback_gl(ctx, filtered, half_texel, linear_integer=False):
    prog = gl.program(ctx, vertex="marching_cubes/tools/table_readback.vert",
                      defines={"FILTERED": int(filtered),
                               "HALF_TEXEL": "0.5" if half_texel else "0.0"},
                      varyings=("entry",))
    with gl.Scope() as scope:
        if filtered:
            texture = scope.track(ctx.texture((16, 256), 1, tables.triangle_table()
                                              .astype(np.float32).tobytes(), dtype="f4"))
            texture.filter = (moderngl.LINEAR, moderngl.LINEAR)
        else:
            _, texture = table_textures_gl(ctx, scope)
            if linear_integer:
                texture.filter = (moderngl.LINEAR, moderngl.LINEAR)
        texture.use(0)
        prog["triangle_table"].value = 0
        vao = scope.track(ctx.vertex_array(prog, []))
        buffer, count = gl.transform_feedback(ctx, vao, mode=moderngl.POINTS, vertices=16 * 256,
                                              record_dtype=np.float32, capacity=16 * 256)
        scope.track(buffer)
        return gl.read_records(buffer, count, np.float32).reshape(256, 16)
