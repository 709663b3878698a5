"""What a lesson's picture or measurement shows while it needs an answer the student has not
passed: which question, and where to pass it.

On a student's install the shaders' exercise blocks draw the lab without each step until its
check passes (:mod:`tplib.student.blocks`): before Q5 no cell has a case, so there is no
triangle to measure or to show.  A lesson function that needs a step says so with
:func:`needs`; while the step is missing it returns a :class:`Needs` instead of running: a
text (it prints, fills a caption), shown as a grey WAITING block, that
:func:`tplib.student.predictions.held` waits on instead of judging.

Example
-------
>>> @needs("q05")
... def cut_cells(passes): ...
>>> cut_cells(passes)            # before Q5 passed: a Needs, not a measurement
WAITING for an earlier answer: needs Q5's answer (...): pass Q5's check in 03_...
"""
from __future__ import annotations

import functools

from tplib.i18n import _
from tplib.student import blocks
from tplib.student.verdicts import COLOURS, Shown


def missing(questions) -> tuple[str, ...]:
    """The questions of ``questions`` whose step the blocks draw without (in their order)."""
    return tuple(q for q in questions if not blocks.draws(q))


def needs_text(question: str) -> str:
    """One sentence: what ``question``'s answer draws, and where its check is passed."""
    notebook, what = blocks.NEEDS[question]
    return _("needs Q{n}'s answer ({what}): pass Q{n}'s check in {notebook}.").format(
        n=int(question[1:]), what=_(what), notebook=notebook)


class Needs(Shown, str):
    """What stands for a picture or a measurement that needs answers not passed yet:
    ``WAITING for an earlier answer:`` then :attr:`reason`.  A ``str`` (it prints, fills a
    caption); a notebook shows it as a grey block; what is taken from it, a product
    (``100 * share``) or a public attribute (``table.shrink``), is itself: a measurement of
    a waiting one still waits.  :attr:`questions` are the missing ones; :attr:`message`, as
    a verdict's, is :attr:`reason`.

    With ``made_before``, the answers have passed but the cell's input (a volume, the passes'
    output) was made by a cell run before they did: the reason says to run that cell again.
    """

    questions: tuple[str, ...]
    reason: str  #: the sentences of :func:`needs_text`, one per question, then to run again

    def __new__(cls, questions, made_before: bool = False):
        questions = tuple(questions)
        if not questions:
            raise ValueError("a Needs names at least one question not passed yet")
        if made_before:
            reason = _("this cell's input was made before {answers} passed: run again the "
                       "cell above that makes it, then this one.").format(
                answers=_(" and ").join(_("Q{n}'s answer").format(n=int(q[1:]))
                                        for q in questions))
        else:
            reason = "\n".join([needs_text(q) for q in questions]
                               + [_("Then run this cell again.")])
        self = str.__new__(cls, f"{_('WAITING for an earlier answer')}: {reason}")
        self.questions, self.reason, self.message = questions, reason, reason
        return self

    def __mul__(self, other):  # a measurement scaled (``100 * share``) still waits
        return self

    __rmul__ = __mul__

    def __getattr__(self, name: str):  # only names str lacks; IPython's probes (_...) fail
        if name.startswith("_"):
            raise AttributeError(name)
        return self

    def where(self) -> str:
        """The missing questions and their notebooks, short: ``Q5 (03_...ipynb), Q6 (...)``."""
        return ", ".join(_("Q{n} ({notebook})").format(n=int(q[1:]), notebook=blocks.NEEDS[q][0])
                         for q in self.questions)

    def _label(self) -> str:
        return _("WAITING for an earlier answer")

    def _colour(self) -> str:
        return COLOURS["WAITING"]


def waiting_for(*questions: str) -> Needs | None:
    """``Needs`` of the questions whose steps are missing, or None when every step is drawn:
    for a cell that runs the passes itself (``for cells in ... if not waiting_for(...)``)."""
    absent = missing(questions)
    return Needs(absent) if absent else None


def needs(*questions: str, instead=None, made_before=None):
    """Decorate a lesson function whose result needs ``questions``' steps drawn: while one is
    missing (:func:`missing`), the function is not run and returns ``Needs(missing)``, or
    ``instead(Needs(missing))`` where the caller wants another kind of result (a picture
    saying so, a stored picture of the result).  The decorated function's ``needs`` attribute
    holds ``questions`` (the figure book reads it).

    ``made_before``, for a function of an earlier cell's output: called with the function's
    arguments, True when that output was drawn without the steps (an empty vertex buffer, a
    volume with one layer): the function then returns ``Needs(questions, made_before=True)``,
    which says to run that cell again.

    Raises
    ------
    ValueError
        A question has no exercise block (:data:`tplib.student.blocks.NEEDS`).
    """
    for q in questions:
        if q not in blocks.NEEDS:
            raise ValueError(f"no exercise block answers {q!r}; the blocks' questions are "
                             f"{', '.join(sorted(blocks.NEEDS))}")

    def decorate(fn):
        @functools.wraps(fn)
        def wrapper(*args, **kwargs):
            waiting = waiting_for(*questions)
            if waiting is None and made_before is not None and made_before(*args, **kwargs):
                waiting = Needs(questions, made_before=True)
            if waiting is not None:
                return waiting if instead is None else instead(waiting)
            return fn(*args, **kwargs)

        wrapper.needs = questions
        return wrapper

    return decorate
