"""Q2's triangle (tplib.lessons.diagrams.triangle_uv): T and B solve E = ΔU·T + ΔV·B (numpy's linear
solver), and the default triangle's frame is the one the vertex shader receives."""
import numpy as np
import pytest

from tplib.lessons.diagrams import triangle_uv
from tplib.parallax import shader_frame

pytestmark = pytest.mark.gl


@pytest.mark.parametrize("uv", [(1.0, 0.0), (0.8, 0.2), (1.4, -0.3), (0.3, 0.6)])
def test_t_and_b_solve_the_edge_equations(uv):
    f = triangle_uv.triangle_frame(uv, vertex=2)
    du = np.array([[f.du1, f.dv1], [f.du2, f.dv2]])
    tb = np.linalg.solve(du, np.array([f.e1, f.e2]))
    np.testing.assert_allclose(f.tangent, tb[0], atol=1e-12)
    np.testing.assert_allclose(f.bitangent, tb[1], atol=1e-12)
    np.testing.assert_allclose(f.e1, f.positions[1] - f.positions[0])
    assert (f.du2, f.dv2) == pytest.approx(tuple(np.array(uv) - f.uvs[0]))


def test_the_quads_triangle_gives_the_shaders_frame():
    f = triangle_uv.triangle_frame()
    gpu = shader_frame()
    np.testing.assert_allclose(f.tangent / np.linalg.norm(f.tangent), gpu["tangent"][0], atol=1e-6)
    np.testing.assert_allclose(f.bitangent / np.linalg.norm(f.bitangent), gpu["bitangent"][0],
                               atol=1e-6)


def test_a_uv_on_the_line_of_the_others_is_refused():
    with pytest.raises(ValueError, match="degenerate UV"):
        triangle_uv.triangle_frame((0.0, 0.5), vertex=2)
