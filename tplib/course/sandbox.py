"""The process that runs a student's Python answer (Q2's function) for the grader, and hands
back only values.

Started by :class:`tplib.course.worker.StudentFunction` as a script, ``python -I sandbox.py``,
in the grader's empty folder: no tplib module is loaded in this process (this file imports
only the standard library, numpy and IPython's input transformer), and importing tplib fails
(the answer must compute, not call the lab's own function).  The answer's stdout is stderr:
the pipe to the grader carries JSON lines only.

This is a process boundary, not a container: the answer runs as the grading user, on the
grading machine's files.  Run the grading where the students' code may run.

Protocol, one JSON object a line: first ``{"source", "name"}`` (the answer cell, each top-level
statement run in turn, those that fail skipped: a ``%magic`` or a ``print`` costs nothing),
answered ``{"callable": bool, "kind": type name}``; then ``{"args": [lists of numbers]}`` for
each call, answered ``{"value": [lists of numbers] or None}`` or ``{"raised": name,
"message"}``.
"""
from __future__ import annotations

import ast
import importlib.abc
import json
import os
import sys


class _NoTplib(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name == "tplib" or name.startswith("tplib."):
            raise ImportError("tplib is not importable where the grader runs your function")
        return None


def _load(source: str) -> dict:
    import numpy

    namespace: dict = {"__name__": "__answer__", "np": numpy}  # the notebook's own import
    try:
        from IPython.core.inputtransformer2 import TransformerManager

        source = TransformerManager().transform_cell(source)
    except ImportError:
        pass
    for node in ast.parse(source).body:
        try:
            exec(compile(ast.Module([node], []), "<answer cell>", "exec"), namespace)  # noqa: S102
        except Exception:  # noqa: BLE001 - a statement of the cell that fails is skipped
            continue
    return namespace


def _values(result):
    import numpy as np

    if result is None:
        return None
    return [np.asarray(v, dtype=np.float64).tolist() for v in result]


def main() -> None:
    """Serve the grader's requests until stdin closes."""
    sys.meta_path.insert(0, _NoTplib())
    pipe = os.fdopen(os.dup(1), "w", encoding="utf-8")
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    requests = sys.stdin
    function = None

    def reply(obj):
        pipe.write(json.dumps(obj) + "\n")
        pipe.flush()

    for line in requests:
        request = json.loads(line)
        if "source" in request:
            try:
                function = _load(request["source"]).get(request["name"])
            except Exception as exc:  # noqa: BLE001 - a cell that does not parse
                reply({"raised": type(exc).__name__, "message": str(exc)})
                continue
            reply({"callable": callable(function), "kind": type(function).__name__})
            continue
        try:
            import numpy as np

            value = _values(function(*(np.asarray(a, dtype=np.float64)
                                       for a in request["args"])))
        except BaseException as exc:  # noqa: BLE001 - the student's bug, named to the check
            reply({"raised": type(exc).__name__, "message": str(exc)[:300]})
            continue
        reply({"value": value})


if __name__ == "__main__":
    main()
