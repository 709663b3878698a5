"""Exercises of Q9, Q10 and Q12, each with a check that says pass or fail and gives a hint.

The student writes a small numpy function that mirrors one line of the lab's shaders:

* Q10 :func:`check_interpolation_t`  where along an edge the density crosses 0
  (``gen_vertices``: ``v0 + (v1 − v0) · l0 / (l0 − l1)``).
* Q9  :func:`check_gradient_normal`  the normal from central differences of the density
  (``gen_vertices``: ``grad.x = density(p + (d,0,0)) − density(p − (d,0,0))`` ...).
* Q12 :func:`check_triplanar_weights`  the blend weights of the three projections
  (``render``: ``poidsx = |n.x| / (|n.x| + |n.y| + |n.z|)`` ...).

:func:`triplanar_weights` is the reference helper (with the sharpness exponent as an extra).
A check never raises on a wrong answer (the notebook cells run under nbval): it returns a
:class:`tplib.checks.CheckResult` whose text says what went wrong.
"""
from __future__ import annotations

import numpy as np

from ...checks import CheckResult, waiting
from ...validate import in_range


def _call(fn, *args):
    try:
        with np.errstate(all="ignore"):  # a division by 0 is judged by the check, not warned
            return np.asarray(fn(*args), dtype=np.float64), None
    except Exception as exc:  # the student's bug is reported, not raised
        return None, CheckResult(False, f"your function raised {type(exc).__name__}: {exc}")


# ---------------------------------------------------------------- Q10: linear interpolation
def interpolation_t(d0, d1):
    """Reference: the fraction t of the edge from corner 0 to corner 1 where the density,
    linear along the edge, crosses 0 (``d0`` and ``d1`` of opposite signs)."""
    d0, d1 = np.asarray(d0, np.float64), np.asarray(d1, np.float64)
    return d0 / (d0 - d1)


def check_interpolation_t(fn) -> CheckResult:
    """Check ``fn(d0, d1) -> t`` (numpy arrays of corner densities, opposite signs).

    The vertex is then ``v0 + t · (v1 − v0)``.  Passes when t is within 1e-9 of the exact
    crossing on 1000 random edges and on edges where the surface is close to one corner.
    """
    rng = np.random.default_rng(10)
    d0 = rng.uniform(0.01, 2.0, 1000) * rng.choice([-1, 1], 1000)
    d1 = -np.sign(d0) * rng.uniform(0.01, 2.0, 1000)
    d0[:3], d1[:3] = (1e-3, -1e-3, 0.5), (-2.0, 1.5, -0.5)
    t, error = _call(fn, d0.copy(), d1.copy())
    if error is not None:
        return error
    expected = interpolation_t(d0, d1)
    if t.shape != expected.shape:
        return CheckResult(False, f"t must have one value per edge, shape {expected.shape}, "
                                  f"got {t.shape}")
    if np.allclose(t, 0.5):  # the shipped placeholder: the midpoint
        return waiting("my_t in the cell above still returns 0.5 (the midpoint, as shipped): "
                       "change the line marked '# <- your answer' so that it returns, for each "
                       "edge, the fraction t from corner 0 where the density crosses 0; then "
                       "run the cell again.")
    if np.allclose(t, 1.0 - expected):
        return CheckResult(False, "t is measured from the wrong corner: you get 1 − t. At t = 0 "
                                  "the vertex is on corner 0, so t must be small when d0 is "
                                  "close to 0.")
    if np.any(~np.isfinite(t)) or np.any(t < -1e-9) or np.any(t > 1 + 1e-9):
        return CheckResult(False, "some t are outside [0, 1]: the vertex left its edge. Check "
                                  "the sign of the denominator (d0 − d1 with d0, d1 of opposite "
                                  "signs never vanishes).")
    worst = float(np.abs(t - expected).max())
    if worst > 1e-9:
        return CheckResult(False, f"t is off by up to {worst:.3g}. The density along the edge is "
                                  "d0 + t·(d1 − d0); solve d0 + t·(d1 − d0) = 0 for t.")
    return CheckResult(True, "t = d0 / (d0 − d1) on every edge: the vertex sits where the "
                             "linear density crosses 0 (the smooth sphere of Q10).")


# --------------------------------------------------------------------- Q9: gradient normal
def _test_density(p):
    """An ellipsoid, not a sphere: the normal is not simply p / |p|."""
    p = np.asarray(p, np.float64)
    return 1.0 - np.sqrt((p[..., 0] / 1.3) ** 2 + p[..., 1] ** 2 + (p[..., 2] / 0.7) ** 2)


def _exact_normal(p):
    p = np.asarray(p, np.float64)
    g = np.stack([p[..., 0] / 1.3 ** 2, p[..., 1], p[..., 2] / 0.7 ** 2], axis=-1)
    return g / np.linalg.norm(g, axis=-1, keepdims=True)


def gradient_normal(density, p, d):
    """Reference: the outward unit normal at points ``p`` (..., 3) from central differences
    of ``density`` with step ``d``.  Density grows into the solid, so the outward normal is
    the *negative* normalised gradient."""
    p = np.asarray(p, np.float64)
    grad = np.stack([density(p + e) - density(p - e) for e in np.eye(3) * d], axis=-1)
    return -grad / np.linalg.norm(grad, axis=-1, keepdims=True)


