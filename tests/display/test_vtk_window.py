"""Importing tplib picks VTK's EGL window, so pyvista prints no "bad X server connection"
into cell outputs on a machine with no display (the issue's hazard list, item 5)."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PLOT = ("import pyvista as pv\n"
        "p = pv.Plotter(off_screen=True, window_size=(32, 32))\n"
        "p.add_mesh(pv.Sphere()); p.screenshot(); p.close()\n")


def _run(prelude: str) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "VTK_DEFAULT_OPENGL_WINDOW")}
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")]))
    return subprocess.run([sys.executable, "-c", prelude + PLOT], capture_output=True, text=True,
                          env=env, timeout=120)


@pytest.mark.full  # ~17 s: a fresh process importing VTK
def test_importing_tplib_first_silences_vtks_x_warning():
    pytest.importorskip("pyvista")
    control = _run("")
    if "bad X server connection" not in control.stdout + control.stderr:
        pytest.skip("this VTK does not try X11 without a display: nothing to silence here")
    with_tplib = _run("import tplib\n")
    assert with_tplib.returncode == 0, with_tplib.stderr
    assert "bad X server connection" not in with_tplib.stdout + with_tplib.stderr
