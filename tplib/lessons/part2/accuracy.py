"""How far a marching-cubes sphere is from the exact one (Q9, Q10): normals and positions;
the measurements behind notebook 04's boxes on the report (:func:`gradient_direction_on_sphere`,
:func:`interpolation_weights`); and what the predictions of notebooks 04 and 06 are checked
against."""
from __future__ import annotations

import numpy as np

from tplib import gl
from tplib.i18n import _
from tplib.marching_cubes import tables
from tplib.marching_cubes.passes.gen_vertices import gen_vertices
from tplib.marching_cubes.grid import make_grid
from tplib.marching_cubes.options import SurfaceOptions
from tplib.marching_cubes.passes.list_triangles import list_triangles
from tplib.student.needs import needs

SURFACE = ("q05", "q06")
"""The questions without whose steps the lab's passes make no surface (no case, no slice)."""


def sphere_errors(vertices, radius: float = 1.0, centre=(0.0, 0.0, 0.0)) -> dict:
    """Compare the vertices of a sphere's mesh with the exact sphere.

    Parameters
    ----------
    vertices : ndarray of :data:`tplib.marching_cubes.VERTEX`
        From :func:`tplib.marching_cubes.gen_vertices` or :func:`tplib.marching_cubes.surface_cache.surface`.
    radius : float
    centre : 3 floats

    Returns
    -------
    dict
        ``mean_angle``, ``max_angle``: degrees between each vertex normal and the exact normal
        (the radial direction at the vertex); ``mean_distance``, ``max_distance``: the
        distance from each vertex to the exact sphere, in world units.
    """
    vertices = np.asarray(vertices)
    if len(vertices) == 0:
        raise ValueError("no vertex: the mesh is empty (does the grid contain the sphere?)")
    if not radius > 0:
        raise ValueError(f"radius must be positive, got {radius!r}")
    p = vertices["position"].astype(np.float64) - np.asarray(centre, np.float64)
    r = np.linalg.norm(p, axis=1)
    n = vertices["normal"].astype(np.float64)
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    cosine = np.clip(np.sum(n * p, axis=1) / np.maximum(r, 1e-300), -1.0, 1.0)
    angle = np.degrees(np.arccos(cosine))
    distance = np.abs(r - radius)
    return {"mean_angle": float(angle.mean()), "max_angle": float(angle.max()),
            "mean_distance": float(distance.mean()), "max_distance": float(distance.max())}


# ------------------------------------------- the report corrected (the notebooks' boxes' numbers)
def gradient_direction_on_sphere(cells: int = 24) -> dict:
    """The measurement of notebook 04's box on Q9, shown after its check: which way the
    report's ``grad = normalize(grad)`` points on the sphere ``1 − length(ws)``.

    The sphere's vertices are made by the lab's passes; at each, the report's lines (in numpy,
    ``d = 1/256``) are compared with the outward radius ``p / |p|``.  (This docstring leaves
    the correction to the box: it is part of Q9's answer.)

    Returns
    -------
    dict
        ``report_cosine``: mean cosine between the report's normalize(grad) and the outward
        radius; ``lab_cosine``: the same for the lab's normals (``outnorm``).
    """
    vertices = gen_vertices("1.0 - length(ws)", bounds=((-1.3,) * 3, (1.3,) * 3), cells=cells)
    p = vertices["position"].astype(np.float64)
    d = 1.0 / 256.0

    def density(q):
        return 1.0 - np.linalg.norm(q, axis=-1)

    grad = np.stack([density(p + e) - density(p - e) for e in np.eye(3) * d], axis=-1)
    report = grad / np.linalg.norm(grad, axis=-1, keepdims=True)
    radius = p / np.linalg.norm(p, axis=-1, keepdims=True)
    lab = vertices["normal"].astype(np.float64)
    return {"report_cosine": float(np.sum(report * radius, axis=-1).mean()),
            "lab_cosine": float(np.sum(lab * radius, axis=-1).mean())}


