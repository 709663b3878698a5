"""The clock of the limit on tries (:mod:`tplib.student.tries`) in the tests: it moves only when told,
so no test sleeps.  Import the fixture :func:`clock` into a test module to use it."""
import pytest

from tplib.student import tries


class FakeClock:
    """Seconds that move only when told (far from any real monotonic time)."""

    def __init__(self, start=1e12):
        self.now = start

    def __call__(self):
        return self.now


@pytest.fixture
def clock():
    """A :class:`FakeClock`, with no try counted before the test nor left after it (the limit
    is per session)."""
    tries.LIMIT.forget()
    yield FakeClock()
    tries.LIMIT.forget()
