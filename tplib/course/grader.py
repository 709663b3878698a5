"""The course's grader: each question graded from its answer cell's text, outside the
student's kernel.

For each test cell of a notebook (:func:`tplib.course.submission.question_spec`), the answer is
read from its answer cell as a literal (:func:`tplib.course.submission.read_answer`) and judged
by tplib's check in a fresh process (:mod:`tplib.course.worker`, ``python -I`` in an empty
folder, in its own process group): what the student's code did in the kernel (patched tplib,
output turned off, a folder named ``tplib`` beside the notebook, an object that equals
anything) is never seen.  A process that dies or runs past ``timeout`` costs that question
only, with a reason.

:class:`tplib.course.autograde.CleanGrades` calls :func:`grade_notebook` inside ``nbgrader
autograde``.
"""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path

from tplib.course import submission
from tplib.i18n import _

#: seconds a question's grading process may run (the teacher sets it at release time)
TIMEOUT = 120.0

#: the mime type of a test cell's output that carries its question's grade as JSON
#: (:meth:`Grade.to_json`; what ``python -m tplib class-report`` reads)
GRADE_MIME = "application/vnd.tplib.grade+json"


@dataclass(frozen=True)
class Grade:
    """One question's grade and why.

    Attributes
    ----------
    question : str
    earned, points : float
    verdict : str
        ``"PASS"``, ``"FAIL"`` or ``"WAITING"`` (the cell as shipped).
    message : str
        The check's message, or why the answer could not be judged.
    misconception : str or None
        The id of the mistake the check recognised, when it names one.
    """

    question: str
    earned: float
    points: float
    verdict: str
    message: str
    misconception: str | None = None

    def to_json(self) -> dict:
        return asdict(self)

    def output(self):
        """The test cell's output that shows this grade: the points as text (what nbgrader
        reads), the verdict and its reason as HTML, the grade as JSON (:data:`GRADE_MIME`)."""
        import nbformat

        from tplib.course.grading import points_label, verdict_html

        label = points_label(self.question, self.earned, self.points)
        return nbformat.v4.new_output("execute_result", execution_count=None, data={
            "text/plain": f"{self.earned:g}",
            "text/html": verdict_html(label, self.verdict, self.message),
            GRADE_MIME: self.to_json()})


def _boot() -> str:
    root = str(Path(__file__).resolve().parents[2])
    return (f"import sys; sys.path.insert(0, {root!r}); "
            "from tplib.course.worker import main; main()")


def _fail(spec, message: str) -> Grade:
    return Grade(spec.question, 0.0, spec.points, "FAIL", message)