def interpolation_weights(cells: int = 16) -> dict:
    """The measurement of notebook 04's box on Q10: the report's interpolation formula fed
    its ``l_0`` and ``l_1`` as the report defines them («la distance respective entre notre
    point et les angles v_0 et v_1»).

    The sphere ``1 − length(ws)`` is extracted by the lab's passes; for each vertex, where it
    lies along its edge (t) is compared with the formula fed the distances from the vertex to
    the two corners.  (The formula and its right reading are Q10's answer: its PASS shows
    them.)

    Returns
    -------
    dict
        ``with_distances``: the largest difference between t and the formula;
        ``distances_outside``: the fraction of vertices for which the formula leaves [0, 1].
    """
    kw = dict(bounds=((-1.3,) * 3, (1.3,) * 3), cells=cells)
    grid = make_grid(**kw, texture_limit=gl.limits().max_3d_texture_size)
    records = list_triangles("1.0 - length(ws)", **kw)
    vertices = gen_vertices("1.0 - length(ws)", records, options=SurfaceOptions(normals="face"),
                            **kw)
    corner, edges = np.array(tables.CORNERS), np.array(tables.EDGE_CORNERS)
    cell = np.repeat(records["cell"], 3, axis=0)
    edge = records["edges"].reshape(-1)
    a, b = cell + corner[edges[edge, 0]], cell + corner[edges[edge, 1]]
    spacing, lo = np.array(grid.spacing), np.array(grid.lo)
    local = (vertices["position"] - lo) / spacing
    t = np.sum((local - a) * (b - a), axis=-1)
    v0, v1 = lo + a * spacing, lo + b * spacing
    r0 = np.linalg.norm(vertices["position"] - v0, axis=-1)
    r1 = np.linalg.norm(vertices["position"] - v1, axis=-1)
    with np.errstate(all="ignore"):
        by_distance = r0 / (r0 - r1)
    return {"with_distances": float(np.nanmax(np.abs(t - by_distance))),
            "distances_outside": float(np.mean(~((by_distance >= 0) & (by_distance <= 1))))}


# ------------------------------------------- what the predictions of 04 and 06 are checked against
SPHERE = "1.0 - length(ws)"
#: the box notebook 04 measures the sphere in, 1.25 each way (wider than
#: :data:`tplib.marching_cubes.SPHERE_BOUNDS`, 1.2: its coarse grids keep a margin of cells)
MEASURED_SPHERE_BOUNDS = ((-1.25,) * 3, (1.25,) * 3)
#: the four settings of notebook 04: (interpolation, normals)
COMBINATIONS = (("midpoint", "face"), ("midpoint", "gradient"), ("linear", "gradient"),
                ("linear", "face"))


def sphere_mode_errors(cells: int = 12) -> dict:
    """:func:`sphere_errors` of the unit sphere made by the lab's passes in each of the four
    :data:`COMBINATIONS`: ``{(interpolation, normals): errors}``."""
    from tplib.marching_cubes.surface_cache import surface
    return {(i, n): sphere_errors(surface(SPHERE, bounds=MEASURED_SPHERE_BOUNDS, cells=cells,
                                          options=SurfaceOptions(interpolation=i, normals=n)))
            for i, n in COMBINATIONS}


@needs(*SURFACE, "q10")  # before Q10, linear vertices are the midpoints
def what_rounds_the_outline(cells: int = 12) -> str:
    """Which change of pass 3 brings the vertices of the sphere onto it (a round outline):
    ``"normals"`` (Q9), ``"vertices"`` (Q10), ``"both"`` or ``"neither"``, measured as the
    largest distance of the vertices to the sphere falling by half or more from the midpoint +
    face normals sphere of notebook 03."""
    e = sphere_mode_errors(cells)
    start = e["midpoint", "face"]["max_distance"]
    by_normals = e["midpoint", "gradient"]["max_distance"] <= 0.5 * start
    by_vertices = e["linear", "face"]["max_distance"] <= 0.5 * start
    return {(True, True): "both", (True, False): "normals", (False, True): "vertices",
            (False, False): "neither"}[by_normals, by_vertices]


def distance_ratio(interpolation: str = "linear", cells: int = 16) -> float:
    """By how many times the mean distance of the sphere's vertices to the exact sphere falls
    when the cells double from ``cells`` to ``2 · cells`` (gradient normals)."""
    from tplib.marching_cubes.surface_cache import surface
    options = SurfaceOptions(interpolation=interpolation)
    coarse, fine = (sphere_errors(surface(SPHERE, bounds=MEASURED_SPHERE_BOUNDS, cells=c,
                                          options=options))["mean_distance"]
                    for c in (cells, 2 * cells))
    return coarse / fine


@needs(*SURFACE, "q10")
def distance_falls(interpolation: str = "linear", cells: int = 16) -> str:
    """:func:`distance_ratio` said as notebook 04's prediction asks it: ``"twice"`` (an error
    proportional to the cell size) or ``"four times"`` (to its square), whichever the measured
    ratio is nearer to (on a log scale: above √8 is nearer 4)."""
    return "four times" if distance_ratio(interpolation, cells) > 8 ** 0.5 else "twice"


@needs(*SURFACE, "q09", "q10")  # it compares the four settings of Q9 and Q10
def sphere_error_table(resolutions=(8, 16, 32, 64)) -> str:
    """The table of notebook 04: for each resolution and each of :data:`COMBINATIONS`, the
    mean and largest normal angle (degrees) and vertex distance to the sphere."""
    head = _("cells  vertices   normals | mean angle°  max angle° | mean dist   max dist")
    rows = [head]
    for cells in resolutions:
        for (i, n), e in sphere_mode_errors(cells).items():
            rows.append(f"{cells:5d} {i:>9s} {n:>9s} | {e['mean_angle']:11.4f} "
                        f"{e['max_angle']:10.4f} | {e['mean_distance']:10.6f} "
                        f"{e['max_distance']:10.6f}")
    return "\n".join(rows)


