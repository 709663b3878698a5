"""The host side of the four passes (Q5-Q7): what the lab's C++ asks OpenGL for, next to the
moderngl calls tplib makes, and a drawing of the buffers, textures and passes with the sizes of
the student's grid.

:data:`HOST_CALLS` is the table (one row per host-side step); :func:`pass_sizes` runs the passes
on a grid and measures what each one reads and writes; :func:`host_calls_figure` draws it.  The
report names one of the lab's host functions, ``compute_density_pass_init`` (the FBO of
``build_density``); the others are named here by what they do.
"""
from __future__ import annotations

import textwrap
from dataclasses import dataclass

import numpy as np
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch

from tplib import gl
from tplib.i18n import N_, _
from tplib.lessons.figure_book import figure, figure_pixels, new_figure
from tplib.marching_cubes import RECORD, VERTEX, build_density, gen_vertices, list_triangles, tables
from tplib.marching_cubes.grid import make_grid
from tplib.marching_cubes.densities.shapes import SPHERE_BOUNDS

SPHERE = "1.0 - length(ws)"
CELLS = 32


@dataclass(frozen=True)
class HostCall:
    """One host-side step: the pass, what it does, the lab's OpenGL (C++), tplib's moderngl,
    and the tplib function that does it (``module:function``)."""

    pass_name: str
    step: str
    lab: str
    tplib: str
    where: str


HOST_CALLS = (
    HostCall("build_density", N_("framebuffer with a layered 3D texture"),
             "compute_density_pass_init: glGenFramebuffers, glTexImage3D(GL_R32F), "
             "glFramebufferTexture(GL_COLOR_ATTACHMENT0, tex, 0)",
             "ctx.texture3d(corners, 1, dtype='f4'); ctx.framebuffer([stand-in 2D]) + "
             "glNamedFramebufferTexture (moderngl refuses a 3D attachment)",
             "tplib.gl.passes:layered_pass"),
    HostCall("build_density", N_("instanced draw, one quad per slice, gl_Layer"),
             N_("glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, nz + 1); the geometry shader "
                "sets gl_Layer = gl_InstanceID (Q6: or a loop of glDrawArrays)"),
             "vao.render(TRIANGLE_STRIP, vertices=4, instances=nz + 1)",
             "tplib.gl.passes:layered_pass"),
    HostCall("list_triangles", N_("tables as integer textures"),
             "glActiveTexture + glBindTexture of GL_R32I textures, isampler2D, texelFetch",
             "ctx.texture((16, 256), 1, dtype='i4'), filter NEAREST; texture.use(location=i)",
             "tplib.marching_cubes.passes.list_triangles:table_textures_gl"),
    HostCall("list_triangles", N_("transform feedback with its varyings"),
             "glTransformFeedbackVaryings(prog, 2, {\"outtripos\", \"outtriedge\"}, "
             "GL_INTERLEAVED_ATTRIBS); glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buf); "
             "glBeginTransformFeedback(GL_POINTS)",
             "ctx.program(..., varyings=('outtripos', 'outtriedge')); vao.transform(buffer, "
             "mode=POINTS)",
             "tplib.gl.passes:transform_feedback"),
    HostCall("list_triangles", N_("rasterizer discard"),
             "glEnable(GL_RASTERIZER_DISCARD) ... glDisable",
             N_("done inside vao.transform (moderngl enables it around the draw)"),
             "tplib.gl.passes:transform_feedback"),
    HostCall("list_triangles", N_("the primitives query"),
             "glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, q) ... "
             "glGetQueryObjectuiv(q, GL_QUERY_RESULT)",
             N_("ctx.query(primitives=True): GL_PRIMITIVES_GENERATED, which also counts what "
                "did not fit in the buffer"),
             "tplib.gl.passes:transform_feedback"),
    HostCall("list_triangles", N_("buffer growth on overflow"),
             N_("(the report does not say; a fixed-size buffer loses the records past its end)"),
             N_("generated > capacity: release, ctx.buffer(reserve=generated × record size), "
                "run again"),
             "tplib.gl.passes:transform_feedback"),
    HostCall("gen_vertices", N_("records in, triangles out by transform feedback"),
             "glVertexAttribIPointer(in_tripos, in_triedge) on the records buffer; "
             "glTransformFeedbackVaryings({\"outvert\", \"outnorm\"}); glDrawArrays(GL_POINTS)",
             "ctx.vertex_array(prog, [(records, '3i 3i', 'in_tripos', 'in_triedge')]); "
             "vao.transform(vertices, mode=POINTS)",
             "tplib.marching_cubes.passes.gen_vertices:vertices_gl"),
    HostCall("render", N_("draw the triangles"),
             "glBindBuffer(GL_ARRAY_BUFFER, vertices); glDrawArrays(GL_TRIANGLES, 0, n)",
             "ctx.vertex_array(prog, [(vbo, '3f 3f 1f', ...)]); vao.render(TRIANGLES)",
             "tplib.marching_cubes.passes.render:draw_gl"),
)


