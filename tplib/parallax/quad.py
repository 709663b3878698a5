"""The lab's quad and its tangent frame (Q2).

The quad is the square [−1, 1]² in the plane z = 0, facing +z, made of two triangles that
share the diagonal from the top-left to the bottom-right corner.  Its texture coordinates
run from (0, 0) at the bottom-left to (1, 1) at the top-right.

:func:`tangent_frame` solves, for each triangle with edges E1 = P2 − P1, E2 = P3 − P1 and UV
deltas (ΔU1, ΔV1), (ΔU2, ΔV2),

    E1 = ΔU1 · T + ΔV1 · B
    E2 = ΔU2 · T + ΔV2 · B

for T and B (Q2's exercise: the solution is the student's to write, and the check's PASS shows
it; this numpy twin serves the figures and the measurements after the exercise).
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

#: The corners, in the lab's order: top-left, bottom-left, bottom-right, top-right.
CORNERS = np.array([[-1.0, 1.0, 0.0], [-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [1.0, 1.0, 0.0]])
CORNER_UVS = np.array([[0.0, 1.0], [0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])
#: The two triangles, as corner indices.
TRIANGLES = ((0, 1, 2), (0, 2, 3))

#: One vertex as the vertex shader receives it (attributes of ``shaders/parallax/quad.vert``).
VERTEX_DTYPE = np.dtype([("position", "f4", 3), ("normal", "f4", 3), ("text_coords", "f4", 2),
                         ("tangent", "f4", 3), ("bitangent", "f4", 3)])


class TangentFrame(NamedTuple):
    """Tangent, bitangent (as the formula gives them, not normalised) and unit normal."""

    tangent: np.ndarray
    bitangent: np.ndarray
    normal: np.ndarray


def triangles() -> tuple[np.ndarray, np.ndarray]:
    """Positions (2, 3, 3) and texture coordinates (2, 3, 2) of the quad's two triangles."""
    index = np.array(TRIANGLES)
    return CORNERS[index], CORNER_UVS[index]


def tangent_frame(positions, uvs) -> TangentFrame:
    """T, B and N of triangles from their corners and texture coordinates (Q2's formula).

    Parameters
    ----------
    positions : array_like, shape (3, 3) or (n, 3, 3)
        The corners P1, P2, P3 of one triangle or of ``n`` triangles.
    uvs : array_like, shape (3, 2) or (n, 3, 2)
        Their texture coordinates.

    Returns
    -------
    TangentFrame
        ``tangent`` and ``bitangent`` of shape (3,) or (n, 3), such that
        E = ΔU · T + ΔV · B holds for both edges; ``normal`` = E1 × E2 normalised.

    Raises
    ------
    ValueError
        On wrong shapes, non-finite values, a degenerate UV triangle (ΔU1ΔV2 − ΔU2ΔV1 = 0:
        the texture is squashed to a line and no tangent exists) or a degenerate triangle.
    """
    p = np.asarray(positions, dtype=np.float64)
    t = np.asarray(uvs, dtype=np.float64)
    single = p.ndim == 2
    if single:  # one triangle: work on a batch of one
        p = p[None]
        t = t[None]
    if p.ndim != 3 or p.shape[1:] != (3, 3):
        raise ValueError(f"positions must have shape (3, 3) or (n, 3, 3), got {np.shape(positions)}")
    if t.shape != p.shape[:1] + (3, 2):
        raise ValueError(f"uvs must have shape {(3, 2) if single else (p.shape[0], 3, 2)} "
                         f"to match the positions, got {np.shape(uvs)}")
    if not (np.isfinite(p).all() and np.isfinite(t).all()):
        raise ValueError("positions and uvs must be finite numbers (found NaN or inf)")
    e1, e2 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
    du1, dv1 = (t[:, 1] - t[:, 0]).T
    du2, dv2 = (t[:, 2] - t[:, 0]).T
    det = du1 * dv2 - du2 * dv1
    scale = np.abs(t).max(axis=(1, 2)) ** 2 + 1.0
    bad = np.abs(det) <= 1e-12 * scale
    if bad.any():
        raise ValueError(
            f"triangle {int(np.argmax(bad))} has a degenerate UV triangle: "
            "ΔU1·ΔV2 − ΔU2·ΔV1 = 0, so its texture coordinates lie on a line and T, B are not "
            "defined; give the three corners texture coordinates that span an area"
        )
    inv = 1.0 / det
    tangent = inv[:, None] * (dv2[:, None] * e1 - dv1[:, None] * e2)
    bitangent = inv[:, None] * (-du2[:, None] * e1 + du1[:, None] * e2)
    cross = np.cross(e1, e2)
    length = np.linalg.norm(cross, axis=1)
    if (length <= 1e-12 * (np.abs(p).max(axis=(1, 2)) ** 2 + 1.0)).any():
        raise ValueError("a triangle has zero area (its corners are on a line): no normal")
    normal = cross / length[:, None]
    if single:
        return TangentFrame(tangent[0], bitangent[0], normal[0])
    return TangentFrame(tangent, bitangent, normal)


def vertices() -> np.ndarray:
    """The six vertices of the quad (two triangles) with their attributes, as uploaded."""
    positions, uvs = triangles()
    frame = tangent_frame(positions, uvs)
    data = np.zeros(6, VERTEX_DTYPE)
    data["position"] = positions.reshape(6, 3)
    data["text_coords"] = uvs.reshape(6, 2)
    for name, value in zip(("tangent", "bitangent", "normal"), frame):
        data[name] = np.repeat(value, 3, axis=0)
    return data
