"""Q7 and Q8: texture units of the live programs, the triangle table read back by a shader."""
import numpy as np
import pytest

from tplib import marching_cubes as mc
from tplib.marching_cubes import tables
from tplib.lessons.part2 import gpu_state
from tplib.marching_cubes import gpu_state as engine_gpu_state

pytestmark = pytest.mark.gl


def test_integer_table_reads_back_exactly_and_filtered_float_does_not():
    exact = engine_gpu_state.read_triangle_table()
    np.testing.assert_array_equal(exact, tables.triangle_table())
    blurred = engine_gpu_state.read_triangle_table(filtered=True)
    wrong = blurred != tables.triangle_table()
    assert wrong.mean() > 0.3
    assert (blurred != np.round(blurred)).any()  # edge numbers that are not integers
    # at texel centres the bilinear weights are 1 and 0: the right numbers, by exact coordinates
    centred = engine_gpu_state.read_triangle_table(filtered=True, half_texel=True)
    np.testing.assert_array_equal(centred, tables.triangle_table())
    with pytest.raises(ValueError, match="half_texel is for the filtered lookup"):
        engine_gpu_state.read_triangle_table(half_texel=True)


def test_units_listed_from_the_live_programs(monkeypatch):
    from tplib.student import answers

    monkeypatch.setattr(answers, "_passed", {})  # Q7 not passed in this session
    v = mc.gen_vertices("1.0 - length(ws)", bounds=((-1.2,) * 3, (1.2,) * 3), cells=8)
    mc.render(v, size=(32, 32), style=mc.Style(texturing="triplanar"))
    rows = gpu_state.texture_units()  # hides list_triangles' units until Q7 passed
    found = {(r["pass"], r["sampler"]): (r["type"], r["unit"]) for r in rows}
    # list_triangles' units are Q7's answer: hidden (None) until Q7 passed, live for its check
    for sampler, kind in (("density", "sampler3D"), ("case_triangles", "isampler2D"),
                          ("triangle_table", "isampler2D")):
        assert found[("list_triangles", sampler)] == (kind, None)
    assert engine_gpu_state.live_units("list_triangles") == {"density": 2, "case_triangles": 0,
                                                      "triangle_table": 1}
    assert found[("gen_vertices", "density")] == ("sampler3D", 0)
    assert found[("render", "surface_texture")] == ("sampler2D", 0)
    # what notebook 03 prints after Q7: the same rows, Q7's units as "?"
    lines = gpu_state.texture_units_text(rows).splitlines()
    assert len(lines) == len(rows)
    assert any(l.split() == ["list_triangles", "isampler2D", "case_triangles", "unit", "?"]
               for l in lines), lines
    assert any(l.split() == ["render", "sampler2D", "surface_texture", "unit", "0"]
               for l in lines), lines


def test_records_table_shows_the_first_rows_and_counts_the_rest():
    records = np.zeros(12, mc.RECORD)
    records[1] = ((3, 4, 5), (0, 8, 3))
    html = gpu_state.table_html(records, rows=3)
    assert html.count("<tr>") == 4 and "<th>cell</th>" in html and "<th>edges</th>" in html
    assert "[3 4 5]" in html and "[0 8 3]" in html and "9 more rows" in html


def test_show_table_is_the_table_under_its_caption():
    records = np.zeros(12, mc.RECORD)
    shown = gpu_state.show_table(records, rows=3, caption="cell = outtripos <b>\n6 records")
    assert shown.data == ("<p>cell = outtripos &lt;b&gt;<br>6 records</p>"
                          + gpu_state.table_html(records, 3))


def test_records_table_refuses_a_bad_row_count():
    with pytest.raises(ValueError, match="rows must be a positive int"):
        gpu_state.table_html(np.zeros(3, mc.RECORD), rows=0)


def test_layered_draw_source_is_the_instanced_branch_at_its_line():
    text = gpu_state.layered_draw_source()
    header, body = text.split("\n", 1)
    line = int(header.split("line ")[1].split(",")[0])
    from pathlib import Path
    import tplib.gl
    file_lines = (Path(tplib.gl.__file__).parent / "passes.py").read_text().splitlines()
    assert file_lines[line - 1].strip() == "if instanced:"
    assert body.startswith("if instanced:\n")
    assert "instances=nz" in body and "for z in range(nz):" in body


def test_an_integer_table_under_a_linear_filter_reads_0_even_through_texelfetch():
    """03's Q8 box: an integer texture cannot be filtered. With NEAREST (the pass's) texelFetch
    reads the table exactly; with LINEAR set on the same texture the GL calls it incomplete and
    every read gives 0 (the table's own zeros are the only entries left right)."""
    m = gpu_state.integer_table_filters()
    assert m["NEAREST"]["right"] == 4096
    assert m["LINEAR"]["values"] == [0.0]
    assert m["LINEAR"]["right"] == int((tables.triangle_table() == 0).sum())
    assert "4096 of 4096" in gpu_state.integer_table_filters_text()
