"""A parallax cross-section (Q4): the depth profile under one pixel's view ray, and where plain
parallax, offset limiting, steep parallax (its layers drawn) and parallax occlusion mapping land,
against the true intersection of the ray with the relief.

Everything comes from the shader for that pixel: ``text_coords`` and ``tangent_view_dir``
(:func:`tplib.parallax.read_varying`) place the ray, :func:`tplib.parallax.shifted_text_coords`
gives where each mode reads.  The profile and the true intersection are the height texture
sampled as the GPU samples it (bilinear, repeating).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tplib.lessons.figure_book import figure, figure_pixels, new_figure
from tplib.parallax.renderer import (QuadView, default_surface, read_varying, render,
                                     shifted_text_coords)
from tplib.validate import picture_size

LANDING_MODES = ("parallax", "offset_limited", "steep", "pom")
SIZE = 96
PIXEL = (60, 48)  # its ray enters over grout and meets the next tile's wall
COLOURS = {"parallax": "tab:red", "offset_limited": "tab:orange", "steep": "tab:purple",
           "pom": "tab:green"}


def sample_depth(depth: np.ndarray, uv) -> np.ndarray:
    """The height texture at ``uv`` as GL's LINEAR filter with REPEAT reads it, 0..1.

    Parameters
    ----------
    depth : ndarray (H, W) uint8
        A surface's depth map, row 0 at the top (v = 1).
    uv : array_like (..., 2)
    """
    g = depth[::-1].astype(np.float64) / 255.0  # GL row 0 is v = 0
    h, w = g.shape
    uv = np.asarray(uv, np.float64)
    x, y = uv[..., 0] * w - 0.5, uv[..., 1] * h - 0.5
    x0, y0 = np.floor(x), np.floor(y)
    fx, fy = x - x0, y - y0
    x0, y0 = x0.astype(int), y0.astype(int)
    xs, ys = (x0 % w, (x0 + 1) % w), (y0 % h, (y0 + 1) % h)
    return ((1 - fy) * ((1 - fx) * g[ys[0], xs[0]] + fx * g[ys[0], xs[1]])
            + fy * ((1 - fx) * g[ys[1], xs[0]] + fx * g[ys[1], xs[1]]))


@dataclass(frozen=True)
class CrossSection:
    """One pixel's ray through the relief.

    Attributes
    ----------
    pixel : (x, y)
        Column and row in the picture (row 0 at the top).
    uv : ndarray (2,)
        ``text_coords`` at the pixel, where the ray enters the quad (depth 0).
    view : ndarray (3,)
        ``tangent_view_dir`` at the pixel (unit, towards the eye).
    landings : dict
        ``{mode: uv}``: ``shifted_text_coords`` of each mode at the pixel (NaN: discarded).
    true_depth : float
        Depth (0..1) where the ray first meets the relief; ``true_uv`` there.
    layers : float
        The number of layers steep and POM used at this view angle.
    """

    pixel: tuple
    uv: np.ndarray
    view: np.ndarray
    landings: dict
    true_depth: float
    true_uv: np.ndarray
    layers: float
    height_scale: float
    depth_map: np.ndarray

    def ray_uv(self, depth) -> np.ndarray:
        """Where the ray is at ``depth`` (0 at the quad, 1 at the deepest): uv − depth · s,
        s = view.xy / view.z · height_scale."""
        step = self.view[:2] / self.view[2] * self.height_scale
        return self.uv - np.asarray(depth, float)[..., None] * step

    def along(self, uv) -> np.ndarray:
        """The distance from the entry point along the ray's direction in UV space."""
        d = -self.view[:2] / np.linalg.norm(self.view[:2])
        return (np.asarray(uv, float) - self.uv) @ d


