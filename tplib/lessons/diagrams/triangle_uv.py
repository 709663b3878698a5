"""Q2's triangle in object space and in UV space: E1, E2 beside ΔU1, ΔV1, ΔU2, ΔV2, and the
T and B the lab's formula gives (:func:`tplib.parallax.tangent_frame`).

:func:`triangle_frame` is the numbers, :func:`triangle_uv_figure` the two panels,
:func:`triangle_uv_panel` the notebook's sliders moving one vertex's UV.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tplib.i18n import _
from tplib.lessons.figure_book import figure, figure_pixels, new_figure
from tplib.parallax.quad import tangent_frame, triangles
from tplib.validate import finite


@dataclass(frozen=True)
class TriangleFrame:
    """One triangle: corners P1..P3, their UVs, the edges and UV deltas, and T, B, N."""

    positions: np.ndarray
    uvs: np.ndarray
    e1: np.ndarray
    e2: np.ndarray
    du1: float
    dv1: float
    du2: float
    dv2: float
    tangent: np.ndarray
    bitangent: np.ndarray
    normal: np.ndarray


def triangle_frame(uv=None, *, vertex: int = 2, triangle: int = 0) -> TriangleFrame:
    """The lab's quad's triangle with vertex ``vertex`` (0, 1, 2 for P1..P3) moved to ``uv``.

    Parameters
    ----------
    uv : (u, v), optional
        The moved vertex's texture coordinates (default: the quad's own).
    vertex : {0, 1, 2}
    triangle : {0, 1}
        Which of the quad's two triangles.

    Raises
    ------
    ValueError
        A degenerate UV triangle (from :func:`tplib.parallax.tangent_frame`), a vertex or
        triangle out of range, a uv that is not two finite numbers.
    """
    if vertex not in (0, 1, 2):
        raise ValueError(f"vertex must be 0, 1 or 2 (P1, P2, P3), got {vertex!r}")
    if triangle not in (0, 1):
        raise ValueError(f"triangle must be 0 or 1, got {triangle!r}")
    positions, uvs = triangles()
    p, t = positions[triangle].copy(), uvs[triangle].copy()
    if uv is not None:
        t[vertex] = [finite("u", uv[0]), finite("v", uv[1])]
    frame = tangent_frame(p, t)
    (du1, dv1), (du2, dv2) = t[1] - t[0], t[2] - t[0]
    return TriangleFrame(p, t, p[1] - p[0], p[2] - p[0], du1, dv1, du2, dv2, *frame)


def _arrow(ax, start, vec, colour, label):
    ax.annotate("", xy=start + vec, xytext=start,
                arrowprops=dict(arrowstyle="-|>", color=colour, lw=2.2, mutation_scale=16))
    ax.plot([], [], color=colour, lw=2.2, label=label)


def triangle_uv_figure(f: TriangleFrame) -> np.ndarray:
    """Two panels: the triangle in object space (x, y; z = 0) with E1, E2, T, B; the same
    triangle in UV space with ΔU1, ΔV1, ΔU2, ΔV2.

    Returns
    -------
    ndarray (h, w, 3) uint8
    """
    fig = new_figure(figsize=(11, 6.4), dpi=80)
    ax, bx = fig.subplots(1, 2)
    p, t = f.positions[:, :2], f.uvs
    for a, pts, names in ((ax, p, ("P1", "P2", "P3")), (bx, t, ("UV1", "UV2", "UV3"))):
        a.fill(*pts.T, color="0.9", ec="0.4")
        for q, n in zip(pts, names):
            a.annotate(n, q, textcoords="offset points", xytext=(6, 6), fontsize=10)
        a.grid(alpha=0.3)
    _arrow(ax, p[0], f.e1[:2], "tab:blue", "E1 = P2 - P1")
    _arrow(ax, p[0], f.e2[:2], "tab:cyan", "E2 = P3 - P1")
    centre = p.mean(axis=0)
    for vec, colour, name in ((f.tangent, "tab:red", "T"), (f.bitangent, "tab:green", "B")):
        _arrow(ax, centre, vec[:2], colour, f"{name} = ({vec[0]:+.2f}, {vec[1]:+.2f}, {vec[2]:+.2f})")
    ax.set_xlabel(_("x (object space)"))
    ax.set_ylabel(_("y (object space; z = 0, N = +z)"))
    ax.set_title(_("object space: E1, E2 and the T, B they give"), fontsize=10)
    ends = np.vstack([p, centre + f.tangent[:2], centre + f.bitangent[:2]])
    ax.set_xlim(ends[:, 0].min() - 0.3, ends[:, 0].max() + 0.3)
    ax.set_ylim(ends[:, 1].min() - 0.3, ends[:, 1].max() + 0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, fontsize=8)
    det = f.du1 * f.dv2 - f.du2 * f.dv1
    t0 = t[0]
    steps = (((f.du1, 0), (0, 0), "tab:orange", "-", f"ΔU1 = {f.du1:+.2f}"),
             ((f.du1, f.dv1), (f.du1, 0), "tab:purple", "-", f"ΔV1 = {f.dv1:+.2f}"),
             ((f.du2, 0), (0, 0), "tab:brown", "--", f"ΔU2 = {f.du2:+.2f}"),
             ((f.du2, f.dv2), (f.du2, 0), "tab:pink", "--", f"ΔV2 = {f.dv2:+.2f}"))
    for tip, tail, colour, style, label in steps:
        bx.annotate("", xy=t0 + tip, xytext=t0 + tail,
                    arrowprops=dict(arrowstyle="-|>", color=colour, lw=2, ls=style))
        bx.plot([], [], color=colour, lw=2, ls=style, label=label)
    bx.set_xlabel("u")
    bx.set_ylabel("v")
    bx.set_title(_("UV space: ΔU1·ΔV2 − ΔU2·ΔV1 = {det:+.3f}").format(det=det), fontsize=10)
    bx.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, fontsize=8)
    lo, hi = np.minimum(t.min(axis=0), 0) - 0.15, np.maximum(t.max(axis=0), 1) + 0.15
    bx.set_xlim(lo[0], hi[0])
    bx.set_ylim(lo[1], hi[1])
    fig.suptitle("[T; B] = 1/(ΔU1ΔV2 − ΔU2ΔV1) · [[ΔV2, −ΔV1], [−ΔU2, ΔU1]] · [E1; E2]",
                 fontsize=11)
    return figure_pixels(fig)


def triangle_uv_panel(*, vertex: int = 2):
    """The notebook's form: u and v sliders for one vertex's texture coordinates."""
    import ipywidgets as w

    from tplib.display.image_view import interact

    start = triangles()[1][0][vertex]
    controls = {"u": w.FloatSlider(value=start[0], min=-0.5, max=1.5, step=0.05, description="u"),
                "v": w.FloatSlider(value=start[1], min=-0.5, max=1.5, step=0.05, description="v")}
    box, _view = interact(lambda u, v: triangle_uv_figure(triangle_frame((u, v), vertex=vertex)),
                      controls)
    return box


@figure("q02_triangle_object_and_uv", "Q2: the triangle in object space (E1, E2, T, B) and in UV "
        "space (ΔU1, ΔV1, ΔU2, ΔV2), P3's UV moved to (0.8, 0.2) (01_normal_mapping)")
def _q02_triangle():
    return triangle_uv_figure(triangle_frame((0.8, 0.2), vertex=2))
