"""One marching cube stepped through (Q5): corner densities, sign bits, case, table row, cut
edges, the interpolated points and the triangles, every value read back from the passes.

:func:`step_cell` runs ``build_density`` (the corner densities), ``list_triangles`` (the cell's
records) and ``gen_vertices`` on those records twice (midpoint and linear vertices, gradient
normals); :func:`one_cell_figure` draws it; :func:`one_cell_panel` is the notebook's i/j/k
sliders; :func:`cell_view` the same cell in 3D, turned by dragging.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from matplotlib.patches import Rectangle
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from tplib import gl
from tplib.lessons.figure_book import figure, figure_pixels, new_figure
from tplib.marching_cubes import build_density, gen_vertices, list_triangles, tables
from tplib.marching_cubes.grid import make_grid
from tplib.marching_cubes.options import SurfaceOptions
from tplib.marching_cubes.densities.shapes import SPHERE_BOUNDS

SPHERE = "1.0 - length(ws)"
CELLS = 6
DEFAULT_CELL = (1, 1, 1)


@dataclass(frozen=True)
class CellStep:
    """One cell as the passes saw it.

    Attributes
    ----------
    cell : (i, j, k)
    corners : ndarray (8, 3) int
        Grid index of each corner, in the tables' corner order.
    positions : ndarray (8, 3)
        World position of each corner.
    densities : ndarray (8,) float32
        ``build_density``'s value at each corner.
    bits : ndarray (8,) int
        1 where the corner is inside (density >= 0).
    case : int
        ``sum(bits[c] << c)``.
    table_row : tuple of (int, int, int)
        ``tables.TRIANGLES[case]``.
    cut_edges : tuple of int
        The edges the case cuts (set bits of ``tables.EDGE_TABLE[case]``).
    records : ndarray of RECORD
        ``list_triangles``' records of this cell.
    linear, midpoint : ndarray of VERTEX
        ``gen_vertices``' output for those records (3 vertices per triangle).
    volume : ndarray
        The whole density volume (for the slice).
    """

    cell: tuple
    corners: np.ndarray
    positions: np.ndarray
    densities: np.ndarray
    bits: np.ndarray
    case: int
    table_row: tuple
    cut_edges: tuple
    records: np.ndarray
    linear: np.ndarray
    midpoint: np.ndarray
    volume: np.ndarray
    bounds: tuple
    cells: tuple

    def edge_points(self) -> dict:
        """``{edge: (midpoint vertex, linear vertex, t)}`` for every edge a record uses, read
        from ``gen_vertices``' output (vertex n of a triangle lies on the record's edge n);
        ``t`` is where the linear vertex sits from the edge's corner a (0) to b (1)."""
        out = {}
        edges = self.records["edges"].ravel()
        for e, m, v in zip(edges, self.midpoint["position"], self.linear["position"]):
            a, b = tables.EDGE_CORNERS[int(e)]
            axis = tables.EDGE_AXIS[int(e)]
            pa, pb = self.positions[a], self.positions[b]
            out[int(e)] = (m, v, float((v[axis] - pa[axis]) / (pb[axis] - pa[axis])))
        return dict(sorted(out.items()))


def step_cell(i: int, j: int, k: int, *, density=SPHERE, bounds=SPHERE_BOUNDS,
              cells=CELLS) -> CellStep:
    """Run the passes and keep what they did in cell (i, j, k).

    Raises
    ------
    ValueError
        A cell index outside the grid (the message gives the range).
    """
    grid = make_grid(bounds, cells, texture_limit=gl.limits().max_3d_texture_size)
    cell = tuple(int(v) for v in (i, j, k))
    for axis, v, n in zip("ijk", cell, grid.cells):
        if not 0 <= v < n:
            raise ValueError(f"cell {axis} must be from 0 to {n - 1}, got {v}")
    if isinstance(density, str):  # a slider moves the cell: passes 1 and 2 run once
        volume, records = _passes(density, grid.lo, grid.hi, grid.cells)
    else:
        volume, records = _passes.__wrapped__(density, grid.lo, grid.hi, grid.cells)
    mine = records[(records["cell"] == np.array(cell)).all(axis=1)]
    linear, midpoint = (gen_vertices(density, mine, bounds=bounds, cells=cells,
                                     options=SurfaceOptions(interpolation=interpolation))
                        for interpolation in ("linear", "midpoint"))
    corners = np.array(cell) + np.array(tables.CORNERS)
    positions = np.array(grid.lo) + corners * np.array(grid.spacing)
    densities = volume[corners[:, 0], corners[:, 1], corners[:, 2]]
    bits = (densities >= 0).astype(int)
    case = int(sum(int(b) << c for c, b in enumerate(bits)))
    cut = tuple(e for e in range(12) if tables.EDGE_TABLE[case] >> e & 1)
    return CellStep(cell, corners, positions, densities, bits, case, tables.TRIANGLES[case], cut,
                    mine, linear, midpoint, volume, bounds, grid.cells)


