"""What a class costs: each notebook run top to bottom in a fresh kernel, and the class size a node
gives for stated assumptions.

    python benchmarks/bench_class.py                      # every notebook, then the sizing
    python benchmarks/bench_class.py --notebooks 00,03    # some of them
    python benchmarks/bench_class.py --trace 03           # memory after each cell of 03
    python -m benchmarks                                  # with every other table

Each notebook runs in a new ipykernel (jupyter_client), from ``notebooks/``, with this checkout's
tplib first on ``PYTHONPATH`` and the environment ``hub/`` gives a student (:data:`RECIPE_ENV`:
``LP_NUM_THREADS``, the allocator's settings).  ``--baseline CHECKOUT`` adds, for each notebook,
a run with another checkout's tplib and without the allocator's settings, and one with this
tplib without them: what each cut saved, in the same run (:func:`run`).  Every code cell runs in order, as nbval runs it; a cell that fails is
counted, not hidden.  Mesa's shader cache is the user's own (warm after the first run, as on a
hub where the image's build warmed it).

Per notebook:

* ``wall s``: the kernel's start to the last cell's reply;
* ``CPU s``: user + system seconds of the kernel and its children (``/proc/PID/stat``), start
  included;
* ``peak MiB``: the largest resident memory of the kernel's process tree, sampled every 20 ms,
  and never less than the kernel's own ``VmHWM`` (the kernel's high-water mark, which no
  sampling misses);
* ``final MiB``: the tree's ``VmRSS`` once the last cell has run (what a kernel left open
  holds while the student reads on); ``final anon MiB`` the private part of it (``RssAnon``:
  the rest is libraries' pages, which every kernel on a node shares).  The sizing counts the
  whole RSS: the safe side.

The server row is a ``jupyter lab`` single-user server on 127.0.0.1 (what a hub spawns), its own
RSS once it has served one kernel start through its REST API: the server without its kernels.

The sizing (``--node-cores``, ``--node-gib``, ``--reserve-gib``, ``--kernels``, ``--active``)
gives the students one node serves at once: memory per student = the server + the heaviest
notebook at its peak + ``kernels - 1`` other kernels at the heaviest final RSS (and the same
with the libraries' shared pages counted once per node); CPU per student = ``active`` (the
share of the time a student's kernel computes: a drag, a cell) × ``LP_NUM_THREADS`` cores.
Nothing here is asserted in tests: these machines are shared.
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import threading
import time
import urllib.request
import uuid
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
# What hub/ sets for every student's server and kernels (tests/hub/test_hub_recipe.py checks that
# hub/jupyterhub_config.py and hub/values.yaml say the same): llvmpipe's render threads (one
# per core of the node otherwise), VTK offscreen, and glibc's allocator told to hand big freed
# blocks back (a fixed mmap threshold) with few arenas for the GL and llvmpipe threads.
LP_NUM_THREADS = 2
RECIPE_ENV = {"LP_NUM_THREADS": str(LP_NUM_THREADS), "MALLOC_ARENA_MAX": "2",
              "MALLOC_MMAP_THRESHOLD_": "262144", "VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow",
              "PYVISTA_OFF_SCREEN": "true"}
ALLOCATOR = ("MALLOC_ARENA_MAX", "MALLOC_MMAP_THRESHOLD_")
CELL_TIMEOUT = 600
SAMPLE_S = 0.02
MIB = 1024 * 1024
PAGE = os.sysconf("SC_PAGE_SIZE")
TICKS = os.sysconf("SC_CLK_TCK")

COLUMNS = ("notebook", "cells", "failed", "wall s", "CPU s", "peak MiB", "final MiB", "final anon MiB")


# ---- the kernel's process tree, from /proc ---------------------------------------------------

def _children(pid: int) -> list[int]:
    """Every live descendant of ``pid``."""
    parents = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            parents.setdefault(int(stat.rsplit(")", 1)[1].split()[1]), []).append(int(entry.name))
    found, todo = [], [pid]
    while todo:
        kids = parents.get(todo.pop(), [])
        found += kids
        todo += kids
    return found


def _status_kib(pid: int, field: str) -> int:
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith(field + ":"):
                return int(line.split()[1])
    except OSError:
        pass
    return 0


def tree_rss_mib(pid: int, field: str = "VmRSS") -> float:
    """Resident memory of ``pid`` and its descendants (``VmRSS``, or ``RssAnon``), MiB."""
    return sum(_status_kib(p, field) for p in [pid, *_children(pid)]) / 1024


def tree_cpu_s(pid: int) -> float:
    """User + system CPU seconds of ``pid``, of its waited-for children and of its live ones."""
    total = 0.0
    for k, p in enumerate([pid, *_children(pid)]):
        try:
            fields = Path(f"/proc/{p}/stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        ticks = int(fields[11]) + int(fields[12])  # utime, stime
        if k == 0:
            ticks += int(fields[13]) + int(fields[14])  # cutime, cstime (children waited for)
        total += ticks / TICKS
    return total


class _Sampler(threading.Thread):
    """The peak of :func:`tree_rss_mib` while it runs."""

    def __init__(self, pid: int):
        super().__init__(daemon=True)
        self.pid, self.peak, self._done = pid, 0.0, threading.Event()

    def run(self):
        while not self._done.wait(SAMPLE_S):
            self.peak = max(self.peak, tree_rss_mib(self.pid))

    def stop(self) -> float:
        self._done.set()
        self.join()
        return max(self.peak, _status_kib(self.pid, "VmHWM") / 1024)


# ---- one notebook in a fresh kernel ----------------------------------------------------------

def kernel_env(lp_threads: int = LP_NUM_THREADS, root: Path = ROOT, allocator: bool = True) -> dict:
    """The environment of a student's kernel: ``root``'s tplib first, :data:`RECIPE_ENV`
    (without its allocator settings if not ``allocator``)."""
    env = {k: v for k, v in os.environ.items() if k not in ALLOCATOR}
    env.update({k: v for k, v in RECIPE_ENV.items() if allocator or k not in ALLOCATOR},
               LP_NUM_THREADS=str(lp_threads))
    env["PYTHONPATH"] = os.pathsep.join([str(root), *filter(None, [os.environ.get("PYTHONPATH")])])
    return env


def notebook_path(key: str) -> Path:
    """``"03"`` or a file name → the notebook's path."""
    found = sorted(NOTEBOOKS.glob(f"{key}*.ipynb"))
    if not found:
        raise SystemExit(f"no notebook starts with {key!r} in {NOTEBOOKS}")
    return found[0]


