"""sphere_errors: zero on the exact sphere, the right numbers on a known perturbation, and the
ordering Q9/Q10 teach on the GPU's meshes."""
import numpy as np
import pytest

from tplib.marching_cubes import VERTEX
from tplib.lessons.part2.accuracy import sphere_errors
from tplib.marching_cubes.surface_cache import surface
from tplib.marching_cubes import SurfaceOptions

pytestmark = pytest.mark.gl


def _vertices(p, n):
    v = np.zeros(len(p), VERTEX)
    v["position"], v["normal"] = p, n
    return v


def test_exact_sphere_has_no_error():
    rng = np.random.default_rng(1)
    d = rng.normal(size=(300, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    e = sphere_errors(_vertices(2.0 * d + (1, 2, 3), d), radius=2.0, centre=(1, 2, 3))
    assert max(e.values()) < 1e-5


def test_known_perturbation():
    p = np.array([[1.1, 0, 0], [0, 0.95, 0]])
    n = np.array([[1.0, 1.0, 0], [0, 1.0, 0]])  # 45° off, then exact
    e = sphere_errors(_vertices(p, n))
    assert e["max_angle"] == pytest.approx(45.0, abs=1e-4)
    assert e["mean_angle"] == pytest.approx(22.5, abs=1e-4)
    assert e["max_distance"] == pytest.approx(0.1, abs=1e-6)
    assert e["mean_distance"] == pytest.approx(0.075, abs=1e-6)


def test_linear_and_gradient_are_closer_than_midpoint_and_face():
    bounds = ((-1.3,) * 3, (1.3,) * 3)
    e = {(i, n): sphere_errors(surface("1.0 - length(ws)", bounds=bounds, cells=24,
                                       options=SurfaceOptions(interpolation=i, normals=n)))
         for i in ("midpoint", "linear") for n in ("face", "gradient")}
    assert e["linear", "gradient"]["max_distance"] < e["midpoint", "gradient"]["max_distance"] / 3
    assert e["linear", "gradient"]["mean_angle"] < e["linear", "face"]["mean_angle"] / 3
    assert e["linear", "gradient"]["mean_angle"] < 2.0


def test_empty_mesh_is_refused():
    with pytest.raises(ValueError, match="empty"):
        sphere_errors(np.zeros(0, VERTEX))
