"""A process forked after the first GL call (multiprocessing's default start method on Linux)
gets an error naming the 'spawn' start method at once, instead of hanging; spawn works."""
import multiprocessing
import subprocess
import sys

import pytest

pytestmark = pytest.mark.gl

FORKED = r"""
import multiprocessing, sys
import tplib.gl as gl
import tplib.marching_cubes as mc
B = ((-1.2,) * 3, (1.2,) * 3)

def work(_):
    try:
        return float(mc.build_density("1.0 - length(ws)", bounds=B, cells=2)[1, 1, 1])
    except gl.GLForkedError as exc:
        return "refused: " + str(exc)

def numpy_work(_):
    return float(mc.SPHERE is not None)

if __name__ == "__main__":
    mc.build_density("1.0 - length(ws)", bounds=B, cells=2)  # the GL thread exists now
    context = multiprocessing.get_context(sys.argv[1])
    with context.Pool(1) as pool:
        print(pool.map(work, [0])[0])
        print(pool.map(numpy_work, [0])[0])
"""


def _run(tmp_path, method):
    script = tmp_path / "forked.py"
    script.write_text(FORKED)
    proc = subprocess.run([sys.executable, str(script), method], capture_output=True, text=True,
                          timeout=120)  # a hang (the old behaviour) fails here
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc.stdout.splitlines()


@pytest.mark.skipif("fork" not in multiprocessing.get_all_start_methods(), reason="no fork")
def test_a_forked_child_is_refused_at_once_naming_spawn(tmp_path):
    gl_line, numpy_line = _run(tmp_path, "fork")
    assert gl_line.startswith("refused: ")
    assert "'spawn'" in gl_line and "get_context('spawn')" in gl_line
    assert numpy_line == "1.0"  # what needs no GL still works in the child


def test_a_spawned_child_renders(tmp_path):
    gl_line, _ = _run(tmp_path, "spawn")
    assert float(gl_line) == pytest.approx(1.0 - (3 * (1.2 * 0) ** 2) ** 0.5, abs=1e-6)
