"""The grader's process for one question: tplib's check on one answer, its verdict as JSON.

Started by :func:`tplib.course.grader.grade_question` as ``python -I`` in an empty folder, with
tplib's own folder first on ``sys.path``: no folder beside the student's notebook, no
``PYTHONPATH``, no student's kernel.  It reads one request on stdin,
``{"spec": QuestionSpec fields, "answer": repr of the answer}``, calls the question's check
(imported from tplib, as the test cell names it) and writes ``{"verdict", "message",
"misconception"}`` on the stdout it was given; whatever the check prints goes to stderr.

A data or GLSL answer reaches the check as the literal read from the cell; Q2's function as a
stand-in that runs the student's code in a third process (:mod:`tplib.course.sandbox`) and
returns only the values it computed.
"""
from __future__ import annotations

import ast
import json
import os
import subprocess
import sys

#: exception names the stand-in re-raises as they are (the check treats them apart)
_KNOWN = {"NotImplementedError": NotImplementedError}


class StudentFunction:
    """A stand-in for the student's function: each call sends its arguments to the sandbox
    process and returns the values it sent back (numbers in lists, as numpy arrays)."""

    def __init__(self, source: str, name: str):
        self.name = name
        from pathlib import Path

        sandbox = Path(__file__).resolve().with_name("sandbox.py")  # a script: no tplib loaded
        self._process = subprocess.Popen(
            [sys.executable, "-I", str(sandbox)], stdin=subprocess.PIPE,
            stdout=subprocess.PIPE, text=True, cwd=os.getcwd())
        self.loaded = self._ask({"source": source, "name": name})

    def _ask(self, request: dict) -> dict:
        try:
            self._process.stdin.write(json.dumps(request) + "\n")
            self._process.stdin.flush()
            line = self._process.stdout.readline()
        except (BrokenPipeError, OSError):
            line = ""
        if not line:
            code = self._process.poll()
            from tplib.i18n import _

            return {"raised": "ProcessExited", "message": _(
                "the process running your function ended (exit code {code})").format(code=code)}
        try:
            reply = json.loads(line)
        except ValueError:
            return {"raised": "ProtocolError", "message": "-"}
        return reply if isinstance(reply, dict) else {"raised": "ProtocolError", "message": ""}

    def __call__(self, *args):
        import numpy as np

        reply = self._ask({"args": [np.asarray(a, dtype=np.float64).tolist() for a in args]})
        if "raised" in reply:
            kind = str(reply.get("raised"))
            error = _KNOWN.get(kind) or type(kind if kind.isidentifier() else "Error",
                                             (Exception,), {})
            raise error(str(reply.get("message", "")))
        value = reply.get("value")
        if value is None:
            return None
        if not isinstance(value, list):
            raise TypeError("your function must return T, B")
        return tuple(np.asarray(v, dtype=np.float64) for v in value)

    def close(self):
        if self._process.poll() is None:
            self._process.kill()
        self._process.wait()


def verdict(spec: dict, answer):
    """Run the check of ``spec`` on ``answer``: a :class:`tplib.student.verdicts.CheckResult`."""
    from tplib.i18n import _
    from tplib.student.verdicts import CheckResult

    namespace: dict = {}
    exec("\n".join(spec["imports"]), namespace)  # noqa: S102 - the teacher's test cell
    stand_in = None
    if spec["form"] == "python":
        stand_in = StudentFunction(answer, spec["variable"])
        if "raised" in stand_in.loaded:
            stand_in.close()
            return CheckResult(False, _("your answer cell could not run: {kind}: {error}").format(
                kind=stand_in.loaded["raised"], error=stand_in.loaded["message"]))
        if not stand_in.loaded.get("callable"):
            stand_in.close()
            return CheckResult(False, _("{name} must be a function, got {kind}").format(
                name=spec["variable"], kind=stand_in.loaded.get("kind")))
        namespace[spec["variable"]] = stand_in
    else:
        namespace[spec["variable"]] = answer
    try:
        return eval(spec["call"], namespace)  # noqa: S307 - the teacher's test cell
    finally:
        if stand_in is not None:
            stand_in.close()


def main() -> None:
    """Read a request on stdin, write the verdict's JSON on the stdout given."""
    out = os.fdopen(os.dup(1), "w", encoding="utf-8")
    os.dup2(2, 1)  # what the check prints goes to stderr
    sys.stdout = sys.stderr
    request = json.loads(sys.stdin.read())
    spec = request["spec"]
    answer = (request["answer"] if spec["form"] == "python"
              else ast.literal_eval(request["answer"]))
    result = verdict(spec, answer)
    out.write(json.dumps({"verdict": result.verdict, "message": result.message,
                          "misconception": getattr(result, "misconception", None)}))
    out.flush()
