"""pyvista in the notebook without VTK in the kernel: a mesh drawn by the browser (vtk.js),
turned by dragging and zoomed by the wheel, and pyvista's filters run on it.

The route, offline
------------------
pyvista 0.49 draws in the browser through trame-pyvista, whose trame-vtklocal downloads a
WebAssembly bundle the first time it runs: not here (no network at run time).  The route taken
is the one pyvista's ``html`` backend took before it: the scene is written by trame-vtk's
serializers (what ``VtkLocalView.export`` writes, the vtksz file) and embedded in trame-vtk's
standalone vtk.js page (``trame_vtk.tools.vtksz2html``), shown in an ``<iframe srcdoc>``.  The
page holds vtk.js and the mesh: the browser loads nothing else, and no server or socket is
opened for it.

VTK stays out of the kernel
---------------------------
Each call runs in a child process (``python -m tplib.display.pyvista_view DIR``): the mesh goes
to it as numpy arrays in a temporary folder, pyvista wraps it there, and only the page and the
printed text come back; the child exits, its memory with it.  The scene is VTK's mapper, actor,
renderer and window of ``vtkRenderingCore``, the classes ``pyvista.Plotter.add_mesh`` fills, made
without the plotter: the plotter loads matplotlib and opens an OpenGL context (llvmpipe) that a
page drawn by the browser does not need, about 120 MiB more (``benchmarks/bench_class.py``).

Where pyvista or trame-vtk is not installed, or the child fails, :func:`pyvista_view` says why
and shows the lab's orbit view (:func:`tplib.display.view3d.show`) instead.

>>> lesson.pyvista_view(mesh, scalars="normal")                       # doctest: +SKIP
>>> print(lesson.in_pyvista(mesh, "print(mesh.area)"))                  # doctest: +SKIP
"""
from __future__ import annotations

import html
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
import traceback
from pathlib import Path

import numpy as np

from tplib.i18n import _

REQUIRED = ("pyvista", "trame_vtk")  #: what the child imports (pip names: pyvista, trame-vtk)
SCALARS = ("occlusion", "normal")  #: what colours the mesh: occlusion in grey, normals as RGB
CHILD_TIMEOUT_S = 300
CODE_NAME = "<your pyvista code>"


def empty_text() -> str:
    """What the view and the filter say of a mesh without triangles (nothing is run)."""
    return _("The mesh has no triangles: nothing for pyvista to draw or measure.")


def missing() -> list[str]:
    """The packages of :data:`REQUIRED` that this Python cannot import (none imported here)."""
    return [name for name in REQUIRED if importlib.util.find_spec(name) is None]


class BrowserView:
    """A mesh drawn by vtk.js in the browser: the standalone page in an ``<iframe srcdoc>``.

    Attributes
    ----------
    page : str
        The whole HTML page (vtk.js and the mesh, nothing fetched).
    size : (int, int)
        The frame's width and height in CSS pixels.
    numbers : dict
        What pyvista counted in the child: ``points``, ``triangles``, ``area``, ``volume``.
    title : str or None
    """

    def __init__(self, page: str, size, numbers: dict, title: str | None = None):
        self.page, self.size, self.numbers, self.title = page, tuple(size), dict(numbers), title

    def caption(self) -> str:
        """One line under the frame: what is drawn and how to turn it."""
        return _("pyvista mesh, drawn by vtk.js in the browser: {points} points, {triangles} "
                 "triangles; drag to turn it, the wheel zooms.").format(**self.numbers)

    def _repr_html_(self) -> str:
        width, height = self.size
        heading = f"<b>{html.escape(self.title)}</b><br>" if self.title else ""
        return (f'<div class="tplib-pyvista-view">{heading}'
                f'<iframe sandbox="allow-scripts" style="width:{width}px;height:{height}px;'
                f'border:1px solid #ccc" srcdoc="{html.escape(self.page, quote=True)}"></iframe>'
                f"<div>{html.escape(self.caption())}</div></div>")


