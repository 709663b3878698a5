"""A surface too big for one path names the other only when the other holds it, so the two
paths' errors never send the student back and forth."""
import dataclasses

import pytest

import tplib.gl as gl
import tplib.marching_cubes as mc
import importlib

list_triangles = importlib.import_module("tplib.marching_cubes.passes.list_triangles")

pytestmark = pytest.mark.gl

B = ((-1.2,) * 3, (1.2,) * 3)
CELLS = 24  # the sphere: about 2 600 triangles, 1 300 vertices


@pytest.fixture
def small_transform_feedback(monkeypatch):
    monkeypatch.setattr(list_triangles, "TRANSFORM_FEEDBACK_BYTES", 200 * list_triangles.TRIANGLE_BYTES)


@pytest.fixture
def small_storage_blocks(monkeypatch):
    real = gl.limits()
    small = dataclasses.replace(real, max_shader_storage_block_size=16 * 1024)
    monkeypatch.setattr(gl, "limits", lambda: small)


def _error(method):
    with pytest.raises(ValueError) as info:
        mc.extract(mc.SPHERE, bounds=B, cells=CELLS, options=mc.SurfaceOptions(method=method))
    return str(info.value)


def test_transform_feedback_sends_to_compute_when_compute_holds_it(small_transform_feedback):
    message = _error("transform_feedback")
    assert "method='compute'" in message and "fewer cells" in message


def test_compute_sends_to_transform_feedback_when_that_holds_it(small_storage_blocks):
    message = _error("compute")
    assert "method='transform_feedback'" in message and "fewer cells" in message


def test_when_neither_holds_it_neither_names_the_other(small_transform_feedback,
                                                       small_storage_blocks):
    tf, cs = _error("transform_feedback"), _error("compute")
    assert "method=" not in tf and "method=" not in cs
    assert "fewer cells" in tf and "fewer cells" in cs


def test_the_cells_advised_fit(small_transform_feedback):
    message = _error("transform_feedback")
    advised = eval(message.split("cells=")[-1].split(" would fit")[0])
    mesh = mc.extract(mc.SPHERE, bounds=B, cells=advised,
                      options=mc.SurfaceOptions(method="transform_feedback"))
    assert len(mesh.points) > 0