def signed_weights(normals) -> np.ndarray:
    """The report's prose weights of Q12 taken literally, ``n / (n.x + n.y + n.z)`` with the
    signed components (notebook 06's box; what they give is its prediction and measurement).

    Raises
    ------
    ValueError
        The components sum to 0: the report's weights are then not defined.
    """
    n = np.asarray(normals, np.float64)
    if n.shape[-1:] != (3,):
        raise ValueError(f"normals must have shape (..., 3), got {n.shape}")
    total = n.sum(axis=-1, keepdims=True)
    if np.any(total == 0.0):
        raise ValueError("n.x + n.y + n.z is 0 for a normal: the report's signed weights "
                         "divide by it and are not defined there")
    return n / total + 0.0  # + 0.0: no −0 printed for a zero weight


@needs(*SURFACE, made_before=lambda vertices, *a, **k: len(vertices["normal"]) == 0)
def naive_stretch_share(vertices, factor: float = 2.0) -> float:
    """The share of the vertices where the naive projection along z, ``texture(x, y)``,
    stretches the texture more than ``factor`` times along the slope (``1 / |n.z| >
    factor``)."""
    n = np.asarray(vertices["normal"], np.float64)
    nz = np.abs(n[:, 2]) / np.linalg.norm(n, axis=1)
    return float(np.mean(nz < 1.0 / factor))


#: notebook 06's zones of the rock, by the distance r = length(ws.xy) from its axis: the
#: tunnel of the hollow centre, the ring of the pillars, the outside
OCCLUSION_ZONES = ((0.0, 1.0), (1.0, 2.0), (2.0, np.inf))


def occlusion_by_zone(vertices, zones=OCCLUSION_ZONES) -> list[dict]:
    """``gen_vertices``' occlusion ``occ`` (the share of a vertex's rays that escape) in each
    zone of the rock: for each, ``zone`` (r from, to), ``vertices`` (how many), ``occ`` (its
    median) and ``occ2`` (the median of occ², what the colour is multiplied by)."""
    p = np.asarray(vertices["position"], np.float64)
    occ = np.asarray(vertices["occlusion"], np.float64)
    r = np.hypot(p[:, 0], p[:, 1])
    out = []
    for lo, hi in zones:
        inside = (r >= lo) & (r < hi)
        if not inside.any():
            raise ValueError(f"no vertex at r from {lo} to {hi}: pick zones the surface crosses")
        out.append({"zone": (lo, hi), "vertices": int(inside.sum()),
                    "occ": float(np.median(occ[inside])), "occ2": float(np.median(occ[inside] ** 2))})
    return out


@needs(*SURFACE, made_before=lambda vertices, *a, **k: len(vertices["position"]) == 0)
def occlusion_by_zone_text(vertices) -> str:
    """:func:`occlusion_by_zone` as a table."""
    lines = [_("zone (r = length(ws.xy))     vertices   median occ   median occ²")]
    for z in occlusion_by_zone(vertices):
        lo, hi = z["zone"]
        where = _("r ≥ {lo:g}").format(lo=lo) if np.isinf(hi) else _("{lo:g} ≤ r < {hi:g}").format(
            lo=lo, hi=hi)
        lines.append(f"{where:28s} {z['vertices']:8d}   {z['occ']:10.2f}   {z['occ2']:11.2f}")
    return "\n".join(lines)


def _no_surface(without, *args, **kwargs) -> bool:
    without = np.asarray(without)
    return not np.any(without != without[0, 0])


@needs(*SURFACE, made_before=_no_surface)  # the rock's pictures, drawn by the lab's passes
def brightness_ratio(without, with_) -> float:
    """The mean brightness of the surface's pixels in picture ``with_`` over that in
    ``without`` (the same view; the background is the colour of the corner pixel)."""
    without, with_ = np.asarray(without, np.float64), np.asarray(with_, np.float64)
    surface = np.any(without != without[0, 0], axis=-1)
    return float(with_[surface][:, :3].mean() / without[surface][:, :3].mean())


def weights_outside_share(normals) -> dict:
    """The share of ``normals`` whose blend weights leave [0, 1]: ``"signed"`` with the
    report's prose weights (:func:`signed_weights`), ``"abs"`` with the lab's (Q12's answer,
    named by its key in this dict only)."""
    from tplib.student.checks.shading import triplanar_weights

    def outside(w):
        return float(np.mean(((w < 0) | (w > 1)).any(axis=-1)))
    return {"signed": outside(signed_weights(normals)), "abs": outside(triplanar_weights(normals))}