@dataclass(frozen=True)
class PassSizes:
    """What each pass reads and writes on one grid (measured from the passes' outputs)."""

    cells: tuple
    corners: tuple
    density_bytes: int
    table_bytes: int
    records: int
    record_bytes: int
    vertices: int
    vertex_bytes: int


def pass_sizes(density=SPHERE, *, bounds=SPHERE_BOUNDS, cells=CELLS) -> PassSizes:
    """Run the passes on ``density`` and measure their outputs."""
    grid = make_grid(bounds, cells, texture_limit=gl.limits().max_3d_texture_size)
    volume = build_density(density, bounds=bounds, cells=cells)
    records = list_triangles(density, bounds=bounds, cells=cells)
    vertices = gen_vertices(density, records, bounds=bounds, cells=cells)
    table_bytes = tables.triangle_table().nbytes + tables.triangle_counts().nbytes
    return PassSizes(grid.cells, grid.corners, volume.nbytes, table_bytes, len(records),
                     records.nbytes, len(vertices), vertices.nbytes)


def _size(n: int) -> str:
    return f"{n / 2**20:.2f} MiB" if n >= 2**20 else f"{n / 2**10:.1f} KiB"


def _table_header(ax, y):
    """The three column headers of the table under the passes, each within its column (the
    lab's, 3.4 to 9.2, takes two lines); returns the text artists."""
    return [ax.text(0.4, y, "step", fontsize=9, weight="bold"),
            ax.text(3.4, y, _("the lab's C++: the OpenGL calls such a pass makes\n"
                    "(the report names compute_density_pass_init)"), fontsize=9, weight="bold"),
            ax.text(9.2, y, _("tplib (moderngl)"), fontsize=9, weight="bold")]


