"""The figures of Part 1 (Q1–Q4), for ``python -m tplib figures`` and the notebooks."""
from __future__ import annotations

import numpy as np

from tplib.lessons.figure_book import figure, figure_pixels, new_figure
from tplib.parallax.quad import tangent_frame, triangles
from tplib.parallax.renderer import MODES, SHOW, default_surface, QuadView, render

#: The view of the figures: from above the quad, slightly to the side, so relief shows; far
#: enough for the whole quad to be in the picture.
VIEW = dict(view=QuadView(camera_pitch=45.0, camera_yaw=15.0, camera_distance=3.4), size=384)


def panels(images, titles, *, columns=None, width=3.0):
    """Pictures side by side with a title over each, as one RGB image."""
    columns = columns or len(images)
    rows = -(-len(images) // columns)
    fig = new_figure(figsize=(width * columns, width * rows + 0.4 * rows), layout="tight")
    axes = fig.subplots(rows, columns, squeeze=False)
    for ax in axes.flat:
        ax.axis("off")
    for ax, image, title in zip(axes.flat, images, titles):
        ax.imshow(image, cmap="gray" if np.ndim(image) == 2 else None, vmin=0, vmax=255)
        ax.set_title(title, fontsize=10)
    return figure_pixels(fig)


def draw_tbn_frames(ax, rotation: float = 0.0) -> None:
    """Draw the quad's two triangles and, at the centre of each, its T, B, N (Q2) on 3D axes.

    The three vectors are drawn with the same length (0.6): T and B as directions only (the
    formula gives them length 2 on the lab's quad — the quad is 2 wide for a texture 1 wide).

    Parameters
    ----------
    ax : matplotlib Axes3D
        Axes made with ``projection="3d"``.
    rotation : float
        The model matrix's turn about z in degrees, applied to the triangles and the frames.
    """
    positions, uvs = triangles()
    frame = tangent_frame(positions, uvs)
    a = np.radians(rotation)
    turn = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    positions = positions @ turn.T
    colours = {"T": "tab:red", "B": "tab:green", "N": "tab:blue"}
    for k, (tri, t, b, n) in enumerate(zip(positions, *frame)):
        loop = np.vstack([tri, tri[:1]])
        ax.plot(loop[:, 0], loop[:, 1], loop[:, 2], color="0.4")
        c = tri.mean(axis=0)
        for name, v in (("T", t), ("B", b), ("N", n)):
            v = turn @ (v / np.linalg.norm(v)) * 0.6
            ax.quiver(*c, *v, color=colours[name], arrow_length_ratio=0.2, linewidth=2)
            ax.text(*(c + v * 1.15), name, color=colours[name])
        ax.text(*c - 0.15, f"triangle {k + 1}", fontsize=8, color="0.3")
    ax.set(xlim=(-1.2, 1.2), ylim=(-1.2, 1.2), zlim=(0, 1.0), xlabel="x", ylabel="y", zlabel="z")
    ax.view_init(elev=35, azim=-60)


def tbn_image(rotation: float = 0.0) -> np.ndarray:
    """:func:`draw_tbn_frames` as an RGB image."""
    fig = new_figure(figsize=(5, 4.5), layout=None)
    ax = fig.add_subplot(projection="3d")
    draw_tbn_frames(ax, rotation)
    ax.set_title("T (red), B (green), N (blue) of each triangle")
    return figure_pixels(fig)


def varyings_image(rotation: float = 0.0, size: int = 192) -> np.ndarray:
    """Every varying of Q3 as false colour, side by side."""
    kw = dict(view=QuadView(camera_pitch=30.0, camera_distance=3.8, rotation=rotation),
              size=size)
    return panels([render(show=name, **kw)[..., :3] for name in SHOW], SHOW, columns=4)


def modes_image(size: int = 256, **view) -> np.ndarray:
    """The same view in every mode (and POM with self-shadowing), side by side."""
    view = {"view": QuadView(camera_pitch=60.0, camera_yaw=20.0), "height_scale": 0.08, **view}
    images = [render(mode, size=size, **view)[..., :3] for mode in MODES]
    images.append(render("pom", size=size, self_shadow=True, **view)[..., :3])
    return panels(images, [*MODES, "pom + self_shadow"], columns=4)


@figure("q01_colour_map", "Q1: the colour map — tiles, each with its own shade (notebook 01)")
def _colour_map():
    return default_surface().colour


@figure("q01_normal_map", "Q1: the normal map derived from the height map, RGB = 127 n + 128 "
                          "(notebook 01)")
def _normal_map():
    return default_surface().normal


@figure("q01_lit_result", "Q1: colour + normals = result: Phong lighting, normal mapping "
                          "(notebook 01)", needs=("q01",))
def _lit_result():
    return render("normal", **VIEW)


@figure("q02_tbn_frames", "Q2: tangent, bitangent and normal of the quad's two triangles "
                          "(notebook 01)")
def _tbn_frames():
    return tbn_image()


@figure("q03_varyings", "Q3: the varyings as false colour, 0.5 v + 0.5 (notebook 01)")
def _varyings():
    return varyings_image(rotation=30.0)


@figure("q04_height_map", "Q4: the height map, as the lab's texture: white is deep (notebook 02)")
def _height_map():
    return default_surface().depth


@figure("q04_parallax_result", "Q4: parallax mapping, height_scale 0.08 (notebook 02)",
        needs=("q01", "q04"))
def _parallax_result():
    return render("parallax", height_scale=0.08, **VIEW)


@figure("q04_modes", "Q4 and beyond: every mode at a grazing view, pitch 60° (notebook 02)",
        needs=("q01", "q04"))
def _modes():
    return modes_image()
