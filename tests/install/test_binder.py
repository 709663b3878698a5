"""binder/ as repo2docker reads it: the repository installed with its lab extra, Mesa's EGL
packages, and the offscreen environment set by ``start`` before the server runs."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
BINDER = REPO / "binder"


def test_requirements_install_this_repository_with_an_existing_extra():
    lines = [l.strip() for l in (BINDER / "requirements.txt").read_text().splitlines()
             if l.strip() and not l.startswith("#")]
    assert lines == ["-e .[lab]"]
    tomllib = pytest.importorskip("tomllib")  # Python >= 3.11
    extras = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]["optional-dependencies"]
    assert "lab" in extras and any(d.startswith("jupyterlab") for d in extras["lab"])


def test_apt_has_mesa_egl():
    packages = set((BINDER / "apt.txt").read_text().split())
    assert {"libegl1", "libegl-mesa0", "libgl1", "libgl1-mesa-dri", "libgbm1"} <= packages


def test_start_sets_offscreen_environment_and_runs_the_command(tmp_path):
    probe = ("import json, os; print(json.dumps({k: os.environ.get(k) for k in "
             "('VTK_DEFAULT_OPENGL_WINDOW', 'PYVISTA_OFF_SCREEN', 'MESA_SHADER_CACHE_DIR')}))")
    out = subprocess.run(["bash", str(BINDER / "start"), sys.executable, "-c", probe],
                         env={"HOME": str(tmp_path), "PATH": "/usr/bin:/bin"},
                         capture_output=True, text=True, check=True)
    env = json.loads(out.stdout)
    assert env["VTK_DEFAULT_OPENGL_WINDOW"] == "vtkEGLRenderWindow"
    assert env["PYVISTA_OFF_SCREEN"] == "true"
    # tplib makes each process's Mesa cache (test_shader_cache_named_by_binder_would_stay_empty)
    assert env["MESA_SHADER_CACHE_DIR"] is None


@pytest.mark.gl
@pytest.mark.full  # a kernel's worth of imports in a fresh process (pyvista, tplib)
def test_shader_cache_named_by_binder_would_stay_empty(tmp_path):
    """Why binder/ names no MESA_SHADER_CACHE_DIR: with one set, a kernel that draws with tplib
    and then with pyvista writes nothing there (tplib gave the process its own cache)."""
    named = tmp_path / "mesa_shader_cache"
    named.mkdir()
    code = ("import os, pyvista as pv, tplib.parallax as px\n"
            "px.render('pom', size=32)\n"
            "p = pv.Plotter(off_screen=True, window_size=(32, 32)); p.add_mesh(pv.Sphere())\n"
            "p.screenshot(return_img=True); p.close()\n"
            "d = os.environ['MESA_SHADER_CACHE_DIR']\n"
            "print(d, sum(len(f) for _, _, f in os.walk(d)))\n")
    env = {**os.environ, "MESA_SHADER_CACHE_DIR": str(named), "PYTHONPATH": str(REPO),
           "VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow", "PYVISTA_OFF_SCREEN": "true"}
    env.pop("MESA_SHADER_CACHE_DISABLE", None)
    env.pop("TPLIB_PRIVATE_SHADER_CACHE", None)
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         timeout=120, check=True).stdout.split()
    used, entries = out[-2], int(out[-1])
    assert used != str(named) and entries > 0, out  # the process's own cache got the shaders
    assert list(named.iterdir()) == []