def run_worker(request: dict, timeout: float,
               language: str | None = None) -> tuple[dict | None, str]:
    """Run :mod:`tplib.course.worker` on ``request``: ``(its JSON reply, "")`` or ``(None,
    why it gave none)``.  The process and any it started are killed at ``timeout``; its
    messages are in ``language`` (the notebook's, :func:`notebook_language`) when given."""
    with tempfile.TemporaryDirectory(prefix="tplib-grade-") as empty:
        # a check's PASS keeps the passed lines for later sessions: here, in this folder only,
        # so that no student's lines reach another's grading
        env = {**os.environ, "TPLIB_PASSED_DIR": os.path.join(empty, "passed")}
        if language:
            env["LANGUAGE"] = language  # tplib.i18n follows Python's conventions
        process = subprocess.Popen([sys.executable, "-I", "-c", _boot()], cwd=empty, env=env,
                                   stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                   stderr=subprocess.PIPE, text=True, start_new_session=True)
        try:
            out, err = process.communicate(json.dumps(request), timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.communicate()
            return None, _("its grading ran past the time limit ({seconds:g} s) and was "
                           "stopped: an endless loop, or a shader too slow to draw").format(
                seconds=timeout)
        finally:
            try:  # the sandbox of Q2 (same process group) goes with it
                os.killpg(process.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
    try:
        return json.loads(out), ""
    except ValueError:
        tail = " ".join(err.strip().splitlines()[-2:])[:300]
        return None, _("its grading process ended (exit code {code}) before a verdict: "
                       "{tail}").format(code=process.returncode, tail=tail or "-")


def grade_question(spec: submission.QuestionSpec, answer_source: str | None,
                   timeout: float = TIMEOUT, language: str | None = None) -> Grade:
    """Grade one question from its answer cell's source.

    Parameters
    ----------
    spec : QuestionSpec
        From the question's test cell.
    answer_source : str or None
        The answer cell's source; None: the notebook has no such cell.
    timeout : float
        Seconds the grading process may run (> 0).
    language : str, optional
        The language of the check's messages (the notebook's).

    Raises
    ------
    ValueError
        ``timeout`` is not a positive number.
    """
    if not (isinstance(timeout, (int, float)) and timeout > 0):
        raise ValueError(f"timeout must be a number of seconds > 0, got {timeout!r}")
    if answer_source is None:
        return _fail(spec, _("the answer cell of {question} is missing from the notebook")
                     .format(question=spec.question))
    try:
        answer = submission.read_answer(answer_source, spec.variable, spec.form)
    except submission.NotALiteral as exc:
        return _fail(spec, str(exc))
    request = {"spec": {"call": spec.call, "imports": list(spec.imports),
                        "variable": spec.variable, "form": spec.form},
               "answer": answer if spec.form == "python" else submission.literal_source(answer)}
    reply, why = run_worker(request, timeout, language)
    if reply is None:
        return _fail(spec, _("{question}: {why}.").format(question=spec.question, why=why))
    passed = reply.get("verdict") == "PASS"
    return Grade(spec.question, spec.points if passed else 0.0, spec.points,
                 str(reply.get("verdict")), str(reply.get("message", "")),
                 reply.get("misconception"))


def _grade_id(cell) -> str:
    return cell.get("metadata", {}).get("nbgrader", {}).get("grade_id", "")


def question_specs(nb) -> dict[str, submission.QuestionSpec]:
    """``{question: spec}`` of every test cell of ``nb``: the teacher's notebook (the course's
    ``source/``), never a submission, whose test cells the student could have rewritten."""
    found = {}
    for cell in nb.cells:
        if cell.cell_type == "code" and _grade_id(cell).endswith("_check"):
            spec = submission.question_spec(cell.source)
            if spec is not None:
                found[spec.question] = spec
    return found


def answer_sources(nb) -> dict[str, str]:
    """``{question: source}`` of the answer cells (``qNN_answer``) of a submitted notebook; the
    first where a student duplicated one."""
    found: dict[str, str] = {}
    for cell in nb.cells:
        grade_id = _grade_id(cell)
        if cell.cell_type == "code" and grade_id.endswith("_answer"):
            found.setdefault(grade_id[:-len("_answer")], cell.source)
    return found


def grade_notebook(nb, specs: dict[str, submission.QuestionSpec],
                   timeout: float = TIMEOUT, jobs: int = 2) -> dict[str, Grade]:
    """``{question: Grade}`` of the submitted notebook ``nb`` (an nbformat node) for every
    question of ``specs`` (:func:`question_specs` of the teacher's notebook), ``jobs``
    questions at a time."""
    from concurrent.futures import ThreadPoolExecutor

    sources = answer_sources(nb)
    language = notebook_language(nb)
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        futures = {q: pool.submit(grade_question, spec, sources.get(q), timeout, language)
                   for q, spec in specs.items()}
        return {q: future.result() for q, future in futures.items()}


def notebook_language(nb) -> str | None:
    """The language a notebook reads its messages in: the code of its ``set_language("fr")``
    cell (the French edition's first cell), or None (the environment's)."""
    import re

    for cell in nb.cells:
        if cell.get("cell_type") == "code":
            found = re.search(r"set_language\(\s*['\"]([A-Za-z_]+)['\"]\s*\)", cell.source)
            if found:
                return found.group(1)
    return None
