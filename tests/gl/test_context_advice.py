"""The doctor's advice is derived from what it measured (tplib.gl.environment): a variable
that changes what Mesa offers is named as the cause, an x11 backend without a display gets its
own advice, packages are advised only for a library that does not load; a context without
compute shaders runs the marching cubes on the transform-feedback path, and says so."""
import os
import subprocess
import sys

import pytest

from full_tables import sampled
from tplib.gl import environment

OURS = ("DISPLAY", "TPLIB_GL_BACKEND", *environment.OVERRIDES)


def _run(args, **env):
    environ = {k: v for k, v in os.environ.items() if k not in OURS}
    environ.update(env)
    return subprocess.run([sys.executable, *args], capture_output=True, text=True,
                          env=environ, timeout=300)


def _doctor(**env):
    return _run(["-m", "tplib", "doctor"], **env)


# (variables set, what the failure's advice must name); each leaves no 4.3 context
CAUSES = [
    ({"MESA_GLSL_VERSION_OVERRIDE": "420"}, "MESA_GLSL_VERSION_OVERRIDE=420"),
    ({"MESA_EXTENSION_OVERRIDE": "-GL_ARB_compute_shader"},
     "MESA_EXTENSION_OVERRIDE=-GL_ARB_compute_shader"),
    ({"GALLIUM_DRIVER": "softpipe"}, "GALLIUM_DRIVER=softpipe"),
    ({"MESA_GL_VERSION_OVERRIDE": "3.3"}, "MESA_GL_VERSION_OVERRIDE=3.3"),
    ({"__EGL_VENDOR_LIBRARY_FILENAMES": "/nonexistent/egl_vendor.json"},
     "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json"),
    ({"TPLIB_GL_BACKEND": "x11"}, "DISPLAY is not set"),
]


@pytest.mark.parametrize("case", sampled(CAUSES, 3, ids=[c[1].split("=")[0] for c in CAUSES]))
def test_the_failure_names_its_own_cause_not_the_install_hint(case):
    env, words = case
    proc = _doctor(**env)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert words in proc.stdout and "Traceback" not in proc.stderr, proc.stdout
    assert "apt-get install" not in proc.stdout  # the libraries are installed: no help there
    if "TPLIB_GL_BACKEND" not in env:
        assert f"unset {words.split('=')[0]}" in proc.stdout  # what to do, by name


def test_packages_are_advised_only_for_a_library_that_does_not_load(monkeypatch):
    for name in environment.OVERRIDES:
        monkeypatch.delenv(name, raising=False)
    assert environment.missing_libraries() == []
    installed = environment.failure_advice("egl", "3.3 (Core Profile) Mesa, softpipe")
    assert "apt-get" not in installed and "offers OpenGL 3.3" in installed
    monkeypatch.setitem(environment.LIBRARIES, "libtplib_missing.so.9",
                        ("libtplib-missing9", "tplib-missing"))
    missing = environment.failure_advice("egl")
    assert "do not load: libtplib_missing.so.9" in missing
    assert "sudo apt-get install libtplib-missing9\n" in missing and "libegl1" not in missing


def test_an_x11_backend_without_a_display_gets_its_own_advice(monkeypatch):
    for name in environment.OVERRIDES:
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("DISPLAY", ":7")
    assert "DISPLAY=:7 could not be used" in environment.failure_advice("x11")


NO_COMPUTE = {"MESA_EXTENSION_OVERRIDE": "-GL_ARB_compute_shader",
              "MESA_GL_VERSION_OVERRIDE": "4.5"}  # a 4.5 context that makes no compute shader

PATHS = """
import warnings
import numpy as np
import tplib.gl as gl, tplib.marching_cubes as mc
B = ((-1.2,) * 3, (1.2,) * 3)
print("COMPUTE", gl.limits().compute_shaders)
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    auto = mc.extract("1.0 - length(ws)", bounds=B, cells=24)  # 'auto': compute above 16^3
    asked = mc.extract("1.0 - length(ws)", bounds=B, cells=24,
                       options=mc.SurfaceOptions(method="compute"))
told = [str(w.message) for w in caught if w.category.__name__ == "NoComputeWarning"]
print("TOLD", len(told), told[0] if told else "-")
tf = mc.extract("1.0 - length(ws)", bounds=B, cells=24,
                options=mc.SurfaceOptions(method="transform_feedback"))
print("SAME", np.array_equal(auto.points, tf.points) and np.array_equal(asked.points, tf.points),
      len(tf.points))
try:
    mc.extract("1.0 / 0.0", bounds=B, cells=4)
except ValueError as exc:
    print("REFUSED", str(exc)[:40])
"""


@pytest.mark.gl
def test_without_compute_shaders_the_marching_cubes_take_transform_feedback_and_say_so():
    proc = _run(["-c", PATHS], **NO_COMPUTE)
    assert proc.returncode == 0, proc.stderr[-3000:]
    out = dict(line.split(" ", 1) for line in proc.stdout.splitlines())
    assert out["COMPUTE"] == "False"
    count, told = out["TOLD"].split(" ", 1)
    assert count == "1" and "no compute shaders" in told and "transform-feedback path" in told
    assert "MESA_EXTENSION_OVERRIDE=-GL_ARB_compute_shader" in told
    same, points = out["SAME"].split()
    assert same == "True" and int(points) > 0
    assert out["REFUSED"].startswith("your density is NaN or infinite")


@pytest.mark.full  # ~3 s: the doctor's whole run in a fresh process
def test_the_doctor_passes_without_compute_shaders_and_says_why():
    proc = _doctor(**NO_COMPUTE)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert any(line.split() == ["compute", "shaders", "no"] for line in proc.stdout.splitlines())
    assert "NOTE: this OpenGL has no compute shaders" in proc.stdout
    assert "MESA_EXTENSION_OVERRIDE=-GL_ARB_compute_shader" in proc.stdout and "OK" in proc.stdout
