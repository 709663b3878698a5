"""How fast pictures follow the hand in a real browser (issue 13), as a student gets them.

    python benchmarks/bench_browser.py          # this table alone (about 3 minutes)
    python -m benchmarks                        # with every other table

Drives JupyterLab + headless Chromium through the browser test harness
(``tests/browser_harness.py``: the notebooks as they are, comms over subshells on) and measures,
for each slider below (00's ``light_angle``, a 256² picture of about 2 ms, gives the floor
that the browser ↔ kernel round trip sets):

* ``key p50 / p90``: a key press (ArrowRight / ArrowLeft, alternately) → the next picture on
  screen (the ``<img>``'s load event), page clock, ``KEYS`` presses, each after the picture
  came to rest;
* ``drag pictures/s``: pictures shown while the mouse drags the slider for 2 s (a move every
  16 ms), button down to button up;
* ``values in drag /s``: the slider's distinct values on the way (distance / the step one
  key press makes) per second of the drag, the most pictures a drag can show;
* ``release → final``: button up → the lossless PNG on screen;
* the Python side, medians over the frames of those moves, from the view's own clock
  (``ImageView.timings``): ``render``, ``encode`` (JPEG while moving / PNG at rest), ``wait``
  (for the browser to say the frame before is on screen) and ``send`` (the widget message
  handed to the kernel's socket), in ms.

05's "3D view follows the widgets" is unticked first: its pyvista view, redrawn after each
new surface on the widgets' thread, costs about a second and holds back the next slider
message.

A slider made with ``continuous_update=False`` sends its value on release only: its drag
shows 0 pictures (what the notebook does today, not a limit of the view).  Nothing here is
asserted; the machine is shared, so compare rows of one run only.
"""
from __future__ import annotations

import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

KEYS = 10
DRAG_S = 2.0
COLUMNS = ("notebook", "slider", "transport", "key p50 ms", "key p90 ms", "drag pictures/s",
           "values in drag /s", "release → final ms", "draft render/encode/wait/send ms", "final render/encode/wait/send ms",
           "draft KiB", "final KiB")

# (notebook, slider description, the ImageView's name in the kernel, code run first)
SLIDERS = [
    # 00's picture costs ~2 ms: its row is the floor the browser ↔ kernel round trip sets
    ("00_start_here.ipynb", "light_angle", "view", ""),
    ("02_parallax_mapping.ipynb", "height_scale", "parallax_view", ""),
    ("05_density_functions.ipynb", "pillars weight", "builder.view",
     "builder.checkboxes['pillars'].value = True; follow.value = False"),
    ("06_triplanar_texturing.ipynb", "yaw", "rock_view.view", ""),
]

# Each slider is measured with the transport of before this phase 2 first, then as
# tplib is, then with the GIL held too, in the same kernel: "ipywidgets": the picture does not
# carry the linked sliders' values (``ImageView.link``), each value waits for the kernel's
# answer to the last; "picture (now)": tplib as it is; "ipywidgets, GIL held": also
# moderngl's read-back waits for the draws, GIL held (``tplib.gl.rawgl.finish`` a no-op).
# A view with no linked control skips the first.
PRELUDE = "import tplib.gl.rawgl as _r; _finish = _r.finish; _links = {view}._linked"
VARIANTS = [
    ("ipywidgets", "_r.finish = _finish; {view}._linked = {{}}"),
    ("picture (now)", "_r.finish = _finish; {view}._linked = _links"),
    ("ipywidgets, GIL held", "_r.finish = lambda: None; {view}._linked = {{}}"),
]

KEY_CLOCK = """() => { window.__tplibKeys = [];
    document.addEventListener('keydown', () => window.__tplibKeys.push(performance.now()), true); }"""


def _percentile(values, q):
    if not values:
        return None
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]


