"""What an nbgrader autograder-test cell of the course runs: the check, then the points.

A released notebook's test cell (locked: nbgrader restores it before grading) imports the
question's check again from tplib and calls :func:`score`.  nbgrader reads the points from the
cell's result: :class:`Score` shows as its number of points in plain text (nbgrader's partial
credit) and as the check's verdict in the notebook.  An error in the cell also scores 0.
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


@dataclass(frozen=True)
class Score:
    """The points a question's answer earned, with the verdict that gave them."""

    question: str
    earned: float
    points: float
    verdict: str
    message: str

    def __repr__(self) -> str:  # nbgrader reads the cell's text/plain result as the points
        return f"{self.earned:g}"

    def _repr_html_(self) -> str:
        # the verdict's word in the course's language: PASS, FAIL, WAITING (N_ below)
        colour = COLOURS.get(self.verdict, COLOURS["FAIL"])
        label = (_("{question}: {earned:g} of {points:g} point") if self.points == 1 else
                 _("{question}: {earned:g} of {points:g} points")).format(
            question=f"Q{int(self.question[1:])}", earned=self.earned, points=self.points)
        return (f"<pre style='color:{colour};white-space:pre-wrap'><b>{html.escape(label)}"
                f"</b> ({html.escape(_(self.verdict))})\n{html.escape(self.message)}</pre>")


def score(question: str, points: float, run) -> Score:
    """Run a question's check and turn its verdict into points.

    Parameters
    ----------
    question : str
        ``"qNN"``.
    points : float
        What a pass is worth; a FAIL, a WAITING (the cell as shipped) or a check that cannot
        run (the answer's name deleted, a crash) earns 0.
    run : callable
        No arguments; calls the check (imported from tplib in the test cell) on the answer.

    Returns
    -------
    Score
    """
    stderr = io.StringIO()  # anything written to stderr would make nbgrader give 0
    try:
        with warnings.catch_warnings(), contextlib.redirect_stderr(stderr):
            warnings.simplefilter("ignore")
            result = run()
    except Exception as exc:  # noqa: BLE001 - whatever the answer did, it earns nothing
        return Score(question, 0, points, "FAIL", _(
            "The check could not run on your answer: {error}. Run the answer cell above, "
            "then this one.").format(error=f"{type(exc).__name__}: {exc}"))
    if not isinstance(result, CheckResult):
        return Score(question, 0, points, "FAIL", _(
            "The check returned {kind}, not a verdict.").format(kind=type(result).__name__))
    return Score(question, points if result.passed else 0, points, result.verdict,
                 result.message)