def run_notebook(path: Path, lp_threads: int = LP_NUM_THREADS, trace: bool = False,
                 env: dict | None = None) -> dict:
    """One row of the table (and, with ``trace``, the tree's RSS after each cell)."""
    import nbformat
    from jupyter_client import KernelManager

    cells = [c.source for c in nbformat.read(path, as_version=4).cells if c.cell_type == "code"]
    km = KernelManager(kernel_name="python3")
    start = time.perf_counter()
    km.start_kernel(env=env or kernel_env(lp_threads), cwd=str(path.parent))
    pid = km.provisioner.process.pid
    sampler = _Sampler(pid)
    sampler.start()
    kc = km.client()
    kc.start_channels()
    failed, after_cell = [], []
    try:
        kc.wait_for_ready(timeout=120)
        for k, source in enumerate(cells):
            reply = kc.execute_interactive(source, timeout=CELL_TIMEOUT, output_hook=lambda m: None)
            if reply["content"]["status"] != "ok":
                failed.append(f"cell {k}: {reply['content'].get('ename')}")
            if trace:
                after_cell.append((k, tree_rss_mib(pid), source.splitlines()[0][:60] if source else ""))
        wall = time.perf_counter() - start
        time.sleep(0.2)  # let a released buffer reach the allocator
        final, anon, cpu = tree_rss_mib(pid), tree_rss_mib(pid, "RssAnon"), tree_cpu_s(pid)
        peak = sampler.stop()
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)
    row = {"notebook": path.stem, "cells": len(cells), "failed": len(failed), "wall s": wall,
           "CPU s": cpu, "peak MiB": peak, "final MiB": final,
           "final anon MiB": anon}
    if failed:
        print(f"  {path.stem}: " + "; ".join(failed), file=sys.stderr)
    if trace:
        row["trace"] = after_cell
    return row


# ---- the single-user server ------------------------------------------------------------------

