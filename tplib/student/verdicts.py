"""The verdict an exercise check returns: pass, fail, or waiting for an answer, with a message.

A check never raises because of the student's answer (the notebook cells run under nbval):
it returns a :class:`CheckResult`, which a notebook shows as a green PASS, a red FAIL (a wrong
answer, with a hint) or a neutral WAITING (the exercise as shipped, nothing written yet: what to
write and where).

A PASS is only what a check measured: a ``CheckResult(True, ...)`` made by hand shows the same
green PASS but unlocks nothing.  The check itself records its pass
(:func:`tplib.student.answers.passed`), :func:`tplib.student.answers.reveal` runs the check again on the answer
that passed before it shows what its PASS said, and a graded course runs its own locked check
cells (``python -m tplib release``).
"""
from __future__ import annotations

import html
from dataclasses import dataclass

from tplib.i18n import N_, _

# verdict → colour of its block in the notebook (WAITING: neutral grey, not an error)
COLOURS = {"PASS": "#1b7f3b", "FAIL": "#b00020", "WAITING": "#555555"}

# verdict → the word a student reads before the message (looked up when shown)
LABELS = {"PASS": N_("PASS"), "FAIL": N_("FAIL"), "WAITING": N_("WAITING for your answer")}


class Shown:
    """A verdict as a notebook shows it: its label, then its message, as text and as a
    coloured block.  A subclass has a ``message`` and gives ``_label()`` and ``_colour()``
    (this result and :class:`tplib.student.predictions.Verdict`)."""

    message: str

    def _label(self) -> str:
        raise NotImplementedError

    def _colour(self) -> str:
        raise NotImplementedError

    def __str__(self) -> str:
        return _("{label}: {message}").format(label=self._label(), message=self.message)

    __repr__ = __str__

    def _repr_html_(self) -> str:
        said = _("{label}: {message}").format(label=f"<b>{html.escape(self._label())}</b>",
                                               message=html.escape(self.message))
        return f"<pre style='color:{self._colour()};white-space:pre-wrap'>{said}</pre>"


@dataclass(frozen=True, repr=False)
class CheckResult(Shown):
    """The verdict of a check.

    Attributes
    ----------
    passed : bool
        Also the truth value of the result (``assert check(answer)`` in tests).
    message : str
        What was measured and a hint when it failed; what to write and where when waiting.
    waiting : bool
        True when the answer is the shipped placeholder (nothing written yet): neither pass
        nor fail.  Made by :func:`waiting`.
    misconception : str or None
        On a FAIL, the id of the mistake the check recognised in what the answer does (the
        ids of the teacher's notes, ``teacher/notes/qNN.md``); None when it names none.  The
        class report counts the class's wrong answers by it.
    """

    passed: bool
    message: str
    waiting: bool = False
    misconception: str | None = None

    def __post_init__(self):
        if self.passed and self.waiting:
            raise ValueError("a check result is passed or waiting, not both")
        if self.misconception is not None and (self.passed or self.waiting):
            raise ValueError("only a FAIL names a misconception")

    def __bool__(self) -> bool:
        return self.passed

    @property
    def verdict(self) -> str:
        """``"PASS"``, ``"FAIL"`` or ``"WAITING"`` (the same in every language; what a student
        reads is :data:`LABELS`' word, from the catalogue)."""
        return "PASS" if self.passed else "WAITING" if self.waiting else "FAIL"

    def _label(self) -> str:
        return _(LABELS[self.verdict])

    def _colour(self) -> str:
        return COLOURS[self.verdict]


def waiting(message: str) -> CheckResult:
    """The verdict for an exercise nobody has answered yet.

    Parameters
    ----------
    message : str
        What to write and where (the cell, the function or string to fill in), never the
        answer.
    """
    return CheckResult(False, message, waiting=True)
