"""What notebook 03 measures of each pass (tplib.lessons.part2.pass_outputs), against numpy
or hand-made inputs whose answer is known."""
import numpy as np
import pytest

import tplib.marching_cubes as mc
from tplib.marching_cubes import tables
from tplib.lessons.part2 import pass_outputs

BOUNDS = ((-2.0, -2.0, -1.0), (2.0, 2.0, 1.0))


def _pillars_volume(solid_slices):
    """A 9 × 9 × 5 corner volume over BOUNDS, solid at the four pillars on ``solid_slices``."""
    volume = -np.ones((9, 9, 5), np.float32)
    for px, py in pass_outputs.PILLARS:
        i, j = int(round((px + 2) * 2)), int(round((py + 2) * 2))
        volume[i, j, solid_slices] = 1.0
    return volume


@pytest.mark.parametrize("slices, expected", [(slice(None), "every slice"),
                                              ([1, 2], "some slices"), ([], "no slice")])
def test_pillar_slices_reads_the_corners_on_the_pillars_axes(slices, expected):
    assert pass_outputs.pillar_slices(_pillars_volume(slices), BOUNDS) == expected


@pytest.mark.gl
def test_cut_cell_percent_is_numpys_share_of_cut_cases():
    bounds = ((-1.2,) * 3, (1.2,) * 3)
    passes = mc.extract_passes(mc.SPHERE, bounds=bounds, cells=16,
                               options=mc.SurfaceOptions(method="transform_feedback"))
    x, y, z = mc.Grid(*bounds, (16,) * 3).points().transpose(3, 0, 1, 2)
    cases = tables.cell_cases(1.0 - np.sqrt(x * x + y * y + z * z))
    share = 100.0 * np.mean((cases != 0) & (cases != 255))
    assert pass_outputs.cut_cell_percent(passes) == pytest.approx(share, abs=1e-9)
    assert 0 < share < 50


@pytest.mark.gl
def test_composite_error_is_float32_rounding():
    cells = (12, 12, 8)
    volume = mc.build_density(mc.COMPOSITE, bounds=mc.COMPOSITE_BOUNDS, cells=cells)
    error, largest = pass_outputs.composite_error(volume, mc.COMPOSITE_BOUNDS, cells)
    assert 0 <= error < 1e-4 * largest
    error, _ = pass_outputs.composite_error(volume + 0.5, mc.COMPOSITE_BOUNDS, cells)
    assert error == pytest.approx(0.5, rel=1e-3)


def test_empty_blocks_counts_blocks_without_triangles():
    class World:
        triangles_per_block = np.array([[[0, 3], [5, 0]]])
    assert pass_outputs.empty_blocks(World()) == 2


def test_world_layers_text_sums_the_blocks_and_places_the_busiest_layer():
    from tplib.marching_cubes.world import BLOCK_SIZE, WORLD_ORIGIN

    class World:
        triangles_per_block = np.zeros((3, 3, 8), int)
    World.triangles_per_block[1, 1, 3] = 7  # the central column, layer 3
    World.triangles_per_block[0, 2, 5] = 2
    lines = pass_outputs.world_layers_text(World()).splitlines()
    assert lines[0].endswith("[0 0 0 7 0 2 0 0]")
    z0 = WORLD_ORIGIN[2] + 3 * BLOCK_SIZE[2]
    assert f"z from {z0:g} to {z0 + BLOCK_SIZE[2]:g}" in lines[1]
    columns = np.array([[int(v) for v in line.strip(" []").split()] for line in lines[-3:]])
    np.testing.assert_array_equal(columns, World.triangles_per_block.sum(axis=2).T)


def _prediction_cell(pid, notebook="03_marching_cubes_passes.ipynb"):
    """The markdown asking prediction ``pid`` of ``notebook``, and its code cell."""
    import pathlib

    import nbformat

    nb = nbformat.read(pathlib.Path(__file__).parents[2] / "notebooks" / notebook, 4)
    i = next(i for i, c in enumerate(nb.cells) if pid in c.metadata.get("tags", []))
    return nb.cells[i - 1].source, nb.cells[i].source


