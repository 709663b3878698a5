"""The pyvista view: the browser's page holds vtk.js and this very mesh, pyvista measures it in a
child process (VTK never in the caller), nothing is fetched from a network, and where pyvista
or trame-vtk cannot run the lab's orbit view comes instead, saying why."""
import base64
import io
import json
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from tplib.display import pyvista_view as pvv
from tplib.display.view3d import sphere

REPO = Path(__file__).resolve().parents[2]
needs_pyvista = pytest.mark.skipif(bool(pvv.missing()), reason=f"not installed: {pvv.missing()}")


def _scene(page: str) -> dict:
    """The vtksz scene embedded in the standalone page."""
    packed = base64.b64decode(re.search(r'const base64Str = "([^"]+)"', page).group(1))
    with zipfile.ZipFile(io.BytesIO(packed)) as vtksz:
        return json.loads(vtksz.read("index.json"))


def _arrays(scene: dict) -> dict:
    """The scene's data arrays by their vtk.js class and size."""
    out = {}
    for entry in scene["hashes"].values():
        dtype = {"Float32Array": np.float32, "Uint8Array": np.uint8, "Int32Array": np.int32,
                 "Uint32Array": np.uint32, "Float64Array": np.float64}[entry["type"]]
        out.setdefault(entry["type"], []).append(
            np.frombuffer(base64.b64decode(entry["content"]), dtype))
    return out


def _numpy_area_volume(vertices):
    p = vertices["position"].reshape(-1, 3, 3).astype(np.float64)
    area = np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1).sum() / 2
    volume = abs(np.einsum("ij,ij->i", p[:, 0], np.cross(p[:, 1], p[:, 2])).sum()) / 6
    return area, volume


@needs_pyvista
def test_the_page_holds_vtk_js_and_this_mesh_coloured_by_its_normals():
    ball = sphere(radius=2.0, resolution=12)   # positions twice the normals
    view = pvv.pyvista_view(ball, scalars="normal", size=(320, 240), title="a ball")
    assert isinstance(view, pvv.BrowserView)
    assert "OfflineLocalView" in view.page and "<script" in view.page
    arrays = _arrays(_scene(view.page))
    triples = [a.reshape(-1, 3) for a in arrays["Float32Array"] if a.size == ball.size * 3]
    assert any(np.allclose(a, ball["position"], atol=1e-6) for a in triples)   # the points
    assert any(np.allclose(a, ball["normal"], atol=1e-6) for a in triples)     # the normals
    colours = arrays["Uint8Array"][0].reshape(-1, 3)   # x, y, z -> red, green, blue
    np.testing.assert_allclose(colours, (ball["normal"] * 0.5 + 0.5) * 255, atol=1.0)
    area, volume = _numpy_area_volume(ball)
    assert view.numbers["triangles"] == len(ball) // 3
    assert view.numbers["area"] == pytest.approx(area, rel=1e-5)
    assert view.numbers["volume"] == pytest.approx(volume, rel=1e-4)
    shown = view._repr_html_()
    assert shown.count("<iframe") == 1 and 'sandbox="allow-scripts"' in shown
    assert "width:320px;height:240px" in shown and "a ball" in shown
    assert "<script" not in shown.split("srcdoc=")[1].split('"')[1]   # escaped into srcdoc


@needs_pyvista
def test_occlusion_is_a_point_scalar_through_a_grey_table():
    ball = sphere(resolution=10)
    ball["occlusion"] = np.linspace(0.0, 1.0, len(ball))
    scene = _scene(pvv.pyvista_view(ball, scalars="occlusion").page)
    occlusion = [a for a in _arrays(scene)["Float32Array"] if a.size == len(ball)]
    assert any(np.allclose(a, ball["occlusion"]) for a in occlusion)
    assert '"occlusion"' in json.dumps(scene["scene"])


@needs_pyvista
def test_a_filter_measures_the_sphere_against_the_analytic_values():
    """A clip keeps the half opposite its normal; area and volume are those of the triangles
    (numpy's, independently), below the sphere's 4πr² and 4/3πr³: the mesh is inscribed."""
    ball = sphere(radius=1.0, resolution=48)
    printed = pvv.in_pyvista(ball, """
lower = mesh.clip(normal="z", origin=(0, 0, 0))
print(mesh.area, mesh.volume, lower.points[:, 2].max(), lower.area)
""")
    area, volume, top, lower = (float(v) for v in printed.split())
    mine_area, mine_volume = _numpy_area_volume(ball)
    assert area == pytest.approx(mine_area, rel=1e-6) and volume == pytest.approx(mine_volume, rel=1e-5)
    assert 0.99 * 4 * np.pi < area < 4 * np.pi and 0.98 * 4 / 3 * np.pi < volume < 4 / 3 * np.pi
    assert top <= 1e-6 and lower == pytest.approx(area / 2, rel=0.01)


@needs_pyvista
def test_a_failing_line_of_the_code_is_named():
    with pytest.raises(ValueError, match=r"line 2 \(mesh\.no_such_filter\(\)\).*AttributeError"):
        pvv.in_pyvista(sphere(resolution=6), "n = mesh.n_points\nmesh.no_such_filter()\n")
    with pytest.raises(ValueError, match="line 1"):
        pvv.in_pyvista(sphere(resolution=6), "print(mesh.area")