def cross_section(*, height_scale: float = 0.1, camera_pitch: float = 55.0, layers: int = 16,
                  camera_yaw: float = 0.0, pixel=None, size: int = SIZE,
                  surface=None) -> CrossSection:
    """Read one pixel's ray and each mode's landing point from the shader.

    Parameters
    ----------
    height_scale, camera_pitch, layers, camera_yaw, size, surface
        As in :func:`tplib.parallax.render`.
    pixel : (x, y), optional
        Default :data:`PIXEL` (for the default size).

    Raises
    ------
    ValueError
        A pixel the quad does not cover, a camera looking straight down (no side view), and as
        in :func:`tplib.parallax.render`.
    """
    surface = surface or default_surface()
    view_args = dict(view=QuadView(camera_pitch=camera_pitch, camera_yaw=camera_yaw),
                     height_scale=height_scale, layers=layers, size=size, surface=surface)
    x, y = PIXEL if pixel is None else (int(pixel[0]), int(pixel[1]))
    width, height = picture_size(size)
    if not (0 <= x < width and 0 <= y < height):
        raise ValueError(f"pixel must be inside the {width}×{height} picture, got {pixel!r}")
    camera = {k: view_args[k] for k in ("view", "size", "surface")}
    uv = read_varying("text_coords", **camera)[y, x, :2].astype(np.float64)
    view = read_varying("tangent_view_dir", **camera)[y, x].astype(np.float64)
    if np.isnan(uv).any():
        raise ValueError(f"pixel {(x, y)} is not on the quad: choose one the quad covers")
    if np.linalg.norm(view[:2]) < 1e-4:
        raise ValueError("the camera looks straight down the quad's normal: tilt it "
                         "(camera_pitch or camera_yaw) to see a cross-section")
    landings = {m: shifted_text_coords(m, **view_args)[y, x].astype(np.float64)
                for m in LANDING_MODES}
    section = CrossSection((x, y), uv, view, landings, np.nan, uv, 0.0, float(height_scale),
                           surface.depth)
    s = np.linspace(0.0, 1.0, 4001)
    below = s >= sample_depth(surface.depth, section.ray_uv(s))
    hit = float(s[np.argmax(below)]) if below.any() else np.nan
    if below.any() and hit > 0:  # refine between the last point above and the first below
        lo, hi = hit - s[1], hit
        for _ in range(30):
            mid = (lo + hi) / 2
            lo, hi = (lo, mid) if mid >= sample_depth(surface.depth, section.ray_uv(mid)) \
                else (mid, hi)
        hit = hi
    most = int(layers)
    n_layers = most + (max(most // 4, 1) - most) * abs(view[2])
    return CrossSection((x, y), uv, view, landings, hit, section.ray_uv(hit), n_layers,
                        float(height_scale), surface.depth)


def cross_section_figure(c: CrossSection, picture: np.ndarray | None = None) -> np.ndarray:
    """The side view: relief (grey), the ray, the steep layers, each mode's landing point.

    With ``picture`` (the POM render), it is drawn on the left with the pixel marked.

    Returns
    -------
    ndarray (h, w, 3) uint8
    """
    fig = new_figure(figsize=(13 if picture is not None else 9, 5), dpi=80)
    if picture is not None:
        grid = fig.add_gridspec(1, 2, width_ratios=(1, 2.2))
        px = fig.add_subplot(grid[0])
        px.imshow(picture)
        px.plot(*c.pixel, marker="+", ms=18, mew=2, color="yellow")
        px.set_title("parallax occlusion mapping:\nthe pixel (+) of the cross-section", fontsize=10)
        px.set_xlabel("pixel x")
        px.set_ylabel("pixel y")
        ax = fig.add_subplot(grid[1])
    else:
        ax = fig.subplots()
    reach = float(c.along(c.ray_uv(1.0)))
    lam = np.linspace(-0.1 * reach, 1.15 * reach, 800)
    direction = -c.view[:2] / np.linalg.norm(c.view[:2])
    profile = sample_depth(c.depth_map, c.uv + lam[:, None] * direction)
    ax.fill_between(lam, profile, 1.05, color="0.75", label="relief (height map: depth)")
    ax.plot(lam, profile, color="0.3", lw=1)
    hit = c.true_depth if np.isfinite(c.true_depth) else 1.0
    ax.plot([0, reach * hit], [0, hit], color="k", lw=1.8, label="view ray of the pixel")
    ax.plot([reach * hit, reach], [hit, 1], color="k", lw=1, ls="--",
            label="the ray's line beyond the hit (what plain parallax assumes)")
    for i in range(1, int(np.ceil(c.layers)) + 1):
        d = i / c.layers
        if d <= 1:
            ax.axhline(d, color="tab:purple", lw=0.6, alpha=0.7)
    ax.plot([], [], color="tab:purple", lw=0.6, label=f"steep's layers ({c.layers:.1f})")
    if np.isfinite(c.true_depth):
        ax.plot(c.along(c.true_uv), c.true_depth, "k*", ms=16, label="true intersection")
    for m, uv in c.landings.items():
        if np.isnan(uv).any():
            continue
        at = float(c.along(uv))
        err = np.linalg.norm(uv - c.true_uv) * c.depth_map.shape[1]
        ax.plot(at, sample_depth(c.depth_map, uv), "o", ms=9, mfc="none", mew=2.2,
                color=COLOURS[m], label=f"{m}: reads here ({err:.1f} texels off)")
        ax.axvline(at, color=COLOURS[m], lw=0.8, ls=":")
    ax.set_xlim(lam[0], lam[-1])
    ax.set_ylim(1.05, -0.05)
    ax.set_xlabel("distance along the ray's direction in texture space (uv units)")
    ax.set_ylabel("depth (0 = the quad's plane, 1 = deepest)")
    ax.set_title(f"cross-section under pixel {c.pixel}: height_scale {c.height_scale:g}, "
                 f"view z {c.view[2]:.2f}", fontsize=10)
    ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=8)
    return figure_pixels(fig)


def cross_section_picture(*, height_scale=0.1, camera_pitch=55.0, layers=16, camera_yaw=0.0,
                          pixel=None, size=SIZE, surface=None) -> np.ndarray:
    """The POM render and its cross-section for one setting of the controls."""
    c = cross_section(height_scale=height_scale, camera_pitch=camera_pitch, layers=layers,
                      camera_yaw=camera_yaw, pixel=pixel, size=size, surface=surface)
    picture = render("pom", view=QuadView(camera_pitch=camera_pitch, camera_yaw=camera_yaw),
                     height_scale=height_scale, layers=layers, size=size, surface=surface)
    return cross_section_figure(c, picture)


def cross_section_panel(controls: dict | None = None):
    """The notebook's form: the section follows height_scale, camera pitch (and yaw) and layers
    sliders; two more sliders choose the pixel.

    Parameters
    ----------
    controls : dict, optional
        The notebook's own parallax sliders ``{"height_scale": ..., "camera_pitch": ...,
        "layers": ..., "camera_yaw": ...}`` (``camera_yaw`` optional; other entries, such as
        ``mode``, are ignored): the section then follows those same widgets, shown where the
        notebook shows them, once they rest (the notebook's picture follows the hand), and
        this panel shows the pixel sliders only.  Default: the
        panel makes and shows its own height_scale, camera pitch and layers sliders.
    """
    import ipywidgets as w

    from tplib.display.image_view import interact

    pixel = {"x": w.IntSlider(value=PIXEL[0], min=0, max=SIZE - 1, description="pixel x"),
             "y": w.IntSlider(value=PIXEL[1], min=0, max=SIZE - 1, description="pixel y")}
    if controls is None:
        shared = {
            "height_scale": w.FloatSlider(value=0.1, min=0.0, max=0.3, step=0.01,
                                          description="height_scale"),
            "camera_pitch": w.FloatSlider(value=55.0, min=5.0, max=80.0, step=1.0,
                                          description="camera pitch"),
            "layers": w.IntSlider(value=16, min=4, max=64, description="layers"),
        }
    else:
        missing = {"height_scale", "camera_pitch", "layers"} - set(controls)
        if missing:
            raise ValueError(f"controls must hold the sliders {sorted(missing)} too")
        shared = {k: controls[k] for k in ("height_scale", "camera_pitch", "layers",
                                           "camera_yaw") if k in controls}
    # the notebook's sliders move its WebGL2 preview: this panel follows them once they rest
    box, view = interact(lambda x, y, **kw: cross_section_picture(pixel=(x, y), **kw),
                         {**shared, **pixel}, at_rest=() if controls is None else shared)
    if controls is None:
        return box
    return w.VBox([w.HBox(list(pixel.values())), view.widget])


@figure("q04_cross_section", "Q4: one pixel's view ray through the relief, where parallax, offset "
        "limiting, steep (its layers) and POM land against the true intersection "
        "(02_parallax_mapping)")
def _q04_cross_section():
    return cross_section_picture()
