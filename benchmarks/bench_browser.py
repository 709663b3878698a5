"""How fast pictures follow the hand in a real browser, as a student gets them.

    python benchmarks/bench_browser.py                      # this tree alone (about 3 minutes)
    python benchmarks/bench_browser.py --against 672be45    # and another commit, same run
    python benchmarks/bench_browser.py --only 02 --trace    # 02 only, where the page's time goes
    python -m benchmarks                                    # with every other table

Drives JupyterLab + headless Chromium through the browser test harness
(``tests/browser_harness.py``: the notebooks as they are, comms over subshells on) and measures,
for each slider below (00's ``light_angle``, a 256² picture of about 2 ms, gives the floor
that the browser ↔ kernel round trip sets):

* ``key p50 / p90 ms``: a key press (ArrowRight / ArrowLeft, alternately) → the next picture on
  screen (the ``<img>``'s load event, or a frame of the WebGL2 preview), page clock, ``KEYS``
  presses, each after the picture came to rest;
* ``drag pictures/s``: pictures shown while the mouse drags the slider for 2 s (a move every
  16 ms), button down to button up; ``of them preview``: how many the browser drew itself;
* ``release → exact ms``: button up → the lossless PNG (the offscreen picture) on screen, and
  where it goes (the rows under it, ``·``): button up → the browser's "rest" message (page
  clock); the rest reaching the kernel → its exact render starting (kernel clock: the
  kernel's queue); the render (the pass and the preview's scene); the PNG encoding; waiting
  for the browser's last acknowledgement and sending; the rest is the two trips and the
  browser's decoding (what is left of the total; with no "rest" message, a view the
  browser does not preview, it holds the kernel's ``SETTLE_S`` wait too);
* ``kernel CPU s``: the kernel's CPU seconds (all its threads) from the button down to the
  picture at rest after that 2 s drag;
* ``150-step drag ms`` and ``× plain``: Playwright's ``mouse.move(steps=150)`` over the slider
  (it waits for the page to take each move: a busy page makes it longer), and that time over
  the same drag of a plain slider with no picture, in a notebook of its own in the same
  JupyterLab (the page keeping up with the hand: 1.0 is a page that is never busy).

``--against REV`` (repeatable) checks REV out in a temporary git worktree and measures the same
sliders there, in the same run with the same browser: a column per tree.  ``--trace`` records a
Chrome performance trace (CDP ``Tracing``) of the 150-step drag in this tree and prints where the
page's main thread went (top-level tasks by kind, script time by source).

05's ``pillars weight`` changes the surface: in a tree with the preview the kernel extracts
each surface (64³ cells) and the browser draws it (``drag pictures/s`` counts surfaces there).
Nothing here is asserted; the machine is shared, so compare columns of one run only.
"""
from __future__ import annotations

import argparse
import collections
import json
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

REPO = Path(__file__).resolve().parents[1]
KEYS = 10
DRAG_S = 2.0
STEPS = 150
TRACE_FILE = None  # --trace-file: where the last trace is written (open it in chrome://tracing)

# (notebook, slider description, code run first)
SLIDERS = [
    # 00's picture costs ~2 ms: its row is the floor the browser ↔ kernel round trip sets
    ("00_start_here.ipynb", "light_angle", ""),
    ("02_parallax_mapping.ipynb", "height_scale", ""),
    ("02_parallax_mapping.ipynb", "camera yaw", ""),
    ("05_density_functions.ipynb", "pillars weight", "builder.checkboxes['pillars'].value = True"),
    ("06_triplanar_texturing.ipynb", "yaw", ""),
]
MEASURES = ("key p50 ms", "key p90 ms", "drag pictures/s", "of them preview", "release → exact ms",
            "· release → rest ms", "· rest → render ms", "· render ms", "· PNG ms",
            "· ack + send ms", "· trips + decode ms", "kernel CPU s", "150-step drag ms",
            "× plain")

