"""The README's ``pytest`` runs in worker processes (pytest-xdist, pyproject's addopts), and the
way tests are shared out keeps what must stay together in one process: a notebook's cells run
in order in one kernel under nbval, and a module's JupyterLab or Chromium starts once; and a
notebook's kernel that lost a port to another process at its start is started again."""
import shlex
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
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


def _root_conftest():
    """The repository's conftest.py as a module of its own (pytest has it as 'conftest')."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("root_conftest", REPO / "conftest.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_notebook_kernel_that_died_at_start_is_started_again(monkeypatch):
    nbval_kernel = pytest.importorskip("nbval.kernel")
    outcomes = []

    def start(**kwargs):
        outcome = outcomes.pop(0)
        if isinstance(outcome, Exception):
            raise outcome
        return outcome

    monkeypatch.setattr(nbval_kernel, "start_new_kernel", start)
    module = _root_conftest()  # wraps the stand-in
    retry = nbval_kernel.start_new_kernel
    assert retry is not start
    outcomes[:] = [RuntimeError("Kernel died before replying to kernel_info"), ("km", "kc")]
    assert retry(kernel_name="python3") == ("km", "kc") and not outcomes
    outcomes[:] = [RuntimeError("Kernel didn't respond in 60 seconds"), ("km", "kc")]
    with pytest.raises(RuntimeError, match="respond"):  # a slow kernel is not started twice
        retry(kernel_name="python3")
    outcomes[:] = [RuntimeError("Kernel died")] * module.KERNEL_STARTS + [("km", "kc")]
    with pytest.raises(RuntimeError, match="died"):
        retry(kernel_name="python3")
    assert outcomes == [("km", "kc")]
