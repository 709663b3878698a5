"""The Part 1 figures are registered and are pictures of what they say."""
import pytest
import numpy as np

from tplib.lessons.figure_book import registry
from tplib.parallax import default_surface

pytestmark = pytest.mark.gl

NAMES = ["q01_colour_map", "q01_normal_map", "q01_lit_result", "q02_tbn_frames", "q03_varyings",
         "q04_height_map", "q04_parallax_result", "q04_modes"]


def test_every_part1_figure_is_registered():
    assert set(NAMES) <= set(registry())


def test_maps_are_the_surface_and_pictures_are_images():
    figures = registry()
    assert np.array_equal(figures["q04_height_map"].make(), default_surface().depth)
    assert np.array_equal(figures["q01_normal_map"].make(), default_surface().normal)
    lit = figures["q01_lit_result"].make()
    assert lit.dtype == np.uint8 and lit.shape[2] == 4 and (lit[..., 3] == 255).mean() > 0.3
    frames = figures["q02_tbn_frames"].make()
    # the three arrow colours of matplotlib's tab palette are all drawn
    for rgb in ((214, 39, 40), (44, 160, 44), (31, 119, 180)):
        assert (np.abs(frames.astype(int) - rgb).sum(axis=-1) < 30).sum() > 50, rgb


def test_parallax_figure_shows_parallax_on_the_lit_view():
    # the same view as the Q1 result: parallax moves what the deep texels show, not the rest
    figures = registry()
    lit, parallax = figures["q01_lit_result"].make(), figures["q04_parallax_result"].make()
    assert lit.shape == parallax.shape
    changed = (lit != parallax).any(axis=-1) & (lit[..., 3] > 0)
    assert 0.05 < changed.sum() / (lit[..., 3] > 0).sum() < 0.6
