"""Predictions: the student writes what they expect before a picture, the page checks it after.

A prediction cell (tags ``prediction`` and ``pNN_name``) calls :func:`predict` with the
student's guess, ``...`` as shipped; the cell after the picture calls :func:`held` with what
the picture measured.  A guess is not graded: a wrong one is the lesson's best moment, so its
verdict says what to look at, never "FAIL".

Example
-------
>>> predict("p02_grazing", ..., choices=("grows", "shrinks", "stays"))   # as shipped: waiting
>>> held("p02_grazing", "grows", look="the bricks slide further at a grazing view")
"""
from __future__ import annotations

import math
import sys
from dataclasses import dataclass

from tplib.student.needs import Needs
from tplib.student.verdicts import Shown
from tplib.i18n import N_, _
from tplib.validate import is_number

# prediction id -> (the student's guess, the choices or None for a number, its tolerance)
_guesses: dict[str, tuple[object, tuple | None, float | None]] = {}

#: the words a prediction's measurement answers with (the lesson's functions return them), marked
#: for the catalogue: :func:`held` compares the guess with the measurement in the reader's
#: language, so a French notebook offers the French words as its choices
CHOICES = (N_("top"), N_("bottom"), N_("left"), N_("right"), N_("yes"), N_("no"),
           N_("changes"), N_("stays"), N_("tile faces"), N_("grout and bevels"),
           N_("everything"), N_("nothing"), N_("grows"), N_("shrinks"), N_("every slice"),
           N_("some slices"), N_("no slice"), N_("normals"), N_("vertices"), N_("both"),
           N_("twice"), N_("four times"), N_("inside"), N_("outside"), N_("only adds"),
           N_("carves holes"), N_("bevels"), N_("everywhere"), N_("grow"), N_("shrink"),
           N_("stay"), N_("the smallest"), N_("a larger one"), N_("thicker"), N_("thinner"),
           N_("the same"), N_("swells"))

COLOURS = {"HELD": "#1b7f3b", "MISSED": "#8a5a00", "WAITING": "#555555", "NOTED": "#555555"}

#: the output's mime type that carries what a picture measured (:func:`held`), read by the
#: teacher's class report beside the guesses
MEASURED_MIME = "application/vnd.tplib.prediction+json"


@dataclass(frozen=True, repr=False)
class Verdict(Shown):
    """What the page says of a prediction: ``kind`` is WAITING, NOTED, HELD or MISSED; after
    the picture (:func:`held`), ``pid`` and what it ``measured``."""

    kind: str
    message: str
    pid: str | None = None
    measured: object = None

    def _repr_mimebundle_(self, include=None, exclude=None):
        if self.pid is None:
            return None
        measured = self.measured if isinstance(self.measured, str) else float(self.measured)
        return {MEASURED_MIME: {"pid": self.pid, "measured": measured}}

    def __bool__(self) -> bool:
        return self.kind == "HELD"

    def _label(self) -> str:
        return {"WAITING": _("WAITING for your guess"), "NOTED": _("GUESS NOTED"),
                "HELD": _("YOUR GUESS HELD"), "MISSED": _("NOT WHAT HAPPENED")}[self.kind]

    def _colour(self) -> str:
        return COLOURS[self.kind]


def _check_id(pid) -> str:
    if not isinstance(pid, str) or not pid.startswith("p") or not pid[1:3].isdigit():
        raise ValueError(f"a prediction id is 'pNN_name' (NN: the notebook's number), got {pid!r}")
    return pid


def _finite(value, what: str, fix: str = "") -> float:
    """``value`` (a real number) as a finite float, or a ValueError naming ``what`` and the
    numbers a prediction takes: ``10**400`` does not fit a float (OverflowError otherwise),
    and an infinite or NaN value can be neither guessed nor measured."""
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not math.isfinite(number):
        raise ValueError(_("{what} is {value}: a prediction compares finite numbers only, "
                           "between -{largest:.3g} and {largest:.3g}.{fix}").format(
            what=what, value=_shown(value), largest=sys.float_info.max,
            fix=f" {fix}" if fix else ""))
    return number


def _shown(value) -> str:
    """``value`` as the student wrote it, shortened when it is a huge integer."""
    text = repr(value) if not isinstance(value, int) else str(value)
    return text if len(text) <= 24 else _("a number of {digits} digits").format(
        digits=len(text.lstrip("-")))


