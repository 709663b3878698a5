"""The measured limits: the longest loop and the biggest density that work on each
path, and the time from Ctrl-C to the student's prompt during long GLSL work.

    python benchmarks/bench_limits.py            # about 2 to 5 minutes on llvmpipe
    python benchmarks/bench_limits.py --quick

Three tables:

* ``loop``: a density whose loop adds exactly 0 when it runs whole
  (``1 - length(ws) + (x - n)``, ``x`` counted up ``n`` times), extracted at 32³ on each path;
  ``points`` against the loop-free sphere's.  A loop the driver cuts shrinks the surface, or
  is refused before compiling: ``refused``.
* ``density``: densities of N sine terms (about 31 characters each), extracted at 12³ on each
  path, first call (compile + the first dispatch's machine code) and the same call again.
* ``interrupt``: a fresh process runs the largest density, a thread sends it SIGINT after 1 s;
  the seconds from the signal to ``KeyboardInterrupt`` in the main thread, whether the GL
  thread was still on the job then, and how long the next call waited for the driver call in
  progress (it cannot be cut) before it ran.

The machine may be shared: the load average is printed with the tables.  Nothing here is
asserted (tests/gl/test_loops.py, tests/gl/test_interrupt.py assert the behaviour).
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
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
    from test_gl_interrupt import INTERRUPTED

    code = long_density(terms, 0.125 + time.time() % 1)
    proc = subprocess.run([sys.executable, "-c", INTERRUPTED, code], capture_output=True,
                          text=True, timeout=1200)
    lines = dict(line.split(" ", 1) for line in proc.stdout.splitlines() if " " in line)
    if "INTERRUPTED" not in lines:
        return [("interrupt", f"{len(code)} chars", "not interrupted", proc.stdout[-200:],
                 proc.stderr[-200:], "")]
    latency, state = lines["INTERRUPTED"].split()
    return [("interrupt", f"{terms} terms, {len(code)} chars", f"{latency} s to the prompt",
             f"GL thread {state}", f"next call waited {lines.get('WAITED', '?')} s",
             f"next call right: {lines.get('NEXT', '?')}")]


COLUMNS = ["table", "path / size", "n or size", "measured", "reference", "verdict"]


def run(quick: bool = True) -> list[tuple]:
    """The three tables' rows (``python -m benchmarks`` runs the quick sizes)."""
    lengths = (2100, 4000, 65535, 65536) if quick else (2000, 2100, 4000, 20000, 65535, 65536)
    sizes = (300, 1000) if quick else (300, 1000, 2000)
    return loops(lengths) + densities(sizes) + interrupt(sizes[-1])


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
