"""Naive vs triplanar texturing that shows the difference (Q12): a grid texture on the rock,
a close-up of a steep wall, and the stretching measured as texels per pixel along the two
screen axes.

The measurement reads what the render pass does: the surface is drawn with a "ramp" texture
(red = u, green = v over the tile) and with a black one; their difference is 0.8 × the texture
the shader sampled at each pixel (``render.frag``: texture · 0.8 + lighting, occlusion off), so
the texture coordinate of every pixel comes back, and its change from one pixel to the next,
times the tile's size in texels, is the texels per pixel.
"""
from __future__ import annotations

import math
from dataclasses import replace
from functools import lru_cache

import numpy as np

from tplib.camera import OrbitCamera
from tplib.lessons.figure_book import figure, figure_pixels, new_figure
from tplib.marching_cubes import render
from tplib.marching_cubes.options import SurfaceOptions
from tplib.marching_cubes.passes.render import Style
from tplib.marching_cubes.densities import terms
from tplib.marching_cubes import surface_cache as shading
from tplib.lessons.part2.shape_figures import composite_body
from tplib.marching_cubes.textures import DEFAULT_SIZE, grid_texture, rock_texture

TEXTURE_SCALE = 1.5           # world units per tile, as q12_naive / q12_triplanar
SIZE = (320, 320)
FULL_CAMERA = OrbitCamera(yaw=35.0, pitch=20.0, up="z")
WALL = (1.68, -0.75, -0.94)   # a point on a steep wall of the rock (normal about +x)
CLOSE_CAMERA = OrbitCamera(yaw=-8.0, pitch=10.0, distance=1.6, target=WALL, up="z")
RAMP_TOP = 0.5                # ramp values 0..0.5: 0.8 × 0.5 + lighting stays under 1
TEETH = 8                     # the ramp repeats 8 times across the tile: 8 × finer than 8 bits
STEP = 4                      # pixels between the two samples of a difference


@lru_cache(maxsize=1)
def rock_vertices() -> np.ndarray:
    """The Q12 rock (composite with noise, 64³ cells), as q12_naive and q12_triplanar draw it:
    by the lab's passes, whose triangle order those figures' pixels depend on."""
    return shading.surface(composite_body("noise"), bounds=terms.SHAPE_BOUNDS, cells=64,
                           options=SurfaceOptions(occlusion_rays=16, method="transform_feedback"))


def ramp_texture(size: int = DEFAULT_SIZE) -> np.ndarray:
    """Red = u, green = v, each a sawtooth of :data:`TEETH` teeth across the tile (0 to
    :data:`RAMP_TOP`), blue 0."""
    ramp = (np.arange(size) * TEETH % size) / size * RAMP_TOP
    image = np.zeros((size, size, 3))
    image[..., 0] = ramp[None, :]
    image[..., 1] = ramp[:, None]
    return np.round(image * 255).astype(np.uint8)


def texture_coordinates(texturing: str, camera: OrbitCamera, *, size=SIZE, vertices=None):
    """The (u, v) coordinates the shader sampled at every pixel, in teeth of the ramp (one
    tooth = 1 / :data:`TEETH` of the tile, so known only up to a whole tooth), NaN where the
    lighting is near saturation.

    Returns
    -------
    ndarray (h, w, 2) float
    """
    vertices = rock_vertices() if vertices is None else vertices
    style = Style(texturing=texturing, occlusion=False, texture_scale=TEXTURE_SCALE)
    black, ramp = (render(vertices, size=size, camera=camera, style=replace(style, texture=t))
                   [..., :3].astype(float)
                   for t in (np.zeros((DEFAULT_SIZE, DEFAULT_SIZE, 3), np.uint8), ramp_texture()))
    sampled = (ramp - black) / 255.0 / 0.8 / RAMP_TOP  # position in the tooth, 0..1
    uv = sampled[..., :2].copy()
    uv[black.max(axis=-1) > 255 * (1 - 0.8 * RAMP_TOP) - 2] = np.nan  # would saturate
    return uv


def texels_per_pixel(uv: np.ndarray, mask=None, texels: int = DEFAULT_SIZE) -> tuple[float, float]:
    """Median texels per pixel along the screen's x and y axes.

    The change of (u, v) (in teeth) over :data:`STEP` pixels, times the texels of a tooth;
    differences across a tooth's seam (a jump) or with an unknown end are left out.
    """
    out = []
    for axis in (1, 0):
        a = uv
        b = np.roll(uv, -STEP, axis=axis)
        d = (b - a)
        ok = np.isfinite(d).all(axis=-1) & (np.abs(d) < 0.2).all(axis=-1)
        if axis == 1:
            ok[:, -STEP:] = False
        else:
            ok[-STEP:, :] = False
        if mask is not None:
            ok &= mask
        rate = np.linalg.norm(d[ok], axis=-1) / STEP * texels / TEETH
        out.append(float(np.median(rate)) if rate.size else math.nan)
    return out[0], out[1]