def pyvista_view(mesh, *, scalars: str = "occlusion", size=(480, 360), title: str | None = None,
                 yaw: float = 30.0, pitch: float = 25.0):
    """Show ``mesh`` in a pyvista view drawn by the browser, coloured by ``scalars``.

    Parameters
    ----------
    mesh : WeldedMesh or ndarray of VERTEX
        A surface of the lab (:func:`tplib.marching_cubes.mesh.welded_mesh`, or gen_vertices'
        triangles), with its normals and occlusion.
    scalars : {"occlusion", "normal"}
        The point scalars that colour it: the occlusion in grey (0 black, 1 white), or the
        normal as a colour (x, y, z → red, green, blue, from -1..1 to 0..255).
    size : (int, int)
        The frame's width and height in CSS pixels, 64 to 2048.
    title : str, optional
        A line above the frame.
    yaw, pitch : float
        The first camera, in degrees about the mesh's centre.

    Returns
    -------
    BrowserView, tplib.display.orbit.OrbitView or IPython.display.HTML
        The browser's view; where pyvista or trame-vtk is missing or the child failed, the lab's
        orbit view of the same mesh under a line saying why; for a mesh without triangles, that
        line alone (:func:`empty_text`).
    """
    if scalars not in SCALARS:
        raise ValueError(_("scalars must be one of {allowed}, got {value!r}").format(
            allowed=", ".join(SCALARS), value=scalars))
    size = _size(size)
    from tplib.validate import finite

    request = {"view": {"scalars": scalars, "size": list(size), "yaw": finite("yaw", yaw),
                        "pitch": finite("pitch", pitch)}}
    arrays = mesh_arrays(mesh)
    if not len(arrays["triangles"]):
        from IPython.display import HTML

        return HTML(f'<div class="tplib-pyvista-empty">{html.escape(empty_text())}</div>')
    absent = missing()
    if absent:
        return _orbit_instead(mesh, _("The pyvista view needs {names}, not installed in this "
                                      "Python (pip install \"tplib[lab]\"): the lab's orbit view "
                                      "instead.").format(names=", ".join(absent)), size, title)
    try:
        result, page = _run_child(arrays, request)
    except RuntimeError as exc:
        return _orbit_instead(mesh, _("The pyvista view could not be made ({reason}): the lab's "
                                      "orbit view instead.").format(reason=exc), size, title)
    return BrowserView(page, size, result["numbers"], title)


def in_pyvista(mesh, code: str) -> str:
    """Run ``code`` with pyvista on ``mesh`` in a child process; return what it printed.

    Parameters
    ----------
    mesh : WeldedMesh or ndarray of VERTEX
        Given to ``code`` as ``mesh``, a ``pyvista.PolyData`` with the point arrays ``Normals``
        and ``occlusion``; ``pv`` (pyvista) and ``np`` (numpy) are imported.
    code : str
        Python using pyvista: a filter (``mesh.clip``, ``mesh.slice``), ``mesh.area``,
        ``mesh.volume``... and ``print`` what it measures.

    Returns
    -------
    str
        What ``code`` printed, or, where pyvista is not installed or the mesh has no triangles,
        a sentence saying so.

    Raises
    ------
    ValueError
        ``code`` failed: the error and the line of ``code`` it came from.
    """
    if not isinstance(code, str) or not code.strip():
        raise ValueError(_("code must be Python using pyvista (a str), got {value!r}").format(
            value=code))
    arrays = mesh_arrays(mesh)
    if not len(arrays["triangles"]):
        return empty_text()
    absent = missing()
    if absent:
        return _("This cell runs pyvista, which needs {names}, not installed in this Python "
                 "(pip install \"tplib[lab]\").").format(names=", ".join(absent))
    result, _page = _run_child(arrays, {"code": code})
    if result.get("error") and result.get("line"):
        raise ValueError(_("Your pyvista code failed on its line {line} ({source}): "
                           "{error}").format(**result))
    if result.get("error"):
        raise ValueError(_("Your pyvista code failed: {error}").format(**result))
    return result["printed"]


# ---- the kernel's side ----------------------------------------------------------------------

def _size(size) -> tuple[int, int]:
    try:
        width, height = (int(v) for v in size)
    except (TypeError, ValueError):
        raise ValueError(_("size must be (width, height) in pixels, got {value!r}").format(
            value=size)) from None
    if not (64 <= width <= 2048 and 64 <= height <= 2048):
        raise ValueError(_("size must be from 64 to 2048 pixels each way, got {value!r}").format(
            value=size))
    return width, height


