"""Looking inside the passes: texture units of the live programs (Q7) and the triangle table
read back through the GPU, as integers and, wrongly, as a filtered float texture (Q8)."""
from __future__ import annotations

import ast
import inspect
import textwrap

import moderngl
import numpy as np

from ... import answers, gl
from ...validate import is_integer
from .. import tables
from ..list_triangles import table_textures_gl

_GLSL_TYPES = {0x8B5E: "sampler2D", 0x8B5F: "sampler3D", 0x8DCA: "isampler2D",
               0x8DCB: "isampler3D", 0x8DD2: "usampler2D"}

PASS_FILES = {
    "build_density": "marching_cubes/build_density.frag",
    "list_triangles": "marching_cubes/list_triangles.geom",
    "gen_vertices": "marching_cubes/gen_vertices.geom",
    "render": "marching_cubes/render.frag",
}


def texture_units() -> list[dict]:
    """The sampler uniforms of the marching-cubes programs compiled so far, and the texture
    unit each one reads (Q7).

    The unit is the uniform's value in the live program, set by the pass with
    ``texture.use(unit)`` (``glActiveTexture`` + ``glBindTexture``) and ``prog[name] = unit``
    (``glUniform1i``).  Call it after running the passes: a program not compiled yet is not
    listed.

    Returns
    -------
    list of dict
        One row per sampler, keys ``pass`` (one of :data:`PASS_FILES`), ``sampler`` (the
        uniform's name), ``type`` (``sampler3D``, ``isampler2D``, ...) and ``unit`` (int; None
        until Q7's check passed in this session: the units are Q7's answer), in pass order.
    """
    rows = _live_units()
    if not answers._has_passed("q07"):
        rows = [{**row, "unit": None} for row in rows]
    return rows


def _live_units() -> list[dict]:
    """:func:`texture_units` with every unit, whatever was passed (what Q7's check reads)."""
    return gl.call(_units_gl)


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
    order = list(PASS_FILES)
    return sorted(rows, key=lambda r: (order.index(r["pass"]), r["unit"]))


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
    from ...gl import passes as gl_passes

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
