"""Looking inside the passes: what the host bound on each texture unit for pass 2 and the units
the live programs' samplers read (Q7), and the triangle table read back through the GPU, as
integers and, wrongly, as a filtered float texture (Q8)."""
from __future__ import annotations

import ast
import inspect
import textwrap

import moderngl
import numpy as np

from tplib import gl
from tplib.student import answers
from tplib.i18n import _
from tplib.validate import is_integer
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


QUIZ_PASS = "list_triangles"
"""The pass whose units Q7 asks: :func:`texture_units` hides them until Q7's check passed."""


def texture_units() -> list[dict]:
    """The sampler uniforms of the marching-cubes programs compiled so far, and the texture
    unit each one reads (Q7).

    The unit is the uniform's value in the live program, set by the pass with
    ``texture.use(unit)`` (``glActiveTexture`` + ``glBindTexture``) and ``prog[name] = unit``
    (``glUniform1i``).  Call it after running the passes: a program not compiled yet is not
    listed.  The units of :data:`QUIZ_PASS` are Q7's answer: they read ``None`` until Q7's
    check has passed in this session.

    Returns
    -------
    list of dict
        One row per sampler, keys ``pass`` (one of :data:`PASS_FILES`), ``sampler`` (the
        uniform's name), ``type`` (``sampler3D``, ``isampler2D``, ...) and ``unit`` (int, or
        None while hidden), in pass order then sampler order.
    """
    shown = answers.has_passed("q07")
    rows = [dict(r, unit=r["unit"] if shown or r["pass"] != QUIZ_PASS else None)
            for r in gl.call(_units_gl)]
    order = list(PASS_FILES)
    return sorted(rows, key=lambda r: (order.index(r["pass"]), r["sampler"]))


def texture_units_text(rows=None) -> str:
    """:func:`texture_units` as lines of text, one per sampler: its pass, type, name and unit
    (``?`` while hidden); what notebook 03 prints after Q7."""
    rows = texture_units() if rows is None else rows
    return "\n".join(f"{r['pass']:15s} {r['type']:11s} {r['sampler']:16s} "
                     + _("unit {unit}").format(unit="?" if r["unit"] is None else r["unit"])
                     for r in rows)


def _live_units() -> list[dict]:
    """:func:`texture_units`' rows with every unit shown, Q7's included: private to Q7's check
    and the tests (no public call hands out Q7's answer before its check passed)."""
    return gl.call(_units_gl)


def _pass_units(pass_name: str) -> dict[str, int]:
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


def bound_textures_text(rows=None) -> str:
    """:func:`bound_textures` as lines of text, one per unit (what notebook 03 prints)."""
    rows = bound_textures() if rows is None else rows
    lines = []
    for row in rows:
        seen = [_("3D texture {size}").format(size=" × ".join(map(str, row["texture_3d"])))
                if row["texture_3d"] else "",
                _("2D integer texture {size}").format(size=" × ".join(map(str, row["texture_2d"])))
                if row["texture_2d"] else ""]
        seen = [s for s in seen if s] or [_("nothing of the pass's")]
        lines.append(_("unit {unit}: {what}").format(unit=row["unit"], what=", ".join(seen)))
    return "\n".join(lines)


def _units_gl(ctx):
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


def read_triangle_table(filtered: bool = False, *, half_texel: bool = False) -> np.ndarray:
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
    return gl.call(_readback_gl, bool(filtered), bool(half_texel))


def _readback_gl(ctx, filtered, half_texel):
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
        texture.use(0)
        prog["triangle_table"].value = 0
        vao = scope.track(ctx.vertex_array(prog, []))
        buffer, count = gl.transform_feedback(ctx, vao, mode=moderngl.POINTS, vertices=16 * 256,
                                              record_dtype=np.float32, capacity=16 * 256)
        scope.track(buffer)
        return gl.read_records(buffer, count, np.float32).reshape(256, 16)


def table_html(records: np.ndarray, rows: int = 8) -> str:
    """The first rows of a structured array (records, vertices) as an HTML table.

    Parameters
    ----------
    records : ndarray
        A structured array (one column per field, e.g. :data:`RECORD`) or a plain 1-D array.
    rows : int
        How many rows to show (at least 1); a line under the table counts the others.

    Returns
    -------
    str
        HTML, for ``IPython.display.HTML``.
    """
    import html

    if not (is_integer(rows) and rows >= 1):
        raise ValueError(f"rows must be a positive int, got {rows!r}")
    records = np.asarray(records)
    names = records.dtype.names or ("value",)
    head = "".join(f"<th>{html.escape(n)}</th>" for n in ("#",) + names)
    body = []
    for i, row in enumerate(records[:rows]):
        values = [row[n] for n in names] if records.dtype.names else [row]
        cells = "".join(f"<td>{html.escape(_fmt(v))}</td>" for v in values)
        body.append(f"<tr><td>{i}</td>{cells}</tr>")
    more = f"<p>… {len(records) - rows} more rows</p>" if len(records) > rows else ""
    return (f"<table><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"
            f"{more}")


def show_table(records: np.ndarray, rows: int = 8, *, caption: str = ""):
    """:func:`table_html` under a caption (its lines kept), displayed where it is a cell's last
    expression.

    Returns
    -------
    IPython.display.HTML
    """
    import html

    from IPython.display import HTML

    head = f"<p>{html.escape(caption).replace(chr(10), '<br>')}</p>" if caption else ""
    return HTML(head + table_html(records, rows))


def _fmt(value) -> str:
    value = np.asarray(value)
    if value.dtype.kind == "f":
        return np.array2string(value, precision=4, suppress_small=True)
    return np.array2string(value) if value.ndim else str(value)


def layered_draw_source() -> str:
    """The draw calls of :func:`tplib.gl.layered_pass` (Q6): the ``if instanced:`` branch with
    its ``glDrawArraysInstanced`` and the loop of ``glDrawArrays``, as the file has them.

    Found in the function's syntax tree (the ``if`` that tests ``instanced``), so a change of
    indentation or wording elsewhere in the function does not move it.

    Returns
    -------
    str
        A first line naming the file and line, then the branch's source.
    """
    from tplib.gl import passes as gl_passes

    source, first = inspect.getsourcelines(gl_passes.layered_pass)
    source = textwrap.dedent("".join(source))
    for node in ast.walk(ast.parse(source)):
        if (isinstance(node, ast.If) and isinstance(node.test, ast.Name)
                and node.test.id == "instanced"):
            segment = ast.get_source_segment(source, node, padded=True)
            line = first + node.lineno - 1
            return (f"# tplib/gl/passes.py, line {line}, layered_pass: glDrawArraysInstanced, "
                    f"or glDrawArrays in a loop\n" + textwrap.dedent(segment))
    raise LookupError("layered_pass has no 'if instanced:' branch any more")