def host_calls_figure(sizes: PassSizes) -> np.ndarray:
    """Passes (blue), the GPU memory they read and write (orange), arrows, sizes; under each
    pass, the lab's OpenGL calls and tplib's moderngl calls.

    Returns
    -------
    ndarray (h, w, 3) uint8
    """
    fig = new_figure(figsize=(15, 9.4), dpi=80, layout=None)
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_xlim(0, 15)
    ax.set_ylim(-0.8, 8.6)
    ax.axis("off")

    def box(x, y, w, h, text, colour, size=9):
        ax.add_patch(FancyBboxPatch((x, y), w, h, boxstyle="round,pad=0.05", fc=colour,
                                    ec="0.3"))
        ax.text(x + w / 2, y + h / 2, text, ha="center", va="center", fontsize=size)

    def arrow(a, b, text=""):
        ax.add_patch(FancyArrowPatch(a, b, arrowstyle="-|>", mutation_scale=16, lw=1.5,
                                     color="0.2"))
        if text:
            ax.text((a[0] + b[0]) / 2, (a[1] + b[1]) / 2 + 0.12, text, fontsize=8, ha="center")

    nx, ny, nz = sizes.corners
    passes = ["build_density", "list_triangles", "gen_vertices", "render"]
    xs = [0.4, 4.1, 7.8, 11.5]
    for x, name in zip(xs, passes):
        box(x, 6.4, 3.0, 0.8, name, "#cfe0f5", 11)
    data = [
        (0.4, 7.55, f"density: 3D texture R32F\n{nx}×{ny}×{nz} texels = "
                    f"{_size(sizes.density_bytes)}"),
        (4.1, 7.55, f"tables: isampler2D 16×256 + 256×1\n{_size(sizes.table_bytes)}"),
        (5.95, 5.3, f"records buffer: {sizes.records} × {RECORD.itemsize} B\n"
                    f"(outtripos, outtriedge) = {_size(sizes.record_bytes)}"),
        (9.65, 5.3, f"vertex buffer: {sizes.vertices} × {VERTEX.itemsize} B\n"
                    f"(outvert, outnorm, outocc) = {_size(sizes.vertex_bytes)}"),
        (11.5, 7.55, "picture: colour + depth\nrenderbuffers"),
    ]
    for x, y, text in data:
        box(x, y, 3.0 if y > 7 else 3.3, 0.75, text, "#fbe3c4", 8.5)
    arrow((1.9, 7.2), (1.9, 7.55), "writes")
    arrow((3.4, 7.9), (4.1, 6.95), "reads (texelFetch)")
    arrow((5.6, 7.55), (5.6, 7.2))
    arrow((5.6, 6.4), (6.6, 6.05), "writes (TF)")
    arrow((7.6, 6.05), (8.6, 6.4), _("reads"))
    arrow((3.4, 7.75), (7.8, 7.0))
    ax.text(6.4, 7.45, _("reads (gradient, rays)"), fontsize=8)
    arrow((9.3, 6.4), (10.3, 6.05), _("writes (TF)"))
    arrow((11.6, 6.05), (12.2, 6.4), _("draws"))
    arrow((13.0, 7.2), (13.0, 7.55), _("writes"))
    ax.text(0.4, 8.45, _("The host side of the passes on the student's grid: {x}×{y}×{z} cells, "
                         "{n} triangles").format(x=sizes.cells[0], y=sizes.cells[1],
                                                 z=sizes.cells[2], n=sizes.records),
            fontsize=12, weight="bold", va="top")
    rows = {}
    for call in HOST_CALLS:
        rows.setdefault(call.pass_name, []).append(call)
    y = 4.85
    _table_header(ax, y)
    for name in passes:
        for call in rows.get(name, []):
            y -= 0.48
            ax.text(0.4, y, "\n".join(textwrap.wrap(f"{name}: {_(call.step)}", 40)), fontsize=7.5,
                    va="top", color="#1f4e8c")
            ax.text(3.4, y, "\n".join(textwrap.wrap(_(call.lab), 88)), fontsize=7, va="top",
                    family="monospace")
            ax.text(9.2, y, "\n".join(textwrap.wrap(_(call.tplib), 70)), fontsize=7, va="top",
                    family="monospace")
    return figure_pixels(fig)


def host_calls_table() -> str:
    """:data:`HOST_CALLS` as an HTML table for the notebook (``IPython.display.HTML``)."""
    import html

    head = "".join(f"<th>{h}</th>" for h in (_("pass"), _("step"), _("the lab's C++ (OpenGL)"),
                                              _("tplib (moderngl)"), _("in tplib")))
    body = "".join(
        "<tr>" + "".join(f"<td>{html.escape(v)}</td>" for v in
                         (c.pass_name, _(c.step), _(c.lab), _(c.tplib), c.where)) + "</tr>"
        for c in HOST_CALLS)
    return f"<table><tr>{head}</tr>{body}</table>"


def host_calls_picture(density=SPHERE, *, bounds=SPHERE_BOUNDS, cells=CELLS) -> np.ndarray:
    """The diagram for the student's density and grid."""
    return host_calls_figure(pass_sizes(density, bounds=bounds, cells=cells))


@figure("q05_host_calls", "Q5-Q7: the host side of the passes, the lab's OpenGL calls beside "
        "tplib's moderngl calls, buffers and textures with their sizes (03_marching_cubes_passes)")
def _q05_host_calls():
    return host_calls_picture()
