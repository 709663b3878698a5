"""The exercises of Q9, Q10 and Q12: each check passes with the reference answer and fails
with the typical wrong ones; the triplanar weights helper."""
import numpy as np
import pytest

from tplib.marching_cubes.lab import shading_exercises as ex


def test_interpolation_check():
    assert ex.check_interpolation_t(ex.interpolation_t)
    assert ex.check_interpolation_t(lambda d0, d1: d0 / (d0 - d1))
    wrong = {
        "midpoint": lambda d0, d1: np.full_like(d0, 0.5),
        "from the other corner": lambda d0, d1: d1 / (d1 - d0),
        "plus instead of minus": lambda d0, d1: d0 / (d0 + d1),
        "raises": lambda d0, d1: d0 / undefined_name,  # noqa: F821
    }
    hints = {"midpoint": "midpoint", "from the other corner": "wrong corner",
             "plus instead of minus": "outside [0, 1]", "raises": "NameError"}
    for name, fn in wrong.items():
        result = ex.check_interpolation_t(fn)
        assert not result, name
        assert hints[name] in result.message, (name, result.message)


def test_gradient_normal_check():
    assert ex.check_gradient_normal(ex.gradient_normal)
    forward = lambda f, p, d: -np.stack(  # noqa: E731
        [f(p + e) - f(p) for e in np.eye(3) * d], -1)
    wrong = {
        "inward": lambda f, p, d: -ex.gradient_normal(f, p, d),
        "not normalised": lambda f, p, d: -np.stack([f(p + e) - f(p - e) for e in np.eye(3) * d], -1),
        "one-sided": lambda f, p, d: forward(f, p, d) / np.linalg.norm(forward(f, p, d), axis=-1,
                                                                         keepdims=True),
        "position as normal": lambda f, p, d: p / np.linalg.norm(p, axis=-1, keepdims=True),
    }
    hints = {"inward": "inward", "not normalised": "normalise", "one-sided": "central",
             "position as normal": "off"}
    for name, fn in wrong.items():
        result = ex.check_gradient_normal(fn)
        assert not result, name
        assert hints[name] in result.message, (name, result.message)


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


def test_the_shipped_starting_points_wait():
    """The notebooks' unanswered cells (midpoint, one-sided inward normal, n / Σn) wait for an
    answer; a change of them is judged."""
    def shipped_normal(density, p, d):
        grad = np.stack([density(p + e) - density(p) for e in np.eye(3) * d], axis=-1)
        return grad / np.linalg.norm(grad, axis=-1, keepdims=True)

    for result in (ex.check_interpolation_t(lambda d0, d1: 0.5 + 0 * d0),
                   ex.check_gradient_normal(shipped_normal),
                   ex.check_triplanar_weights(lambda n: n / n.sum(axis=1, keepdims=True))):
        assert result.waiting and not result, result
    assert not ex.check_gradient_normal(lambda f, p, d: -shipped_normal(f, p, d)).waiting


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
    assert "PASS" in ex.check_interpolation_t(ex.interpolation_t)._repr_html_()
