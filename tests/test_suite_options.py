"""The README's ``pytest`` runs in worker processes (pytest-xdist, pyproject's addopts), and the
way tests are shared out keeps what must stay together in one process: a notebook's cells run
in order in one kernel under nbval, and a module's JupyterLab or Chromium starts once."""
import shlex
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
TOGETHER = ("loadfile", "loadscope")  # a whole file (a notebook, a module) on one worker


def _project():
    tomllib = pytest.importorskip("tomllib")  # Python >= 3.11
    return tomllib.loads((REPO / "pyproject.toml").read_text())


def _option(args, name):
    for i, arg in enumerate(args):
        if arg == name:
            return args[i + 1]
        if arg.startswith(name + "="):
            return arg.split("=", 1)[1]
    return None


def test_workers_get_whole_files_and_xdist_comes_with_the_test_extra():
    project = _project()
    args = shlex.split(project["tool"]["pytest"]["ini_options"]["addopts"])
    workers = _option(args, "-n") or _option(args, "--numprocesses")
    assert workers is not None, "the README's run is meant to use both cores (-n 2)"
    assert _option(args, "--dist") in TOGETHER, (
        f"--dist {_option(args, '--dist')} splits a notebook's cells or a module's server over "
        f"workers: use one of {TOGETHER}")
    test_extra = project["project"]["optional-dependencies"]["test"]
    assert any(dep.startswith("pytest-xdist") for dep in test_extra), test_extra
