"""How long the lab's path takes a new student, from the notebooks and a recorded walk.

``python tools/path_time.py`` prints one row per notebook and the path's total (00-06), and the
going-further notebooks apart.  The minutes come from two sources:

* **the notebook itself**: its markdown words, the lines of its code cells, and its prediction
  cells, counted from the committed file;
* **the walk** (``tools/path_walk.json``): a read-through in JupyterLab by someone who did not
  write the notebook, answering every prediction and exercise from the lesson alone.  For each
  exercise it records the tries until PASS and the hints opened; for the notebook, the
  interactive views explored and the seconds the cells took to run in the browser.

The model (minutes), stated so that anyone can argue with it:

====================  =====================================================================
reading               markdown words / 110 (technical English read by a French student)
code                  code lines / 10 (read before running, including the cells to fill in)
running               the walk's measured seconds / 60
predictions           2 per prediction cell (read the question, decide, type, read verdict)
exercises             5 for the first try, 3 per further try, 1.5 per hint opened
views                 1 per interactive view explored (sliders dragged, picture watched)
====================  =====================================================================

The walkers so far passed most exercises at the first try, which a student new to GLSL will
not.  So the table is printed twice: as walked, and for a **slower student** who needs at least
:data:`SLOWER_TRIES` tries and opens at least :data:`SLOWER_HINTS` hint on every exercise.  00's
map gives the slower student's minutes (``tests/notebooks/test_path_time.py`` holds them together).
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
WALK = Path(__file__).with_name("path_walk.json")

WORDS_PER_MIN, CODE_LINES_PER_MIN = 110, 10
PREDICTION_MIN, FIRST_TRY_MIN, TRY_MIN, HINT_MIN, VIEW_MIN = 2.0, 5.0, 3.0, 1.5, 1.0
SLOWER_TRIES, SLOWER_HINTS = 2, 1
PATH = tuple(f"{n:02d}" for n in range(7))


def notebook_counts(path):
    """Markdown words, code lines and prediction cells of one notebook."""
    nb = nbformat.read(path, as_version=4)
    words = sum(len(c.source.split()) for c in nb.cells if c.cell_type == "markdown")
    code = [c for c in nb.cells if c.cell_type == "code"]
    lines = sum(len([l for l in c.source.splitlines() if l.strip()]) for c in code)
    predictions = sum("prediction" in c.metadata.get("tags", []) for c in code)
    return words, lines, predictions


def minutes(path, walk, *, least_tries=1, least_hints=0):
    """The model's minutes for one notebook, as a dict of parts (see the module's table);
    each exercise counted with at least ``least_tries`` tries and ``least_hints`` hints."""
    words, lines, predictions = notebook_counts(path)
    exercises = walk.get("exercises", {})
    return {
        "reading": words / WORDS_PER_MIN,
        "code": lines / CODE_LINES_PER_MIN,
        "running": walk.get("run_s", 0.0) / 60.0,
        "predictions": PREDICTION_MIN * predictions,
        "exercises": sum(FIRST_TRY_MIN + TRY_MIN * (max(e["tries"], least_tries) - 1)
                         + HINT_MIN * max(e["hints"], least_hints) for e in exercises.values()),
        "views": VIEW_MIN * walk.get("views", 0),
    }


def table(walks, *, slower=False):
    """Rows (notebook, parts, total) for every notebook that has a walk, in number order; with
    ``slower``, for the slower student (see the module's docstring)."""
    least = dict(least_tries=SLOWER_TRIES, least_hints=SLOWER_HINTS) if slower else {}
    rows = []
    for path in sorted(NOTEBOOKS.glob("[0-9][0-9]_*.ipynb")):
        number = path.name[:2]
        if number not in walks:
            continue
        parts = minutes(path, walks[number], **least)
        rows.append((path.stem, parts, sum(parts.values())))
    return rows


def _print(rows):
    names = list(rows[0][1]) if rows else []
    print(f"{'notebook':34s}" + "".join(f"{n:>12s}" for n in names) + f"{'total':>8s}")
    path_total = further_total = 0.0
    for stem, parts, total in rows:
        print(f"{stem:34s}" + "".join(f"{parts[n]:12.1f}" for n in names) + f"{total:8.0f}")
        if stem[:2] in PATH:
            path_total += total
        else:
            further_total += total
    print(f"the path, 00-06: {path_total:.0f} min ({int(path_total // 60)} h "
          f"{round(path_total % 60):02d}); going further and 07: {further_total:.0f} min")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--walk", type=Path, default=WALK, help="the walk's record (JSON)")
    args = parser.parse_args(argv)
    walks = json.loads(args.walk.read_text(encoding="utf-8"))["notebooks"]
    for slower in (False, True):
        print(f"\n{'a slower student' if slower else 'as walked'}:")
        _print(table(walks, slower=slower))
    return 0


if __name__ == "__main__":
    sys.exit(main())
