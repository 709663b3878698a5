"""The measurements of notebook 05 (Q11): what each prediction is checked against, the report's
pictures term by term, and what the report's unsigned noise does to the solid.

Each function runs the lab's first pass (``build_density``) on the density it studies and
measures the solid (density > 0) it makes, or draws it with the lab's passes.
"""
from __future__ import annotations

import numpy as np

from tplib.i18n import _
from tplib.marching_cubes import surface_cache as shading
from tplib.marching_cubes.densities import terms
from tplib.camera import OrbitCamera
from tplib.marching_cubes.passes.render import Style, render
from tplib.student.needs import needs

CELLS = 48  #: cells per side of the grids measured here (the shapes' box, 6 world units)
CAMERA = OrbitCamera(yaw=35.0, pitch=20.0, up="z")  # the pillars stand along z


def _corners(cells: int = CELLS, bounds=terms.SHAPE_BOUNDS) -> np.ndarray:
    axes = [np.linspace(lo, hi, cells + 1) for lo, hi in zip(*bounds)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)


def _solid(names, cells: int = CELLS, noise=None) -> np.ndarray:
    body = terms.compose({name: 1.0 for name in names}, noise=noise)[0]
    return shading.volume(body, bounds=terms.SHAPE_BOUNDS, cells=cells) > 0


@needs("q06")  # before it, pass 1 writes every slice on layer 0
def cone_solid_side() -> str:
    """Where the report's cone ``dot((0.7, 0.3), (length(p.xz), p.y))`` is solid:
    ``"inside"`` or ``"outside"`` its surface (the corners below the tip within the cone,
    ``y < −(7/3) · length(p.xz)``, solid or not for most of them)."""
    p = _corners()
    inside_cone = p[..., 1] < -(7.0 / 3.0) * np.hypot(p[..., 0], p[..., 2]) - 0.2
    return "inside" if _solid(["cone"])[inside_cone].mean() > 0.5 else "outside"


@needs("q06")
def pillars_without_horizontal() -> str:
    """What unticking ``horizontal_pillar`` does to the four vertical pillars:
    ``"thicker"``, ``"thinner"`` or ``"the same"`` (their solid on the slice z = 1.5, far
    from the horizontal pillar's axis at z = −1)."""
    z = int(round((1.5 - terms.SHAPE_BOUNDS[0][2]) / 6.0 * CELLS))
    alone = _solid(["pillars"])[:, :, z].mean()
    both = _solid(["pillars", "horizontal_pillar"])[:, :, z].mean()
    if abs(alone - both) < 0.01 * both:
        return "the same"
    return "thicker" if alone > both else "thinner"


@needs("q06")
def noise_only_adds() -> str:
    """What the report's unsigned noise does to the shape before it (the ``falloff`` picture):
    ``"only adds"`` when no corner solid without the noise is empty with it, else ``"carves
    holes"``."""
    before = _solid(terms.REPORT_STEPS["falloff"])
    after = _solid(terms.REPORT_STEPS["noise"], noise=terms.noise_term(**terms.REPORT_NOISE))
    return "carves holes" if np.any(before & ~after) else "only adds"


def _outline(picture: np.ndarray) -> np.ndarray:
    return np.any(picture != picture[0, 0], axis=-1)


