"""The limits tplib puts on a student's GLSL and on its machine, and what is measured behind
them: the longest loop and the biggest density that work on each path, the time from Ctrl-C
to the student's prompt during long GLSL work, what a shader's variables cost the compiler,
and the room Mesa's shader cache needs.

    python benchmarks/bench_limits.py            # about 2 to 5 minutes on llvmpipe
    python benchmarks/bench_limits.py --quick

First the limits themselves (``limits``: each constant, its value, where it lives), then the
tables:

* ``loop``: a density whose loop adds exactly 0 when it runs whole
  (``1 - length(ws) + (x - n)``, ``x`` counted up ``n`` times), extracted at 32³ on each path;
  ``points`` against the loop-free sphere's.  A loop the driver cuts shrinks the surface, or
  is refused before compiling: ``refused``.
* ``density``: densities of N sine terms (about 31 characters each), extracted at 12³ on each
  path, first call (compile + the first dispatch's machine code) and the same call again.
* ``interrupt``: a fresh process runs the largest density, a thread sends it SIGINT after 1 s;
  the seconds from the signal to ``KeyboardInterrupt`` in the main thread, whether the GL
  thread was still on the job then, how long the next call waited for the driver call in
  progress (it cannot be cut) before it ran, and what that call was told (the time left).
* ``locals``: Q1's check, a fresh process each, with a ``float a[N]`` indexed by ``uv`` in the
  answer: seconds and peak memory as a student gets it (``limited``: above
  :data:`tplib.gl.resources.MAX_LOCAL_COMPONENTS` refused before compiling) and, in the full
  run, what the compiler takes without the limit (``unlimited``).

The machine may be shared: the load average is printed with the tables.  Nothing here is
asserted (tests/gl/test_loops.py, tests/gl/test_interrupt.py, tests/gl/test_resources.py and
tests/gl/test_shader_cache_disk.py assert the behaviour).
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

import tplib.gl as gl
import tplib.marching_cubes as mc
from tplib.gl.resources import MAX_LOCAL_COMPONENTS

BOUNDS = ((-1.2,) * 3, (1.2,) * 3)
LOOP = ("float x = 0.0;\nfor (int i = 0; i < {n}; i++) {{ x += 1.0; }}\n"
        "return 1.0 - length(ws) + (x - {n}.0);")
METHODS = ("compute", "transform_feedback")


def long_density(terms: int, salt: float) -> str:
    body = " + ".join(f"{1e-5 * (i + 1):.5f}*sin(ws.x*{i % 7 + 1}.0+ws.y*{i % 5}.0+{salt})"
                      for i in range(terms))
    return f"1.0 - length(ws) + {body}"


def loops(lengths) -> list[tuple]:
    rows = []
    for method in METHODS:
        plain = len(mc.extract("1.0 - length(ws)", bounds=BOUNDS, cells=32,
                               options=mc.SurfaceOptions(method=method)).points)
        for n in lengths:
            try:
                points = len(mc.extract(LOOP.format(n=n), bounds=BOUNDS, cells=32,
                                        options=mc.SurfaceOptions(method=method)).points)
                verdict = "right" if points == plain else "WRONG"
            except gl.ShaderError:
                points, verdict = "-", "refused"
            rows.append(("loop", method, n, points, plain, verdict))
    return rows


def densities(sizes) -> list[tuple]:
    rows = []
    for terms in sizes:
        for method in METHODS:
            code = long_density(terms, time.time() % 1)
            times = []
            for _ in range(2):
                start = time.perf_counter()
                mc.extract(code, bounds=BOUNDS, cells=12, options=mc.SurfaceOptions(method=method))
                times.append(time.perf_counter() - start)
            rows.append(("density", method, f"{terms} terms, {len(code)} chars",
                         f"{times[0]:.2f} s first", f"{times[1]:.3f} s again", ""))
    return rows


def interrupt(terms: int) -> list[tuple]:
    tests = Path(__file__).resolve().parents[1] / "tests"
    sys.path[:0] = [str(tests), str(tests / "gl")]  # test_interrupt imports its helpers by name
    from test_interrupt import INTERRUPTED

    code = long_density(terms, 0.125 + time.time() % 1)
    proc = subprocess.run([sys.executable, "-c", INTERRUPTED, code], capture_output=True,
                          text=True, timeout=1200)
    lines = dict(line.split(" ", 1) for line in proc.stdout.splitlines() if " " in line)
    if "INTERRUPTED" not in lines:
        return [("interrupt", f"{len(code)} chars", "not interrupted", proc.stdout[-200:],
                 proc.stderr[-200:], "")]
    latency, state = lines["INTERRUPTED"].split()
    told = lines.get("TOLD", "?")
    told = told[told.find("has run"):].split(". Your call")[0] if "has run" in told else told
    return [("interrupt", f"{terms} terms, {len(code)} chars", f"{latency} s to the prompt",
             f"GL thread {state}", f"next call waited {lines.get('WAITED', '?')} s",
             f"next call right: {lines.get('NEXT', '?')}; told: {told}")]


LOCALS = r"""
import resource, sys, time
from tplib.gl import resources
from tplib.student.checks import quad as px
n = int(sys.argv[1])
if sys.argv[2] == "unlimited":  # what the compiler takes without the limit
    resources.MAX_LOCAL_COMPONENTS = 10 ** 12
