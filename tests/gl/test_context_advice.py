"""A context that cannot be made gets advice for its own cause: an
x11 backend without a display and MESA_GL_VERSION_OVERRIDE are not fixed by installing EGL."""
import os
import subprocess
import sys

import pytest

from tplib.gl import context


def _doctor(**env):
    environ = {k: v for k, v in os.environ.items()
               if k not in ("DISPLAY", "MESA_GL_VERSION_OVERRIDE", "TPLIB_GL_BACKEND")}
    environ.update(env)
    return subprocess.run([sys.executable, "-m", "tplib", "doctor"], capture_output=True,
                          text=True, env=environ, timeout=300)


@pytest.mark.parametrize("env, words", [
    ({"MESA_GL_VERSION_OVERRIDE": "3.3"}, "MESA_GL_VERSION_OVERRIDE=3.3 is set"),
    ({"TPLIB_GL_BACKEND": "x11"}, "DISPLAY is not set"),
])
def test_the_failure_gets_its_own_advice_not_the_install_hint(env, words):
    proc = _doctor(**env)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert words in proc.stdout and "Traceback" not in proc.stderr
    assert "apt-get install" not in proc.stdout  # installing EGL would change nothing


def test_without_either_the_install_hint_stays(monkeypatch):
    monkeypatch.delenv("MESA_GL_VERSION_OVERRIDE", raising=False)
    assert context.failure_advice("egl") == context.INSTALL_HINT
    monkeypatch.setenv("DISPLAY", ":7")
    assert "DISPLAY=:7 could not be used" in context.failure_advice("x11")