def unsigned_or_signed_noise(size=(256, 256), cells: int = 64) -> dict:
    """What the report's unsigned noise does to the falloff shape, against one signed octave of
    the same frequency and amplitude: the solid's volume and its outline on the screen.

    The report's line ``color += Noise_MQ_unsigned(ws, noiseVol0)`` adds the noise to the
    density: the lab's ``build_density.frag`` writes the density through ``out vec4 color``.
    Each density is run through the lab's first pass (the corners of a ``cells``³ grid) and
    drawn by its passes.

    Returns
    -------
    dict
        ``names``: ``"none"``, ``"unsigned"``, ``"signed"``; for each, ``pictures`` (drawn),
        ``triangles``, ``solid`` (the share of the box's corners that are solid); for the two
        noises, ``gained`` and ``lost`` (the share of the box's corners solid with the noise
        only, without it only) and ``outline_gained``, ``outline_lost`` (the share of the
        picture's pixels the shape covers with the noise only, without it only).
    """
    names = ("none", "unsigned", "signed")
    noises = (None, terms.noise_term(**terms.REPORT_NOISE),
              terms.noise_term(**{**terms.REPORT_NOISE, "signed": True}))
    solids, pictures, triangles = [], [], []
    for noise in noises:
        step = "falloff" if noise is None else "noise"
        body = terms.compose({n: 1.0 for n in terms.REPORT_STEPS[step]}, noise=noise)[0]
        solids.append(shading.volume(body, bounds=terms.SHAPE_BOUNDS, cells=cells) > 0)
        vertices = shading.surface(body, bounds=terms.SHAPE_BOUNDS, cells=cells)
        triangles.append(len(vertices) // 3)
        pictures.append(render(vertices, size=size, camera=CAMERA))
    base, outline = solids[0], _outline(pictures[0])
    shapes = [_outline(p) for p in pictures]
    return {"names": names, "pictures": pictures, "triangles": triangles,
            "solid": [float(v.mean()) for v in solids],
            "gained": [float(np.mean(v & ~base)) for v in solids[1:]],
            "lost": [float(np.mean(base & ~v)) for v in solids[1:]],
            "outline_gained": [float(np.mean(o & ~outline)) for o in shapes[1:]],
            "outline_lost": [float(np.mean(outline & ~o)) for o in shapes[1:]]}


def report_steps(size=(200, 200)) -> tuple[list, str]:
    """Each picture of the report's composite (``terms.REPORT_STEPS``) drawn, and a table: its
    triangles and the share of solid corners in three zones around the z axis at
    ``r = length(ws.xy)``: the core (r < 0.5), the ring of the four pillars (0.5 to 1.5), the
    outside (r > 2.5)."""
    p = _corners(64)
    r = np.hypot(p[..., 0], p[..., 1])
    zones = {_("core r<0.5"): r < 0.5, _("ring 0.5-1.5"): (r > 0.5) & (r < 1.5),
             _("outside r>2.5"): r > 2.5}
    pictures = []
    rows = [f"{_('picture'):14s} {_('triangles'):>9s} " + " ".join(f"{z:>13s}" for z in zones)]
    for step, names in terms.REPORT_STEPS.items():
        noise = terms.noise_term(**terms.REPORT_NOISE)
        body = terms.compose({n: 1.0 for n in names}, noise=noise)[0]
        v = shading.surface(body, bounds=terms.SHAPE_BOUNDS, cells=64)
        pictures.append(render(v, size=size, camera=CAMERA))
        solid = shading.volume(body, bounds=terms.SHAPE_BOUNDS, cells=64) > 0
        rows.append(f"{step:14s} {len(v) // 3:9d} "
                    + " ".join(f"{solid[z].mean():13.1%}" for z in zones.values()))
    return pictures, "\n".join(rows)


def terms_table() -> str:
    """The terms of Q11 as an HTML table: name, the report's formula, the GLSL of its file
    (each term is defined once, in ``shaders/marching_cubes/terms/<name>.glsl``)."""
    import html
    left = "style='text-align:left'"  # JupyterLab right-aligns table cells
    head = "".join(f"<th {left}>{html.escape(h)}</th>"
                   for h in (_("term"), _("formula (p = ws)"), _("GLSL (its file)")))
    rows = "".join(f"<tr><td {left}><code>{t.name}</code></td><td {left}>{html.escape(t.formula)}"
                   f"</td><td {left}><pre style='margin:0'>{html.escape(t.glsl)}</pre></td></tr>"
                   for t in terms.TERMS.values())
    return f"<table><tr>{head}</tr>{rows}</table>"


def basic_shapes(size=(256, 256)) -> tuple[list, list]:
    """The report's sphere, cylinder and cone drawn by the lab's passes at 64³ cells, z up as
    every picture of notebook 05: ``(pictures, captions)``, each caption the term's formula."""
    pictures, captions = [], []
    for name in ("sphere", "cylinder", "cone"):
        bounds = ((-1.5,) * 3, (1.5,) * 3) if name == "sphere" else terms.SHAPE_BOUNDS
        body = terms.compose({name: 1.0})[0]
        pictures.append(shading.picture(body, bounds=bounds, cells=64, size=size, camera=CAMERA))
        captions.append(_("{name}: {formula} (64³ cells)").format(
            name=name, formula=terms.TERMS[name].formula))
    return pictures, captions


@needs("q06")
def falloff_weight_effect(weight: float = 2.0) -> str:
    """What the falloff's weight above 1 does to the report's shape before the noise:
    ``"shrinks"`` or ``"swells"`` (its share of solid corners against weight 1)."""
    names = terms.REPORT_STEPS["falloff"]
    shares = []
    for w in (1.0, weight):
        body = terms.compose({n: (w if n == "falloff" else 1.0) for n in names})[0]
        shares.append((shading.volume(body, bounds=terms.SHAPE_BOUNDS, cells=CELLS) > 0).mean())
    return "shrinks" if shares[1] < shares[0] else "swells"