@pytest.mark.gl
def test_p11_cut_cells_can_be_reasoned_from_what_the_page_gives():
    """The page gives the sphere's radius in cells: its area counted in cell faces,
    4π r² / 32³, is an estimate a student can make before the picture, and it holds within the
    prediction's tolerance, while a blind 1 % or 50 % misses (the page used to give no size)."""
    import re

    from tplib.student import answers

    text, cell = _prediction_cell("p11_cut_cells", "11_marching_cubes_further.ipynb")
    radius = float(re.search(r"radius\s+is about (\d+) cells", text).group(1))
    tolerance = float(re.search(r"tolerance=([0-9.]+)", cell).group(1))
    passes = mc.extract_passes(mc.SPHERE, bounds=mc.SPHERE_BOUNDS, cells=32,
                               options=mc.SurfaceOptions(method="transform_feedback"))
    measured = pass_outputs.cut_cell_percent(passes)
    for guess, status in ((100 * 4 * np.pi * radius ** 2 / 32 ** 3, "HELD"), (1, "MISSED"),
                          (50, "MISSED")):
        answers.predict("p11_cut_cells", guess, tolerance=tolerance)
        assert answers.held("p11_cut_cells", measured, look="").kind == status, (guess, measured)


def test_p03_pillars_asks_from_the_term_not_from_the_answer():
    """The prompt gives the pillars' term (which reads x and y only) and lets the student
    conclude; it used to call them 'vertical pillars along z', which is the answer."""
    text, cell = _prediction_cell("p03_pillars")
    assert "1/r − 1" in text and "(±1, ±1)" in text
    assert "vertical" not in text.lower() and "along z" not in text.lower(), text
    assert "every slice" in cell  # still one of the choices


@pytest.mark.gl
def test_the_slices_panel_draws_the_slice_its_slider_names():
    """Notebook 03's slider: k from 0 to nz (corner layers), the picture of slice k of the
    clipped volume, redrawn when the slider moves."""
    import time

    from tplib.display.encode import to_png
    from tplib.lessons.part2 import pass_figures as figures
    from tplib.lessons.part2 import panels as lesson_panels

    volume = np.linspace(-9, 9, 5 * 5 * 4, dtype=np.float32).reshape(5, 5, 4)
    box = lesson_panels.density_slices_panel(volume, BOUNDS)
    slider = box.children[0].children[0]
    assert (slider.description, slider.min, slider.max, slider.value) == ("slice", 0, 3, 1)
    picture = box.children[1].children[0]  # the ImageView's picture widget
    clipped = np.clip(volume, -4, 4)

    def expected(k):
        return to_png(figures.density_slices_figure(clipped, BOUNDS, [k],
                                                    title="density clipped to ±4"))

    assert picture.value == expected(1)
    slider.value = 3  # redrawn, maybe on the view's thread
    deadline = time.monotonic() + 30
    while picture.value != expected(3) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert picture.value == expected(3) and expected(3) != expected(1)


@pytest.mark.gl
def test_each_layer_of_pass_1_holds_its_slice_and_a_shifted_volume_shows():
    """03's framebuffer box: layer k of the 3D texture is slice k of the numpy density; a
    volume whose layers are one slice off differs by far more."""
    cells = (12, 12, 8)
    volume = mc.build_density(mc.COMPOSITE, bounds=mc.COMPOSITE_BOUNDS, cells=cells)
    m = pass_outputs.layer_errors(volume, mc.COMPOSITE_BOUNDS)
    assert m["shape"] == (13, 13, 9)
    assert m["own"] < 1e-4 * m["largest"] and m["next"] > 100 * m["own"]
    shifted = np.concatenate([volume[..., 1:], volume[..., -1:]], axis=-1)
    assert pass_outputs.layer_errors(shifted, mc.COMPOSITE_BOUNDS)["own"] > 0.1
    text = pass_outputs.layer_errors_text(volume, mc.COMPOSITE_BOUNDS)
    assert "13 × 13 texels per layer, 9 layers" in text
