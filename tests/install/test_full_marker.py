"""The ``full`` marker: the default run skips it, saying why; CI=true and TPLIB_FULL_TESTS=1
run it (tests/conftest.py), and full_tables.sampled keeps one case in ``keep`` by default."""
import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import pytest

from full_tables import sampled

TESTS = Path(__file__).resolve().parents[1]


def _tests_conftest():
    """tests/conftest.py as a module of its own (the name 'conftest' is the root one's too)."""
    spec = importlib.util.spec_from_file_location("tests_conftest", TESTS / "conftest.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module

PROBE = """import pytest
from full_tables import sampled

@pytest.mark.full
def test_slow():
    pass

@pytest.mark.parametrize("n", sampled(range(6), keep=3))
def test_table(n):
    pass
"""


def _run(tmp_path, **env):
    (tmp_path / "test_probe.py").write_text(PROBE)
    environ = {k: v for k, v in os.environ.items() if k not in ("CI", "TPLIB_FULL_TESTS")}
    environ.update(env, PYTHONPATH=os.pathsep.join([str(TESTS), str(TESTS.parent)]),
                   PYTEST_DISABLE_PLUGIN_AUTOLOAD="1")  # the probe needs no plugin (nbval: 5 s)
    proc = subprocess.run([sys.executable, "-m", "pytest", "-p", "conftest", "-rs", "-q",
                           "-p", "no:cacheprovider", "--rootdir", str(tmp_path),
                           str(tmp_path / "test_probe.py")],
                          capture_output=True, text=True, cwd=tmp_path, env=environ, timeout=120)
    return proc.stdout


def test_the_default_run_skips_full_tests_and_says_why(tmp_path):
    out = _run(tmp_path)
    assert "2 passed, 5 skipped" in out, out
    assert "TPLIB_FULL_TESTS=1" in out  # the reason, printed by -rs


@pytest.mark.parametrize("env, full", [
    ({}, False), ({"CI": "true"}, True), ({"CI": "TRUE"}, True), ({"TPLIB_FULL_TESTS": "1"}, True),
    ({"CI": "false", "TPLIB_FULL_TESTS": "0"}, False),
])
def test_full_tests_run_in_ci_or_when_asked(monkeypatch, env, full):
    monkeypatch.delenv("CI", raising=False)
    monkeypatch.delenv("TPLIB_FULL_TESTS", raising=False)
    for name, value in env.items():
        monkeypatch.setenv(name, value)
    assert _tests_conftest().run_full_tests() is full


def test_sampled_keeps_every_keep_th_case():
    params = sampled("abcdefg", keep=3, ids=list("ABCDEFG"))
    kept = [p.values[0] for p in params if not p.marks]
    assert kept == ["a", "d", "g"]
    assert [p.id for p in params] == list("ABCDEFG")
    assert all(m.name == "full" for p in params if p.marks for m in p.marks)
    with pytest.raises(ValueError, match="keep"):
        sampled("ab", keep=0)
