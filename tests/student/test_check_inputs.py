"""Exercise checks take what a student may write: numpy scalars are
numbers; a bool is no hint step."""
import numpy as np
import pytest

from tplib.student import answers
from tplib.student import predictions
from tplib.lessons import start_here as start


@pytest.mark.gl
@pytest.mark.parametrize("angle", [np.int64(225), np.float32(225.0), np.float64(225.0), 225])
def test_check_highlight_takes_numpy_scalars(angle):
    verdict = start.check_highlight(angle)
    assert verdict.passed, verdict.message


@pytest.mark.parametrize("angle", [True, "225", np.bool_(True), float("nan")])
def test_check_highlight_refuses_what_is_not_a_number(angle):
    verdict = start.check_highlight(angle)
    assert not verdict.passed and "must be a number" in verdict.message


def test_a_prediction_takes_a_numpy_scalar():
    verdict = predictions.predict("p99_numpy", np.float32(0.5))
    assert verdict.kind == "NOTED", verdict
    assert predictions.predict("p99_numpy", True).kind == "WAITING"


@pytest.mark.parametrize("step", [True, False, 1.0, "2", 0])
def test_hint_refuses_a_step_that_is_no_positive_integer(step):
    with pytest.raises(ValueError, match="step must be an integer"):
        answers.hint("q05", step)


def test_hint_takes_a_numpy_integer():
    assert answers.hint("q05", np.int64(2)) == answers.hint("q05", 2)
    assert answers.hint("q05", 2).startswith("hint 2 of ")
