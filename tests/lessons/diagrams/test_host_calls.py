"""The host-side diagram (tplib.lessons.diagrams.host_calls): the sizes it prints are numpy's for the
grid, and every tplib function its table names exists."""
import importlib

import numpy as np
import pytest

from tplib.lessons.diagrams import host_calls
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


def test_the_table_headers_do_not_run_into_each_other():
    """Each column header ends before the next column's header starts (the lab's header once ran
    into "tplib (moderngl)")."""
    from tplib.lessons.figure_book import new_figure

    fig = new_figure(figsize=(15, 9.4), dpi=80, layout=None)
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_xlim(0, 15)
    ax.set_ylim(-0.8, 8.6)
    texts = host_calls._table_header(ax, 4.75)
    renderer = fig.canvas.get_renderer()
    boxes = [t.get_window_extent(renderer) for t in texts]
    for left, right in zip(boxes, boxes[1:]):
        assert left.x1 < right.x0, (left, right)