@lru_cache(maxsize=4)
def _passes(density, lo, hi, cells):
    """build_density's volume and list_triangles' records (read-only: cached)."""
    volume = build_density(density, bounds=(lo, hi), cells=cells)
    records = list_triangles(density, bounds=(lo, hi), cells=cells)
    volume.setflags(write=False)
    records.setflags(write=False)
    return volume, records


def _cube_axes(ax, step: CellStep, *, normals=True):
    p = step.positions
    for e, (a, b) in enumerate(tables.EDGE_CORNERS):
        cut = e in step.cut_edges
        ax.plot(*zip(p[a], p[b]), color="tab:orange" if cut else "0.55", lw=2.2 if cut else 0.8)
        if cut:
            m = (p[a] + p[b]) / 2
            ax.text(*m, f" e{e}", color="tab:orange", fontsize=7)
    inside = step.bits == 1
    ax.scatter(*p[inside].T, s=55, c="tab:red", depthshade=False, label="corner inside (bit 1)")
    ax.scatter(*p[~inside].T, s=55, facecolors="white", edgecolors="tab:blue",
               depthshade=False, label="corner outside (bit 0)")
    for c in range(8):
        ax.text(*p[c], f"  {c}", fontsize=8)
    if len(step.linear):
        tri = step.linear["position"].reshape(-1, 3, 3)
        ax.add_collection3d(Poly3DCollection(tri, facecolor=(0.4, 0.75, 0.45, 0.55),
                                             edgecolor="darkgreen", lw=0.8))
        ax.scatter(*step.midpoint["position"].T, marker="x", s=40, c="k", depthshade=False,
                   label="midpoint vertex")
        ax.scatter(*step.linear["position"].T, s=22, c="darkgreen", depthshade=False,
                   label="linear vertex")
        if normals:
            size = 0.2 * min(np.ptp(p, axis=0))
            ax.quiver(*step.linear["position"].T, *(size * step.linear["normal"]).T,
                      color="purple", lw=1, label="gradient normal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    lo, hi = p.min(axis=0), p.max(axis=0)
    pad = 0.1 * (hi - lo)
    ax.set_xlim(lo[0] - pad[0], hi[0] + pad[0])
    ax.set_ylim(lo[1] - pad[1], hi[1] + pad[1])
    ax.set_zlim(lo[2] - pad[2], hi[2] + pad[2])
    ax.view_init(elev=22, azim=-60)


def _text(step: CellStep) -> str:
    lines = ["corner  (i, j, k)     density   bit"]
    for c in range(8):
        i, j, k = step.corners[c]
        lines.append(f"  {c}     ({i}, {j}, {k})   {step.densities[c]:+8.4f}    {step.bits[c]}")
    bits = "".join(str(b) for b in step.bits[::-1])
    lines += ["", f"case = bits 7..0 = {bits}b = {step.case}", "table row:",
              f"  TRIANGLES[{step.case}] = {[list(t) for t in step.table_row] or 'none'}",
              f"cut edges: {', '.join(map(str, step.cut_edges)) or 'none'}",
              f"list_triangles' records of this cell: {len(step.records)}"]
    for r in step.records:
        lines.append(f"  outtripos {tuple(r['cell'].tolist())}  "
                     f"outtriedge {tuple(r['edges'].tolist())}")
    if len(step.linear):
        lines += ["", "gen_vertices on each cut edge a-b:",
                  "edge  a-b   t(linear)  linear vertex (x, y, z)"]
        for e, (m, v, t) in step.edge_points().items():
            a, b = tables.EDGE_CORNERS[e]
            lines.append(f" {e:>2}   {a}-{b}    {t:.3f}    ({v[0]:+.3f}, {v[1]:+.3f}, {v[2]:+.3f})")
        lines.append("(midpoint: t = 0.5 on every edge)")
    return "\n".join(lines)


def one_cell_figure(step: CellStep) -> np.ndarray:
    """The cell on its density slice, in 3D with its triangles, and its numbers as a table.

    Returns
    -------
    ndarray (h, w, 3) uint8
    """
    fig = new_figure(figsize=(15, 6), dpi=80)
    grid = fig.add_gridspec(1, 3, width_ratios=(1, 1.3, 1.15))
    ax = fig.add_subplot(grid[0])
    (x0, y0, z0), (x1, y1, z1) = step.bounds
    k = step.cell[2]
    sl = step.volume[:, :, k]
    limit = float(np.abs(sl).max()) or 1.0
    im = ax.imshow(sl.T, origin="lower", cmap="RdBu_r", vmin=-limit, vmax=limit,
                   extent=(-0.5, sl.shape[0] - 0.5, -0.5, sl.shape[1] - 0.5))
    ax.contour(np.arange(sl.shape[0]), np.arange(sl.shape[1]), sl.T, levels=[0.0], colors="k")
    i, j = step.cell[:2]
    ax.add_patch(Rectangle((i, j), 1, 1, fill=False, ec="lime", lw=2.5,
                           label=f"cell ({i}, {j}, {k})"))
    ax.set_xlabel("corner index i (x)")
    ax.set_ylabel("corner index j (y)")
    ax.set_title(f"build_density, slice k = {k}\n(the cell's lower face)", fontsize=10)
    ax.legend(loc="upper right", fontsize=8)
    fig.colorbar(im, ax=ax, label="density (red: solid)", shrink=0.8)
    ax3 = fig.add_subplot(grid[1], projection="3d")
    _cube_axes(ax3, step)
    ax3.set_title(f"case {step.case}: {len(step.table_row)} triangle(s)", fontsize=10)
    ax3.legend(loc="upper left", fontsize=7, bbox_to_anchor=(-0.1, 1.0))
    axt = fig.add_subplot(grid[2])
    axt.axis("off")
    axt.text(0, 1, _text(step), family="monospace", fontsize=8.5, va="top")
    axt.set_title("the numbers, read back from the passes", fontsize=10)
    return figure_pixels(fig)


def one_cell_panel(*, density=SPHERE, bounds=SPHERE_BOUNDS, cells=CELLS, cell=DEFAULT_CELL):
    """The notebook's form: i, j, k sliders over :func:`one_cell_figure`.

    Returns
    -------
    ipywidgets.VBox
    """
    import ipywidgets as w

    from tplib.display.image_view import interact

    n = make_grid(bounds, cells, texture_limit=gl.limits().max_3d_texture_size).cells
    controls = {name: w.IntSlider(value=v, min=0, max=m - 1, description=name,
                                  continuous_update=True)
                for name, v, m in zip("ijk", cell, n)}
    box, _ = interact(lambda i, j, k: one_cell_figure(step_cell(i, j, k, density=density,
                                                                 bounds=bounds, cells=cells)),
                      controls)
    return box


def cell_view(step: CellStep, *, size=(520, 420)):
    """The cell's edges, corners (red inside, blue outside), cut edges and triangles in 3D,
    turned by dragging (:class:`tplib.display.orbit.OrbitView`; the wheel zooms).

    Drawn by matplotlib, as the figure's 3D panel (:func:`one_cell_figure`): no VTK in the
    kernel (a VTK view keeps 100 MiB or more of it, and a class shares one node).

    Returns
    -------
    tplib.display.orbit.OrbitView
    """
    from tplib.display.orbit import OrbitView

    title = f"cell {step.cell}, case {step.case}"

    def draw(yaw, pitch, zoom, size):
        return cell_picture(step, yaw=yaw, pitch=pitch, zoom=zoom, size=size, title=title)

    return OrbitView(draw, yaw=-60.0, pitch=22.0, size=size)


def cell_picture(step: CellStep, *, yaw: float = -60.0, pitch: float = 22.0, zoom: float = 1.0,
                 size=(520, 420), title: str = "") -> np.ndarray:
    """The 3D panel of :func:`one_cell_figure` alone, seen from ``yaw`` (azimuth) and ``pitch``
    (elevation) degrees, ``zoom`` times nearer; (height, width, 3) uint8."""
    dpi = 80
    fig = new_figure(figsize=(size[0] / dpi, size[1] / dpi), dpi=dpi)
    ax = fig.add_subplot(projection="3d")
    _cube_axes(ax, step)
    ax.view_init(elev=pitch, azim=yaw)
    ax.set_box_aspect(None, zoom=zoom)
    if title:
        ax.set_title(title, fontsize=10)
    return figure_pixels(fig)


@figure("q05_one_cell", "Q5: one cell stepped through: corner densities, sign bits, case, table "
        "row, cut edges, midpoint vs linear vertices, gradient normals (03_marching_cubes_passes)")
def _q05_one_cell():
    return one_cell_figure(step_cell(*DEFAULT_CELL))
