"""Long GLSL work (a long density's compile, the first draw or dispatch that turns it into
machine code) runs with the GIL released: other threads run meanwhile, Ctrl-C reaches the
caller while the GL thread is still busy, and the next call works."""
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import tplib.gl as gl
import tplib.marching_cubes as mc
from ticker import ticking
from tplib.gl import rawgl

pytestmark = pytest.mark.gl

B = ((-1.5,) * 3, (1.5,) * 3)


def long_density(terms: int, salt: float) -> str:
    """A density of ``terms`` sines (about 31 characters each), distinct for each ``salt`` so
    that no cache has compiled it."""
    body = " + ".join(f"{1e-5 * (i + 1):.5f}*sin(ws.x*{i % 7 + 1}.0+ws.y*{i % 5}.0+{salt})"
                      for i in range(terms))
    return f"1.0 - length(ws) + {body}"


def test_other_threads_run_while_a_long_density_compiles_and_runs():
    with ticking(0.002) as ticks:  # the kernel's widget threads
        start = time.perf_counter()
        try:
            mesh = mc.extract(long_density(120, time.time() % 1), bounds=B, cells=12,
                              options=mc.SurfaceOptions(method="compute"))
        finally:
            end = time.perf_counter()
    assert len(mesh.points) > 0
    if end - start < 0.3:
        pytest.skip(f"the extraction took {1e3 * (end - start):.0f} ms: too fast to tell")
    during = sum(start < t < end for t in ticks)
    possible = (end - start) / 0.002
    # with the GIL held by the compile and the dispatch (moderngl's calls) the ticker ran
    # about once per second of GL work: a few ticks in all
    assert during > 0.2 * possible, f"{during} ticks in {end - start:.2f} s (of {possible:.0f})"


def test_precompile_makes_modernglls_compile_a_cache_hit():
    gl.limits()
    if rawgl.shader_cache_dir is None or not rawgl.mesa_driver:
        pytest.skip("no private Mesa shader cache (MESA_SHADER_CACHE_DISABLE set, or no Mesa)")
    source = textwrap.dedent(f"""\
        #version 430
        layout(local_size_x = 1) in;
        layout(std430, binding = 0) buffer Out {{ float value[]; }};
        void main() {{ vec3 ws = vec3(gl_GlobalInvocationID); value[0] = {long_density(400, 0.5)}; }}
        """)
    source += f"// {time.time()}\n"  # never compiled before

    def compile_twice(ctx):
        t0 = time.perf_counter()
        assert rawgl.precompile({"compute_shader": source}) is None
        t1 = time.perf_counter()
        shader = ctx.compute_shader(source)
        t2 = time.perf_counter()
        shader.release()
        return t1 - t0, t2 - t1

    unlocked, locked = gl.call(compile_twice)
    assert locked < 0.5 * unlocked, (unlocked, locked)


def test_precompile_reports_a_compile_error_as_moderngl_words_it():
    def both(ctx):
        bad = "#version 430\nlayout(local_size_x = 1) in;\nvoid main() { float x = ; }\n"
        ours = rawgl.precompile({"compute_shader": bad})
        try:
            ctx.compute_shader(bad)
        except Exception as exc:  # moderngl.Error
            return ours, str(exc)
        return ours, None

    ours, theirs = gl.call(both)
    if rawgl.shader_cache_dir is None or not rawgl.mesa_driver:
        assert ours is None
    else:
        assert ours.strip() == theirs.strip()


INTERRUPTED = r"""
import signal, sys, threading, time, os
import numpy as np
import tplib.gl as gl, tplib.marching_cubes as mc
from tplib.gl import context
B = ((-1.5,) * 3, (1.5,) * 3)
density = sys.argv[1]
mc.build_density("1.0 - length(ws)", bounds=B, cells=4)  # the context is up
sent = []
def interrupt():
    time.sleep(1.0)
    sent.append(time.perf_counter())
    os.kill(os.getpid(), signal.SIGINT)
threading.Thread(target=interrupt, daemon=True).start()
start = time.perf_counter()
try:
    mc.extract(density, bounds=B, cells=12, options=mc.SurfaceOptions(method="compute"))
    print("FINISHED", time.perf_counter() - start)
except KeyboardInterrupt:
    caught = time.perf_counter()
    busy = context._GL._current is not None  # the GL thread still on the interrupted job
    print("INTERRUPTED", f"{caught - sent[0]:.3f}", "busy" if busy else "idle", flush=True)
import warnings
before = time.perf_counter()
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    volume = mc.build_density("1.0 - length(ws)", bounds=B, cells=4)
print("WAITED", f"{time.perf_counter() - before:.3f}")  # for the interrupted job's last call
told = [str(w.message) for w in caught if w.category is context.DriverBusyWarning]
print("TOLD", told[0] if told else "-")
grid = np.linspace(-1.5, 1.5, 5)
x, y, z = np.meshgrid(grid, grid, grid, indexing="ij")
print("NEXT", bool(np.allclose(volume, 1.0 - np.sqrt(x * x + y * y + z * z), atol=1e-5)))
"""


def test_ctrl_c_reaches_the_caller_during_long_gl_work_and_the_next_call_works():
    # about 6 s of GL work on llvmpipe (compile, then the dispatch's machine-code compile)
    proc = subprocess.run([sys.executable, "-c", INTERRUPTED, long_density(700, 0.25)],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    lines = dict(line.split(" ", 1) for line in proc.stdout.splitlines())
    if "FINISHED" in lines:
        pytest.skip(f"the GL work ended in {lines['FINISHED']} s, before the interrupt")
    latency, state = lines["INTERRUPTED"].split()
    assert lines["NEXT"] == "True", proc.stdout  # the next call works, whenever the Ctrl-C came
    if state == "idle":  # it came in Python between two GL jobs (a quiet machine's timing)
        pytest.skip(f"the interrupt came between two GL jobs, after {latency} s: nothing to cut")
    # the interrupt did not wait for the GL job to end: the GL thread was still on it
    assert state == "busy", proc.stdout
    if float(lines["WAITED"]) > 1.0:  # a wait a student notices is said, with the time left
        told = lines["TOLD"]
        assert "waits for the one you interrupted" in told, proc.stdout
        assert "cannot be cut and has run" in told
        assert "s left" in told or "cannot tell how long it still takes" in told


def test_the_driver_call_in_progress_is_told_with_its_time_left():
    running = rawgl._Running("compile of a 10-character shader", 20.0)
    assert rawgl.in_progress() is None
    with running:
        what, elapsed, expected = rawgl.in_progress()
        assert what == "compile of a 10-character shader" and 0 <= elapsed < 5 and expected == 20.0
    assert rawgl.in_progress() is None
