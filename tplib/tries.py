"""How fast a check may be tried again: a check whose FAIL says how many entries are right
(Q3) could be brute-forced by a loop; it refuses the tenth try within a minute.

The state is kept per kernel session (this module's :data:`LIMIT`); the clock is passed in, so
tests run with a fake one instead of sleeping.
"""
from __future__ import annotations

import time

from .checks import CheckResult
from .i18n import _

#: tries judged within :data:`WINDOW` seconds before the next one is refused
MOST, WINDOW = 9, 60.0


class TryLimit:
    """At most ``most`` judged tries of a question within ``window`` seconds.

    Parameters
    ----------
    most : int
        Tries allowed in the window; the next one is refused.
    window : float
        Seconds.
    """

    def __init__(self, most: int = MOST, window: float = WINDOW):
        self.most, self.window = int(most), float(window)
        self._times: dict[str, list[float]] = {}

    def refuse(self, question: str, now: float) -> CheckResult | None:
        """A FAIL refusing this try of ``question`` at time ``now``, else None (the try is
        counted).  A refused try is not counted; a time before the last one recorded (another
        clock) starts afresh."""
        times = [t for t in self._times.get(question, []) if 0.0 <= now - t < self.window]
        if len(times) >= self.most:
            wait = self.window - (now - times[0])
            self._times[question] = times
            return CheckResult(False, _(
                "{n} tries of {question} in the last minute: this one is not judged. A loop "
                "of guesses teaches nothing; think instead: run the hint cell, look again at "
                "the pictures and the measurement above, then try once more in {wait:.0f} s."
            ).format(n=len(times), question=question, wait=max(wait, 1.0)))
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