def server_rss_mib(timeout: float = 90.0) -> dict:
    """``{"final MiB", "final anon MiB"}`` of ``jupyter lab`` on 127.0.0.1 after it has
    started (and shut down) one kernel."""
    import json
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    token = uuid.uuid4().hex
    env = dict(kernel_env(), JUPYTER_CONFIG_PATH=str(ROOT / "jupyter_config"))
    server = subprocess.Popen(
        [sys.executable, "-m", "jupyterlab", "--no-browser", "--allow-root", "--ip=127.0.0.1",
         f"--port={port}", f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={NOTEBOOKS}"],
        env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    base = f"http://127.0.0.1:{port}/api"

    def call(method, path, body=None):
        request = urllib.request.Request(base + path, method=method,
                                         data=None if body is None else json.dumps(body).encode(),
                                         headers={"Authorization": f"token {token}"})
        with urllib.request.urlopen(request, timeout=30) as answer:
            return json.loads(answer.read() or b"null")

    try:
        deadline = time.monotonic() + timeout
        while True:
            try:
                call("GET", "/status")
                break
            except OSError:
                if time.monotonic() > deadline or server.poll() is not None:
                    raise RuntimeError("jupyter lab did not start") from None
                time.sleep(0.5)
        kernel = call("POST", "/kernels", {"name": "python3"})
        time.sleep(2.0)
        call("DELETE", f"/kernels/{kernel['id']}")
        time.sleep(1.0)
        return {"final MiB": _status_kib(server.pid, "VmRSS") / 1024,
                "final anon MiB": _status_kib(server.pid, "RssAnon") / 1024}
    finally:
        server.terminate()
        server.wait(timeout=30)


# ---- the class size --------------------------------------------------------------------------

def class_size(rows: list[dict], server: dict, *, node_cores: int = 32, node_gib: float = 128,
               reserve_gib: float = 8, kernels: int = 2, active: float = 0.1) -> dict:
    """Students one node serves at once, by memory and by CPU (see the module's docstring).

    ``by memory`` counts whole RSS (the safe side); ``by private memory`` counts the libraries'
    pages (RSS less ``RssAnon``: the same files for every kernel of the node) once per node."""
    peak = max(r["peak MiB"] for r in rows)
    final = max(r["final MiB"] for r in rows)
    per_student_mib = server["final MiB"] + peak + (kernels - 1) * final
    shared = max(r["final MiB"] - r["final anon MiB"] for r in rows)
    private = (server["final anon MiB"] + max(r["peak MiB"] - (r["final MiB"] - r["final anon MiB"])
                                              for r in rows)
               + (kernels - 1) * max(r["final anon MiB"] for r in rows))
    measured = max(r["CPU s"] / r["wall s"] for r in rows)
    busy_cores = float(LP_NUM_THREADS)  # a drag: llvmpipe's threads busy (the recipe's CPU limit)
    room = (node_gib - reserve_gib) * 1024
    by_memory = int(room // per_student_mib)
    by_private = int((room - shared - server["final MiB"]) // private)
    by_cpu = int(node_cores / (active * busy_cores))
    return {"per student MiB": per_student_mib, "by memory": by_memory,
            "private MiB": private, "shared MiB": shared, "by private memory": by_private,
            "busy kernel cores": busy_cores, "measured cores": measured, "by CPU": by_cpu,
            "students": min(by_memory, by_cpu), "students private": min(by_private, by_cpu)}


def summary(rows: list[dict], **assumptions) -> str:
    """The sizing paragraph under the table."""
    notebooks = [r for r in rows if r["notebook"] != "server"
                 and not r["notebook"].endswith((" before", " tplib"))]
    server = next((r for r in rows if r["notebook"] == "server"),
                  {"final MiB": 0.0, "final anon MiB": 0.0})
    a = {"node_cores": 32, "node_gib": 128, "reserve_gib": 8, "kernels": 2, "active": 0.1,
         **assumptions}
    s = class_size(notebooks, server, **a)
    return (f"Class size on a node of {a['node_cores']} cores and {a['node_gib']:g} GiB "
            f"({a['reserve_gib']:g} GiB kept for the system and the hub), {a['kernels']} live "
            f"kernels per student (the culler stops the rest), kernels busy "
            f"{a['active']:.0%} of the time:\n"
            f"  memory, whole RSS: server {server['final MiB']:.0f} + heaviest peak + "
            f"{a['kernels'] - 1} × heaviest final = {s['per student MiB']:.0f} MiB a student → "
            f"{s['by memory']} students\n"
            f"  memory, libraries' pages ({s['shared MiB']:.0f} MiB) once per node: "
            f"{s['private MiB']:.0f} MiB a student → {s['by private memory']} students\n"
            f"  CPU: a kernel computing takes up to {s['busy kernel cores']:.0f} cores "
            f"(LP_NUM_THREADS={LP_NUM_THREADS}; a whole notebook run averaged "
            f"{s['measured cores']:.2f} here) → {s['by CPU']} students\n"
            f"  → {s['students']} students at once on one node (whole RSS), "
            f"{s['students private']} counting shared pages once")


def run(notebooks=None, lp_threads: int = LP_NUM_THREADS, baseline: str | None = None) -> list[dict]:
    """Rows ``{notebook, cells, failed, wall s, CPU s, peak MiB, final MiB, final anon MiB}``,
    then the server.

    With ``baseline`` (another checkout, e.g. ``git worktree add /tmp/before COMMIT``), each
    notebook of this checkout also runs, just before, with that checkout's tplib and without
    the allocator settings (row ``… before``: that checkout's notebook of the same name, where
    it has one), then with this tplib and without them (row
    ``… tplib``): what each cut saved, measured in the same run."""
    paths = ([notebook_path(k) for k in notebooks] if notebooks
             else sorted(NOTEBOOKS.glob("[0-9][0-9]_*.ipynb")))
    variants = [("", {})]
    if baseline:
        variants = [(" before", dict(root=Path(baseline).resolve(), allocator=False)),
                    (" tplib", dict(allocator=False)), ("", {})]
    rows = []
    for path in paths:
        print(f"  running {path.name}", file=sys.stderr, flush=True)
        for label, how in variants:
            # "before": that checkout's own notebook (a notebook may call what only this tplib has)
            theirs = how["root"] / "notebooks" / path.name if "root" in how else path
            row = run_notebook(theirs if theirs.is_file() else path, lp_threads,
                               env=kernel_env(lp_threads, **how))
            rows.append({**row, "notebook": row["notebook"] + label})
            print("  " + format_table(rows[-1:]).splitlines()[-1], file=sys.stderr, flush=True)
    rows.append({"notebook": "server", "cells": 0, "failed": 0, "wall s": float("nan"),
                 "CPU s": float("nan"), "peak MiB": float("nan"), **server_rss_mib()})
    return rows


def format_table(rows: list[dict]) -> str:
    lines = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    for r in rows:
        cells = [r["notebook"], str(r["cells"]), str(r["failed"])]
        cells += ["–" if r[k] != r[k] else f"{r[k]:.1f}" if k.endswith(" s") else f"{r[k]:.0f}"
                  for k in COLUMNS[3:]]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--notebooks", help="comma-separated prefixes, e.g. 00,03 (default: all)")
    parser.add_argument("--lp-threads", type=int, default=LP_NUM_THREADS)
    parser.add_argument("--trace", help="one notebook: print the tree's RSS after each cell")
    parser.add_argument("--baseline", metavar="CHECKOUT",
                        help="also run each notebook with that checkout's tplib (see run())")
    parser.add_argument("--node-cores", type=int, default=32)
    parser.add_argument("--node-gib", type=float, default=128)
    parser.add_argument("--reserve-gib", type=float, default=8)
    parser.add_argument("--kernels", type=int, default=2, help="live kernels per student")
    parser.add_argument("--active", type=float, default=0.1,
                        help="share of the time a student's kernel computes")
    args = parser.parse_args(argv)
    if args.trace:
        row = run_notebook(notebook_path(args.trace), args.lp_threads, trace=True)
        for k, rss, first in row.pop("trace"):
            print(f"{k:3d} {rss:7.0f} MiB  {first}")
        print(format_table([row]))
        return
    rows = run(args.notebooks.split(",") if args.notebooks else None, args.lp_threads,
               args.baseline)
    print(f"## bench_class: each notebook in a fresh kernel, LP_NUM_THREADS={args.lp_threads}\n")
    print(format_table(rows))
    print()
    print(summary(rows, node_cores=args.node_cores, node_gib=args.node_gib,
                  reserve_gib=args.reserve_gib, kernels=args.kernels, active=args.active))


if __name__ == "__main__":
    main()
