"""The generator of :mod:`tplib.marching_cubes.tables`' case data, ``EDGE_TABLE`` and ``TRIANGLES``.

It runs VTK's ``vtkMarchingCubes`` on each of the 256 single-cell cases (corner values +1
inside, -1 outside, so every output vertex is the midpoint of a cut edge), reads back which edge
each vertex is and keeps VTK's triangles and vertex order; the edge mask of a case is the set
of edges its triangles use.  ``tests/marching_cubes/test_tables.py`` checks that this reproduces the
committed tables exactly, text included.

    python -m tplib.marching_cubes.make_tables > /tmp/tables_data.py   # needs vtk

References
----------
.. [1] W. E. Lorensen and H. E. Cline, "Marching cubes: A high resolution 3D surface
   construction algorithm", SIGGRAPH Computer Graphics 21(4), 163-169, 1987.
"""
from __future__ import annotations

import numpy as np

from tplib.marching_cubes.tables import CORNERS, EDGE_CORNERS


def _vtk_case(case: int) -> tuple:
    """The triangles VTK's marching cubes makes for one cell of ``case``, as edge triples."""
    import vtk
    from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy

    values = np.empty(8)
    for c, (x, y, z) in enumerate(CORNERS):  # VTK's point id: x + 2 y + 4 z
        values[x + 2 * y + 4 * z] = 1.0 if case >> c & 1 else -1.0
    image = vtk.vtkImageData()
    image.SetDimensions(2, 2, 2)
    scalars = numpy_to_vtk(values, deep=True)
    scalars.SetName("density")
    image.GetPointData().SetScalars(scalars)
    contour = vtk.vtkMarchingCubes()
    contour.SetInputData(image)
    contour.SetValue(0, 0.0)
    contour.ComputeNormalsOff()
    contour.ComputeGradientsOff()
    contour.Update()
    mesh = contour.GetOutput()
    if mesh.GetNumberOfPolys() == 0:
        return ()
    points = vtk_to_numpy(mesh.GetPoints().GetData())
    connectivity = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    by_midpoint = {tuple(np.add(CORNERS[a], CORNERS[b])): e for e, (a, b) in enumerate(EDGE_CORNERS)}
    return tuple(tuple(by_midpoint[tuple(np.rint(2 * points[i]).astype(int))] for i in triangle)
                 for triangle in connectivity)


def make_triangles() -> tuple:
    """``TRIANGLES``: each case's triangles as edge triples, from VTK (needs vtk)."""
    return tuple(_vtk_case(case) for case in range(256))


def make_edge_table(triangles) -> tuple:
    """``EDGE_TABLE``: each case's 12-bit mask of the edges its triangles use."""
    return tuple(sum(1 << e for e in {e for t in tris for e in t}) for tris in triangles)


def source(triangles=None) -> str:
    """The Python text of ``EDGE_TABLE`` and ``TRIANGLES`` as ``tables.py`` writes them."""
    triangles = make_triangles() if triangles is None else triangles
    edges = make_edge_table(triangles)
    lines = ["EDGE_TABLE = ("]
    for row in range(0, 256, 8):
        lines.append("    " + " ".join(f"0x{m:03x}," for m in edges[row:row + 8]))
    lines += [")", "", "TRIANGLES = ("]
    for case, tris in enumerate(triangles):
        lines.append(f"    {tris!r},  # {case}")
    lines.append(")")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    print(source(), end="")
