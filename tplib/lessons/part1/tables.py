"""What notebooks 01 and 02 show in one line each: the tables under their pictures, the values
their predictions are compared with (each computed from the picture or the pass that drew it),
and the panels with sliders.
"""
from __future__ import annotations

import functools

import numpy as np

from tplib.lessons.figure_book import figure_pixels, new_figure
from tplib.i18n import _
from tplib.student.needs import needs
from tplib.lessons.part1.measurements import brightness_by_facing, normal_map_effect, shader_frame_difference, \
    shading_not_shadow, varyings_at_texel
from tplib.parallax.quad import tangent_frame, triangles
from tplib.parallax.renderer import (SHOW, QuadView, default_surface, render,
                                     shifted_text_coords, texels_shown)

#: the view of notebook 01's first pictures and of 02's comparison
VIEW_01 = dict(view=QuadView(camera_pitch=40.0, camera_yaw=15.0, camera_distance=3.3), size=320)
VIEW_02 = dict(view=QuadView(camera_pitch=50.0, camera_yaw=15.0, camera_distance=3.3), size=320)


# --- Q1 -------------------------------------------------------------------------------------

@needs("q01")  # before it, the normal map lights nothing
def where_the_relief_shows(size: int = 512) -> str:
    """``"bevels"``, ``"tile faces"`` or ``"everywhere"``: where the normal map changes the
    picture (against mode ``"flat"``), from the texel each pixel shows: the share of bevel
    pixels changed, and of flat-texel pixels changed (a few, by texture filtering)."""
    e = normal_map_effect(size)
    flat_changed = e.changed * (1 - e.changed_showing_bevel) / (1 - e.showing_bevel)
    if flat_changed > 0.5:
        return "everywhere"
    return "bevels" if e.bevels_changed > 0.5 else "tile faces"


def brightness_table(light_x=(-1.5, 0.0, 1.5)) -> str:
    """:func:`brightness_by_facing` as a table to print."""
    lines = [_("light x   right-facing bevels   left-facing bevels   flat texels   "
               "(mean brightness, 0..255)")]
    for x, mean in brightness_by_facing(light_x=light_x).items():
        lines.append(f"{x:7.1f}   {mean['right-facing']:19.0f}   {mean['left-facing']:18.0f}"
                     f"   {mean['flat']:11.0f}")
    return "\n".join(lines)


def cast_shadow_seen(light=(1.5, 0.3, 0.6)) -> str:
    """``"yes"`` when the normal map darkens flat texels (a cast shadow would), else ``"no"``
    (:func:`shading_not_shadow`)."""
    return "yes" if shading_not_shadow(light)["flat_difference"] > 1.5 / 255 else "no"


def shading_report(light=(1.5, 0.3, 0.6)) -> str:
    """Q1's box, measured: the *ombre propre* on the bevels turned away from the light, and no
    *ombre portée* on the flat texels behind them."""
    m = shading_not_shadow(light)
    return _("ombre propre: the bevels turned away from the light are {dark:.0f}/255 darker than "
             "the flat texels.\nombre portée: on {n} pixels of flat texels, the normal map "
             "changes the colour by at most {flat:.1f}/255.").format(
        dark=m["away_darkening"] * 255, n=m["flat_pixels"], flat=m["flat_difference"] * 255)


# --- Q2 -------------------------------------------------------------------------------------

def tangent_near_a_line(closeness=(0.5, 0.1, 0.01)) -> str:
    """``"grow"``, ``"shrink"`` or ``"stay"``: what |T| does as P3's UV comes to the line
    through the two other UVs of the first triangle (``closeness``: its distance, decreasing)."""
    positions, uvs = triangles()
    lengths = []
    for d in closeness:
        moved = uvs[0].copy()
        moved[2] = uvs[0][1] + (uvs[0][1] - uvs[0][0]) * 0.5 + (d, 0.0)  # beside the line u = 0
        lengths.append(float(np.linalg.norm(tangent_frame(positions[0], moved).tangent)))
    if lengths[-1] > 2 * lengths[0]:
        return "grow"
    return "shrink" if lengths[-1] < lengths[0] / 2 else "stay"


