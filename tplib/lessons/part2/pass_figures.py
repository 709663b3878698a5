"""Figures of Part 2 (Q5-Q8) for ``python -m tplib figures``."""
from __future__ import annotations

import numpy as np

from tplib.lessons.figure_book import figure, figure_pixels, new_figure
from tplib.marching_cubes.densities import shapes
from tplib.marching_cubes.densities.shapes import SPHERE_BOUNDS



def density_slices_figure(volume, bounds, slices, *, title=""):
    """Z slices of a corner volume side by side, the surface (density 0) drawn as a black line.

    Parameters
    ----------
    volume : ndarray, shape (nx+1, ny+1, nz+1)
        Corner densities as :func:`tplib.marching_cubes.build_density` returns them.
    bounds : ((xmin, ymin, zmin), (xmax, ymax, zmax))
        The grid's bounds (for the axes and the z of each slice).
    slices : sequence of int
        The slice indices k to show, each from 0 to nz.
    title : str
        A title over the slices.

    Returns
    -------
    ndarray (h, w, 3), uint8
        Red where solid (density > 0), blue where empty, symmetric colour scale.
    """
    volume = np.asarray(volume)
    if volume.ndim != 3:
        raise ValueError(f"volume must be 3D (nx+1, ny+1, nz+1), got shape {volume.shape}")
    (x0, y0, z0), (x1, y1, z1) = bounds
    nz = volume.shape[2] - 1
    slices = [int(k) for k in slices]
    if not slices or not all(0 <= k <= nz for k in slices):
        raise ValueError(f"slices must be indices from 0 to {nz}, got {slices}")
    fig = new_figure(figsize=(3.6 * len(slices), 3.8), dpi=80)
    axes = fig.subplots(1, len(slices), squeeze=False)
    limit = np.abs(volume).max()
    for ax, k in zip(axes[0], slices):
        ax.imshow(volume[:, :, k].T, origin="lower", extent=(x0, x1, y0, y1), cmap="RdBu_r",
                  vmin=-limit, vmax=limit)
        ax.contour(np.linspace(x0, x1, volume.shape[0]), np.linspace(y0, y1, volume.shape[1]),
                   volume[:, :, k].T, levels=[0.0], colors="k", linewidths=1)
        ax.set_title(f"slice k={k}, z={z0 + k * (z1 - z0) / nz:.2f}", fontsize=9)
        ax.set_xlabel("x")
    axes[0][0].set_ylabel("y")
    if title:
        fig.suptitle(title, fontsize=10)
    return figure_pixels(fig)


@figure("q05_faceted_sphere", "The lab's starting picture: midpoint vertices and face normals, 16³ cells",
        needs=("q05", "q06"))
def faceted_sphere():
    from tplib.marching_cubes.extraction import picture
    from tplib.marching_cubes.options import SurfaceOptions
    return picture(shapes.SPHERE, bounds=SPHERE_BOUNDS, cells=16, size=(384, 384),
                   options=SurfaceOptions(interpolation="midpoint", normals="face"))


@figure("q05_density_slices", "Pass 1: slices of the density texture of the composite (red solid, blue empty)",
        needs=("q06",))
def density_slices():
    from tplib.marching_cubes.passes.build_density import build_density
    bounds = shapes.COMPOSITE_BOUNDS
    volume = build_density(shapes.COMPOSITE, bounds=bounds, cells=(64, 64, 40))
    return density_slices_figure(np.clip(volume, -4, 4), bounds, [5, 20, 35],
                                 title="build_density: the composite shape, density clipped to ±4")


@figure("q05_world", "The lab's world: 3 × 3 × 8 blocks of 32³ cells, drawn together",
        needs=("q05", "q06"))
def world_picture():
    from tplib.marching_cubes.options import SurfaceOptions
    from tplib.marching_cubes.passes.render import Style
    from tplib.marching_cubes.world import build_world
    world = build_world(progress=False,  # the lab's passes
                        options=SurfaceOptions(method="transform_feedback"))
    return world.picture(size=(384, 512), style=Style(texturing="triplanar"))


@figure("q06_instanced_vs_loop", "Q6: one instanced draw or a loop of draws fill the same 3D texture",
        needs=("q06",))
def instanced_vs_loop():
    from tplib.marching_cubes.passes.build_density import build_density

    bounds = SPHERE_BOUNDS
    a = build_density(shapes.SPHERE, bounds=bounds, cells=32, instanced=True)
    b = build_density(shapes.SPHERE, bounds=bounds, cells=32, instanced=False)
    fig = new_figure(figsize=(9, 3.2), dpi=80)
    axes = fig.subplots(1, 3)
    for ax, img, title in zip(axes, (a[:, :, 16], b[:, :, 16], np.abs(a - b).max(axis=2)),
                              ("glDrawArraysInstanced (33 instances)", "33 × glDrawArrays",
                               f"|difference|, max {np.abs(a - b).max():g}")):
        ax.imshow(img.T, origin="lower", cmap="viridis")
        ax.set_title(title, fontsize=9)
        ax.axis("off")
    return figure_pixels(fig)


@figure("q08_integer_vs_filtered", "Q8: the triangle table read through isampler2D + texelFetch, and as a filtered float texture")
def integer_vs_filtered():
    from tplib.marching_cubes.gpu_state import read_triangle_table

    exact, blurred = read_triangle_table(), read_triangle_table(filtered=True)
    fig = new_figure(figsize=(7, 4.4), dpi=80)
    axes = fig.subplots(1, 2)
    for ax, table, title in ((axes[0], exact, "isampler2D + texelFetch: exact"),
                             (axes[1], blurred, "sampler2D, LINEAR, texture(): averaged")):
        im = ax.imshow(table[:64], cmap="magma", vmin=-1, vmax=11, aspect="auto",
                       interpolation="nearest")
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("entry (3 per triangle)")
    axes[0].set_ylabel("case (first 64)")
    fig.colorbar(im, ax=axes, label="edge number (-1: end)")
    return figure_pixels(fig)