KEY_CLOCK = """() => { window.__tplibKeys = [];
    document.addEventListener('keydown', () => window.__tplibKeys.push(performance.now()), true); }"""
CPU = "import time as _t; print(_t.process_time())"
# the last exact picture's timings in the kernel (tplib.display.image_view.ImageView.timings), in ms
FINAL = """import gc as _gc, json as _json, time as _t
from tplib.display import image_view as _w
_views = [o for o in _gc.get_objects() if isinstance(o, _w.ImageView) and o.timings
          and o.timings[-1][0] == "final" and len(o.timings[-1]) > 6]
_v = max(_views, key=lambda o: o.timings[-1][6], default=None)
if _v is None:
    print("null")
else:
    _f = _v.timings[-1]
    _rest = _v._last_request + _w.SETTLE_S + (_t.perf_counter() - _t.monotonic())
    print(_json.dumps({"· rest → render ms": (_f[6] - _rest) * 1e3, "· render ms": _f[1] * 1e3,
                       "· PNG ms": _f[2] * 1e3, "· ack + send ms": (_f[3] + _f[4]) * 1e3}))"""
PLAIN = ("import ipywidgets as w\n"
         "w.FloatSlider(value=0.5, min=0, max=1, step=0.001, description='plain')")


def _percentile(values, q):
    if not values:
        return None
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]


def measure(nb, description) -> dict:
    """The measures of one slider (see the module's docstring)."""
    slider = nb.slider(description)
    img = slider.picture_locator()
    nb.page.evaluate(KEY_CLOCK)
    nb.record_frames(img)
    latencies = []
    for i in range(KEYS):
        key = "ArrowRight" if i % 2 == 0 else "ArrowLeft"
        if slider.position >= 1.0:
            key = "ArrowLeft"
        slider.press(key)
        pressed = nb.page.evaluate("window.__tplibKeys[window.__tplibKeys.length - 1]")
        shown = nb.wait_for_frame(img, pressed)
        if shown is not None:
            latencies.append(shown - pressed)
        nb.wait_at_rest(img)
    nb.record_frames(img)
    cpu = float(nb.kernel_exec(CPU))
    pressed, released = slider.drag_slowly(0.9 if slider.position < 0.5 else 0.1, seconds=DRAG_S)
    during = [fmt for t, fmt in nb.frames(img) if pressed < t <= released]
    final = nb.wait_for_frame(img, released, fmt="png")
    nb.wait_at_rest(img)
    cpu = float(nb.kernel_exec(CPU)) - cpu
    rest = img.evaluate("img => Number(img.dataset.restAt || NaN)")
    try:
        parts = json.loads(nb.kernel_exec(FINAL)) or {}
    except ValueError:  # an older tree: no start time in its timings
        parts = {}
    if final is not None and parts:
        if rest == rest and rest >= released:  # not NaN: the browser said the hand rests
            parts["· release → rest ms"] = rest - released
        else:
            parts.pop("· rest → render ms")  # no rest message: the kernel settled by itself
        parts["· trips + decode ms"] = final - released - sum(parts.values())
        if parts["· trips + decode ms"] < 0:  # the exact render began before the release
            parts = {}
    steps = slider.drag_steps(0.9 if slider.position < 0.5 else 0.1, STEPS)
    nb.wait_at_rest(img)
    return {"key p50 ms": _percentile(latencies, 0.5), "key p90 ms": _percentile(latencies, 0.9),
            "drag pictures/s": len(during) / ((released - pressed) / 1e3),
            "of them preview": sum(fmt == "preview" for fmt in during),
            "release → exact ms": None if final is None else final - released, **parts,
            "kernel CPU s": cpu, "150-step drag ms": steps}