def shader_frame_report(rotations=(0.0, 30.0)) -> str:
    """Q2's frame as the vertex shader outputs it against the formula in numpy, one line per
    rotation of the quad (:func:`shader_frame_difference`)."""
    return "\n".join(_("rotation {r:4.0f}°: shader against numpy, largest difference "
                       "(6 vertices): {d:.1e}").format(r=r, d=shader_frame_difference(r))
                     for r in rotations)


def symmetry_report() -> str:
    """The report's remark, checked: triangle 2 is triangle 1 turned by 180° (P ↦ −P, uv ↦
    1 − uv), and its T and B equal triangle 1's; how many edge coordinates are zero."""
    positions, uvs = triangles()
    order = [2, 0, 1]  # under P -> -P: P1 -> P3, P0 -> P2, P2 -> P0
    same_corners = np.array_equal(positions[1], -positions[0][order])
    same_uvs = np.allclose(uvs[1], 1 - uvs[0][order])
    frame = tangent_frame(positions, uvs)
    same = (np.array_equal(frame.tangent[0], frame.tangent[1])
            and np.array_equal(frame.bitangent[0], frame.bitangent[1]))
    edges = np.concatenate([positions[:, 1] - positions[:, 0], positions[:, 2] - positions[:, 0]])
    return _("triangle 2 = −(triangle 1): {corners}; its uv = 1 − uv of triangle 1: {uvs}\n"
             "T and B of the two triangles identical: {same}\n"
             "zero coordinates among the 4 edge vectors: {zeros} of {size}").format(
        corners=same_corners, uvs=same_uvs, same=same, zeros=int((edges == 0).sum()),
        size=edges.size)


# --- Q3 -------------------------------------------------------------------------------------

def varying_lines() -> str:
    """The lines of ``quad.vert`` that declare and set Q3's varyings."""
    from tplib.gl.shaders import shader_lines

    name = "parallax/quad.vert"
    return "\n".join([shader_lines(name, "out vec2 vf_text_coords", "out vec3 vf_tangent_frag_pos"),
                      "   ...", shader_lines(name, "vf_frag_pos = vec3(model", "vf_text_coords ="),
                      shader_lines(name, "vf_tangent_light_pos = TBN", "vf_tangent_frag_pos = TBN")])


def varying_pictures(size: int = 160) -> list:
    """Every varying of :data:`SHOW` painted as false colour, camera pitch 30°."""
    return [render(view=QuadView(camera_pitch=30.0), show=name, size=size) for name in SHOW]


def flat_colour_count(size: int = 96) -> int:
    """How many of :func:`varying_pictures` are one flat colour over the quad (every drawn
    pixel within 2/255 of their mean)."""
    count = 0
    for picture in varying_pictures(size):
        drawn = picture[..., 3] > 0
        colours = picture[..., :3][drawn].astype(float)
        count += bool(np.abs(colours - colours.mean(axis=0)).max() <= 2.0)
    return count


#: the varyings the rotation slider shows
TURNED = ("text_coords", "frag_pos", "tangent_light_dir", "tangent_frag_pos")


#: the pixels of each of the rotation slider's pictures, and between two of them
TURNED_SIZE, TURNED_GAP = 180, 12


@functools.lru_cache(maxsize=1)
def _turned_titles() -> np.ndarray:
    """The title row over :func:`turned_varyings`' pictures, RGB (drawn once: matplotlib takes
    longer than the four passes, and the picture must follow the slider)."""
    width = len(TURNED) * (TURNED_SIZE + TURNED_GAP) - TURNED_GAP
    fig = new_figure(figsize=(width / 100, 0.24), dpi=100, layout="none")
    for k, name in enumerate(TURNED):
        fig.text((k * (TURNED_SIZE + TURNED_GAP) + TURNED_SIZE / 2) / width, 0.5, name,
                 ha="center", va="center", fontsize=10)
    return figure_pixels(fig)


def turned_varyings(rotation: float) -> np.ndarray:
    """The four varyings of :data:`TURNED` with the quad turned by ``rotation`` degrees, side
    by side under their names, as one RGB picture (the rotation slider's)."""
    images = [render(view=QuadView(rotation=rotation, camera_pitch=30.0), show=name,
                     size=TURNED_SIZE)
              for name in TURNED]
    gap = np.full((TURNED_SIZE, TURNED_GAP, 3), 255, np.uint8)
    row = [gap] * (2 * len(images) - 1)
    row[::2] = [np.where(im[..., 3:] > 0, im[..., :3], 255).astype(np.uint8) for im in images]
    return np.concatenate([_turned_titles(), np.concatenate(row, axis=1)], axis=0)


