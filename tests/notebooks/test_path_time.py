"""The path's time: tools/path_time.py's model over the recorded walk, and 00's map.

* the model counts what it says it counts (a notebook built here, numbers known);
* the recorded walk (tools/path_walk.json) covers every exercise of the path, and each of its
  notebooks exists;
* 00's map gives, for each notebook, the minutes the model gives for the recorded walk and for
  the slower student (within 5 min, since the map rounds to 5), and their totals for the path;
* the path as walked, 00-06, fits the 3 h 30 of a session.
"""
from __future__ import annotations

import importlib.util
import json
import re
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("path_time", ROOT / "tools" / "path_time.py")
path_time = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(path_time)

SESSION_MIN = 210
MAP_ROW = re.compile(r"^\| `(\d\d)_\w+` \|.*\| (\d+)(?:–(\d+))? min")
MAP_TOTAL = re.compile(r"the path \(00 to 06\) about (\d) h (\d\d) to (\d) h (\d\d)")


def _walk():
    return json.loads(path_time.WALK.read_text(encoding="utf-8"))["notebooks"]


def _map_cell():
    nb = nbformat.read(ROOT / "notebooks" / "00_start_here.ipynb", as_version=4)
    return next(c.source for c in nb.cells if c.source.startswith("## Map of the lab"))


def test_the_model_counts_words_lines_and_predictions(tmp_path):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("one two three\nfour"),
                nbformat.v4.new_code_cell("a = 1\n\nb = 2"),
                nbformat.v4.new_code_cell("answers.predict('x', ...)")]
    nb.cells[2].metadata["tags"] = ["prediction"]
    path = tmp_path / "99_made_here.ipynb"
    nbformat.write(nb, path)
    assert path_time.notebook_counts(path) == (4, 3, 1)
    parts = path_time.minutes(path, {"exercises": {"q99": {"tries": 3, "hints": 2}},
                                     "views": 2, "run_s": 30})
    assert parts["reading"] == pytest.approx(4 / path_time.WORDS_PER_MIN)
    assert parts["code"] == pytest.approx(0.3)
    assert parts["predictions"] == pytest.approx(2.0)
    assert parts["exercises"] == pytest.approx(5 + 3 * 2 + 1.5 * 2)
    assert parts["views"] == 2 and parts["running"] == pytest.approx(0.5)


def test_the_walk_covers_every_exercise_of_the_path():
    walk = _walk()
    for number in path_time.PATH:
        path = next((ROOT / "notebooks").glob(f"{number}_*.ipynb"))
        nb = nbformat.read(path, as_version=4)
        exercises = {t for c in nb.cells if "exercise" in c.metadata.get("tags", [])
                     for t in c.metadata["tags"] if re.fullmatch(r"q\d\d", t)}
        assert exercises <= set(walk[number]["exercises"]), (number, exercises)
        for record in walk[number]["exercises"].values():
            assert record["tries"] >= 1 and record["hints"] >= 0


def test_00s_map_gives_the_walks_minutes():
    walked = {stem[:2]: total for stem, _, total in path_time.table(_walk())}
    slower = {stem[:2]: total for stem, _, total in path_time.table(_walk(), slower=True)}
    rows = [MAP_ROW.match(line) for line in _map_cell().splitlines()]
    rows = {m.group(1): m for m in rows if m}
    assert set(path_time.PATH) - {"00"} <= set(rows)
    for number, row in rows.items():
        assert abs(int(row.group(2)) - walked[number]) <= 5, (number, row.group(0))
        if number in path_time.PATH:
            assert abs(int(row.group(3)) - slower[number]) <= 5, (number, row.group(0))
    h1, m1, h2, m2 = map(int, MAP_TOTAL.search(_map_cell().replace("\n", " ")).groups())
    assert abs(60 * h1 + m1 - sum(walked[n] for n in path_time.PATH)) <= 5
    assert abs(60 * h2 + m2 - sum(slower[n] for n in path_time.PATH)) <= 5


def test_the_path_fits_one_session():
    totals = {stem[:2]: total for stem, _, total in path_time.table(_walk())}
    assert sum(totals[n] for n in path_time.PATH) <= SESSION_MIN
