"""The host-side diagram (tplib.diagrams.host_calls): the sizes it prints are numpy's for the
grid, and every tplib function its table names exists."""
import importlib

import numpy as np
import pytest

from tplib.diagrams import host_calls
from tplib.marching_cubes import RECORD, VERTEX, cell_cases, tables

pytestmark = pytest.mark.gl


def test_sizes_are_numpys():
    cells = 20
    sizes = host_calls.pass_sizes(cells=cells, bounds=host_calls.SPHERE_BOUNDS)
    axis = np.linspace(-1.2, 1.2, cells + 1)
    x, y, z = np.meshgrid(axis, axis, axis, indexing="ij")
    volume = 1.0 - np.sqrt(x * x + y * y + z * z)
    triangles = int(tables.triangle_counts()[cell_cases(volume)].sum())
    assert sizes.corners == (cells + 1,) * 3
    assert sizes.density_bytes == (cells + 1) ** 3 * 4
    assert sizes.records == triangles and sizes.record_bytes == triangles * RECORD.itemsize
    assert sizes.vertices == 3 * triangles and sizes.vertex_bytes == 3 * triangles * VERTEX.itemsize
    assert sizes.table_bytes == (256 * 16 + 256) * 4


def test_every_named_tplib_function_exists():
    assert {c.pass_name for c in host_calls.HOST_CALLS} == {
        "build_density", "list_triangles", "gen_vertices", "render"}
    for call in host_calls.HOST_CALLS:
        module, name = call.where.split(":")
        assert callable(getattr(importlib.import_module(module), name)), call.where
    assert "compute_density_pass_init" in host_calls.HOST_CALLS[0].lab
