"""What notebook 03 shows of each pass's output (Q5-Q8), as named functions: the cells a
pass's output falls in, the measurements its predictions are checked against, and the vertex
buffer as a mesh.

Each measurement is computed from the pass's own output (a volume, a :class:`Passes`, a table
read back through the GPU), never typed into the notebook.
"""
from __future__ import annotations

import numpy as np

from ...figures import figure_pixels, new_figure
from ...i18n import _
from .. import tables
from ..densities import shapes
from ..grid import Grid
from ..mesh import welded_mesh

PILLARS = ((-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0))
"""The x, y of the composite's four vertical pillars (notebook 05, Q11)."""
PILLAR_SLICES = ("every slice", "some slices", "no slice")
"""The choices of notebook 03's prediction about the pillars."""
FILTERED_READS = ("one of the two", "a number between them")
"""The choices of notebook 03's prediction about a filtered read between two entries."""


def composite_error(volume, bounds, cells) -> tuple[float, float]:
    """``(max |GPU − numpy|, max |numpy|)``: the composite's corner volume read back from
    ``build_density`` against :func:`~tplib.marching_cubes.densities.shapes.composite_numpy`
    evaluated in float64 at the documented corner positions."""
    x, y, z = Grid(*bounds, cells).points().transpose(3, 0, 1, 2)
    expected = shapes.composite_numpy(x, y, z)
    return float(np.abs(np.asarray(volume) - expected).max()), float(np.abs(expected).max())


def pillar_slices(volume, bounds) -> str:
    """On how many z slices of ``volume`` the four pillars are solid: one of
    :data:`PILLAR_SLICES`, read at the corner nearest each pillar's axis."""
    volume = np.asarray(volume)
    (x0, y0, _z0), (x1, y1, _z1) = bounds
    xs = np.linspace(x0, x1, volume.shape[0])
    ys = np.linspace(y0, y1, volume.shape[1])
    solid = np.ones(volume.shape[2], bool)
    for px, py in PILLARS:
        solid &= volume[np.abs(xs - px).argmin(), np.abs(ys - py).argmin(), :] > 0
    return PILLAR_SLICES[0] if solid.all() else PILLAR_SLICES[1] if solid.any() else PILLAR_SLICES[2]


def cut_cell_percent(passes) -> float:
    """The percentage of the grid's cells the surface crosses (case neither 0 nor 255)."""
    per_case = passes.cells_per_case
    return float(100.0 * (per_case.sum() - per_case[0] - per_case[255]) / per_case.sum())


def cases_figure(passes) -> np.ndarray:
    """The cells of each case present in ``passes``, as bars coloured by the case's number of
    triangles in the lab's table (log scale).

    Returns
    -------
    ndarray (h, w, 3), uint8
    """
    import matplotlib

    per_case, counts = passes.cells_per_case, tables.triangle_counts()
    used = np.nonzero(per_case)[0]
    colours = matplotlib.colormaps["viridis"](np.linspace(0, 1, 6))
    fig = new_figure(figsize=(9, 3), dpi=80)
    ax = fig.subplots()
    ax.bar(np.arange(len(used)), per_case[used], color=colours[counts[used]])
    ax.set_yscale("log")
    ax.set_xticks(np.arange(len(used))[::4], used[::4], rotation=90, fontsize=7)
    ax.set_xlabel(_("case (the {n} cases present, every 4th labelled)").format(n=len(used)))
    ax.set_ylabel(_("cells"))
    ax.legend(handles=[matplotlib.patches.Rectangle((0, 0), 1, 1, color=colours[t])
                       for t in range(6)],
              labels=[_("{t} triangles").format(t=t) for t in range(6)], fontsize=7, ncol=6,
              loc="upper center")
    ax.set_ylim(top=30 * per_case.max())  # room for the legend
    return figure_pixels(fig)


def records_count_text(passes) -> str:
    """The measurement under :func:`cases_figure`: the records are Σ cells(case) ×
    triangles(case)."""
    per_case = passes.cells_per_case
    return _("cases 0 and 255 (no triangle): {c0} + {c255} cells\ntriangles = Σ cells(case) × "
             "triangles(case) = {sum} = {records} records").format(
        c0=per_case[0], c255=per_case[255], sum=int(per_case @ tables.triangle_counts()),
        records=len(passes.records))


def vertex_mesh(passes):
    """The vertex buffer of ``passes`` as a welded mesh (this very buffer, a
    :class:`~tplib.marching_cubes.mesh.WeldedMesh`: no VTK), and the number of triangles
    computing each surface point on average."""
    mesh = welded_mesh(passes.grid, passes.records, passes.vertices)
    return mesh, len(passes.vertices) / mesh.n_points


def units_in_use(rows) -> int:
    """How many texture units hold a texture of the pass, in :func:`~.gpu_state.bound_textures`'s
    rows."""
    return sum(bool(r["texture_3d"] or r["texture_2d"]) for r in rows)


def filtered_read_gives() -> str:
    """What the filtered float read of the triangle table returns between two different
    entries, measured: one of :data:`FILTERED_READS` (a number between them as soon as one
    read is not a whole number)."""
    from .gpu_state import read_triangle_table

    blurred = read_triangle_table(filtered=True)
    return FILTERED_READS[1] if np.any(np.abs(blurred - np.round(blurred)) > 1e-4) else FILTERED_READS[0]


def show_vertex_mesh(mesh, *, title: str = ""):
    """``mesh`` in the notebook's 3D view (:func:`tplib.view3d.show`): tan, its edges drawn."""
    from ...view3d import show

    return show(mesh, color="tan", show_edges=True, title=title or None)


def empty_blocks(world) -> int:
    """How many blocks of a :class:`~tplib.marching_cubes.World` hold no triangle."""
    return int((np.asarray(world.triangles_per_block) == 0).sum())