def mesh_arrays(mesh) -> dict:
    """``mesh`` as the arrays the child reads: ``points``, ``triangles``, ``normals``,
    ``occlusion`` (a WeldedMesh as it is, gen_vertices' triangles three points each)."""
    from tplib.display.view3d import surface_vertices
    from tplib.marching_cubes.mesh import WeldedMesh

    if isinstance(mesh, WeldedMesh):
        points, normals, occlusion = mesh.points, mesh.normals, mesh.occlusion
        triangles = mesh.triangles
    else:
        soup = surface_vertices(mesh)
        points, normals, occlusion = soup["position"], soup["normal"], soup["occlusion"]
        triangles = np.arange(len(soup)).reshape(-1, 3)
    return {"points": np.asarray(points, np.float32), "normals": np.asarray(normals, np.float32),
            "occlusion": np.asarray(occlusion, np.float32),
            "triangles": np.asarray(triangles, np.int64)}


def _run_child(arrays: dict, request: dict) -> tuple[dict, str]:
    """Run the child on the mesh's ``arrays`` (:func:`mesh_arrays`) and ``request``; return its
    result and its page ("" if none)."""
    with tempfile.TemporaryDirectory(prefix="tplib-pyvista-") as folder:
        folder = Path(folder)
        np.savez(folder / "mesh.npz", **arrays)
        (folder / "request.json").write_text(json.dumps(request))
        env = {**os.environ, "VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow"}
        try:
            done = subprocess.run([sys.executable, "-m", "tplib.display.pyvista_view",
                                   str(folder)], capture_output=True, text=True, env=env,
                                  timeout=CHILD_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            raise RuntimeError(_("pyvista took longer than {seconds} s").format(
                seconds=CHILD_TIMEOUT_S)) from None
        answer = folder / "result.json"
        if done.returncode != 0 or not answer.is_file():
            last = (done.stderr.strip().splitlines()
                    or [_("exit status {code}").format(code=done.returncode)])
            raise RuntimeError(last[-1])
        page = folder / "view.html"
        return json.loads(answer.read_text()), (page.read_text() if page.is_file() else "")


def _orbit_instead(mesh, reason: str, size, title):
    """The lab's orbit view of ``mesh`` under ``reason``."""
    import ipywidgets as w

    from tplib.display.view3d import show

    view = show(mesh, window_size=size, smooth_shading=True, title=title)
    note = w.HTML(f'<div class="tplib-pyvista-fallback"><i>{html.escape(reason)}</i></div>')
    view.widget.children = (note, *view.widget.children)
    view.view.owned.append(note)
    view.reason = reason
    return view


# ---- the child's side: VTK lives and dies here ----------------------------------------------

def _polydata(arrays):
    """The mesh as a ``pyvista.PolyData`` with its ``Normals`` (active) and ``occlusion``."""
    import pyvista as pv

    triangles = arrays["triangles"]
    faces = np.column_stack([np.full(len(triangles), 3, np.int64), triangles]).ravel()
    mesh = pv.PolyData(arrays["points"], faces)
    mesh.point_data["Normals"] = arrays["normals"]
    mesh.point_data.active_normals_name = "Normals"
    mesh.point_data["occlusion"] = arrays["occlusion"]
    return mesh


def _scene(mesh, scalars: str, size, yaw: float, pitch: float):
    """The render window of ``mesh`` coloured by ``scalars`` (no OpenGL context is made)."""
    from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction, vtkLight,
                                             vtkPolyDataMapper, vtkRenderer, vtkRenderWindow)

    mapper = vtkPolyDataMapper()
    mapper.SetInputData(mesh)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.ScalarVisibilityOn()
    if scalars == "normal":
        colours = np.clip((mesh.point_data["Normals"] * 0.5 + 0.5) * 255, 0, 255)
        mesh.point_data["normal colour"] = colours.astype(np.uint8)
        mapper.SelectColorArray("normal colour")
        mapper.SetColorModeToDirectScalars()
    else:
        grey = vtkColorTransferFunction()
        grey.AddRGBPoint(0.0, 0.05, 0.05, 0.05)
        grey.AddRGBPoint(1.0, 1.0, 1.0, 1.0)
        mapper.SetLookupTable(grey)
        mapper.SelectColorArray("occlusion")
        mapper.SetScalarRange(0.0, 1.0)
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(0.32, 0.34, 0.43)   # pyvista's default background
    light = vtkLight()
    light.SetLightTypeToHeadlight()
    renderer.AddLight(light)
    camera = renderer.GetActiveCamera()
    renderer.ResetCamera(mesh.bounds)
    camera.Azimuth(yaw)
    camera.Elevation(pitch)
    camera.OrthogonalizeViewUp()
    renderer.ResetCamera(mesh.bounds)
    window = vtkRenderWindow()
    window.AddRenderer(renderer)
    window.SetSize(*size)
    return window


