"""The one limit on tries (tplib.student.tries), on its own: a fake clock, never a sleep.  The checks
that use it (Q3, Q7, Q8) are held in test_parallax_exercises and test_exercises_checks."""
import pytest

from fake_clock import FakeClock
from tplib import i18n
from tplib.student import tries


def test_the_tenth_try_in_the_window_is_refused_and_not_counted():
    limit, clock = tries.TryLimit(most=3, window=10.0), FakeClock()
    for _ in range(3):
        clock.now += 1.0
        assert limit.refuse("q07", clock()) is None
    for _ in range(5):  # refused tries are not counted: the window still ends 10 s after the first
        refused = limit.refuse("q07", clock())
        assert refused is not None and not refused.passed and not refused.waiting
    assert "q07: 3 tries in the last minute" in refused.message
    assert "in 8 s" in refused.message  # the first try (at start + 1) leaves it at start + 11
    clock.now += 8.0
    assert limit.refuse("q07", clock()) is None  # the first is out; the two others and this count
    assert limit.refuse("q07", clock()) is not None


def test_each_question_has_its_own_count():
    limit, clock = tries.TryLimit(most=1), FakeClock()
    assert limit.refuse("q07", clock()) is None
    assert limit.refuse("q08", clock()) is None
    assert limit.refuse("q07", clock()) is not None
    limit.forget()
    assert limit.refuse("q07", clock()) is None


def test_a_clock_that_goes_back_starts_afresh():
    limit, clock = tries.TryLimit(most=1), FakeClock()
    assert limit.refuse("q03", clock()) is None
    clock.now -= 500.0  # another clock (a test's fake one after the real one)
    assert limit.refuse("q03", clock()) is None


class Shouting:
    """A catalogue that has one message: the idea below, in capitals."""

    def gettext(self, message):
        return message.upper() if message == "count the entries that differ." else message


def test_the_refusal_gives_the_questions_own_idea_or_the_default(monkeypatch):
    limit, clock = tries.TryLimit(most=1), FakeClock()
    limit.refuse("q08", clock())
    own = limit.refuse("q08", clock(), think="count the entries that differ.").message
    assert "think instead of trying: count the entries that differ." in own
    assert tries.THINK not in own
    limit.refuse("q03", clock())
    assert tries.THINK in limit.refuse("q03", clock()).message
    # the idea is looked up in the catalogue when shown, not when defined
    monkeypatch.setattr(i18n, "_translation", Shouting())
    shown = limit.refuse("q08", clock(), think="count the entries that differ.").message
    assert "COUNT THE ENTRIES THAT DIFFER." in shown


@pytest.mark.parametrize("most, window", [(0, 60.0), (2.5, 60.0), (True, 60.0), (9, 0.0)])
def test_a_bad_limit_is_refused_with_what_is_allowed(most, window):
    with pytest.raises(ValueError, match="limit"):
        tries.TryLimit(most=most, window=window)
