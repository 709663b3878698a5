"""Nothing compiled or sent to the browser before a student's PASS holds the key's lines: a
fresh process, as a student's kernel starts (no key in the blocks, no passed lines), draws
every figure of the lab (the notebooks' pictures, tplib.lessons.figure_book), every pass's
output that an exercise block feeds (key_pictures) and the browser previews of those draws,
while every GLSL source handed to the driver (moderngl's program and compute shader) and
every preview source is captured; none holds a key line (tests/key_lines.py)."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from key_lines import leaks

pytestmark = pytest.mark.gl

ROOT = Path(__file__).resolve().parents[2]
TESTS = ROOT / "tests"

SCRIPT = r'''
import json, sys, tempfile
import moderngl

compiled, previews = [], []
program, compute = moderngl.Context.program, moderngl.Context.compute_shader

def spy_program(self, *args, **kwargs):
    compiled.extend(v for v in (*args, *kwargs.values()) if isinstance(v, str))
    return program(self, *args, **kwargs)

def spy_compute(self, source, *args, **kwargs):
    compiled.append(source)
    return compute(self, source, *args, **kwargs)

moderngl.Context.program, moderngl.Context.compute_shader = spy_program, spy_compute

from tplib.gl import draws
from tplib.display.preview_scene import SCENES
from tplib.lessons.figure_book import registry
import key_pictures

drawn, failed = [], {}
with draws.recording() as calls:
    for name, figure in registry().items():
        try:
            figure.make()
            drawn.append(name)
        except Exception as exc:  # a figure that cannot be drawn without an answer
            failed[name] = f"{type(exc).__name__}: {exc}"
    key_pictures.outputs()
for kind, _picture, params in calls:
    scene, _blobs = SCENES[kind](params)
    previews.extend(scene["sources"].values())
waiting = [name for name, figure in registry().items() if figure.waiting() is not None]
json.dump({"compiled": compiled, "previews": previews, "figures": drawn, "failed": failed,
           "waiting": waiting, "draws": len(calls)}, open(sys.argv[1], "w"))
'''


#: the scenarios: what the student passed before the fresh kernel started (their lines kept
#: in their folder of passed lines): nothing, or Q5 and Q6 (so that passes 2 to 4 draw)
PASSED = {"nothing": (), "q05 and q06": ("q05", "q06")}


@pytest.fixture(scope="module", params=sorted(PASSED))
def captured(request, tmp_path_factory):
    from tplib.student import key as _key

    folder = tmp_path_factory.mktemp("fresh")
    (folder / "passed").mkdir()
    for question in PASSED[request.param]:  # as if the student's own lines had passed
        (folder / "passed" / f"{question}.glsl").write_text(_key.answer(question))
    env = {**os.environ, "TPLIB_DRAW_WITH_KEY": "0", "TPLIB_PASSED_DIR": str(folder / "passed"),
           "PYTHONPATH": os.pathsep.join([str(ROOT), str(TESTS)])}
    proc = subprocess.run([sys.executable, "-c", SCRIPT, str(folder / "out.json")], env=env,
                          capture_output=True, text=True, cwd=folder)
    assert proc.returncode == 0, proc.stderr[-3000:]
    out = json.loads((folder / "out.json").read_text())
    out["passed"] = PASSED[request.param]
    return out


def _leaks(captured, kind):
    """The key lines in what was compiled or previewed, but those of the passed questions."""
    return sorted({leak for text in captured[kind] for leak in leaks(text)
                   if leak[0].split(".")[0] not in captured["passed"]})


#: a figure that needs an earlier answer to be drawn at all: the occlusion rays of a vertex
#: (13_texturing_further) need Q5's triangles; before Q5 passed there is no vertex to cast
#: from, and the figure says so (the book names it: tplib.student.needs)
NEED_AN_ANSWER = "q12_occlusion"


def test_the_fresh_run_compiled_and_previewed_the_lab(captured):
    assert len(captured["figures"]) > 20 and captured["draws"] > 10
    texts = "\n".join(captured["compiled"])
    for stage in ("list_triangles", "gen_vertices", "normal_tex", "slice_offset"):
        assert stage in texts  # every pass with an exercise block compiled
    assert len(captured["previews"]) >= 2
    if captured["passed"]:  # triangles: pass 4 and every figure drew
        assert "surface_colour" in texts and "triplanar_weights" in texts
        assert leaks(texts)  # the student's passed lines (here the key's) drew (control)
        assert NEED_AN_ANSWER not in captured["waiting"]
    else:
        assert NEED_AN_ANSWER in captured["waiting"]
    assert not captured["failed"], captured["failed"]  # each draws, or says what it needs


def test_nothing_compiled_before_a_pass_holds_a_key_line(captured):
    assert not _leaks(captured, "compiled")


def test_nothing_sent_to_the_browser_before_a_pass_holds_a_key_line(captured):
    assert not _leaks(captured, "previews")