def when_turned(name: str, rotations=(0.0, 45.0, 90.0)) -> str:
    """``"changes"`` or ``"stays"``: whether varying ``name`` changes at the texel (0.75, 0.5)
    when the model matrix turns the quad (:func:`varyings_at_texel`)."""
    at = varyings_at_texel(rotations=rotations)[name]
    return "changes" if max(np.abs(a - at[0]).max() for a in at) > 0.02 else "stays"


def varyings_table(rotations=(0.0, 45.0, 90.0)) -> str:
    """:func:`varyings_at_texel` as a table to print, each row saying whether it changes."""
    values = varyings_at_texel(rotations=rotations)
    lines = [_("varying            at rotation {angles}").format(
        angles=", ".join(f"{r:.0f}°" for r in rotations))]
    for name, at in values.items():
        spread = max(np.abs(a - at[0]).max() for a in at)
        verdict = _("changes when the quad turns") if spread > 0.02 else _("stays the same")
        lines.append(f"{name:18s} " + "  ".join(
            np.array2string(a, precision=2, suppress_small=True) for a in at) + f"   -> {verdict}")
    return "\n".join(lines)


# --- Q4 -------------------------------------------------------------------------------------

def _shift_in_texels(height_scale: float, **view) -> np.ndarray:
    """How far (texels of the 512² map) parallax moves each pixel's texture coordinates
    against normal mapping alone; NaN where either discards."""
    moved = shifted_text_coords("parallax", height_scale=height_scale, **view)
    still = shifted_text_coords("normal", **view)
    return np.hypot(*np.moveaxis(moved - still, -1, 0)) * default_surface().size[0]


@needs("q04")  # before it, no texel moves
def parts_that_move(height_scale: float = 0.08, view=VIEW_02) -> str:
    """``"tile faces"``, ``"grout and bevels"``, ``"everything"`` or ``"nothing"``: where
    parallax moves the texture coordinates by more than half a texel (the median pixel), from
    the depth each pixel shows."""
    shift = _shift_in_texels(height_scale, **view)
    rows, cols = texels_shown(**view)
    drawn = np.isfinite(shift) & (rows >= 0)
    deep = default_surface().depth[rows, cols] > 0
    faces_move = np.median(shift[drawn & ~deep]) > 0.5
    deep_moves = np.median(shift[drawn & deep]) > 0.5
    if faces_move and deep_moves:
        return "everything"
    if faces_move or deep_moves:
        return "tile faces" if faces_move else "grout and bevels"
    return "nothing"


def deep_texels_shift(height_scale: float = 0.08, view=VIEW_02) -> dict:
    """Which way, on the screen, parallax moves what the grout and bevels show, against the
    direction towards the eye.

    The texel parallax shows at pixel x, ``uv_p(x)``, is the one normal mapping alone shows at
    x' with ``uv_n(x') = uv_p(x)``: on the screen it moved by ``x − x' = J⁻¹ · (uv_n(x) −
    uv_p(x))``, J the screen Jacobian of ``uv_n`` (the pixels where the quad is drawn both
    ways and the texel shown lies at depth > 0.5).

    Returns
    -------
    dict
        ``pixels``: the median length of the move, in pixels of the ``view``'s picture;
        ``cosine``: the median cosine between the move and the screen direction of the eye
        (the quad's point under the camera, ``eye.xy``, seen from the pixel): +1 towards the
        eye, −1 away; ``up``: the share of those pixels that moved up the screen.
    """
    from tplib.parallax.renderer import matrices

    moved = shifted_text_coords("parallax", height_scale=height_scale, **view)
    still = shifted_text_coords("normal", **view)
    du_dy, du_dx = np.gradient(still[..., 0])
    dv_dy, dv_dx = np.gradient(still[..., 1])
    jac = np.stack([np.stack([du_dx, du_dy], -1), np.stack([dv_dx, dv_dy], -1)], -2)
    surface = default_surface()
    height, width = surface.depth.shape
    uv = np.nan_to_num(moved)
    rows = np.clip(np.floor((1.0 - uv[..., 1]) * height), 0, height - 1).astype(int)
    cols = np.clip(np.floor(uv[..., 0] * width), 0, width - 1).astype(int)
    deep = (surface.depth[rows, cols] > 0.5) & np.isfinite(moved[..., 0])
    deep &= np.isfinite(jac).all(axis=(-1, -2)) & (np.abs(np.linalg.det(np.nan_to_num(jac))) > 0)
    inverse = np.linalg.inv(jac[deep])
    move = np.einsum("nij,nj->ni", inverse, (still - moved)[deep])  # (x, y): right, down
    # the eye seen from each pixel's point on the quad, in texture space (the quad spans
    # −1..1 in world x and y, unturned: u = (x + 1) / 2, v = (y + 1) / 2)
    quad = view.get("view", QuadView())
    eye_uv = (np.asarray(matrices(quad.camera_yaw, quad.camera_pitch,
                                  quad.camera_distance)["eye"][:2]) + 1.0) / 2.0
    towards = np.einsum("nij,nj->ni", inverse, eye_uv - still[deep])
    cosine = np.sum(move * towards, -1) / (np.linalg.norm(move, axis=-1)
                                            * np.linalg.norm(towards, axis=-1))
    return {"pixels": float(np.median(np.linalg.norm(move, axis=-1))),
            "cosine": float(np.median(cosine)), "up": float(np.mean(move[:, 1] < 0))}


