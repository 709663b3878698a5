"""VTK (pyvista) loads only when a 3D view or a mesh is made: it is about 60 MiB of
a kernel that may never show one, so no module a notebook imports loads it, and neither do
the lab's pictures."""
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

PROBE = """
import importlib, pkgutil, sys
import tplib
names = [m.name for m in pkgutil.walk_packages(tplib.__path__, "tplib.")
         if not m.name.endswith(("__main__", "make_tables"))]   # make_tables: VTK by design
for name in names:
    importlib.import_module(name)
import tplib.marching_cubes as mc, tplib.parallax as px
mc.picture(mc.SPHERE, bounds=((-1.2,) * 3, (1.2,) * 3), cells=16, size=(32, 32))
px.render("normal", size=32)
loaded = sorted(m for m in sys.modules if m.split(".")[0] in ("pyvista", "vtk", "vtkmodules"))
print(len(names), "modules;", "vtk:", loaded[:3])
mc.extract(mc.SPHERE, bounds=((-1.2,) * 3, (1.2,) * 3), cells=8)
print("after a mesh:", "pyvista" in sys.modules)
"""


def test_no_module_or_picture_loads_vtk_until_a_mesh_is_made():
    out = subprocess.run([sys.executable, "-c", PROBE], cwd=REPO, capture_output=True, text=True,
                         timeout=300, env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin",
                                           "LP_NUM_THREADS": "1"})
    assert out.returncode == 0, out.stderr[-2000:]
    first, second = out.stdout.strip().splitlines()[-2:]
    count = int(first.split()[0])
    assert count > 40, first  # the walk found the package's modules
    assert first.endswith("vtk: []"), f"imported before any 3D view or mesh: {first}"
    assert second == "after a mesh: True"  # the probe would see VTK once it is loaded
