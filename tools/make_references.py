"""Make the stored results the checks compare with (tplib/student/references/), from the
teacher's key: run in the course's checkout, after editing teacher/key/.

    python tools/make_references.py [OUT]     # default: tplib/student/references

Each question's results are its check's own ``measure_*`` function run on the key's answer
(tplib/student/checks/), on the GL renderer of this machine (written in lines.json: the
checks' tolerances cover other drivers).  The pictures of the finished lab that a result needs
(Q9 and Q10's triangle records, Q11's target) are drawn with the key in every block.
"""
from __future__ import annotations

import json
import os
import re
import sys
from pathlib import Path

os.environ["TPLIB_DRAW_WITH_KEY"] = "1"  # before tplib: the passes draw the finished lab

import numpy as np  # noqa: E402

from tplib import gl  # noqa: E402
from tplib import marching_cubes as mc  # noqa: E402
from tplib.student import key as _key  # noqa: E402
from tplib.student.blocks import QUESTION_OF, forget  # noqa: E402
from tplib.student.checks import quad, shading, shapes  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = ROOT / "tplib" / "student" / "references"
_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.DOTALL)


def _key_function(name: str, source: str):
    namespace = {"np": np}
    exec(compile(source, "teacher/key/q02.py", "exec"), namespace)
    return namespace[name]


def _records(density: str):
    return mc.list_triangles(density, bounds=shading.ELLIPSOID_BOUNDS,
                             cells=shading.ELLIPSOID_CELLS)


def measurements() -> dict[str, dict[str, np.ndarray]]:
    """``{question: {name: array}}``: every stored result, from the key."""
    forget()  # no student's passed lines: the key in every block
    answer = _key.answer
    records = {name: _records(density) for name, density in shading.SURFACES.items()}
    return {
        "q01": quad.measure_normal_lighting(answer("q01")),
        "q02": quad.measure_tangent_frame(_key_function("tangent_bitangent", answer("q02"))),
        "q04": quad.measure_parallax_offset(answer("q04")),
        "q09": shading.measure_vertices("q09", answer("q09"), records),
        "q10": shading.measure_vertices("q10", answer("q10"), records),
        "q11": shapes.measure_target(answer("q11")),
        "q12": shading.measure_triplanar_blend(answer("q12")),
    }


def facts() -> dict:
    """lines.json: the renderer, and how many lines of code each block's answer has."""
    lines = {}
    for block, question in QUESTION_OF.items():
        text = _COMMENT.sub("", _key.answer(question))
        lines[block] = sum(1 for line in text.splitlines() if line.strip())
    renderer = gl.call(lambda ctx: f"{ctx.info['GL_RENDERER']} | {ctx.info['GL_VERSION']}")
    return {"renderer": renderer, "lines": lines}


def write(out: Path) -> list[Path]:
    """Write every question's ``qNN.npz`` and ``lines.json`` into ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for question, arrays in measurements().items():
        path = out / f"{question}.npz"
        np.savez_compressed(path, **arrays)
        written.append(path)
    path = out / "lines.json"
    path.write_text(json.dumps(facts(), indent=1, sort_keys=True) + "\n", encoding="utf-8")
    return [*written, path]


if __name__ == "__main__":
    target = Path(sys.argv[1]) if len(sys.argv) > 1 else DEFAULT
    for p in write(target):
        print(p)