def plain_drag_ms(lab, browser) -> float:
    """The 150-step drag of a plain slider (no observer, no picture), median of three."""
    import browser_harness as bh

    lab.write_notebook("plain_slider.ipynb", [PLAIN])
    nb = bh.Notebook(lab, browser, "plain_slider.ipynb")
    try:
        nb.run_all()
        slider = nb.slider("plain")
        return statistics.median(slider.drag_steps(0.9 if i % 2 == 0 else 0.1, STEPS)
                                 for i in range(3))
    finally:
        nb.close()


def trace_drag(nb, description) -> str:
    """Where the page's main thread goes during a 150-step drag of ``description``: a Chrome
    trace (CDP Tracing) summed by top-level task and by script."""
    slider = nb.slider(description)
    cdp = nb.page.context.new_cdp_session(nb.page)
    events, done = [], []
    cdp.on("Tracing.dataCollected", lambda e: events.extend(e["value"]))
    cdp.on("Tracing.tracingComplete", lambda e: done.append(True))
    cdp.send("Tracing.start", {"traceConfig": {"includedCategories": [
        "devtools.timeline", "disabled-by-default-devtools.timeline", "v8.execute", "blink",
        "toplevel"]}, "transferMode": "ReportEvents"})
    took = slider.drag_steps(0.9 if slider.position < 0.5 else 0.1, STEPS)
    time.sleep(0.5)
    cdp.send("Tracing.end")
    while not done:
        nb.page.wait_for_timeout(50)
    if TRACE_FILE:
        Path(TRACE_FILE).write_text(json.dumps({"traceEvents": events}))
    return summarise_trace(events, took)


def summarise_trace(events, took_ms) -> str:
    """The main thread's time by event name (self time: an event's duration less its
    children's), and script time by source, from a Chrome trace's events."""
    main = {e["tid"] for e in events if e.get("name") == "thread_name"
            and e.get("args", {}).get("name") == "CrRendererMain"}
    work = sorted((e for e in events if e.get("tid") in main and e.get("ph") == "X"
                   and "dur" in e), key=lambda e: (e["ts"], -e["dur"]))
    own, scripts, stack, busy, tasks = collections.Counter(), collections.Counter(), [], 0.0, 0
    for e in work:
        while stack and e["ts"] >= stack[-1]["ts"] + stack[-1]["dur"]:
            stack.pop()
        if stack:
            own[stack[-1]["name"]] -= e["dur"] / 1e3
        else:
            busy, tasks = busy + e["dur"] / 1e3, tasks + 1
        own[e["name"]] += e["dur"] / 1e3
        if e["name"] == "FunctionCall":
            data = e.get("args", {}).get("data", {})
            url = (data.get("url") or "?").rsplit("/", 1)[-1].split("?")[0][:40]
            scripts[f"{url} {data.get('functionName') or ''}"] += e["dur"] / 1e3
        stack.append(e)
    lines = [f"trace of a {STEPS}-step drag ({took_ms:.0f} ms, the trace slows it): main thread "
             f"busy {busy:.0f} ms in {tasks} tasks; self time by event:"]
    lines += [f"  {name:40s} {ms:8.1f} ms" for name, ms in own.most_common(14)]
    lines.append("  scripts (FunctionCall, inclusive):")
    lines += [f"    {name:50s} {ms:8.1f} ms" for name, ms in scripts.most_common(8)]
    return "\n".join(lines)


