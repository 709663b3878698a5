"""How far a marching-cubes sphere is from the exact one (Q9, Q10): normals and positions."""
from __future__ import annotations

import numpy as np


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