def wall_mask(camera: OrbitCamera, *, size=SIZE, vertices=None, steep: float = 0.15) -> np.ndarray:
    """Pixels of steep surface: the triplanar weights picture's blue (xy projection) below
    ``steep``, and not background."""
    vertices = rock_vertices() if vertices is None else vertices
    weights = render(vertices, size=size, camera=camera,
                     style=Style(texturing="weights"))[..., :3].astype(float) / 255
    covered = np.abs(weights.sum(axis=-1) - 1.0) < 0.05  # the weights sum to 1 on the surface
    return covered & (weights[..., 2] < steep)


def stretching() -> dict:
    """Texels per pixel (screen x, screen y) on the close-up's steep wall, naive and triplanar.

    Returns
    -------
    dict
        ``{"naive": (x, y), "triplanar": (x, y), "wall_pixels": n}``
    """
    mask = wall_mask(CLOSE_CAMERA)
    out = {t: texels_per_pixel(texture_coordinates(t, CLOSE_CAMERA), mask)
           for t in ("naive", "triplanar")}
    out["wall_pixels"] = int(mask.sum())
    return out


def stretching_figure(texture: np.ndarray | None = None) -> np.ndarray:
    """The rock with the grid texture, naive and triplanar, whole and in close-up on a steep
    wall, with the measured texels per pixel.

    Returns
    -------
    ndarray (h, w, 3) uint8
    """
    texture = grid_texture() if texture is None else texture
    v = rock_vertices()
    numbers = stretching()
    fig = new_figure(figsize=(13.5, 9.0), dpi=80)
    grid = fig.add_gridspec(2, 3, width_ratios=(1, 1, 0.62))
    for row, (camera, where) in enumerate(((FULL_CAMERA, "the whole rock"),
                                            (CLOSE_CAMERA, "close-up of a steep wall"))):
        for col, texturing in enumerate(("naive", "triplanar")):
            ax = fig.add_subplot(grid[row, col])
            ax.imshow(render(v, size=SIZE, camera=camera,
                             style=Style(texturing=texturing, texture=texture,
                                         texture_scale=TEXTURE_SCALE)))
            title = f"{texturing}: {where}"
            if row == 1:
                x, y = numbers[texturing]
                title += f"\ntexels per pixel: {x:.2f} along x, {y:.2f} along y"
            ax.set_title(title, fontsize=10)
            ax.set_xlabel("screen x (pixels)")
            ax.set_ylabel("screen y (pixels)")
    ax = fig.add_subplot(grid[0, 2])
    ax.imshow(texture)
    ax.set_title("the grid texture (one tile)", fontsize=10)
    ax.set_xlabel("u (texels)")
    ax.set_ylabel("v (texels, row 0 at the top)")
    ax = fig.add_subplot(grid[1, 2])
    labels = ["naive x", "naive y", "triplanar x", "triplanar y"]
    values = [*numbers["naive"], *numbers["triplanar"]]
    ax.bar(labels, values, color=["tab:red", "salmon", "tab:green", "lightgreen"])
    ax.set_ylabel("texels per pixel (median on the wall)")
    ax.set_title(f"stretching on {numbers['wall_pixels']} wall pixels", fontsize=10)
    ax.tick_params(axis="x", labelrotation=30, labelsize=8)
    return figure_pixels(fig)


def stretching_panel():
    """The notebook's form: texturing, texture (grid or rock) and close-up or whole rock."""
    import ipywidgets as w

    from tplib.display.image_view import interact

    textures = {"grid": grid_texture(), "rock": rock_texture()}

    def draw(texturing, texture, view):
        return render(rock_vertices(), size=SIZE,
                      camera=CLOSE_CAMERA if view == "close-up" else FULL_CAMERA,
                      style=Style(texturing=texturing, texture=textures[texture],
                                  texture_scale=TEXTURE_SCALE))

    controls = {"texturing": w.ToggleButtons(options=["naive", "triplanar"],
                                             description="texturing"),
                "texture": w.ToggleButtons(options=["grid", "rock"], description="texture"),
                "view": w.ToggleButtons(options=["close-up", "whole rock"], description="view")}
    box, _ = interact(draw, controls)
    return box


@figure("q12_naive_vs_triplanar", "Q12: a grid texture shows the stretching: naive vs triplanar "
        "on the rock and on a steep wall, texels per pixel along the screen's axes "
        "(13_texturing_further)", needs=("q05", "q06", "q12"))
def _q12_naive_vs_triplanar():
    return stretching_figure()
