"""What notebook 03 shows inside the passes: what the host bound on each texture unit for pass 2 and the units
the live programs' samplers read (Q7), and the triangle table read back through the GPU, as
integers and, wrongly, as a filtered float texture (Q8)."""
from __future__ import annotations

import ast
import inspect
import textwrap

import numpy as np

from tplib import gl
from tplib.student import answers
from tplib.i18n import _
from tplib.validate import is_integer
from tplib.marching_cubes import tables
from tplib.marching_cubes.gpu_state import PASS_FILES, bound_textures, read_triangle_table, units_gl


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
            for r in gl.call(units_gl)]
    order = list(PASS_FILES)
    return sorted(rows, key=lambda r: (order.index(r["pass"]), r["sampler"]))


def texture_units_text(rows=None) -> str:
    """:func:`texture_units` as lines of text, one per sampler: its pass, type, name and unit
    (``?`` while hidden); what notebook 03 prints after Q7."""
    rows = texture_units() if rows is None else rows
    return "\n".join(f"{r['pass']:15s} {r['type']:11s} {r['sampler']:16s} "
                     + _("unit {unit}").format(unit="?" if r["unit"] is None else r["unit"])
                     for r in rows)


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


def integer_table_filters() -> dict:
    """Pass 2's integer triangle table (``GL_R32I``, its ``isampler2D``) read with
    ``texelFetch``, first with the pass's NEAREST filter, then with LINEAR set on the same
    texture (Q8's box).

    An integer texture cannot be filtered: with a LINEAR filter the GL calls it incomplete,
    and every read of it, ``texelFetch`` included, returns 0.

    Returns
    -------
    dict
        ``"NEAREST"``, ``"LINEAR"``: for each, ``right`` (entries of 4096 equal to the table)
        and ``values`` (the distinct values read, sorted).
    """
    table = tables.triangle_table()
    out = {}
    for name in ("NEAREST", "LINEAR"):
        read = read_triangle_table(integer_filter=name.lower())
        out[name] = {"right": int((read == table).sum()),
                     "values": sorted(float(v) for v in np.unique(read))}
    return out


def integer_table_filters_text() -> str:
    """:func:`integer_table_filters` in two lines."""
    lines = []
    for name, m in integer_table_filters().items():
        values = m["values"]
        shown = ", ".join(f"{v:g}" for v in values[:4]) + (", …" if len(values) > 4 else "")
        lines.append(_("filter {name:7s}: texelFetch reads {right} of 4096 entries right; values "
                       "read: {values}").format(name=name, right=m["right"], values=shown))
    return "\n".join(lines)
