"""Predictions (tplib.student.predictions): waiting as shipped, a guess compared with the measurement."""
import pytest

from tplib.student import answers
from tplib.student import predictions


def test_an_untouched_prediction_waits_and_held_waits_for_it():
    assert predictions.predict("p01_test_wait", ..., choices=("left", "right")).kind == "WAITING"
    assert predictions.held("p01_test_wait", "left", look="x").kind == "WAITING"


def test_a_choice_is_compared_case_blind_with_the_measurement():
    assert predictions.predict("p01_test_choice", " Left", choices=("left", "right")).kind == "NOTED"
    assert predictions.held("p01_test_choice", "left", look="x").kind == "HELD"
    assert predictions.held("p01_test_choice", "right", look="x").kind == "MISSED"


def test_a_number_holds_within_its_relative_tolerance():
    answers.predict("p02_test_number", 10, tolerance=0.1)
    assert answers.held("p02_test_number", 10.9, look="x").kind == "HELD"
    assert answers.held("p02_test_number", 11.2, look="x").kind == "MISSED"


def test_a_guess_outside_the_choices_is_not_recorded():
    predictions.predict("p03_test_bad", "left", choices=("left", "right"))
    assert predictions.predict("p03_test_bad", "up", choices=("left", "right")).kind == "WAITING"
    assert predictions.held("p03_test_bad", "left", look="x").kind == "WAITING"
    assert predictions.predict("p03_test_bad", True).kind == "WAITING"


def test_a_bad_id_names_the_form():
    with pytest.raises(ValueError, match="pNN_name"):
        predictions.predict("guess", 1)


@pytest.mark.parametrize("measured, shown", [(78.4743, "78.5"), (0.72613, "0.726"),
                                             (3030.0, "3030"), (12.0, "12"), (1234.56, "1235")])
def test_a_measured_number_is_shown_to_the_digits_a_student_reads(measured, shown):
    answers.predict("p04_test_digits", 1, tolerance=0.0)
    verdict = answers.held("p04_test_digits", measured, look="x")
    assert f"gives {shown}." in str(verdict) and "78.4743" not in str(verdict)


@pytest.mark.parametrize("guess", [10 ** 400, -10 ** 400, float("inf"), float("-inf"),
                                   float("nan")], ids=["10**400", "-10**400", "inf", "-inf", "nan"])
def test_a_guess_that_is_no_finite_float_is_refused_with_the_range(guess):
    predictions.predict("p05_test_finite", 3)
    with pytest.raises(ValueError, match="finite numbers only, between -1.8e") as info:
        predictions.predict("p05_test_finite", guess)
    assert "OverflowError" not in repr(info.value) and "Write a finite number" in str(info.value)
    # the earlier guess is gone: nothing holds against an impossible one
    assert predictions.held("p05_test_finite", 3, look="x").kind == "WAITING"


@pytest.mark.parametrize("measured", [float("inf"), float("nan"), 10 ** 400],
                         ids=["inf", "nan", "10**400"])
def test_a_measurement_that_is_no_finite_float_never_holds(measured):
    predictions.predict("p05_test_measured", 3)
    with pytest.raises(ValueError, match="the measured value of p05_test_measured is"):
        predictions.held("p05_test_measured", measured, look="x")
    with pytest.raises(ValueError, match="must be a number"):
        predictions.held("p05_test_measured", "3", look="x")
    assert predictions.held("p05_test_measured", 3.1, look="x").kind == "HELD"


@pytest.mark.parametrize("tolerance", [-0.1, float("inf"), float("nan"), "10%"])
def test_a_tolerance_is_a_finite_number_of_at_least_0(tolerance):
    with pytest.raises(ValueError, match="tolerance"):
        predictions.predict("p05_test_tolerance", 3, tolerance=tolerance)
