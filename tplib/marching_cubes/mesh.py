"""The GPU passes' output as a pyvista mesh and back: :func:`to_mesh` (a triangle soup, or
welded by the grid edge each vertex lies on, :func:`edge_ids`) and :func:`mesh_vertices`."""
from __future__ import annotations

import numpy as np

from . import tables
from .gen_vertices import VERTEX
from .grid import Grid


def edge_ids(grid: Grid, records: np.ndarray) -> np.ndarray:
    """The grid edge of each triangle vertex, shape (triangles, 3): one integer per edge of the
    whole grid (its lower corner's index times 3 plus its axis)."""
    a = np.array([tables.EDGE_CORNERS[e][0] for e in range(12)])
    corner_offset = np.array(tables.CORNERS)[a]            # (12, 3)
    axis = np.array(tables.EDGE_AXIS)
    p = records["cell"][:, None, :] + corner_offset[records["edges"]]
    nx1, ny1, nz1 = grid.corners
    flat = (p[..., 2].astype(np.int64) * ny1 + p[..., 1]) * nx1 + p[..., 0]
    return flat * 3 + axis[records["edges"]]


def to_mesh(grid: Grid | None, records, vertices, welded: bool, triangles=None):
    """Build the pyvista mesh from gen_vertices' output (and the grid and records, to weld),
    or from a welded mesh's shared vertices and ``triangles`` (:func:`_compute.mesh_gl`)."""
    import pyvista as pv

    if len(vertices) == 0:
        return pv.PolyData()
    n_tri = len(vertices) // 3 if triangles is None else len(triangles)
    if welded and triangles is None:
        ids = edge_ids(grid, records).ravel()
        unique, first, inverse = np.unique(ids, return_index=True, return_inverse=True)
        points = vertices["position"][first]
        normals = np.zeros((len(unique), 3))
        np.add.at(normals, inverse, vertices["normal"])  # face normals: averaged; gradient: equal
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        occlusion = vertices["occlusion"][first]
        connectivity = inverse.reshape(n_tri, 3)
    else:  # already welded (triangles given), or a soup of three vertices per triangle
        points, normals, occlusion = vertices["position"], vertices["normal"], vertices["occlusion"]
        connectivity = np.arange(3 * n_tri).reshape(n_tri, 3) if triangles is None else triangles
    faces = np.hstack([np.full((n_tri, 1), 3), connectivity]).ravel()
    mesh = pv.PolyData(np.asarray(points, np.float32), faces)
    mesh.point_data["Normals"] = np.asarray(normals, np.float32)
    mesh.point_data["occlusion"] = np.asarray(occlusion, np.float32)
    return mesh


def mesh_vertices(mesh) -> np.ndarray:
    """A pyvista mesh as a triangle soup of :data:`VERTEX` (for :func:`render`)."""
    if mesh.n_cells == 0:
        return np.zeros(0, VERTEX)
    if not mesh.is_all_triangles:
        mesh = mesh.triangulate()
    tri = mesh.faces.reshape(-1, 4)[:, 1:].ravel()
    out = np.zeros(len(tri), VERTEX)
    out["position"] = mesh.points[tri]
    if "Normals" in mesh.point_data:
        out["normal"] = np.asarray(mesh.point_data["Normals"])[tri]
    else:
        out["normal"] = np.asarray(mesh.compute_normals(cell_normals=False).point_data["Normals"])[tri]
    out["occlusion"] = np.asarray(mesh.point_data["occlusion"])[tri] if "occlusion" in mesh.point_data else 1.0
    return out
