"""The measurements notebook 01 prints under its pictures (Q1-Q3), one named function each, so
that a cell reads in one line what it measures.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..camera import rotation_z
from .quad import tangent_frame, triangles
from .renderer import SHOW, default_surface, read_varying, render, shader_frame, texels_shown
from .textures import decode_normals

FLAT_TEXEL = (128, 128, 255)  # the normal map's byte for n = (0, 0, 1)


class NormalMapEffect(NamedTuple):
    """Which pixels the normal map changes, at one picture size (shares 0..1)."""

    size: int
    texels_per_pixel: float   # texels of the map across one pixel, on average
    showing_bevel: float      # pixels whose centre shows a bevel texel
    changed: float            # pixels the normal map changes (against mode "flat")
    changed_showing_bevel: float  # of the changed pixels, those showing a bevel
    bevels_changed: float     # of the pixels showing a bevel, those changed


def normal_map_effect(size: int = 256, light=(0.3, 0.8, 0.5)) -> NormalMapEffect:
    """Compare the quad lit with the normal map and without it (``"flat"``), pixel by pixel.

    Each pixel's texel comes from the ``text_coords`` varying (:func:`texels_shown`); a bevel
    texel is one whose normal is not (0, 0, 1).

    Parameters
    ----------
    size : int
        Width and height of the pictures.
    light : 3 floats
        The light's position, as in :func:`tplib.parallax.render`.
    """
    surface = default_surface()
    kw = dict(size=size, light=light)
    changed = (render("flat", **kw) != render("normal", **kw)).any(axis=-1)
    rows, cols = texels_shown(**kw)
    covered = rows >= 0
    bevel = (surface.normal != FLAT_TEXEL).any(axis=-1)[rows[covered], cols[covered]]
    changed = changed[covered]
    return NormalMapEffect(int(size), float(surface.size[0] / np.sqrt(covered.sum())),
                           float(bevel.mean()), float(changed.mean()),
                           float(bevel[changed].mean()), float(changed[bevel].mean()))


def normal_map_effect_table(sizes=(256, 512, 1024), light=(0.3, 0.8, 0.5)) -> str:
    """:func:`normal_map_effect` at several picture sizes, as a table to print."""
    lines = ["picture   texels of the map   pixels showing   pixels changed   changed pixels   "
             "bevel pixels",
             "size      across one pixel    a bevel          by the map       showing a bevel  "
             "changed"]
    for size in sizes:
        e = normal_map_effect(size, light)
        lines.append(f"{e.size:4d}²    {e.texels_per_pixel:10.2f}          {e.showing_bevel:5.0%}"
                     f"            {e.changed:5.0%}            {e.changed_showing_bevel:5.0%}"
                     f"            {e.bevels_changed:5.0%}")
    return "\n".join(lines)


def brightness_by_facing(light_x=(-1.5, 0.0, 1.5), size: int = 320) -> dict:
    """Mean brightness (0..255) of the pixels showing right-facing bevels (normal x > 0.5),
    left-facing ones (x < −0.5) and flat texels, for the light at each ``light_x`` (y 0,
    z 0.6), head-on view.

    Returns
    -------
    dict
        ``{light x: {"right-facing": ..., "left-facing": ..., "flat": ...}}``.
    """
    rows, cols = texels_shown(size=size)
    covered = rows >= 0
    nx = decode_normals(default_surface().normal)[..., 0][rows[covered], cols[covered]]
    groups = {"right-facing": nx > 0.5, "left-facing": nx < -0.5, "flat": np.abs(nx) < 0.01}
    out = {}
    for x in light_x:
        picture = render("normal", light=(x, 0.0, 0.6), size=size)
        brightness = picture[..., :3].mean(axis=-1)[covered]
        out[float(x)] = {name: float(brightness[where].mean()) for name, where in groups.items()}
    return out


def shader_frame_difference(rotation: float = 0.0) -> float:
    """Largest difference, over the 6 vertices and T, B, N, between the frame the vertex
    shader computed (:func:`shader_frame`, transform feedback) and Q2's formula in numpy,
    normalised and turned by the model matrix."""
    positions, uvs = triangles()
    frame = tangent_frame(positions, uvs)
    got = shader_frame(rotation)
    turn = rotation_z(rotation)[:3, :3]
    worst = 0.0
    for name, value in zip(("tangent", "bitangent", "normal"), frame):
        unit = value / np.linalg.norm(value, axis=1, keepdims=True)
        numpy_side = np.repeat(unit, 3, axis=0) @ turn.T
        worst = max(worst, float(np.abs(got[name] - numpy_side).max()))
    return worst


def varyings_at_texel(rotations=(0.0, 45.0, 90.0), u: float = 0.75, v: float = 0.5) -> dict:
    """Every varying of :data:`SHOW` at the pixel showing the texel (u, v), for each rotation
    of the quad (the model matrix), camera pitch 30°.

    Returns
    -------
    dict
        ``{varying: [value at each rotation]}`` (3-vectors).
    """
    out = {name: [] for name in SHOW}
    for rotation in rotations:
        kw = dict(rotation=rotation, camera_pitch=30.0, size=160)
        tc = read_varying("text_coords", **kw)
        r, c = np.unravel_index(np.nanargmin(np.hypot(tc[..., 0] - u, tc[..., 1] - v)),
                                tc.shape[:2])
        for name in SHOW:
            out[name].append(read_varying(name, **kw)[r, c])
    return out
