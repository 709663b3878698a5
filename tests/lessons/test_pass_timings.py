"""The measurements notebook 03 prints about the passes' cost: what they compare and count is
checked against numpy (the times themselves are never asserted: benchmarks/ is for speed)."""
import numpy as np
import pytest

from tplib.marching_cubes import tables
from tplib.marching_cubes import Grid
from tplib.lessons.part2 import pass_timings

pytestmark = pytest.mark.gl

SPHERE = "1.0 - length(ws)"
BOUNDS = ((-1.2, -1.2, -1.2), (1.2, 1.2, 1.2))


def numpy_triangles(cells):
    """The sphere's triangle count from numpy: its corner signs, cases and the table's counts."""
    x, y, z = Grid(*BOUNDS, (cells,) * 3).points().transpose(3, 0, 1, 2)
    cases = tables.cell_cases(1.0 - np.sqrt(x * x + y * y + z * z))
    return int(tables.triangle_counts()[cases].sum())


def test_instanced_and_loop_give_the_same_texture_and_both_are_timed():
    m = pass_timings.instanced_or_loop(SPHERE, bounds=BOUNDS, cells=(6, 5, 7), repeats=1)
    assert m["slices"] == 8  # nz + 1 corner layers
    assert m["identical"] is True
    assert m["instanced_ms"] > 0 and m["loop_ms"] > 0
    assert m["per_draw_us"] == pytest.approx(1e3 * (m["loop_ms"] - m["instanced_ms"]) / 7)


@pytest.mark.parametrize("cells", [8, 12])
def test_the_pass_times_count_the_triangles_numpy_counts(cells):
    m = pass_timings.pass_milliseconds(SPHERE, bounds=BOUNDS, cells=cells, repeats=1,
                                       size=(32, 32))
    assert m["cells"] == cells ** 3
    assert m["triangles"] == numpy_triangles(cells) > 0
    assert all(m[p] > 0 for p in (*pass_timings.PASSES, "render"))
    assert m["list_triangles_us_per_1000_cells"] == pytest.approx(
        1e6 * m["list_triangles"] / cells ** 3)


def test_the_table_has_a_row_per_grid():
    rows = pass_timings.pass_table(SPHERE, bounds=BOUNDS, grids=(8, 12), repeats=1,
                                   size=(32, 32)).splitlines()
    assert len(rows) == 3
    assert rows[1].split()[:2] == ["8³", str(numpy_triangles(8))]
    assert rows[2].split()[:2] == ["12³", str(numpy_triangles(12))]


@pytest.mark.parametrize("repeats", [0, 1.5, "3"])
def test_bad_repeats_are_refused(repeats):
    with pytest.raises(ValueError, match="repeats must be an integer"):
        pass_timings.median_ms(lambda: None, repeats)


def test_host_calls_count_one_draw_against_one_per_slice():
    """Q6's measurement: one glDrawArraysInstanced, or one glDrawArrays and one slice_offset
    set per corner layer (nz + 1 of them)."""
    m = pass_timings.host_calls(SPHERE, bounds=BOUNDS, cells=(6, 5, 7))
    assert m["slices"] == 8
    assert m["instanced"]["draws"] == 1 and m["loop"]["draws"] == 8
    assert m["loop"]["uniform_sets"] - m["instanced"]["uniform_sets"] == 8 - 1
    text = pass_timings.host_calls_text(m).splitlines()  # what notebook 03 prints
    assert [line.split()[:3] for line in text] == [["instanced:", "1", "draw"],
                                                  ["loop:", "8", "draw"]]
    assert text[1].split()[4] == str(m["loop"]["uniform_sets"])
    # the counting is undone: a later pass counts nothing and still draws
    import moderngl
    assert moderngl.VertexArray.render.__name__ == "render"
