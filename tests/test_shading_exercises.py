"""The numpy warm-up of Q12: its check passes with the reference answer and fails
with the typical wrong ones; the triplanar weights helper."""
import numpy as np
import pytest

from tplib.marching_cubes.lab import shading_exercises as ex


def test_triplanar_check():
    assert ex.check_triplanar_weights(lambda n: ex.triplanar_weights(n))
    assert ex.check_triplanar_weights(lambda n: np.abs(n) / np.abs(n).sum(-1, keepdims=True))
    wrong = {
        "no abs": lambda n: n / np.abs(n).sum(-1, keepdims=True),
        "not normalised": lambda n: np.abs(n),
        "squared": lambda n: n ** 2,  # sums to 1 for unit normals, but not the lab's weights
    }
    hints = {"no abs": "negative", "not normalised": "sum to", "squared": "square"}
    for name, fn in wrong.items():
        result = ex.check_triplanar_weights(fn)
        assert not result, name
        assert hints[name] in result.message, (name, result.message)


def test_the_shipped_starting_point_waits():
    """Notebook 06's unanswered cell (n / Σn) waits for an answer; a change of it is judged."""
    result = ex.check_triplanar_weights(lambda n: n / n.sum(axis=1, keepdims=True))
    assert result.waiting and not result, result
    assert not ex.check_triplanar_weights(lambda n: -n / n.sum(axis=1, keepdims=True)).waiting


def test_triplanar_weights_sum_to_one_and_follow_the_normal():
    rng = np.random.default_rng(0)
    n = rng.normal(size=(1000, 3))
    for k in (1.0, 2.0, 4.0, 64.0):
        w = ex.triplanar_weights(n, k)
        np.testing.assert_allclose(w.sum(-1), 1.0, atol=1e-12)
        assert (w >= 0).all()
    np.testing.assert_allclose(ex.triplanar_weights(n, 1.0),
                               np.abs(n) / np.abs(n).sum(-1, keepdims=True), atol=1e-12)
    # larger sharpness gives more of the weight to the dominant axis
    dominant = np.argmax(np.abs(n), axis=-1)
    w1 = ex.triplanar_weights(n, 1.0)[np.arange(1000), dominant]
    w8 = ex.triplanar_weights(n, 8.0)[np.arange(1000), dominant]
    assert (w8 >= w1 - 1e-12).all() and w8.mean() > w1.mean() + 0.2
    np.testing.assert_allclose(ex.triplanar_weights([0, 0, -2.0]), [0, 0, 1])


@pytest.mark.parametrize("normals, sharpness, message", [
    ([[0, 0, 0]], 1.0, "zero vector"),
    ([[1, 0]], 1.0, "shape"),
    ([[np.nan, 0, 1]], 1.0, "finite"),
    ([[0, 0, 1]], 0.5, "sharpness must be from 1 to 64"),
])
def test_triplanar_weights_refuse_bad_input(normals, sharpness, message):
    with pytest.raises(ValueError, match=message):
        ex.triplanar_weights(normals, sharpness)


def test_a_result_prints_pass_or_fail():
    assert str(ex.check_triplanar_weights(np.abs)).startswith("FAIL: ")
    assert "PASS" in ex.check_triplanar_weights(ex.triplanar_weights)._repr_html_()
