"""3D views of meshes in notebooks.

:func:`show` draws a mesh with the lab's own pass 4 (:func:`tplib.marching_cubes.render`) in an
orbit view (:func:`tplib.display.orbit.orbit_render`): drag to turn it, the wheel to zoom; in the
browser the WebGL2 preview turns it while the kernel draws the exact picture.  No VTK is loaded
for it: a VTK render window costs a kernel 80 to 150 MiB that it keeps (a class on one
node: ``benchmarks/bench_class.py``).

A pyvista mesh is taken as it is (its surface's triangles); pyvista and VTK stay for the tests
that compare with VTK's contour filter, for 07's demonstration of VTK's EGL window, and for
03's pyvista view drawn by the browser, made in a child process (:mod:`.pyvista_view`).
"""
from __future__ import annotations

import numpy as np

from tplib.i18n import _


def describe() -> str:
    """One sentence for a notebook: what draws the 3D views."""
    return _("3D views: the lab's render pass, turned by dragging (the wheel zooms); in a live "
             "page the browser's WebGL2 preview turns them, then the kernel's exact picture.")


def show(mesh, *, window_size=(640, 420), title: str | None = None, color=None,
         show_edges: bool = False, smooth_shading: bool = False, yaw: float = 30.0,
         pitch: float = 25.0):
    """Show ``mesh`` in the notebook, drawn by the lab's pass 4 and turned by dragging.

    Parameters
    ----------
    mesh : pyvista.DataSet, WeldedMesh or ndarray of VERTEX
        A surface: a pyvista mesh, :class:`tplib.marching_cubes.mesh.WeldedMesh`, or
        gen_vertices' triangles.
    window_size : (int, int)
        The picture's width and height in pixels.
    title : str, optional
        A line above the picture.
    color : colour, optional
        A name (``"tan"``), ``"#rrggbb"`` or 3 floats in 0..1: the surface's colour (default:
        the lab's).
    show_edges : bool
        Draw the triangles' edges.
    smooth_shading : bool
        The mesh's vertex normals interpolated across each triangle; False: each triangle lit
        by its own plane's normal (flat, as pyvista's default).
    yaw, pitch : float
        The first camera, in degrees.

    Returns
    -------
    tplib.display.orbit.OrbitView
    """
    from tplib.display.orbit import orbit_render
    from tplib.marching_cubes.passes.render import Style

    vertices = surface_vertices(mesh, smooth=smooth_shading)
    colour = {} if color is None else {"colour": _lit_colour(color)}
    view = orbit_render(vertices, size=tuple(window_size), yaw=yaw, pitch=pitch,
                        style=Style(wireframe=bool(show_edges), **colour))
    if title:
        import html

        import ipywidgets as w

        heading = w.HTML(f"<b>{html.escape(str(title))}</b>")
        view.widget.children = (heading, *view.widget.children)
        view.view.owned.append(heading)
    return view


def surface_vertices(mesh, *, smooth: bool = True) -> np.ndarray:
    """``mesh`` as the triangle soup of :data:`~tplib.marching_cubes.passes.gen_vertices.VERTEX`
    that pass 4 draws; with ``smooth`` False each triangle's normals are its plane's."""
    from tplib.marching_cubes.mesh import WeldedMesh, mesh_vertices
    from tplib.marching_cubes.passes.gen_vertices import VERTEX

    if isinstance(mesh, WeldedMesh):
        out = mesh.vertices()
    elif isinstance(mesh, np.ndarray) and mesh.dtype == VERTEX:
        out = mesh.copy()
    elif hasattr(mesh, "point_data"):  # a pyvista dataset: its surface
        out = mesh_vertices(mesh if hasattr(mesh, "is_all_triangles") else mesh.extract_surface())
    else:
        raise TypeError(_("show needs a mesh (pyvista, WeldedMesh or gen_vertices' triangles), "
                          "got {kind}").format(kind=type(mesh).__name__))
    if not smooth and len(out):
        p = out["position"].reshape(-1, 3, 3).astype(np.float64)
        face = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
        length = np.linalg.norm(face, axis=1, keepdims=True)
        face = np.where(length > 0, face / np.where(length > 0, length, 1), 0.0)
        # the plane's normal on the side the vertex normals point to (outward)
        given = out["normal"].reshape(-1, 3, 3).sum(axis=1)
        face *= np.where((face * given).sum(axis=1, keepdims=True) < 0, -1.0, 1.0)
        out["normal"] = np.repeat(face, 3, axis=0)
    return out


def sphere(radius: float = 1.0, resolution: int = 48) -> np.ndarray:
    """A UV sphere of ``radius`` about the origin as pass 4's triangles (exact normals), made in
    numpy: ``resolution`` steps around and from pole to pole."""
    if not (3 <= int(resolution) <= 512):
        raise ValueError(f"resolution must be from 3 to 512, got {resolution!r}")
    from tplib.marching_cubes.passes.gen_vertices import VERTEX

    n = int(resolution)
    theta, phi = np.meshgrid(np.linspace(0, 2 * np.pi, n + 1), np.linspace(0, np.pi, n + 1))
    unit = np.stack([np.sin(phi) * np.cos(theta), np.sin(phi) * np.sin(theta), np.cos(phi)], -1)
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")   # row (phi), column (theta)
    a, b, c, d = (unit[i, j], unit[i, j + 1], unit[i + 1, j], unit[i + 1, j + 1])
    corners = np.concatenate([np.stack([a, c, d], 2), np.stack([a, d, b], 2)]).reshape(-1, 3)
    out = np.zeros(len(corners), VERTEX)
    out["position"], out["normal"], out["occlusion"] = radius * corners, corners, 1.0
    return out


def _lit_colour(color) -> tuple[float, float, float]:
    """``color`` as pass 4's base colour: the lab's lighting adds white (0.6 diffuse + 0.3
    specular) to 0.8 × the colour, so it is darkened enough for its hue to stay on the lit side."""
    if isinstance(color, str):
        text = color.strip()
        if text.startswith("#") and len(text) == 7:
            rgb = tuple(int(text[k:k + 2], 16) / 255 for k in (1, 3, 5))
        else:
            from matplotlib.colors import to_rgb

            rgb = to_rgb(text)
    else:
        rgb = tuple(float(v) for v in color)
        if len(rgb) != 3 or not all(0.0 <= v <= 1.0 for v in rgb):
            raise ValueError(f"color must be a name, '#rrggbb' or 3 floats in 0..1, got {color!r}")
    return tuple(0.5 * v for v in rgb)
