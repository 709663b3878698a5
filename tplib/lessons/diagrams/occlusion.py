"""Occlusion made visible (Q12): the occlusion term alone, the rays of one vertex coloured by
whether they were blocked, and how the term converges as the rays grow.

The occlusion is ``gen_vertices``' own output (``outocc``, the fraction of rays that escape).
The rays of one vertex are the pass's directions (:func:`tplib.marching_cubes.ray_directions`,
flipped into the hemisphere above the vertex as ``vertex.glsl`` does) marched through
``build_density``'s volume, sampled as the GPU samples it (trilinear, clamped); the tests check
that this march blocks the same rays as the GPU (the fraction equals ``outocc``).

The pictures are matplotlib's 3D axes (unlit grey, lines, a translucent rock), not VTK: a VTK
render window costs a kernel 80 to 150 MiB that it keeps; the rays view turns by
dragging in a :class:`tplib.display.orbit.OrbitView`.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from tplib import gl
from tplib.i18n import _
from tplib.lessons.figure_book import figure, figure_pixels, needs_picture, new_figure
from tplib.marching_cubes import build_density, gen_vertices, list_triangles, ray_directions
from tplib.marching_cubes.densities import terms
from tplib.marching_cubes import surface_cache as shading
from tplib.marching_cubes.grid import make_grid
from tplib.marching_cubes.options import SurfaceOptions
from tplib.lessons.part2.shape_figures import composite_body
from tplib.student.needs import needs

SURFACE = ("q05", "q06")  # no rock before the cases and the slices

CELLS = 40
RAY_COUNTS = (4, 8, 16, 32)
REFERENCE_RAYS = 64  # the most the pass takes
STEPS = 16
LENGTH_CELLS = 8.0   # the pass's default ray length, in cells
VIEW = dict(elevation=20.0, azimuth=35.0)


@lru_cache(maxsize=1)
def rock() -> tuple[str, dict]:
    """The Q12 rock (the report's composite with noise) and the grid it is sampled on."""
    return composite_body("noise"), dict(bounds=terms.SHAPE_BOUNDS, cells=CELLS,
                                         library=shading.library())


def _grid(grid: dict):
    """The :class:`~tplib.marching_cubes.grid.Grid` of a ``rock()``-style grid dict."""
    return make_grid(grid["bounds"], grid["cells"], texture_limit=gl.limits().max_3d_texture_size)


@lru_cache(maxsize=4)
def _records(density, bounds, cells, library):
    return list_triangles(density, bounds=bounds, cells=cells, library=library)


def occlusion_of(rays: int, *, length_cells: float = LENGTH_CELLS, steps: int = STEPS,
                 density=None, grid=None) -> np.ndarray:
    """``gen_vertices``' vertices of the rock with ``rays`` occlusion rays (the same records,
    so the same vertex order for every ray count)."""
    density, grid = (density, grid) if density is not None else rock()
    records = _records(density, grid["bounds"], grid["cells"], grid["library"])
    spacing = max(_grid(grid).spacing)
    options = SurfaceOptions(occlusion_rays=rays, occlusion_steps=steps,
                             occlusion_length=length_cells * spacing, library=grid["library"])
    return gen_vertices(density, records, bounds=grid["bounds"], cells=grid["cells"],
                        options=options)


def sample_trilinear(volume: np.ndarray, grid, points) -> np.ndarray:
    """The density at world ``points`` as the pass's ``sample_density`` reads it: trilinear
    between corner samples, clamped to the grid (the texture's CLAMP_TO_EDGE)."""
    g = _grid(grid)
    volume = np.asarray(volume, float)
    top = np.array(volume.shape) - 1
    coords = ((np.asarray(points, float) - np.array(g.lo)) / np.array(g.spacing)).reshape(-1, 3)
    coords = np.clip(coords, 0, top)
    low = np.minimum(np.floor(coords).astype(int), np.maximum(top - 1, 0))
    t = coords - low
    value = np.zeros(len(coords))
    for corner in np.ndindex(2, 2, 2):
        index = np.minimum(low + corner, top)
        weight = np.prod(np.where(corner, t, 1.0 - t), axis=1)
        value += weight * volume[index[:, 0], index[:, 1], index[:, 2]]
    return value.reshape(np.shape(points)[:-1])


@dataclass(frozen=True)
class VertexRays:
    """The rays of one vertex: directions (flipped above the surface), whether each was
    blocked, the march's sample points, and the pass's own occlusion for the vertex."""

    position: np.ndarray
    normal: np.ndarray
    directions: np.ndarray
    blocked: np.ndarray
    hits: np.ndarray
    length: float
    gpu_occlusion: float

    @property
    def open_fraction(self) -> float:
        return float(1.0 - self.blocked.mean())


def vertex_rays(vertex: int, vertices: np.ndarray, rays: int, *, length_cells=LENGTH_CELLS,
                steps=STEPS, density=None, grid=None, volume=None) -> VertexRays:
    """March ``rays`` rays from one of ``vertices`` (gen_vertices' output) as vertex.glsl does."""
    density, grid = (density, grid) if density is not None else rock()
    if volume is None:
        volume = build_density(density, **grid)
    spacing = max(_grid(grid).spacing)
    length = length_cells * spacing
    p = vertices["position"][vertex].astype(np.float64)
    n = vertices["normal"][vertex].astype(np.float64)
    d = ray_directions(rays).astype(np.float64)
    d[d @ n < 0] *= -1
    s = np.arange(1, steps + 1) * (length / steps)
    points = p + d[:, None, :] * s[None, :, None]
    inside = sample_trilinear(volume, grid, points) >= 0
    blocked = inside.any(axis=1)
    first = np.where(blocked, inside.argmax(axis=1), steps - 1)
    return VertexRays(p, n, d, blocked, points[np.arange(rays), first], length,
                      float(vertices["occlusion"][vertex]))


@needs(*SURFACE)
def convergence_text(counts=RAY_COUNTS, reference=REFERENCE_RAYS) -> str:
    """:func:`convergence` as notebook 13 prints it, one line per ray count."""
    return "\n".join(
        _("{rays:2d} rays: mean |occ − occ({reference} rays)| = {mean:.3f}, 95 % of the vertices "
          "within {p95:.3f}").format(rays=rays, reference=reference, mean=mean, p95=p95)
        for rays, (mean, p95) in convergence(counts, reference).items())


def convergence(counts=RAY_COUNTS, reference=REFERENCE_RAYS, **kw) -> dict:
    """Mean and 95th-percentile |occlusion(rays) − occlusion(reference)| over all vertices."""
    ref = occlusion_of(reference, **kw)["occlusion"]
    out = {}
    for n in counts:
        err = np.abs(occlusion_of(n, **kw)["occlusion"] - ref)
        out[n] = (float(err.mean()), float(np.percentile(err, 95)))
    return out


def _camera(direction) -> tuple[float, float]:
    """matplotlib's (elevation, azimuth) in degrees of a camera looking from ``direction``."""
    d = np.asarray(direction, float) / np.linalg.norm(direction)
    return float(np.degrees(np.arcsin(d[2]))), float(np.degrees(np.arctan2(d[1], d[0])))


def _scene(vertices, size, rays: VertexRays | None = None, *, elevation=None, azimuth=None,
           zoom: float = 1.0, title: str | None = None) -> np.ndarray:
    """The rock grey by its occlusion, unlit (matplotlib's 3D axes: no VTK in the kernel), and
    with ``rays`` one vertex's rays, red blocked / green open, its normal blue, over the rock
    near it made translucent.  The camera: ``elevation`` and ``azimuth`` in degrees (default:
    :data:`VIEW`, or across the vertex's hemisphere), ``zoom`` 2 half the box."""
    from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

    corners = vertices["position"].reshape(-1, 3, 3).astype(np.float64)
    grey = vertices["occlusion"].reshape(-1, 3).mean(axis=1)
    if rays is not None:  # the rock within reach of the rays, and a camera across them
        near = np.linalg.norm(corners.mean(axis=1) - rays.position, axis=1) < 2.0 * rays.length
        corners, grey = corners[near], grey[near]
        side = np.cross(rays.normal, [0.3, 0.5, 0.8])
        default = _camera(side)
        centre = rays.position + 0.4 * rays.length * rays.normal
        half = np.full(3, 1.3 * rays.length)
    else:
        default = (VIEW["elevation"], VIEW["azimuth"])
        lo, hi = corners.reshape(-1, 3).min(axis=0), corners.reshape(-1, 3).max(axis=0)
        centre, half = (lo + hi) / 2, (hi - lo) / 2
    elevation = default[0] if elevation is None else elevation
    azimuth = default[1] if azimuth is None else azimuth
    dpi = 80
    fig = new_figure(figsize=(size[0] / dpi, size[1] / dpi), dpi=dpi, layout=None)
    ax = fig.add_axes((0, 0, 1, 1), projection="3d")
    shades = np.repeat(np.clip(grey, 0, 1)[:, None], 3, axis=1)
    alpha = 0.3 if rays is not None else 1.0
    colours = np.c_[shades, np.full(len(grey), alpha)]
    # each triangle's edges in its own grey: no light seams between neighbours
    ax.add_collection3d(Poly3DCollection(corners, facecolors=colours,
                                         edgecolors=colours if rays is None else "none",
                                         linewidths=0.4))
    ax.computed_zorder = False  # the rays over the translucent rock, in the order drawn
    if rays is not None:
        ends = np.where(rays.blocked[:, None], rays.hits,
                        rays.position + rays.directions * rays.length)
        segments = np.stack([np.broadcast_to(rays.position, ends.shape), ends], axis=1)
        ax.add_collection3d(Line3DCollection(segments, linewidths=2, colors=np.where(
            rays.blocked[:, None], (0.85, 0.1, 0.1), (0.2, 0.8, 0.2))))
        tip = rays.position + 0.8 * rays.length * rays.normal
        ax.plot(*np.stack([rays.position, tip]).T, color="blue", lw=3)
        ax.scatter(*rays.position[:, None], color="blue", s=30, depthshade=False)
    half = half / max(float(zoom), 1e-3)
    for axis, c, h in zip("xyz", centre, half):
        getattr(ax, f"set_{axis}lim")(c - h, c + h)
    ax.set_box_aspect(2 * half, zoom=1.3)
    ax.view_init(elev=elevation, azim=azimuth)
    ax.set_axis_off()
    if title:
        fig.suptitle(title, fontsize=10, y=0.98)
    return figure_pixels(fig)


def grey_picture(vertices, size=(320, 320)) -> np.ndarray:
    """The occlusion term alone, grey (1 white = open), unlit."""
    return _scene(vertices, size)


def rays_picture(vertices, rays: VertexRays, size=(320, 320)) -> np.ndarray:
    """One vertex's rays (red blocked, green open) and its normal, over the rock near it."""
    return _scene(vertices, size, rays)


def chosen_vertex(vertices) -> int:
    """A vertex half in the open: the one whose occlusion is nearest 0.5 (the first)."""
    return int(np.argmin(np.abs(vertices["occlusion"] - 0.5)))


@needs(*SURFACE, instead=needs_picture)
def occlusion_figure(*, length_cells: float = LENGTH_CELLS) -> np.ndarray:
    """Grey pictures at 4, 16 and 32 rays and the 64-ray reference, one vertex's 32 rays, and
    the error against 64 rays as the rays grow.

    Returns
    -------
    ndarray (h, w, 3) uint8
    """
    fig = new_figure(figsize=(13, 8.4), dpi=80)
    axes = fig.subplots(2, 3)
    runs = {n: occlusion_of(n, length_cells=length_cells) for n in (*RAY_COUNTS, REFERENCE_RAYS)}
    ref = runs[REFERENCE_RAYS]["occlusion"]
    for ax, n in zip(axes.ravel()[:4], (4, 16, 32, REFERENCE_RAYS)):
        ax.imshow(grey_picture(runs[n]))
        err = np.abs(runs[n]["occlusion"] - ref).mean()
        ax.set_title(f"{n} rays" + (" (the reference)" if n == REFERENCE_RAYS else
                                    f": mean error {err:.3f}"), fontsize=10)
        ax.axis("off")
    fig.suptitle("gen_vertices' occlusion term alone (white 1 = every ray escapes, black 0 = "
                 "all blocked), the Q12 rock", fontsize=11)
    v = chosen_vertex(runs[32])
    rays = vertex_rays(v, runs[32], 32, length_cells=length_cells)
    ax = axes[1, 1]
    ax.imshow(rays_picture(runs[32], rays))
    ax.set_title(f"vertex {v}: 32 rays, red blocked, green open\n"
                 f"open {rays.open_fraction:.3f}, gen_vertices says {rays.gpu_occlusion:.3f}",
                 fontsize=10)
    ax.axis("off")
    ax = axes[1, 2]
    means = [np.abs(runs[n]["occlusion"] - ref).mean() for n in RAY_COUNTS]
    p95 = [np.percentile(np.abs(runs[n]["occlusion"] - ref), 95) for n in RAY_COUNTS]
    ax.loglog(RAY_COUNTS, means, "o-", label="mean |occ(n) − occ(64)|")
    ax.loglog(RAY_COUNTS, p95, "s--", label="95th percentile")
    ax.loglog(RAY_COUNTS, means[0] * (np.array(RAY_COUNTS) / 4.0) ** -0.5, ":", color="0.5",
              label="∝ 1/√n")
    from matplotlib.ticker import NullFormatter

    ax.set_xticks(RAY_COUNTS, [str(n) for n in RAY_COUNTS])
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("rays per vertex n")
    ax.set_ylabel("occlusion error against 64 rays")
    ax.set_title(f"convergence over {len(ref)} vertices", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    return figure_pixels(fig)


@needs(*SURFACE)
def occlusion_panel():
    """The notebook's form: ray count, ray length and vertex sliders; the grey picture and the
    chosen vertex's rays side by side (vertex -1: the one nearest half open)."""
    import ipywidgets as w

    from tplib.display.image_view import interact

    n_vertices = len(occlusion_of(1))
    runs = {}  # gen_vertices' output per (rays, length)

    def state(rays, length_cells, vertex):
        if (rays, length_cells) not in runs:
            runs[rays, length_cells] = occlusion_of(rays, length_cells=length_cells)
        vertices = runs[rays, length_cells]
        chosen = chosen_vertex(vertices) if vertex < 0 else vertex
        return vertices, vertex_rays(chosen, vertices, rays, length_cells=length_cells)

    def draw(rays, length_cells, vertex):
        vertices, vr = state(rays, length_cells, vertex)
        return np.hstack([grey_picture(vertices), rays_picture(vertices, vr)])

    controls = {"rays": w.IntSlider(value=16, min=1, max=64, description="rays"),
                "length_cells": w.FloatSlider(value=LENGTH_CELLS, min=1.0, max=24.0, step=1.0,
                                              description="ray length (cells)"),
                "vertex": w.IntSlider(value=-1, min=-1, max=n_vertices - 1, description="vertex")}
    box, _ = interact(draw, controls)
    return box


@needs(*SURFACE)
def rays_view(rays: int = 32, vertex: int | None = None, *, length_cells: float = LENGTH_CELLS):
    """One vertex's rays in a view the student turns by dragging (:class:`tplib.display.orbit.OrbitView`:
    yaw and pitch from the camera across the vertex's hemisphere, the wheel zooms)."""
    from tplib.display.orbit import OrbitView

    vertices = occlusion_of(rays, length_cells=length_cells)
    chosen = chosen_vertex(vertices) if vertex is None else int(vertex)
    vr = vertex_rays(chosen, vertices, rays, length_cells=length_cells)
    title = _("vertex {v}: {n} of {rays} rays blocked").format(v=chosen, n=int(vr.blocked.sum()),
                                                                rays=rays)
    elevation, azimuth = _camera(np.cross(vr.normal, [0.3, 0.5, 0.8]))

    def draw(yaw, pitch, zoom, size):
        return _scene(vertices, size, vr, elevation=pitch, azimuth=yaw, zoom=zoom, title=title)

    return OrbitView(draw, yaw=azimuth, pitch=elevation, size=(640, 480))


@figure("q12_occlusion", "Q12: the occlusion term alone as the rays grow (4 → 32, against 64), "
        "one vertex's rays red blocked / green open (13_texturing_further)", needs=SURFACE)
def _q12_occlusion():
    return occlusion_figure()
