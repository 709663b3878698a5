"""How far a marching-cubes sphere is from the exact one (Q9, Q10): normals and positions;
and the measurements that correct the report there (:func:`gradient_direction_on_sphere`,
:func:`interpolation_weights`)."""
from __future__ import annotations

import numpy as np

from ... import gl
from .. import tables
from ..passes.build_density import build_density
from ..passes.gen_vertices import gen_vertices
from ..grid import make_grid
from ..passes.list_triangles import list_triangles


def sphere_errors(vertices, radius: float = 1.0, centre=(0.0, 0.0, 0.0)) -> dict:
    """Compare the vertices of a sphere's mesh with the exact sphere.

    Parameters
    ----------
    vertices : ndarray of :data:`tplib.marching_cubes.VERTEX`
        From :func:`tplib.marching_cubes.gen_vertices` or :func:`tplib.marching_cubes.shading.surface`.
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
    """Q9's correction: for the sphere ``1 − length(ws)`` the report's ``grad =
    normalize(grad)`` points inward; the outward normal is minus it.

    The sphere's vertices are made by the lab's passes; at each, the density's gradient by
    central differences (numpy, step 1/256) is compared with the outward radius ``p / |p|``.

    Returns
    -------
    dict
        ``report_cosine``: mean cosine between the report's normalize(grad) and the outward
        radius (−1: inward); ``lab_cosine``: the same for the lab's normals (``outnorm``, +1).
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
    """Q10's correction: in ``v0 + (v1 − v0) · l0 / (l0 − l1)`` the l are the densities at the
    corners, not distances (the report: «l_0 et l_1, la distance respective entre notre point
    et les angles v_0 et v_1»).

    The sphere ``1 − length(ws)`` is extracted by the lab's passes; for each vertex, where it
    lies along its edge (t) is compared with the formula fed the corner densities, and fed
    the distances from the vertex to the two corners.

    Returns
    -------
    dict
        ``with_densities``: largest |t − l0 / (l0 − l1)| with l the densities (≈ 0);
        ``with_distances``: the same with l the distances (large: the distances are both
        positive, so l0 / (l0 − l1) leaves [0, 1]); ``distances_outside``: the fraction of
        vertices for which it does.
    """
    kw = dict(bounds=((-1.3,) * 3, (1.3,) * 3), cells=cells)
    grid = make_grid(**kw, texture_limit=gl.limits().max_3d_texture_size)
    records = list_triangles("1.0 - length(ws)", **kw)
    vertices = gen_vertices("1.0 - length(ws)", records, normals="face", **kw)
    volume = build_density("1.0 - length(ws)", **kw)
    corner, edges = np.array(tables.CORNERS), np.array(tables.EDGE_CORNERS)
    cell = np.repeat(records["cell"], 3, axis=0)
    edge = records["edges"].reshape(-1)
    a, b = cell + corner[edges[edge, 0]], cell + corner[edges[edge, 1]]
    spacing, lo = np.array(grid.spacing), np.array(grid.lo)
    local = (vertices["position"] - lo) / spacing
    t = np.sum((local - a) * (b - a), axis=-1)
    l0, l1 = volume[tuple(a.T)].astype(np.float64), volume[tuple(b.T)].astype(np.float64)
    v0, v1 = lo + a * spacing, lo + b * spacing
    r0 = np.linalg.norm(vertices["position"] - v0, axis=-1)
    r1 = np.linalg.norm(vertices["position"] - v1, axis=-1)
    with np.errstate(all="ignore"):
        by_distance = r0 / (r0 - r1)
    return {"with_densities": float(np.abs(t - l0 / (l0 - l1)).max()),
            "with_distances": float(np.nanmax(np.abs(t - by_distance))),
            "distances_outside": float(np.mean(~((by_distance >= 0) & (by_distance <= 1))))}
