"""What notebook 03 shows of each pass's output (Q5-Q8), as named functions: the cells a
pass's output falls in, the measurements its predictions are checked against, and the vertex
buffer as a mesh.

Each measurement is computed from the pass's own output (a volume, a :class:`Passes`, a table
read back through the GPU), never typed into the notebook.
"""
from __future__ import annotations

import numpy as np

from tplib.lessons.figure_book import figure_pixels, new_figure
from tplib.lessons.part2.stored import stored_instead
from tplib.i18n import _
from tplib.marching_cubes import tables
from tplib.marching_cubes.densities import shapes
from tplib.marching_cubes.grid import Grid
from tplib.marching_cubes.mesh import welded_mesh
from tplib.student.needs import needs

PILLARS = ((-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0))
"""The x, y of the composite's four vertical pillars (notebook 05, Q11)."""
PILLAR_SLICES = ("every slice", "some slices", "no slice")
"""The choices of notebook 03's prediction about the pillars."""


def composite_error(volume, bounds, cells) -> tuple[float, float]:
    """``(max |GPU − numpy|, max |numpy|)``: the composite's corner volume read back from
    ``build_density`` against :func:`~tplib.marching_cubes.densities.shapes.composite_numpy`
    evaluated in float64 at the documented corner positions."""
    x, y, z = Grid(*bounds, cells).points().transpose(3, 0, 1, 2)
    expected = shapes.composite_numpy(x, y, z)
    return float(np.abs(np.asarray(volume) - expected).max()), float(np.abs(expected).max())


def one_layer(volume, *args, **kwargs) -> bool:
    """True for a volume drawn before Q6: every slice on layer 0, the others left empty."""
    return not np.asarray(volume)[..., 1:].any()


def _no_record(passes, *args, **kwargs) -> bool:
    """True for passes drawn before Q5 or Q6: no triangle."""
    return len(passes.records) == 0


def layer_errors(volume, bounds) -> dict:
    """Each layer k of pass 1's 3D texture (read back as ``volume``) against the composite's
    density computed in numpy at the corners of slice k, and at those of slice k + 1.

    Returns
    -------
    dict
        ``shape``: the texture's texels (x, y, layers); ``own``: the largest difference of any
        layer with its own slice; ``next``: the smallest, over the layers, of the largest
        difference with the next slice (what a layer written one slice off would show);
        ``largest``: the largest |density|, for scale.
    """
    volume = np.asarray(volume)
    cells = tuple(n - 1 for n in volume.shape)
    x, y, z = Grid(*bounds, cells).points().transpose(3, 0, 1, 2)
    expected = shapes.composite_numpy(x, y, z)
    own = np.abs(volume - expected).reshape(-1, volume.shape[2]).max(axis=0)
    shifted = np.abs(volume[..., :-1] - expected[..., 1:]).reshape(-1, volume.shape[2] - 1)
    return {"shape": volume.shape, "own": float(own.max()), "next": float(shifted.max(axis=0).min()),
            "largest": float(np.abs(expected).max())}


@needs("q06", made_before=one_layer)  # before it, every slice lands on layer 0
def layer_errors_text(volume, bounds) -> str:
    """:func:`layer_errors` in two lines."""
    m = layer_errors(volume, bounds)
    nx, ny, nz = m["shape"]
    return _("the 3D texture: {nx} × {ny} texels per layer, {nz} layers\n"
             "each layer against the numpy density of its slice: largest difference {own:.1e}; "
             "against the next slice: at least {next:.2f} (densities up to {largest:.0f})").format(
        nx=nx, ny=ny, nz=nz, own=m["own"], next=m["next"], largest=m["largest"])


@needs("q06", made_before=one_layer)  # before it, pass 1 writes every slice on layer 0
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


def _no_triangle(world, *args, **kwargs) -> bool:
    """True for a world built before Q5 or Q6: no triangle in any block."""
    return int(np.asarray(world.triangles_per_block).sum()) == 0


@needs("q05", "q06", made_before=_no_record)
def cut_cell_percent(passes) -> float:
    """The percentage of the grid's cells the surface crosses (case neither 0 nor 255)."""
    per_case = passes.cells_per_case
    return float(100.0 * (per_case.sum() - per_case[0] - per_case[255]) / per_case.sum())


@needs("q05", instead=stored_instead("q05_cases"), made_before=_no_record)  # every cell case 0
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