code = (f"float a[{n}];\n"
        f"a[int(uv.x * {n - 1}.0)] = 1.0;\n"
        "vec3 n = normalize(texture(normal_tex, uv).rgb * 2.0 - 1.0) * a[int(uv.y)];\n"
        "colour = phong(base, n, light_dir, view_dir, 32.0);")
start = time.perf_counter()
verdict = px.check_normal_lighting(code)
print(f"{time.perf_counter() - start:.2f}", resource.getrusage(resource.RUSAGE_SELF).ru_maxrss,
      "refused" if "MAX_LOCAL_COMPONENTS" in verdict.message else "compiled")
"""


def local_arrays(sizes) -> list[tuple]:
    """Q1's check with ``float a[n]``: ``(n, "unlimited")`` measures the compiler without the
    limit, ``(n, "limited")`` what a student gets."""
    rows = []
    for n, mode in sizes:
        proc = subprocess.run([sys.executable, "-c", LOCALS, str(n), mode], capture_output=True,
                              text=True, timeout=1200)
        if proc.returncode != 0:
            rows.append(("locals", f"float a[{n}], {mode}", "failed", proc.stderr[-120:], "", ""))
            continue
        seconds, peak_kib, verdict = proc.stdout.split()
        rows.append(("locals", f"float a[{n}] in Q1, {mode}", f"{seconds} s",
                     f"{int(peak_kib) / 2**20:.2f} GB peak", f"limit {MAX_LOCAL_COMPONENTS}",
                     verdict))
    return rows


def limit_rows() -> list[tuple]:
    """Each limit tplib puts on a snippet or on the machine: name, value, where it lives."""
    from tplib.gl import loops as gl_loops, shader_cache, student_code

    return [
        ("limits", "snippet characters", student_code.MAX_SNIPPET_CHARS,
         "tplib.gl.student_code.MAX_SNIPPET_CHARS", "", "ValueError above"),
        ("limits", "snippet lines", student_code.MAX_SNIPPET_LINES,
         "tplib.gl.student_code.MAX_SNIPPET_LINES", "", "ValueError above"),
        ("limits", "numbers in a snippet's variables", MAX_LOCAL_COMPONENTS,
         "tplib.gl.resources.MAX_LOCAL_COMPONENTS", "", "refused on the line above"),
        ("limits", "loop iterations (llvmpipe)", gl_loops.LOOP_LIMIT,
         "tplib.gl.loops.LOOP_LIMIT", "", "refused on the line above"),
        ("limits", "free space for Mesa's shader cache",
         f"{(shader_cache.INDEX_BYTES + shader_cache.MIN_FREE_BYTES) / 2**20:.1f} MiB",
         "tplib.gl.shader_cache.MIN_FREE_BYTES + INDEX_BYTES",
         f"cache at most {shader_cache.MAX_SIZE}", "moved, else off, below"),
        ("limits", "this process's shader cache", gl.rawgl.shader_cache_dir or "off",
         "MESA_SHADER_CACHE_DIR", shader_cache.notice() or "", ""),
    ]


COLUMNS = ["table", "path / size", "n or size", "measured", "reference", "verdict"]


def run(quick: bool = True) -> list[tuple]:
    """The limits and the tables' rows (``python -m benchmarks`` runs the quick sizes)."""
    lengths = (2100, 4000, 65535, 65536) if quick else (2000, 2100, 4000, 20000, 65535, 65536)
    sizes = (300, 1000) if quick else (300, 1000, 2000)
    fits = MAX_LOCAL_COMPONENTS - 3  # the answer's 'vec3 n' takes 3 of the numbers
    arrays = [(64, "limited"), (fits, "limited"), (100_000, "limited")]
    if not quick:  # the compiler's cost without the limit (100 000: about 30 s and 3 GB)
        arrays += [(n, "unlimited") for n in (1024, fits, 16_384, 100_000)]
        arrays.append((4_000_000, "limited"))
    return (limit_rows() + loops(lengths) + densities(sizes) + interrupt(sizes[-1])
            + local_arrays(arrays))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    print(f"renderer: {gl.limits().renderer}; load average {os.getloadavg()[0]:.1f} "
          f"on {os.cpu_count()} cores")
    print("| " + " | ".join(COLUMNS) + " |")
    print("|" + "---|" * len(COLUMNS))
    for row in run(quick=args.quick):
        print("| " + " | ".join(str(c) for c in row) + " |")
    print(f"load average after: {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