def _python_side(nb, view):
    """Medians (render, encode, send in ms; bytes) of the draft and final frames recorded by
    the view since the last call, then clear its record."""
    timings = eval(nb.kernel_exec(f"print([tuple(t) for t in {view}.timings]); {view}.timings.clear()"))
    out = {}
    for kind in ("draft", "final"):
        rows = [t[1:] for t in timings if t[0] == kind]
        if rows:
            med = [statistics.median(r[i] for r in rows) for i in range(5)]
            out[kind] = ("/".join(f"{1e3 * m:.1f}" for m in med[:4]), med[4] / 1024)
    return out


def measure(nb, description, view):
    slider = nb.slider(description)
    img = slider.picture_locator()
    nb.page.evaluate(KEY_CLOCK)
    nb.record_frames(img)
    _python_side(nb, view)
    latencies = []
    step = None
    for i in range(KEYS):
        before = slider.value
        key = "ArrowRight" if i % 2 == 0 else "ArrowLeft"
        if slider.position >= 1.0:
            key = "ArrowLeft"
        slider.press(key)
        pressed = nb.page.evaluate("window.__tplibKeys[window.__tplibKeys.length - 1]")
        shown = nb.wait_for_frame(img, pressed)
        if shown is not None:
            latencies.append(shown - pressed)
        nb.wait_at_rest(img)
        step = step or abs(slider.value - before) or None
    keys = _python_side(nb, view)
    nb.record_frames(img)
    start = slider.value
    pressed, released = slider.drag_slowly(0.9 if slider.position < 0.5 else 0.1, seconds=DRAG_S)
    # a drag can show no more pictures than the slider has values on the way
    values = None if step is None else abs(slider.value - start) / step / ((released - pressed) / 1e3)
    during = [t for t, _ in nb.frames(img) if pressed < t <= released]
    final = nb.wait_for_frame(img, released, fmt="png")
    nb.wait_at_rest(img)
    drag = _python_side(nb, view)
    draft = drag.get("draft") or keys.get("draft")
    full = drag.get("final") or keys.get("final")
    return (description, _percentile(latencies, 0.5), _percentile(latencies, 0.9),
            len(during) / ((released - pressed) / 1e3), values,
            None if final is None else final - released,
            draft[0] if draft else None, full[0] if full else None,
            draft[1] if draft else None, full[1] if full else None)


def run(sliders=SLIDERS):
    """One row per slider (see the module's docstring); no row when the browser tests cannot
    run here (the reason goes to stderr)."""
    import browser_harness as bh

    reason = bh.skip_reason()
    if reason:
        print(f"bench_browser skipped: {reason}", file=sys.stderr)
        return []
    rows = []
    lab = bh.JupyterLab()
    try:
        browser = bh.Browser()
        try:
            for notebook, description, view, setup in sliders:
                nb = bh.Notebook(lab, browser, notebook)
                try:
                    nb.run_all()
                    if setup:
                        out = nb.kernel_exec(setup)
                        if out:
                            raise RuntimeError(f"{notebook}: {setup!r} failed: {out}")
                    linked = nb.kernel_exec(f"print(bool({view}._linked))").strip() == "True"
                    for label, code in [("", PRELUDE)] + VARIANTS:
                        if not linked and label == "ipywidgets":
                            continue
                        out = nb.kernel_exec(code.format(view=view))
                        if out:
                            raise RuntimeError(f"{notebook}: {code!r} failed: {out}")
                        if not label:
                            continue
                        row = measure(nb, description, view)
                        rows.append((notebook.split("_")[0], row[0], label) + row[1:])
                        print(f"  measured {notebook} {label}", file=sys.stderr, flush=True)
                finally:
                    nb.close()
        finally:
            browser.close()
    finally:
        lab.close()
    return rows


def _cell(value):
    if value is None:
        return "–"
    return f"{value:.1f}" if isinstance(value, float) else str(value)


if __name__ == "__main__":
    rows = run()
    print("| " + " | ".join(COLUMNS) + " |")
    print("|" + "---|" * len(COLUMNS))
    for row in rows:
        print("| " + " | ".join(_cell(v) for v in row) + " |")