def measure_tree(repo, sliders, browser, trace=False) -> dict:
    """{(notebook, slider): measures} in a JupyterLab whose kernels import ``repo``'s tplib."""
    import browser_harness as bh

    results, traces = {}, []
    lab = bh.JupyterLab(repo=repo)
    try:
        plain = plain_drag_ms(lab, browser)
        print(f"  {repo.name} plain slider: {plain:.0f} ms", file=sys.stderr, flush=True)
        for notebook in dict.fromkeys(n for n, _, _ in sliders):
            if not (lab.root / notebook).is_file():
                continue
            nb = bh.Notebook(lab, browser, notebook)
            try:
                nb.run_all()
                for name, description, setup in sliders:
                    if name != notebook:
                        continue
                    try:
                        if setup:
                            out = nb.kernel_exec(setup)
                            if out:
                                raise RuntimeError(f"{setup!r} failed: {out}")
                        row = measure(nb, description)
                        row["× plain"] = row["150-step drag ms"] / plain
                        results[(notebook, description)] = row
                        print(f"  {repo.name} {notebook} {description}: {json.dumps(row)}",
                              file=sys.stderr, flush=True)  # kept if the run is cut short
                        if trace:
                            traces.append(f"{notebook} {description}\n" + trace_drag(nb, description))
                    except Exception as exc:  # an older tree without this slider: a blank cell
                        print(f"  {repo.name}: {notebook} {description}: {exc}"[:400],
                              file=sys.stderr)
                    print(f"  measured {repo.name} {notebook} {description}", file=sys.stderr,
                          flush=True)
            finally:
                nb.close()
    finally:
        lab.close()
    for text in traces:
        print(text, file=sys.stderr)
    return {"plain": plain, "rows": results}


def run(sliders=SLIDERS, against=(), trace=False):
    """One row (a dict) per (slider, measure), a column per tree (this one, then each of ``against``);
    no row when the browser tests cannot run here (the reason goes to stderr)."""
    import browser_harness as bh

    reason = bh.skip_reason()
    if reason:
        print(f"bench_browser skipped: {reason}", file=sys.stderr)
        return []
    trees, made = [("this tree", REPO)], []
    try:
        for rev in against:
            path = Path(tempfile.mkdtemp(prefix="tplib-against-")) / rev.replace("/", "_")
            subprocess.run(["git", "-C", str(REPO), "worktree", "add", "--detach", str(path), rev],
                           check=True, capture_output=True)
            made.append(path)
            trees.append((rev, path))
        browser = bh.Browser()
        try:
            columns = [measure_tree(path, sliders, browser, trace and i == 0)
                       for i, (_, path) in enumerate(trees)]
        finally:
            browser.close()
    finally:
        for path in made:
            subprocess.run(["git", "-C", str(REPO), "worktree", "remove", "--force", str(path)],
                           capture_output=True)
            shutil.rmtree(path.parent, ignore_errors=True)
    labels = [label for label, _ in trees]
    rows = []
    for notebook, description, _ in sliders:
        for name in MEASURES:
            rows.append({"notebook": notebook.split("_")[0], "slider": description,
                         "measure": name,
                         **{label: c["rows"].get((notebook, description), {}).get(name)
                            for label, c in zip(labels, columns)}})
    rows.append({"notebook": "–", "slider": "plain slider", "measure": "150-step drag ms",
                 **{label: c["plain"] for label, c in zip(labels, columns)}})
    return rows


def _cell(value):
    if value is None:
        return "–"
    return f"{value:.2f}" if isinstance(value, float) else str(value)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--against", action="append", default=[], metavar="REV",
                        help="also measure this commit (a git worktree), same run")
    parser.add_argument("--only", action="append", default=[], metavar="PREFIX",
                        help="only the notebooks whose name starts so (e.g. 02)")
    parser.add_argument("--trace", action="store_true",
                        help="print where the page's main thread goes during a drag")
    parser.add_argument("--trace-file", help="write the trace there too (Perfetto, chrome://tracing)")
    parser.add_argument("--json", help="also write the rows to this file")
    args = parser.parse_args(argv)
    global TRACE_FILE
    TRACE_FILE = args.trace_file
    args.trace = args.trace or bool(args.trace_file)
    sliders = [s for s in SLIDERS if not args.only or s[0].startswith(tuple(args.only))]
    rows = run(sliders, args.against, args.trace)
    if not rows:
        return
    print("| " + " | ".join(rows[0]) + " |")
    print("|" + "---|" * len(rows[0]))
    for row in rows:
        print("| " + " | ".join(_cell(v) for v in row.values()) + " |")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
