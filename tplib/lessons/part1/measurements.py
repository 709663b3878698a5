"""The measurements notebook 01 prints under its pictures (Q1-Q3), one named function each, so
that a cell reads in one line what it measures.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from tplib.student import answers
from tplib.camera import rotation_z
from tplib.i18n import _
from tplib.parallax.quad import tangent_frame, triangles
from tplib.parallax.renderer import (SHOW, QuadView, default_surface, read_varying, render,
                                     shader_frame, shifted_text_coords, texels_shown)
from tplib.parallax.textures import decode_normals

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
    kw = dict(view=QuadView(light=light), size=size)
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
        picture = render("normal", view=QuadView(light=(x, 0.0, 0.6)), size=size)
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
        kw = dict(view=QuadView(rotation=rotation, camera_pitch=30.0), size=160)
        tc = read_varying("text_coords", **kw)
        r, c = np.unravel_index(np.nanargmin(np.hypot(tc[..., 0] - u, tc[..., 1] - v)),
                                tc.shape[:2])
        for name in SHOW:
            out[name].append(read_varying(name, **kw)[r, c])
    return out


# --- the report corrected (the measurements of the notebooks' «Le rapport dit» boxes) -------

def shading_not_shadow(light=(1.5, 0.3, 0.6), size: int = 160) -> dict:
    """Q1's correction: the report's «ombre» is the bevels' own shading (*ombre propre*); no
    shadow is cast (*ombre portée*).

    The quad is drawn with the normal map and without it (``"flat"``) under the same light.
    On the pixels that read flat texels of the normal map (tile faces and grout bottoms, at
    least 6 texels from a bevel), a cast shadow would darken those lying behind a bevel; the
    two pictures are the same there, and differ on the bevels only.  The bevels turned away
    from the light (their normal's x of the other sign than the light's) are darker than the
    flat texels: that is the *ombre propre*.

    Returns
    -------
    dict
        ``flat_pixels`` and ``bevel_pixels`` (counts), ``flat_difference`` (the largest
        colour difference on flat pixels, 0..1), ``bevel_difference`` (the mean on bevel
        pixels) and ``away_darkening`` (mean brightness of the flat pixels minus that of the
        bevels turned away from the light, 0..1).
    """
    lit = QuadView(light=light)
    normal = render("normal", view=lit, size=size)[..., :3].astype(np.float64) / 255
    flat = render("flat", view=lit, size=size)[..., :3].astype(np.float64) / 255
    uv = shifted_text_coords("normal", view=lit, size=size)
    texels = default_surface().normal
    is_flat = np.all(texels == (128, 128, 255), axis=-1)
    r = 6
    padded = np.pad(is_flat, r, mode="edge")
    window = np.lib.stride_tricks.sliding_window_view(padded, (2 * r + 1, 2 * r + 1))
    far_from_bevels = window.all(axis=(-1, -2))
    h, w = is_flat.shape
    drawn = np.isfinite(uv[..., 0])
    col = np.clip(np.where(drawn, uv[..., 0] * w, 0).astype(int), 0, w - 1)
    row = np.clip(np.where(drawn, (1 - uv[..., 1]) * h, 0).astype(int), 0, h - 1)  # rows top down
    on_flat = drawn & far_from_bevels[row, col]
    on_bevel = drawn & ~is_flat[row, col]
    difference = np.abs(normal - flat).max(axis=-1)
    nx = decode_normals(texels)[..., 0][row, col]
    away = on_bevel & (np.sign(nx) == -np.sign(light[0])) & (np.abs(nx) > 0.5)
    brightness = normal.mean(axis=-1)
    return {"flat_pixels": int(on_flat.sum()), "bevel_pixels": int(on_bevel.sum()),
            "flat_difference": float(difference[on_flat].max()),
            "bevel_difference": float(difference[on_bevel].mean()),
            "away_darkening": float(brightness[on_flat].mean() - brightness[away].mean())}


def varying_space_errors(rotation: float = 50.0, size: int = 48) -> dict:
    """Q3's correction, measured (shown by :func:`space_correction` once Q3 passed): each
    varying read back from the GPU against what a matrix makes of the quad's position.

    The quad is turned by ``rotation`` degrees (the model matrix); at every pixel the object
    position p is ``(2u − 1, 2v − 1, 0)`` from its texture coordinates.

    Returns
    -------
    dict
        Largest differences, at all pixels: ``frag_pos_vs_model_p`` (vf_frag_pos against
        model · p), ``frag_pos_vs_p`` (against p), ``tangent_frag_pos_vs_tbn`` (vf_tangent_frag_pos
        against TBN · vf_frag_pos, TBN's rows the T, B, N the shader computed).
    """
    kw = dict(view=QuadView(rotation=rotation), size=size)
    uv = read_varying("text_coords", **kw)[..., :2]
    frag = read_varying("frag_pos", **kw)
    tangent_frag = read_varying("tangent_frag_pos", **kw)
    drawn = np.isfinite(frag[..., 0])
    p_object = np.concatenate([2 * uv - 1, np.zeros(uv.shape[:-1] + (1,))], axis=-1)[drawn]
    world = p_object @ rotation_z(rotation)[:3, :3].T
    frame = shader_frame(rotation)
    tbn = np.stack([frame["tangent"][0], frame["bitangent"][0], frame["normal"][0]])
    return {"frag_pos_vs_model_p": float(np.abs(frag[drawn] - world).max()),
            "frag_pos_vs_p": float(np.abs(frag[drawn] - p_object).max()),
            "tangent_frag_pos_vs_tbn": float(np.abs(tangent_frag[drawn]
                                                    - frag[drawn] @ tbn.T).max())}


def space_correction(rotation: float = 50.0) -> str:
    """Q3's « En réalité », measured (:func:`varying_space_errors`), once Q3's check passed.

    The correction names each varying's space and matrix: printed before the PASS it would be
    Q3's answer, on the page right under the exercise.  Before, a line saying so.
    """
    if not answers.has_passed("q03"):
        return _("pass Q3's check first: this correction, measured, is its answer.")
    m = varying_space_errors(rotation)
    return _(
        "vf_text_coords: texture (UV) space; no matrix touches it.\n"
        "vf_frag_pos: world space, by the model matrix. Measured on the quad turned by "
        "{rotation:g}°, at every pixel: vf_frag_pos − model·p = {world:.1e}, vf_frag_pos − p "
        "(the object position) = {object:.2f}.\n"
        "vf_tangent_*: tangent space (T, B, N), by TBN, where the normal map's normals are: "
        "vf_tangent_frag_pos − TBN·vf_frag_pos = {tbn:.1e}.\n"
        "On this flat quad T, B, N are the object's axes, hence the report's confusion; on a "
        "curved mesh they part.").format(rotation=rotation, world=m["frag_pos_vs_model_p"],
                                         object=m["frag_pos_vs_p"],
                                         tbn=m["tangent_frag_pos_vs_tbn"])


def quad_texture_units() -> dict:
    """The texture unit each sampler of ``quad.frag`` holds in the live program, after a draw
    (Q2's texture units): ``{sampler: unit}``, read from the GL program, not from tplib's own
    table."""
    from tplib import gl
    from tplib.parallax.renderer import FRAGMENT

    render("normal", size=8)  # compiles the program and sets its samplers

    def read(ctx):
        for stages, prog in reversed(gl.live_programs(ctx)):  # the one the draw just used
            if stages.get("fragment") == FRAGMENT:
                return {name: int(prog[name].value) for name in prog
                        if name.endswith("_tex") and hasattr(prog[name], "value")}
        raise RuntimeError("quad.frag's program is not compiled")

    return gl.call(read)


def quad_texture_units_text() -> str:
    """:func:`quad_texture_units` with the texture the host bound on each unit."""
    bound = {"colour_tex": _("the colour map"), "normal_tex": _("the normal map"),
             "height_tex": _("the height map")}
    lines = [_("sampler       holds unit   where the host bound")]
    for name, unit in sorted(quad_texture_units().items(), key=lambda item: item[1]):
        lines.append(f"{name:13s} {unit:10d}   {bound.get(name, '?')}")
    return "\n".join(lines)
