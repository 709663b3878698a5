"""What an autograder-test cell of the course shows in the student's notebook: the check's
verdict, not the points.

A released notebook's test cell (locked: nbgrader restores it before grading) imports the
question's check from tplib and calls :func:`score`, which shows the verdict of the answer as
the kernel holds it.  The points are never decided here: in ``nbgrader autograde`` the
course's grader (:class:`tplib.course.autograde.CleanGrades`) replaces this cell's output with
the grade it computed from the answer cell's text in a process of its own.  Until then the cell
reads 0 to nbgrader.
"""
from __future__ import annotations

import contextlib
import html
import io
import warnings
from dataclasses import dataclass

from tplib.student.verdicts import COLOURS, CheckResult
from tplib.i18n import N_, _

N_("WAITING")  # a Score's verdict word, with PASS and FAIL (the verdicts' own)


def points_label(question: str, earned: float, points: float) -> str:
    """``"Q4: 1 of 1 point"``, from the catalogue."""
    return (_("{question}: {earned:g} of {points:g} point") if points == 1 else
            _("{question}: {earned:g} of {points:g} points")).format(
        question=f"Q{int(question[1:])}", earned=earned, points=points)


def verdict_html(label: str, verdict: str, message: str) -> str:
    """A verdict as a coloured block: the label in bold, the verdict's word (PASS, FAIL,
    WAITING, in the chosen language), the message."""
    colour = COLOURS.get(verdict, COLOURS["FAIL"])
    return (f"<pre style='color:{colour};white-space:pre-wrap'><b>{html.escape(label)}"
            f"</b> ({html.escape(_(verdict))})\n{html.escape(message)}</pre>")


@dataclass(frozen=True)
class Shown:
    """The verdict a test cell shows in the student's notebook."""

    question: str
    verdict: str
    message: str

    def __repr__(self) -> str:  # nbgrader reads the cell's text/plain result as the points
        return "0"

    def _repr_html_(self) -> str:
        label = _("Q{n}, in this notebook").format(n=int(self.question[1:]))
        note = _("The points come from the course's grader, which reads your answer cell's "
                 "text as written and runs this check apart from this notebook.")
        return verdict_html(label, self.verdict, f"{self.message}\n\n{note}")


def score(question: str, points: float, form: str, run) -> Shown:
    """Run a question's check in the notebook and show its verdict.

    Parameters
    ----------
    question : str
        ``"qNN"``.
    points : float
        What a pass is worth (read by the grader, not here).
    form : str
        How the grader reads the answer (read by the grader, not here).
    run : callable
        No arguments; calls the check (imported from tplib in the test cell) on the answer.

    Returns
    -------
    Shown
    """
    stderr = io.StringIO()  # anything written to stderr would read as an error
    try:
        with warnings.catch_warnings(), contextlib.redirect_stderr(stderr):
            warnings.simplefilter("ignore")
            result = run()
    except Exception as exc:  # noqa: BLE001 - whatever the answer did, it is shown
        return Shown(question, "FAIL", _(
            "The check could not run on your answer: {error}. Run the answer cell above, "
            "then this one.").format(error=f"{type(exc).__name__}: {exc}"))
    if not isinstance(result, CheckResult):
        return Shown(question, "FAIL", _("The check returned {kind}, not a verdict.").format(
            kind=type(result).__name__))
    return Shown(question, result.verdict, result.message)
