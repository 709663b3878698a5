"""Occlusion made visible (Q12): the occlusion term alone, the rays of one vertex coloured by
whether they were blocked, and how the term converges as the rays grow.

The occlusion is ``gen_vertices``' own output (``outocc``, the fraction of rays that escape).
The rays of one vertex are the pass's directions (:func:`tplib.marching_cubes.ray_directions`,
flipped into the hemisphere above the vertex as ``vertex.glsl`` does) marched through
``build_density``'s volume, sampled as the GPU samples it (trilinear, clamped); the tests check
that this march blocks the same rays as the GPU (the fraction equals ``outocc``).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .. import gl
from ..figures import figure, figure_pixels, new_figure
from ..marching_cubes import (build_density, gen_vertices, list_triangles, ray_directions,
                              shading, terms)
from ..marching_cubes.grid import make_grid
from ..marching_cubes.lab.shape_figures import composite_body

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
    return gen_vertices(density, records, occlusion_rays=rays, occlusion_steps=steps,
                        occlusion_length=length_cells * spacing, **grid)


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


def convergence(counts=RAY_COUNTS, reference=REFERENCE_RAYS, **kw) -> dict:
    """Mean and 95th-percentile |occlusion(rays) − occlusion(reference)| over all vertices."""
    ref = occlusion_of(reference, **kw)["occlusion"]
    out = {}
    for n in counts:
        err = np.abs(occlusion_of(n, **kw)["occlusion"] - ref)
        out[n] = (float(err.mean()), float(np.percentile(err, 95)))
    return out


def _mesh(vertices):
    import pyvista as pv

    n = len(vertices)
    faces = np.hstack([np.full((n // 3, 1), 3), np.arange(n).reshape(-1, 3)]).ravel()
    mesh = pv.PolyData(vertices["position"].astype(np.float32), faces)
    mesh.point_data["occlusion"] = vertices["occlusion"]
    return mesh


def _plotter(vertices, size, rays: VertexRays | None = None):
    from .. import view3d

    pl = view3d.plotter(size)
    pl.set_background("white")
    _add_rock(pl, vertices, opacity=0.3 if rays is not None else 1.0)
    if rays is not None:
        _add_rays(pl, rays)
        _rays_camera(pl, rays)
    else:
        pl.view_vector((1.0, 0.8, 0.45), viewup=(0.0, 0.0, 1.0))
        pl.camera.zoom(1.25)
    return pl


def _add_rock(pl, vertices, opacity: float, render: bool = True):
    """The rock, grey by its occlusion (replacing the one ``pl`` holds)."""
    pl.add_mesh(_mesh(vertices), scalars="occlusion", cmap="gray", clim=(0, 1), lighting=False,
                show_scalar_bar=False, opacity=opacity, name="rock", render=render)


def _add_rays(pl, rays: VertexRays, render: bool = True):
    """The rays of one vertex, red blocked / green open, and its normal."""
    import pyvista as pv

    for i, (d, b, h) in enumerate(zip(rays.directions, rays.blocked, rays.hits)):
        end = h if b else rays.position + d * rays.length
        pl.add_mesh(pv.Line(rays.position, end), color="red" if b else "limegreen",
                    line_width=3, name=f"ray{i}", render=render)
    pl.add_mesh(pv.Sphere(radius=0.04 * rays.length, center=rays.position), color="blue",
                name="vertex", render=render)
    pl.add_mesh(pv.Arrow(start=rays.position, direction=rays.normal, scale=0.8 * rays.length),
                color="blue", name="normal", render=render)


def _rays_camera(pl, rays: VertexRays):
    """A camera looking across the hemisphere of the vertex."""
    side = np.cross(rays.normal, [0.3, 0.5, 0.8])  # look across the hemisphere
    side /= np.linalg.norm(side)
    pl.camera.focal_point = rays.position + 0.4 * rays.length * rays.normal
    pl.camera.position = rays.position + 3.2 * rays.length * side
    pl.camera.up = rays.normal


class _Drafts:
    """The panel's two pictures from plotters kept open while a slider moves: a new VTK window
    costs most of a redraw (its first render); here the rock's mesh (the same triangles for
    every ray count, so the grey view keeps its camera) and the rays are replaced."""

    def __init__(self, size=(320, 320)):
        self.size, self.grey, self.rays, self.mesh_of = size, None, None, None

    def picture(self, vertices, rays: VertexRays) -> np.ndarray:
        if self.grey is None or len(vertices) != self.mesh_of:
            self.close()
            self.grey = _plotter(vertices, self.size)
            self.rays = _plotter(vertices, self.size, rays)
            self.mesh_of = len(vertices)
        _add_rock(self.grey, vertices, opacity=1.0, render=False)
        self.rays.clear_actors()
        _add_rock(self.rays, vertices, opacity=0.3, render=False)
        _add_rays(self.rays, rays, render=False)
        # as a new plotter's camera is when first used (its clipping range comes from there)
        self.rays.renderer.camera_position = self.rays.renderer.get_default_cam_pos()
        self.rays.reset_camera(render=False)
        _rays_camera(self.rays, rays)
        pictures = []
        for pl in (self.grey, self.rays):
            pl.render()  # a screenshot of a plotter rendered before does not render again
            pictures.append(pl.screenshot(return_img=True))
        return np.hstack(pictures)

    def close(self):
        for pl in (self.grey, self.rays):
            if pl is not None:
                pl.close()


def grey_picture(vertices, size=(320, 320)) -> np.ndarray:
    """The occlusion term alone, grey (1 white = open), by VTK offscreen."""
    pl = _plotter(vertices, size)
    try:
        return pl.screenshot(return_img=True)
    finally:
        pl.close()


def rays_picture(vertices, rays: VertexRays, size=(320, 320)) -> np.ndarray:
    pl = _plotter(vertices, size, rays)
    try:
        return pl.screenshot(return_img=True)
    finally:
        pl.close()


def chosen_vertex(vertices) -> int:
    """A vertex half in the open: the one whose occlusion is nearest 0.5 (the first)."""
    return int(np.argmin(np.abs(vertices["occlusion"] - 0.5)))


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


def occlusion_panel():
    """The notebook's form: ray count, ray length and vertex sliders; the grey picture and the
    chosen vertex's rays side by side (vertex -1: the one nearest half open)."""
    import ipywidgets as w

    from ..widgets import interact

    n_vertices = len(occlusion_of(1))
    runs, drafts = {}, _Drafts()  # gen_vertices' output per (rays, length)

    def state(rays, length_cells, vertex):
        if (rays, length_cells) not in runs:
            runs[rays, length_cells] = occlusion_of(rays, length_cells=length_cells)
        vertices = runs[rays, length_cells]
        chosen = chosen_vertex(vertices) if vertex < 0 else vertex
        return vertices, vertex_rays(chosen, vertices, rays, length_cells=length_cells)

    def draw(rays, length_cells, vertex):
        vertices, vr = state(rays, length_cells, vertex)
        return np.hstack([grey_picture(vertices), rays_picture(vertices, vr)])

    def draft(rays, length_cells, vertex):
        return drafts.picture(*state(rays, length_cells, vertex))

    controls = {"rays": w.IntSlider(value=16, min=1, max=64, description="rays"),
                "length_cells": w.FloatSlider(value=LENGTH_CELLS, min=1.0, max=24.0, step=1.0,
                                              description="ray length (cells)"),
                "vertex": w.IntSlider(value=-1, min=-1, max=n_vertices - 1, description="vertex")}
    box, _ = interact(draw, controls, draft=draft)
    return box


def rays_view(rays: int = 32, vertex: int | None = None, *, length_cells: float = LENGTH_CELLS):
    """One vertex's rays in a pyvista view the student can turn (static under nbval)."""
    from .. import view3d

    vertices = occlusion_of(rays, length_cells=length_cells)
    chosen = chosen_vertex(vertices) if vertex is None else int(vertex)
    vr = vertex_rays(chosen, vertices, rays, length_cells=length_cells)
    return view3d.show(_plotter(vertices, (640, 480), vr),
                       title=f"vertex {chosen}: {int(vr.blocked.sum())} of {rays} rays blocked")


@figure("q12_occlusion", "Q12: the occlusion term alone as the rays grow (4 → 32, against 64), "
        "one vertex's rays red blocked / green open (13_texturing_further)")
def _q12_occlusion():
    return occlusion_figure()