def deep_texels_shift_text(height_scale: float = 0.08) -> str:
    """:func:`deep_texels_shift` in a sentence."""
    m = deep_texels_shift(height_scale)
    return _("height_scale = {scale}: what the grout and bevels show moves {pixels:.1f} pixels "
             "(median); cosine with the direction towards the eye {cosine:+.2f} (+1: towards "
             "it); {up:.0%} of those pixels move up the screen.").format(scale=height_scale, **m)


def offset_table(scales=(0.02, 0.05, 0.1), angles=(0, 30, 60, 80)) -> str:
    """The lab's offset for the deepest texel (height 1), in texels of the 512² map, for each
    ``height_scale`` and view angle θ from the normal: its growth at grazing angles (its
    formula is Q4's answer)."""
    size = default_surface().size[0]
    lines = [_("height_scale   {angles}   (offset in texels at height 1)").format(
        angles="  ".join(f"θ={a:>2d}°" for a in angles))]
    for s in scales:
        lines.append(f"{s:10.2f}    " + "  ".join(f"{np.tan(np.radians(a)) * s * size:5.1f}"
                                                  for a in angles))
    return "\n".join(lines)


@needs("q04")
def offset_growth(pitches=(30.0, 70.0), height_scale: float = 0.1) -> str:
    """``"grows"``, ``"shrinks"`` or ``"stays"``: how the mean shift of the texture coordinates
    (parallax against normal mapping) changes from the first camera pitch to the second."""
    means = [float(np.nanmean(_shift_in_texels(height_scale, view=QuadView(camera_pitch=p),
                                               size=160)))
             for p in pitches]
    if means[1] > 1.2 * means[0]:
        return "grows"
    return "shrinks" if means[1] < means[0] / 1.2 else "stays"


# --- beyond the lab (notebook 10) -----------------------------------------------------------

#: the shader folders :func:`glsl_function` searches
GLSL_FOLDERS = ("parallax", "common")


def glsl_function(signature: str) -> str:
    """The GLSL function of Part 1's shaders that starts with ``signature`` (e.g. ``"vec2
    steep_parallax_mapping"``), with its file and line numbers, whichever file of
    ``shaders/parallax/`` or ``shaders/common/`` holds it.

    Raises
    ------
    ValueError
        No file there defines it.
    """
    from tplib.gl.shaders import shader_root

    for path in sorted(p for folder in GLSL_FOLDERS for p in (shader_root() / folder).iterdir()):
        lines = path.read_text(encoding="utf-8").splitlines()
        start = next((i for i, line in enumerate(lines) if line.startswith(signature)), None)
        if start is not None:
            end = next(i for i in range(start, len(lines)) if lines[i].startswith("}"))
            return (f"--- shaders/{path.parent.name}/{path.name}, lines {start + 1}-{end + 1}\n"
                    + "\n".join(lines[start:end + 1]))
    raise ValueError(f"no file of shaders/{{{','.join(GLSL_FOLDERS)}}}/ defines {signature!r}")