def test_bad_arguments_say_what_is_allowed():
    ball = sphere(resolution=6)
    with pytest.raises(ValueError, match="occlusion, normal"):
        pvv.pyvista_view(ball, scalars="curvature")
    with pytest.raises(ValueError, match="64 to 2048"):
        pvv.pyvista_view(ball, size=(10, 400))
    with pytest.raises(ValueError, match=r"\(width, height\)"):
        pvv.pyvista_view(ball, size=300)
    with pytest.raises(ValueError, match="a str"):
        pvv.in_pyvista(ball, "")


def test_without_trame_vtk_the_orbit_view_comes_saying_why(monkeypatch):
    from tplib.display.orbit import OrbitView

    monkeypatch.setattr(pvv, "REQUIRED", (*pvv.REQUIRED, "tplib_no_such_package"))
    view = pvv.pyvista_view(sphere(resolution=8), size=(128, 96))
    assert isinstance(view, OrbitView)
    assert "tplib_no_such_package" in view.reason and "orbit view" in view.reason
    assert view.view.image.shape[:2] == (96, 128) and view.view.image.std() > 0  # a picture
    assert "tplib_no_such_package" in view.widget.children[0].value
    text = pvv.in_pyvista(sphere(resolution=8), "print(mesh.area)")
    assert "tplib_no_such_package" in text
    view.close()


@needs_pyvista
def test_when_the_child_fails_the_orbit_view_says_why(monkeypatch):
    from tplib.display.orbit import OrbitView

    monkeypatch.setattr(pvv, "CHILD_TIMEOUT_S", 0.01)
    view = pvv.pyvista_view(sphere(resolution=8), size=(128, 96))
    assert isinstance(view, OrbitView) and "0.01 s" in view.reason
    view.close()


# The caller and the child, watched: the caller never loads VTK, no socket reaches past the
# machine (Python's audit events in the child, every connect(2) of both under strace).
WATCH = """
import os, sys
with open({log!r}, "a") as f:
    f.write(f"python {{os.getpid()}}\\n")   # this Python is watched
def hook(event, args):
    if event in ("socket.connect", "socket.getaddrinfo", "socket.gethostbyname",
                 "urllib.Request", "http.client.connect"):
        with open({log!r}, "a") as f:
            f.write(f"{{event}} {{args!r}}\\n")
sys.addaudithook(hook)
"""
CALLER = """
import sys
from tplib.display.pyvista_view import in_pyvista, pyvista_view
from tplib.display.view3d import sphere
view = pyvista_view(sphere(resolution=16), scalars="occlusion")
print(type(view).__name__, len(view.page) > 100_000, in_pyvista(sphere(resolution=8), "print(mesh.n_cells)").strip())
print(sorted(m for m in sys.modules if m.split(".")[0] in ("vtk", "vtkmodules", "pyvista", "trame_vtk")))
"""


@needs_pyvista
def test_no_network_and_no_vtk_in_the_caller(tmp_path):
    (tmp_path / "sitecustomize.py").write_text(WATCH.format(log=str(tmp_path / "audit.log")))
    env = {"PATH": "/usr/bin:/bin", "PYTHONPATH": f"{tmp_path}:{REPO}", "LP_NUM_THREADS": "1",
           "HOME": str(tmp_path)}
    command = [sys.executable, "-c", CALLER]
    strace = shutil.which("strace")
    if strace:
        command = [strace, "-f", "-qq", "-e", "trace=connect,sendto,sendmsg",
                   "-o", str(tmp_path / "strace.log"), *command]
    done = subprocess.run(command, cwd=tmp_path, env=env, capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    first, loaded = done.stdout.strip().splitlines()[-2:]
    assert first == "BrowserView True 128" and loaded == "[]", done.stdout
    audit = (tmp_path / "audit.log").read_text().splitlines()
    assert len(audit) >= 3, audit   # the caller and both children were watched
    assert all(line.startswith("python ") for line in audit), audit
    if strace:
        calls = (tmp_path / "strace.log").read_text().splitlines()
        assert sum("CLD_EXITED" in line for line in calls) >= 2, calls[:5]   # children followed
        inet = [line for line in calls if "AF_INET" in line
                and not re.search(r'inet_addr\("127\.|inet_pton\(AF_INET6, "::1"', line)]
        assert not inet, inet[:5]


def test_a_mesh_without_triangles_is_said_not_run(monkeypatch):
    """The vertex buffer before list_triangles emits a record: a sentence, no child process."""
    from tplib.marching_cubes.passes.gen_vertices import VERTEX

    def no_child(*_args, **_kwargs):
        raise AssertionError("a child process was started for an empty mesh")

    monkeypatch.setattr(pvv, "_run_child", no_child)
    empty = np.zeros(0, VERTEX)
    shown = pvv.pyvista_view(empty)._repr_html_()
    assert "tplib-pyvista-empty" in shown and "no triangles" in shown
    assert pvv.in_pyvista(empty, "print(mesh.area)") == pvv.empty_text()
