"""The GPU passes' output as a mesh and back: :func:`to_mesh` (a pyvista mesh: a triangle soup,
or welded by the grid edge each vertex lies on, :func:`edge_ids`), :class:`WeldedMesh` (the
same welded mesh in numpy, for a kernel that need not load VTK, written as binary STL by
:meth:`WeldedMesh.save` and read back by :func:`read_stl`) and :func:`mesh_vertices`."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tplib.marching_cubes import tables
from tplib.marching_cubes.passes.gen_vertices import VERTEX
from tplib.marching_cubes.grid import Grid

#: One triangle of a binary STL file (50 bytes, little-endian): its unit normal, its three
#: corners, and a 2-byte attribute count (0).  The file: an 80-byte header, the number of
#: triangles (uint32), then the records.
STL_TRIANGLE = np.dtype([("normal", "<f4", 3), ("corners", "<f4", (3, 3)), ("attributes", "<u2")])
STL_HEADER = 80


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


@dataclass(frozen=True)
class WeldedMesh:
    """A welded triangle mesh in numpy: each point once, no zero-area triangle (:func:`weld`).

    What :func:`to_mesh` makes with ``welded=True``, without VTK (about 60 MiB of a kernel
    that only counts the points or shows the mesh: :func:`tplib.display.view3d.show` draws it).

    Attributes
    ----------
    points, normals : ndarray (n, 3)
    occlusion : ndarray (n,)
    triangles : ndarray (k, 3) of int
    """

    points: np.ndarray
    normals: np.ndarray
    occlusion: np.ndarray
    triangles: np.ndarray

    @property
    def n_points(self) -> int:
        return len(self.points)

    @property
    def n_cells(self) -> int:
        return len(self.triangles)

    def vertices(self) -> np.ndarray:
        """The mesh as a triangle soup of :data:`VERTEX` (three vertices per triangle)."""
        tri = self.triangles.ravel()
        out = np.zeros(len(tri), VERTEX)
        out["position"] = self.points[tri]
        out["normal"] = self.normals[tri]
        out["occlusion"] = self.occlusion[tri]
        return out

    def save(self, path) -> Path:
        """Write the mesh as a binary STL file (what 3D printers and modellers read).

        Each triangle's normal is its plane's, on the side its corners turn anticlockwise
        (STL's rule); the mesh's vertex normals and occlusion are not part of STL.

        Returns
        -------
        pathlib.Path
        """
        path = Path(path)
        if path.suffix.lower() != ".stl":
            raise ValueError(f"save writes binary STL: name the file *.stl, got {path.name!r}")
        records = np.zeros(self.n_cells, STL_TRIANGLE)
        corners = self.points[self.triangles].astype(np.float64)
        face = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
        length = np.linalg.norm(face, axis=1, keepdims=True)
        records["normal"] = np.where(length > 0, face / np.where(length > 0, length, 1), 0.0)
        records["corners"] = corners
        header = b"tplib marching cubes".ljust(STL_HEADER, b" ")
        with open(path, "wb") as f:
            f.write(header)
            f.write(np.uint32(self.n_cells).tobytes())
            f.write(records.tobytes())
        return path


def welded_mesh(grid: Grid | None, records, vertices, triangles=None) -> WeldedMesh:
    """gen_vertices' output welded by grid edge (``grid`` and ``records``), or a welded mesh's
    shared ``vertices`` and ``triangles`` (:func:`tplib.marching_cubes.compute_path.mesh_gl`),
    as a :class:`WeldedMesh`."""
    if len(vertices) == 0:
        return WeldedMesh(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros(0), np.zeros((0, 3), np.int64))
    if triangles is None:
        ids = edge_ids(grid, records).ravel()
        unique, first, inverse = np.unique(ids, return_index=True, return_inverse=True)
        triangles = inverse.reshape(-1, 3)
        normals = np.zeros((len(unique), 3))
        np.add.at(normals, inverse, vertices["normal"])  # face normals: averaged; gradient: equal
        vertices = vertices[first].copy()
        vertices["normal"] = normals / np.linalg.norm(normals, axis=1, keepdims=True)
    return WeldedMesh(*weld(vertices, triangles))


def to_mesh(grid: Grid | None, records, vertices, welded: bool, triangles=None):
    """Build the pyvista mesh from gen_vertices' output (and the grid and records, to weld),
    or from a welded mesh's shared vertices and ``triangles``
    (:func:`tplib.marching_cubes.compute_path.mesh_gl`).

    A welded mesh holds each position once and no zero-area triangle (:func:`weld`,
    :func:`welded_mesh`); a soup is the passes' triangles as they are, three vertices each,
    zero-area ones included."""
    import pyvista as pv

    if len(vertices) == 0:
        return pv.PolyData()
    if welded:
        w = welded_mesh(grid, records, vertices, triangles)
        points, normals, occlusion, connectivity = w.points, w.normals, w.occlusion, w.triangles
    else:  # a soup of three vertices per triangle
        points, normals, occlusion = vertices["position"], vertices["normal"], vertices["occlusion"]
        connectivity = np.arange(len(vertices)).reshape(-1, 3)
    n_tri = len(connectivity)
    if n_tri == 0:
        return pv.PolyData()
    # the cells straight from (n, 3) connectivity: no legacy [3, a, b, c, ...] array to build;
    # deep: VTK gets its own copy (a shallow one points into this function's array)
    mesh = pv.PolyData.from_regular_faces(np.asarray(points, np.float32), connectivity, deep=True)
    mesh.point_data["Normals"] = np.asarray(normals, np.float32)
    mesh.point_data["occlusion"] = np.asarray(occlusion, np.float32)
    return mesh


def weld(vertices: np.ndarray, triangles: np.ndarray):
    """Vertices shared by position, and no zero-area triangle.

    Where the density is exactly 0 at a grid corner, the vertices of every cut edge at that
    corner lie on it: distinct grid edges, one position.  They are merged here (equal
    positions, exactly: each is the corner itself), and the triangles that two or three of
    them made collapse to zero area and are dropped; the mesh's other triangles then share
    the corner.  So a file format that merges points by position (STL) reads back the same
    points and triangles.

    Parameters
    ----------
    vertices : ndarray of VERTEX
        Each welded vertex once (by grid edge).
    triangles : ndarray (n, 3) of int
        Indices into ``vertices``.

    Returns
    -------
    points (m, 3), normals (m, 3) unit, occlusion (m,), triangles (k, 3)
        ``k`` ≤ ``n``: the triangles whose three corners are distinct points.
    """
    positions = np.ascontiguousarray(vertices["position"])
    tri = np.asarray(triangles, np.int64)
    if _all_distinct(positions):  # the usual case: nothing to merge, the order kept as it is
        keep = (tri[:, 0] != tri[:, 1]) & (tri[:, 1] != tri[:, 2]) & (tri[:, 0] != tri[:, 2])
        if keep.all() and np.bincount(tri.ravel(), minlength=len(positions)).all():
            return (positions.copy(), vertices["normal"].astype(np.float64),
                    vertices["occlusion"].copy(), tri)
    _, first, inverse = np.unique(positions, axis=0, return_index=True, return_inverse=True)
    inverse = inverse.ravel()
    normals = vertices["normal"][first].astype(np.float64)
    merged = np.bincount(inverse, minlength=len(first)) > 1
    if merged.any():  # the merged points' normals averaged; the others kept bit for bit
        total = np.zeros((len(first), 3))
        np.add.at(total, inverse, vertices["normal"])
        normals[merged] = total[merged] / np.linalg.norm(total[merged], axis=1, keepdims=True)
    tri = inverse[tri]
    keep = (tri[:, 0] != tri[:, 1]) & (tri[:, 1] != tri[:, 2]) & (tri[:, 0] != tri[:, 2])
    tri = tri[keep]
    used = np.unique(tri)  # points only the dropped triangles had (none, when merged above)
    remap = np.full(len(first), -1, np.int64)
    remap[used] = np.arange(len(used))
    # the points in their first order of appearance (grid order), not sorted by position
    order = np.argsort(first[used], kind="stable")
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    points_index = first[used][order]
    return (positions[points_index], normals[used][order], vertices["occlusion"][points_index],
            rank[remap[tri]])


def _all_distinct(positions: np.ndarray) -> bool:
    """True if no two rows of ``positions`` (n, 3) float32 are equal: one sort of a 64-bit
    hash of each row's three words.  Equal rows have equal hashes; an equal hash of distinct
    rows (a collision) only answers False, and :func:`weld` then takes the exact way.
    """
    zeroed = positions + np.float32(0)  # -0.0 becomes 0.0, as np.unique compares them
    words = zeroed.view(np.uint32).reshape(len(positions), 3).astype(np.uint64)
    key = (words[:, 0] * np.uint64(0x9E3779B97F4A7C15)
           ^ (words[:, 1] * np.uint64(0xC2B2AE3D27D4EB4F) + words[:, 2]))
    key.sort()
    return not (key[1:] == key[:-1]).any()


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


def read_stl(path) -> np.ndarray:
    """The triangles of a binary STL file, as :data:`STL_TRIANGLE` records.

    Raises
    ------
    ValueError
        The file is not binary STL (an ASCII one, or its size does not match its count).
    """
    data = Path(path).read_bytes()
    if len(data) < STL_HEADER + 4:
        raise ValueError(f"{Path(path).name}: {len(data)} bytes, shorter than a binary STL "
                         f"header ({STL_HEADER + 4} bytes)")
    count = int(np.frombuffer(data, "<u4", 1, STL_HEADER)[0])
    expected = STL_HEADER + 4 + count * STL_TRIANGLE.itemsize
    if len(data) != expected:
        raise ValueError(f"{Path(path).name}: {len(data)} bytes, but its header counts {count} "
                         f"triangles ({expected} bytes): not a binary STL file (an ASCII STL? "
                         "write it again in binary)")
    return np.frombuffer(data, STL_TRIANGLE, count, STL_HEADER + 4).copy()
