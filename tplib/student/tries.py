"""How fast a check may be tried again: a check whose FAIL says how many entries are right
(Q3, Q7, Q8) could be brute-forced by a loop; it refuses the tenth try within a minute, and
says what to think about instead.

The state is kept per kernel session (this module's :data:`LIMIT`); the clock is passed in, so
tests run with a fake one instead of sleeping.
"""
from __future__ import annotations

import time

from tplib.student.verdicts import CheckResult
from tplib.i18n import N_, _

#: tries judged within :data:`WINDOW` seconds before the next one is refused
MOST, WINDOW = 9, 60.0

#: what a refusal tells the student to do instead, unless the check names its own idea
THINK = N_("run the hint cell, look again at the pictures and the measurement above.")


class TryLimit:
    """At most ``most`` judged tries of a question within ``window`` seconds.

    Parameters
    ----------
    most : int
        Tries allowed in the window (>= 1); the next one is refused.
    window : float
        Seconds (> 0).

    Raises
    ------
    ValueError
        ``most`` is not an int >= 1 or ``window`` is not > 0.
    """

    def __init__(self, most: int = MOST, window: float = WINDOW):
        if isinstance(most, bool) or not isinstance(most, int) or most < 1 or not window > 0:
            raise ValueError(f"a try limit needs most, an int >= 1, and window > 0 seconds; "
                             f"got most={most!r}, window={window!r}")
        self.most, self.window = most, float(window)
        self._times: dict[str, list[float]] = {}

    def refuse(self, question: str, now: float, think: str = THINK) -> CheckResult | None:
        """A FAIL refusing this try of ``question`` at time ``now``, else None (the try is
        counted).

        A refused try is not counted; a time before the last one recorded (another clock)
        starts afresh.  ``think`` (an English message, looked up in the catalogue here) is
        what the refusal asks the student to think about instead of trying again.
        """
        times = [t for t in self._times.get(question, []) if 0.0 <= now - t < self.window]
        if len(times) >= self.most:
            wait = self.window - (now - times[0])
            self._times[question] = times
            return CheckResult(False, _(
                "{question}: {n} tries in the last minute, so this one is not judged. A loop of "
                "guesses teaches nothing; think instead of trying: {think} Then try once more "
                "in {wait:.0f} s."
            ).format(question=question, n=len(times), think=_(think), wait=max(wait, 1.0)))
        self._times[question] = [*times, now]
        return None

    def forget(self) -> None:
        """Forget every try (a new session)."""
        self._times.clear()


#: the session's tries
LIMIT = TryLimit()


def clock() -> float:
    """The default clock of the checks: :func:`time.monotonic`, in seconds."""
    return time.monotonic()