def predict(pid: str, guess, *, choices=None, tolerance: float | None = None) -> Verdict:
    """Record the student's guess for prediction ``pid``, before the picture is drawn.

    Parameters
    ----------
    pid : str
        ``"pNN_name"``, NN the notebook's number.
    guess : object
        ``...`` as shipped (nothing guessed yet); else one of ``choices``, or a number.
    choices : sequence of str, optional
        The allowed answers; without it the guess is a number.
    tolerance : float, optional
        For a number: how far from the measured value still counts as right (relative, e.g.
        0.25 for 25 %); default 0.25.

    Returns
    -------
    Verdict
        WAITING when nothing is guessed, NOTED once the guess is valid (the picture comes next);
        a WAITING saying what to write when the guess is not one of the choices or not a number.

    Raises
    ------
    ValueError
        A number that is not finite (inf, NaN) or does not fit a float (``10**400``), or a
        ``tolerance`` that is not a finite number of at least 0.
    """
    _check_id(pid)
    _guesses.pop(pid, None)
    choices = None if choices is None else tuple(choices)
    if tolerance is not None:
        if not is_number(tolerance):
            raise ValueError(f"tolerance must be a number of at least 0 (0.25 for 25 %), "
                             f"got {tolerance!r}")
        tolerance = _finite(tolerance, "tolerance")
        if tolerance < 0:
            raise ValueError(f"tolerance must be at least 0 (0.25 for 25 %), got {tolerance!r}")
    if guess is Ellipsis or guess is None:
        return Verdict("WAITING", _waiting_text(choices))
    if choices is not None:
        if not isinstance(guess, str) or guess.strip().lower() not in [c.lower() for c in choices]:
            return Verdict("WAITING", _("{guess!r} is not one of the choices: {choices}.").format(
                guess=guess, choices=", ".join(repr(c) for c in choices)))
        guess = guess.strip().lower()
    else:
        if not is_number(guess):  # numpy scalars are numbers
            return Verdict("WAITING", _("write a number in the cell, got {guess!r}.").format(
                guess=guess))
        guess = _finite(guess, _("your guess"), _("Write a finite number in the cell."))
    _guesses[pid] = (guess, choices, 0.25 if tolerance is None else float(tolerance))
    return Verdict("NOTED", _("your guess is {guess}; run the picture below and see.").format(
        guess=guess if choices else f"{guess:g}"))


def _waiting_text(choices) -> str:
    if choices:
        return _("write your guess in the cell above, one of {choices}, then run it.").format(
            choices=", ".join(repr(c) for c in choices))
    return _("write your guess in the cell above, a number, then run it.")


def held(pid: str, measured, *, look: str) -> Verdict:
    """Compare the guess of ``pid`` with what the picture measured.

    Parameters
    ----------
    pid : str
        The prediction's id, as given to :func:`predict`.
    measured : str, float or Needs
        What the picture shows: one of the prediction's choices (an English word of
        :data:`CHOICES`, read in the chosen language), or a number (computed from the
        picture or the pass that drew it, never typed into the notebook).
    look : str
        What to look at in the picture, shown whichever way the guess went.

    Returns
    -------
    Verdict
        HELD or MISSED, each with the measured value and ``look``; WAITING when no guess was
        recorded in this session, or when ``measured`` is a :class:`~tplib.student.needs.Needs`
        (the picture needs an answer not passed yet: it says which and where).

    Raises
    ------
    ValueError
        A measured number that is not a number, not finite (inf, NaN: the measurement failed,
        and no guess holds against it) or does not fit a float.
    """
    _check_id(pid)
    if isinstance(measured, Needs):  # the picture needs an answer not passed yet
        return Verdict("WAITING", _("the picture cannot be measured yet: {why}").format(
            why=measured.reason))
    if pid not in _guesses:
        return Verdict("WAITING", _("no guess yet: fill in the prediction cell of {pid} above "
                                    "and run it, then run this cell again.").format(pid=pid),
                       pid, str(measured).strip().lower() if isinstance(measured, str)
                       else float(measured))
    guess, choices, tolerance = _guesses[pid]
    if choices is not None:
        measured_text = _(str(measured).strip()).lower()  # in the language of the choices
        right = guess == measured_text
    else:
        if not is_number(measured):
            raise ValueError(f"the measured value of {pid} must be a number, got {measured!r}")
        measured = _finite(measured, _("the measured value of {pid}").format(pid=pid))
        measured_text = _number_text(measured)
        right = abs(guess - measured) <= tolerance * max(abs(measured), 1e-12)
    if right:
        return Verdict("HELD", _("the picture gives {measured}, as you guessed. {look}").format(
            measured=measured_text, look=look), pid, measured_text if choices else measured)
    return Verdict("MISSED", _("you guessed {guess}, the picture gives {measured}. {look}").format(
        guess=guess if choices else _number_text(guess), measured=measured_text, look=look),
        pid, measured_text if choices else measured)


def _number_text(x: float) -> str:
    """A measured number as a student reads it: whole numbers whole, others to 3 digits
    (78.4743 reads 78.5, 0.72613 reads 0.726, 3030.0 reads 3030)."""
    if float(x).is_integer() or abs(x) >= 100:
        return f"{x:.0f}"
    return f"{x:.3g}"
