"""The triplanar weights in numpy (shading_exercises.triplanar_weights), which notebook 06's
measurements use after Q12's check: they follow |n|^k / Σ|n|^k and refuse bad input."""
import numpy as np
import pytest

from tplib.student.checks import shading as ex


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


@pytest.mark.gl
def test_q9_passes_the_exact_normal_and_fails_a_one_sided_difference():
    """Issue 19: the check once failed the exact analytic normal of its own ellipsoid (0.79°
    from the lab's central differences, against a 0.5° tolerance).  Measured on the 20³
    ellipsoid: exact 0.79°, one-sided difference 13.2° (at any step), the tolerance 2°."""
    # the density 1 − |ws / a| has the gradient −ws / (a² |ws / a|): outward, ws / a²
    exact = "return normalize(ws / vec3(1.69, 1.0, 0.49));"
    got = ex._run_on_ellipsoid("q09", "gradient_normal", exact)  # against the lab's, stored
    angles = ex._normal_angles(got)[0]
    assert 0.5 < angles.max() < ex.NORMAL_TOLERANCE_DEG   # 0.79°: within the tolerance
    # ... but it is not the gradient of the density: the check's second surface fails it
    # (student2: a copying student read the ellipsoid's axes in help() and passed with it)
    result = ex.check_gradient_glsl(exact)
    assert not result.passed and "do not follow the density" in result.message
    for step in ("h[i]", "0.25 * h[i]"):
        one_sided = ("vec3 g;\nfor (int i = 0; i < 3; ++i) {\n    vec3 up = ws;\n"
                     f"    up[i] += {step};\n"
                     "    g[i] = sample_density(up) - sample_density(ws);\n}\n"
                     "return -normalize(g);")
        result = ex.check_gradient_glsl(one_sided)
        assert not result.passed and "one side only" in result.message, step
    assert 0.79 < ex.NORMAL_TOLERANCE_DEG < 13.2