@needs("q05", made_before=_no_record)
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
    computing each surface point on average (0 for an empty buffer)."""
    mesh = welded_mesh(passes.grid, passes.records, passes.vertices)
    return mesh, (len(passes.vertices) / mesh.n_points if mesh.n_points else 0.0)


@needs("q05", "q06", made_before=_no_record)  # before them, the vertex buffer is empty
def show_vertex_mesh(passes, *, title: str = ""):
    """The vertex buffer of ``passes`` welded into a mesh (:func:`vertex_mesh`), in the
    notebook's 3D view (:func:`tplib.display.view3d.show`): tan, its edges drawn."""
    from tplib.display.view3d import show

    mesh, _sharing = vertex_mesh(passes)
    return show(mesh, color="tan", show_edges=True, title=title or None)


@needs("q05", "q06")
def lab_start_pictures(cells: int = 16, size=(256, 256)):
    """The lab's starting picture of the sphere (edge midpoints, face normals) beside the same
    cells with linear vertices and gradient normals (Q9 and Q10, notebook 04).

    Returns
    -------
    IPython.display.HTML
    """
    from IPython.display import HTML

    from tplib.display.image_view import side_by_side
    from tplib.marching_cubes.extraction import picture
    from tplib.marching_cubes.options import SurfaceOptions

    kw = dict(bounds=shapes.SPHERE_BOUNDS, cells=cells, size=size)
    start = picture(shapes.SPHERE, options=SurfaceOptions(interpolation="midpoint",
                                                          normals="face"), **kw)
    smooth = picture(shapes.SPHERE, **kw)
    return HTML(side_by_side([start, smooth], [_("midpoint + face normals (the lab's start)"),
                                               _("linear + gradient normals")]))


@needs("q05", "q06", made_before=_no_triangle)
def empty_blocks(world) -> int:
    """How many blocks of a :class:`~tplib.marching_cubes.World` hold no triangle."""
    return int((np.asarray(world.triangles_per_block) == 0).sum())


@needs("q05", "q06", made_before=_no_triangle)
def world_layers_text(world) -> str:
    """The triangles of the lab's world (:func:`~tplib.marching_cubes.build_world`, default
    block size and origin) per layer of 3 × 3 blocks along z and per column of blocks, with the
    busiest layer and the central column placed in the world (what notebook 11 prints)."""
    from tplib.marching_cubes.world import BLOCK_SIZE, WORLD_ORIGIN

    per_block = np.asarray(world.triangles_per_block)
    layers = per_block.sum(axis=(0, 1))
    z0 = WORLD_ORIGIN[2] + BLOCK_SIZE[2] * layers.argmax()
    x0 = WORLD_ORIGIN[0] + BLOCK_SIZE[0]
    return "\n".join([
        _("triangles per layer of 3 × 3 blocks along z (the pillars' axis): {layers}").format(
            layers=layers),
        _("the busiest layer, z from {z0:g} to {z1:g}, also holds the horizontal pillar "
          "(z = -1)").format(z0=z0, z1=z0 + BLOCK_SIZE[2]),
        _("triangles per column of 8 blocks (x across, y down): the central column, x and y from "
          "{x0:g} to {x1:g},\nholds the axes of the four pillars (at ±1) and of the hollow "
          "central one").format(x0=x0, x1=x0 + BLOCK_SIZE[0]),
        str(per_block.sum(axis=2).T)])


# ------------------------------------------- the pictures stored for notebook 03 (part2.stored)
def stored_density_slices() -> np.ndarray:
    """Pass 1's slices of notebook 03's composite, as its panel draws them (clipped to ±4)."""
    from tplib.lessons.part2.pass_figures import density_slices_figure
    from tplib.marching_cubes.passes.build_density import build_density

    volume = build_density(shapes.COMPOSITE, bounds=shapes.COMPOSITE_BOUNDS, cells=(48, 48, 32))
    return density_slices_figure(np.clip(volume, -4.0, 4.0), shapes.COMPOSITE_BOUNDS,
                                 [4, 12, 20, 28])


def stored_cases() -> np.ndarray:
    """The cells per case of notebook 03's sphere, 32³ cells (:func:`cases_figure`)."""
    from tplib.marching_cubes.extraction import extract_passes
    from tplib.marching_cubes.options import SurfaceOptions

    passes = extract_passes(shapes.SPHERE, bounds=shapes.SPHERE_BOUNDS, cells=32,
                            options=SurfaceOptions(method="transform_feedback"))
    return cases_figure.__wrapped__(passes)


#: stored picture -> what draws it, with the key in the blocks (tools/make_stored_pictures.py)
STORED_PICTURES = {"q05_cases": stored_cases, "q06_density_slices": stored_density_slices}
