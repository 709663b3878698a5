"""The cube-case exercise: its check accepts the right answer and refuses typical wrong ones."""
import pytest

from tplib.checks import CheckResult
from tplib.marching_cubes.lab.exercises import check_cube_case


def right(d):
    return sum(1 << c for c in range(8) if d[c] >= 0)


WRONG = {
    "inverted": (lambda d: sum(1 << c for c in range(8) if d[c] < 0), "inverted"),
    "reversed": (lambda d: sum(1 << (7 - c) for c in range(8) if d[c] >= 0), "reversed"),
    "strict": (lambda d: sum(1 << c for c in range(8) if d[c] > 0), ">= 0, not > 0"),
    "float": (lambda d: float(right(d)), "an int"),
    "raises": (lambda d: d[8], "IndexError"),
    "off by one": (lambda d: (right(d) + 1) % 256, "list_triangles.geom"),
}


def test_the_shipped_answer_waits():
    """0 for every cell (the notebook's cube_case as shipped) is no answer yet, not a wrong one."""
    result = check_cube_case(lambda d: 0)
    assert result.waiting and not result and str(result).startswith("WAITING")
    assert "cube_case" in result.message


def test_right_answer_passes():
    result = check_cube_case(right)
    assert isinstance(result, CheckResult) and result.passed
    assert str(result).startswith("PASS")


@pytest.mark.parametrize("name", WRONG)
def test_typical_wrong_answers_fail_with_a_hint(name):
    fn, words = WRONG[name]
    result = check_cube_case(fn)
    assert not result.passed and str(result).startswith("FAIL")
    assert words in result.message
