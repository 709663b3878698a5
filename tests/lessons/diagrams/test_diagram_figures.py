"""The seven diagrams are registered, written at least 200 px each way, not blank,
and each a different picture."""
import itertools

import numpy as np
import pytest

from tplib.lessons.figure_book import registry

pytestmark = pytest.mark.gl

NAMES = ["q02_triangle_object_and_uv", "q04_cross_section", "q05_one_cell", "q05_case_classes",
         "q05_host_calls", "q12_occlusion", "q12_naive_vs_triplanar"]


@pytest.fixture(scope="module")
def pictures():
    figures = registry()
    return {name: np.asarray(figures[name].make()) for name in NAMES}


@pytest.mark.full  # ~26 s: every diagram drawn (each diagram's own tests run by default)
def test_each_diagram_is_a_picture_of_something(pictures):
    for name, image in pictures.items():
        assert image.dtype == np.uint8 and image.ndim == 3, name
        assert min(image.shape[:2]) >= 200, (name, image.shape)
        grey = image[..., :3].astype(float).mean(axis=-1)
        assert grey.std() > 10, name                      # not one flat colour
        values, counts = np.unique(image[..., :3].reshape(-1, 3), axis=0, return_counts=True)
        assert counts.max() < 0.97 * grey.size, name      # not all background


def test_the_diagrams_differ(pictures):
    for (a, x), (b, y) in itertools.combinations(pictures.items(), 2):
        assert x.shape != y.shape or not np.array_equal(x, y), (a, b)