def _page(window) -> str:
    """The standalone vtk.js page of ``window``: trame-vtk's serializers (what
    ``VtkLocalView.export`` writes) embedded by ``trame_vtk.tools.vtksz2html``."""
    import io
    import zipfile

    import trame_vtk.modules.vtk.serializers as serializers
    from trame_vtk.tools.vtksz2html import write_html

    serializers.initialize_serializers()
    context = serializers.SynchronizationContext()
    context.set_ignore_last_dependencies(True)
    window_id = serializers.reference_id(window)
    scene = serializers.serialize(None, window, window_id, context, 1)
    camera = window.GetRenderers().GetFirstRenderer().GetActiveCamera()
    scene["extra"] = {"vtkRefId": window_id, "centerOfRotation": camera.GetFocalPoint(),
                      "camera": serializers.reference_id(camera)}
    hashes = {}
    for entry in serializers.extract_array_hash(scene):
        key = entry["hash"]
        hashes[key] = {**entry, "content": context.get_cached_data_array(key, False)}
    packed = io.BytesIO()
    with zipfile.ZipFile(packed, "w") as vtksz:
        vtksz.writestr("index.json", json.dumps({"hashes": hashes, "scene": scene}),
                       compress_type=zipfile.ZIP_DEFLATED)
    out = io.StringIO()
    write_html(packed.getvalue(), out)
    return out.getvalue()


def _run_code(mesh, code: str) -> dict:
    """Run ``code`` with ``mesh``, ``pv`` and ``np``: what it printed, and where it failed, the
    error, its line of ``code`` (from 1) and that line's text."""
    import contextlib
    import io

    import pyvista as pv

    printed = io.StringIO()
    try:
        compiled = compile(code, CODE_NAME, "exec")
        with contextlib.redirect_stdout(printed):
            exec(compiled, {"mesh": mesh, "pv": pv, "np": np})
    except Exception as exc:  # the student's code: say what and where, keep what it printed
        lines = [frame.lineno for frame in traceback.extract_tb(exc.__traceback__)
                 if frame.filename == CODE_NAME]
        if isinstance(exc, SyntaxError):
            lines = [exc.lineno]
        line = lines[-1] if lines and lines[-1] else None
        return {"printed": printed.getvalue(), "error": f"{type(exc).__name__}: {exc}",
                "line": line, "source": code.splitlines()[line - 1].strip() if line else ""}
    return {"printed": printed.getvalue(), "error": None}


def main(argv=None) -> int:
    """The child: read ``DIR/mesh.npz`` and ``DIR/request.json``, write ``DIR/result.json``
    (and ``DIR/view.html`` for a view)."""
    folder = Path((argv or sys.argv[1:])[0])
    request = json.loads((folder / "request.json").read_text())
    with np.load(folder / "mesh.npz") as data:
        mesh = _polydata({key: data[key] for key in data.files})
    if "code" in request:
        result = _run_code(mesh, request["code"])
    else:
        view = request["view"]
        page = _page(_scene(mesh, view["scalars"], view["size"], view["yaw"], view["pitch"]))
        (folder / "view.html").write_text(page)
        result = {"numbers": {"points": mesh.n_points, "triangles": mesh.n_cells,
                              "area": float(mesh.area), "volume": float(mesh.volume)}}
    (folder / "result.json").write_text(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
