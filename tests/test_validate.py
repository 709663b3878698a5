"""The boundary checks of plain numbers: a float back, or a ValueError that names the range."""
import math

import numpy as np
import pytest

from tplib.validate import choice, finite, in_range, is_integer, picture_size


def test_finite_and_in_range_give_floats_back():
    assert finite("x", 3) == 3.0 and isinstance(finite("x", 3), float)
    assert in_range("k", np.float32(2.5), 1, 64) == 2.5
    assert in_range("k", 64, 1, 64) == 64.0


@pytest.mark.parametrize("call, message", [
    (lambda: finite("yaw", "left"), "yaw must be a number, got 'left'"),
    (lambda: finite("yaw", None), "yaw must be a number"),
    (lambda: finite("yaw", math.nan), "yaw must be a finite number"),
    (lambda: in_range("pitch", 95, -89, 89, " degrees"), "pitch must be from -89 to 89 degrees, got 95.0"),
    (lambda: in_range("k", math.inf, 1, 64), "k must be a finite number"),
])
def test_bad_numbers_are_refused(call, message):
    with pytest.raises(ValueError, match=message):
        call()


@pytest.mark.parametrize("slip", [True, "0.5", b"1"])
def test_finite_refuses_bools_and_strings(slip):
    with pytest.raises(ValueError, match="must be a number"):
        finite("gradient_step", slip)


def test_is_integer_takes_ints_and_numpy_ints_but_no_bool_float_or_str():
    assert is_integer(3) and is_integer(np.int64(3)) and is_integer(np.uint8(0))
    for value in (True, np.bool_(True), 3.0, np.float32(3), "3", None):
        assert not is_integer(value), value


def test_picture_size_takes_one_or_two_integers_in_the_one_range():
    assert picture_size(256) == (256, 256)
    assert picture_size((np.int64(320), 8)) == (320, 8)
    assert picture_size([4096, 4096]) == (4096, 4096)


@pytest.mark.parametrize("size, message", [
    (7, "size must be from 8 to 4096 pixels each way, got 7"),
    ((64, 4097), "size must be from 8 to 4096"),
    ((64.0, 64), "size must be integers"), (True, "size must be"), ("big", "size must be"),
    ((1, 2, 3), "size must be (width, height)"),
])
def test_picture_size_names_the_range(size, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        picture_size(size)


def test_choice_lists_the_allowed_names():
    assert choice("up", "z", ("y", "z")) == "z"
    with pytest.raises(ValueError, match="up must be one of 'y', 'z', got 'x'"):
        choice("up", "x", ("y", "z"))
    with pytest.raises(ValueError, match="got None"):
        choice("up", None, ("y", "z"))
