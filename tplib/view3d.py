"""3D views of meshes in notebooks, with the pyvista backend picked for the situation.

========== ====================================================== =========================
backend    what the student gets                                  when tplib picks it
========== ====================================================== =========================
``html``   an interactive vtk.js scene embedded in the page; no   a live Jupyter kernel with
           server, so it works on Binder too                      trame-vtk installed
``static`` a PNG rendered offscreen                               no kernel, nbval, or no
                                                                  trame-vtk
``trame``  VTK rendering streamed from a trame server; needs a    only when asked for
           port and, on Binder, jupyter-server-proxy
========== ====================================================== =========================

``TPLIB_3D_BACKEND`` overrides the choice (the test suite sets ``static``).  VTK draws with its
own EGL window; tplib's GL layer lives on its own thread, so pyvista plots never disturb the
lab's pictures (see :mod:`tplib.gl.context`).
"""
from __future__ import annotations

import importlib.util
import os

import tplib  # noqa: F401  (sets VTK's offscreen window before pyvista loads)
from tplib._memory import give_back

BACKENDS = ("html", "static", "trame")


def backend() -> str:
    """The pyvista Jupyter backend tplib uses here (see the module docstring)."""
    chosen = os.environ.get("TPLIB_3D_BACKEND", "").strip().lower()
    if chosen:
        if chosen not in BACKENDS:
            raise ValueError(f"TPLIB_3D_BACKEND={chosen!r}: choose one of {BACKENDS}")
        return chosen
    if _in_kernel() and importlib.util.find_spec("trame_vtk") is not None:
        return "html"
    return "static"


def describe() -> str:
    """One sentence for a notebook: which backend draws the 3D views, and why."""
    return {
        "html": "3D views: pyvista 'html' backend — an interactive vtk.js scene in the page, "
                "no server needed (drag to rotate, scroll to zoom).",
        "static": "3D views: pyvista 'static' backend — a PNG rendered offscreen (no live "
                  "frontend here, e.g. under nbval; in JupyterLab the views are interactive).",
        "trame": "3D views: pyvista 'trame' backend — rendered by a trame server and streamed.",
    }[backend()]


def _in_kernel() -> bool:
    try:
        from IPython import get_ipython
    except ImportError:
        return False
    shell = get_ipython()
    return shell is not None and getattr(shell, "kernel", None) is not None


def plotter(window_size=(640, 420)):
    """An offscreen pyvista plotter sized for a notebook cell."""
    import pyvista as pv

    return pv.Plotter(off_screen=True, notebook=_in_kernel(), window_size=list(window_size))


def show(mesh, *, window_size=(640, 420), title: str | None = None, **add_mesh_kwargs):
    """Show ``mesh`` (a pyvista dataset, or a prepared ``pyvista.Plotter``) in the notebook.

    Parameters
    ----------
    mesh : pyvista.DataSet or pyvista.Plotter
    window_size : (int, int)
    title : str, optional
        Text drawn in the upper left corner.
    **add_mesh_kwargs
        Passed to ``Plotter.add_mesh`` (``scalars=``, ``color=``, ``show_edges=``, ...).

    Returns
    -------
    None or widget
        What pyvista's ``show`` returns for the :func:`backend` in use (it displays the view).
        Except with ``trame`` (a live view), the plotter is closed once shown, a prepared one
        too.
    """
    import pyvista as pv

    chosen = backend()
    if chosen == "html":
        _without_vtk_wasm()
    pl = mesh if isinstance(mesh, pv.Plotter) else plotter(window_size)
    if not isinstance(mesh, pv.Plotter):
        if mesh.n_points == 0:
            pl.add_text("empty mesh: no surface", font_size=12)
        else:
            pl.add_mesh(mesh, **add_mesh_kwargs)
    if title:
        pl.add_text(title, font_size=10)
    shown = pl.show(jupyter_backend=chosen)
    if chosen != "trame":
        # the page holds the scene (html) or the picture (static) now: close the plotter, or
        # its render window and the scene's copies stay in the kernel (about 30 MiB a view)
        pl.close()
        give_back()
    return shown


def _without_vtk_wasm() -> None:
    """Keep trame-vtklocal (VTK.wasm views) out of the html backend.

    The html backend exports a vtk.js scene; to do so pyvista starts its trame server, which
    enables trame-vtklocal whenever it can be imported, and that module downloads VTK.wasm from
    gitlab.kitware.com in a background task.  Offline the task fails and its traceback (pages
    of it) lands in whichever output is open — the 3D view of notebook 05.  The vtk.js scene
    does not use VTK.wasm; pyvista skips the module when its import fails, which ``None`` in
    ``sys.modules`` makes it do.
    """
    import sys

    if "trame.widgets.vtklocal" not in sys.modules:
        sys.modules["trame.widgets.vtklocal"] = None


def screenshot(mesh, *, window_size=(480, 360), **add_mesh_kwargs):
    """A uint8 picture of ``mesh`` drawn by VTK offscreen (for figures and comparisons).

    Returns
    -------
    ndarray, shape (height, width, 3), uint8
        The plotter is closed before returning.
    """
    pl = plotter(window_size)
    try:
        pl.add_mesh(mesh, **add_mesh_kwargs)
        return pl.screenshot(return_img=True)
    finally:
        pl.close()