def check_gradient_normal(fn, d: float = 1.0 / 256.0) -> CheckResult:
    """Check ``fn(density, p, d) -> normals`` on an ellipsoid (density > 0 inside).

    ``density`` is a numpy function of positions (..., 3); ``p`` has shape (N, 3).  Passes when
    every normal is a unit vector pointing outward within 0.01° of the exact normal.
    """
    rng = np.random.default_rng(9)
    directions = rng.normal(size=(500, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    radius = 1.0 / np.sqrt((directions[:, 0] / 1.3) ** 2 + directions[:, 1] ** 2
                           + (directions[:, 2] / 0.7) ** 2)
    p = directions * radius[:, None]  # on the surface
    n, error = _call(fn, _test_density, p.copy(), d)
    if error is not None:
        return error
    if n.shape != p.shape:
        return CheckResult(False, f"give one normal per point, shape {p.shape}, got {n.shape}")
    # the shipped starting point: the normalised one-sided difference
    shipped = np.stack([_test_density(p + e) - _test_density(p) for e in np.eye(3) * d], axis=-1)
    if np.allclose(n, shipped / np.linalg.norm(shipped, axis=-1, keepdims=True), atol=1e-12):
        return waiting("my_normal in the cell above is still the shipped starting point: change "
                       "it (the line marked '# <- fix this' and the one above) so that it "
                       "returns the outward unit normal of the density at each point, as "
                       "gen_vertices computes it; then run the cell again.")
    length = np.linalg.norm(n, axis=-1)
    if not np.allclose(length, 1.0, atol=1e-6):
        return CheckResult(False, f"the normals have lengths from {length.min():.3g} to "
                                  f"{length.max():.3g}: normalise the gradient (the report's "
                                  "grad = normalize(grad)).")
    exact = _exact_normal(p)
    cosine = np.clip(np.sum(n * exact, axis=-1), -1.0, 1.0)
    if np.all(cosine < -0.99):
        return CheckResult(False, "the normals point inward. The density is positive inside "
                                  "(1 − length(p)), so it grows toward the solid: the outward "
                                  "normal is minus the gradient.")
    worst = float(np.degrees(np.arccos(cosine)).max())
    if worst > 0.01:
        return CheckResult(False, f"the normals are up to {worst:.3f}° off. Use central "
                                  "differences, density(p + d·e) − density(p − d·e), on each "
                                  "axis e; a one-sided difference is only first-order accurate.")
    return CheckResult(True, f"gradient normals within {worst:.1e}° of the exact ones on an "
                             "ellipsoid.")


# --------------------------------------------------------------------- Q12: triplanar weights
def triplanar_weights(normals, sharpness: float = 1.0) -> np.ndarray:
    """The triplanar blend weights of unit normals: ``|n|^k / Σ|n|^k`` per axis.

    Parameters
    ----------
    normals : array_like, shape (..., 3)
        Surface normals (need not be unit length; the zero vector is refused).
    sharpness : float
        The exponent k, 1 to 64.  k = 1 is the lab's ``|n.x| / (|n.x| + |n.y| + |n.z|)``;
        larger k narrows the zones where two projections blend.

    Returns
    -------
    ndarray, shape (..., 3)
        Weights of the yz, xz and xy projections (x, y, z), each in [0, 1], summing to 1.
    """
    n = np.abs(np.asarray(normals, np.float64))
    if n.shape[-1:] != (3,):
        raise ValueError(f"normals must have shape (..., 3), got {n.shape}")
    if not np.isfinite(n).all():
        raise ValueError("normals must be finite numbers (no NaN or inf)")
    if np.any(n.max(axis=-1) == 0.0):
        raise ValueError("a normal is the zero vector: it has no direction to blend by")
    sharpness = in_range("sharpness", sharpness, 1.0, 64.0)
    # divide by the largest component first: |n|^64 would underflow for small components
    w = (n / n.max(axis=-1, keepdims=True)) ** sharpness
    return w / w.sum(axis=-1, keepdims=True)


def check_triplanar_weights(fn) -> CheckResult:
    """Check ``fn(normals) -> weights`` (normals (N, 3) unit vectors, weights (N, 3)).

    Passes when the weights equal ``|n.x|, |n.y|, |n.z|`` divided by their sum (the lab's).
    """
    rng = np.random.default_rng(12)
    normals = rng.normal(size=(400, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    normals[:3] = [(0, 0, -1), (1, 0, 0), (0.6, -0.8, 0)]
    w, error = _call(fn, normals.copy())
    if error is not None:
        return error
    if w.shape != normals.shape:
        return CheckResult(False, f"give three weights per normal, shape {normals.shape}, "
                                  f"got {w.shape}")
    with np.errstate(all="ignore"):  # the shipped starting point: n / (n.x + n.y + n.z)
        shipped = normals / normals.sum(axis=1, keepdims=True)
    if np.allclose(w, shipped, atol=1e-12, equal_nan=True):
        return waiting("my_weights in the cell above is still the shipped starting point: "
                       "change the line marked '# <- fix this' so that it returns the lab's "
                       "three blend weights per normal (render.frag's triplanar_weights); then "
                       "run the cell again.")
    if np.any(w < -1e-12):
        return CheckResult(False, "some weights are negative: a face looking down −z must use "
                                  "the xy projection as much as one looking up. Take |n.x|, "
                                  "|n.y|, |n.z|.")
    total = w.sum(axis=-1)
    if not np.allclose(total, 1.0, atol=1e-9):
        return CheckResult(False, f"the weights sum to {total.min():.3g} .. {total.max():.3g}, "
                                  "not 1: the blend would brighten or darken the texture. "
                                  "Divide by |n.x| + |n.y| + |n.z|.")
    worst = float(np.abs(w - triplanar_weights(normals, 1.0)).max())
    if worst > 1e-9:
        return CheckResult(False, f"weights off by up to {worst:.3g}: the lab's weights are "
                                  "proportional to |n| itself (sharpness 1), not to its square.")
    return CheckResult(True, "weights |n|/Σ|n|: non-negative, summing to 1, each projection "
                             "used in proportion to how squarely the face looks along its axis.")
