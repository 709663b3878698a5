"""Q2: the tangent frame in numpy, against hand-computed values, random triangles, the shader."""
import numpy as np
import pytest

from tplib.parallax import shader_frame, tangent_frame, triangles

pytestmark = pytest.mark.gl


def test_lab_quad_by_hand():
    # triangle 1: P1=(-1,1), P2=(-1,-1), P3=(1,-1); UVs (0,1), (0,0), (1,0)
    # E1=(0,-2,0), E2=(2,-2,0); dUV1=(0,-1), dUV2=(1,-1); det = 0*(-1) - 1*(-1) = 1
    # T = dV2 E1 - dV1 E2 = -(0,-2,0) + (2,-2,0) = (2,0,0);  B = -dU2 E1 + dU1 E2 = (0,2,0)
    # triangle 2: E1=(2,-2,0), E2=(2,0,0); dUV1=(1,-1), dUV2=(1,0); det = 0 + 1 = 1
    # T = 0 E1 + E2 = (2,0,0);  B = -E1 + E2 = (0,2,0)
    positions, uvs = triangles()
    frame = tangent_frame(positions, uvs)
    np.testing.assert_array_equal(frame.tangent, [[2, 0, 0], [2, 0, 0]])
    np.testing.assert_array_equal(frame.bitangent, [[0, 2, 0], [0, 2, 0]])
    np.testing.assert_array_equal(frame.normal, [[0, 0, 1], [0, 0, 1]])


def test_random_triangles_reconstruct_their_edges():
    rng = np.random.default_rng(7)
    positions = rng.normal(size=(500, 3, 3))
    uvs = rng.uniform(-2, 2, size=(500, 3, 2))
    frame = tangent_frame(positions, uvs)
    e1, e2 = positions[:, 1] - positions[:, 0], positions[:, 2] - positions[:, 0]
    d1, d2 = uvs[:, 1] - uvs[:, 0], uvs[:, 2] - uvs[:, 0]
    np.testing.assert_allclose(d1[:, :1] * frame.tangent + d1[:, 1:] * frame.bitangent, e1, atol=1e-6)
    np.testing.assert_allclose(d2[:, :1] * frame.tangent + d2[:, 1:] * frame.bitangent, e2, atol=1e-6)
    np.testing.assert_allclose(np.linalg.norm(frame.normal, axis=1), 1.0, atol=1e-12)
    np.testing.assert_allclose(np.einsum("ij,ij->i", frame.normal, e1), 0.0, atol=1e-9)


def test_single_triangle_gives_vectors():
    positions, uvs = triangles()
    frame = tangent_frame(positions[0], uvs[0])
    assert frame.tangent.shape == (3,)
    np.testing.assert_array_equal(frame.tangent, [2, 0, 0])


def test_degenerate_uv_triangle_is_refused():
    positions, uvs = triangles()
    flat_uvs = np.array([[0.0, 0.0], [0.5, 0.5], [1.0, 1.0]])  # on a line: det = 0
    with pytest.raises(ValueError, match="degenerate UV triangle"):
        tangent_frame(positions[0], flat_uvs)


@pytest.mark.parametrize("positions, uvs, match", [
    (np.zeros((3, 2)), np.zeros((3, 2)), "positions must have shape"),
    (np.eye(3), np.zeros((4, 2)), "uvs must have shape"),
    (np.full((3, 3), np.nan), np.eye(3)[:, :2], "finite"),
    (np.zeros((3, 3)), np.array([[0, 0], [1, 0], [0, 1.0]]), "zero area"),
])
def test_bad_shapes_and_values(positions, uvs, match):
    with pytest.raises(ValueError, match=match):
        tangent_frame(positions, uvs)


@pytest.mark.parametrize("rotation", [0.0, 30.0, -115.0])
def test_shader_receives_the_numpy_frame(rotation):
    positions, uvs = triangles()
    frame = tangent_frame(positions, uvs)
    a = np.radians(rotation)
    turn = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    got = shader_frame(rotation)
    for name, value in zip(("tangent", "bitangent", "normal"), frame):
        expected = np.repeat(value / np.linalg.norm(value, axis=1, keepdims=True), 3, axis=0) @ turn.T
        np.testing.assert_allclose(got[name], expected, atol=1e-6)
