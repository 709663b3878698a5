"""The figures of Q9–Q12: every one is registered, non-blank and distinct from the others."""
import pytest
import numpy as np

from tplib.lessons.figure_book import registry

pytestmark = pytest.mark.gl

NAMES = ["q09_gradient_normals", "q10_smooth_sphere", "q11_cylinder", "q11_cone", "q11_pillars",
         "q11_hollow_centre", "q11_helix", "q11_falloff", "q11_noise", "q12_naive",
         "q12_triplanar", "q12_triplanar_weights"]


def test_each_figure_is_non_blank_and_distinct():
    figures = registry()
    images = {}
    for name in NAMES:
        image = np.asarray(figures[name].make())
        assert image.dtype == np.uint8 and image.ndim == 3, name
        rgb = image[..., :3].astype(float)
        background = np.all(image[..., :3] == image[0, 0, :3], axis=-1)
        assert 0.05 < 1 - background.mean() < 0.95, f"{name}: the shape covers too little or all"
        assert rgb[~background].std() > 8, f"{name}: no shading on the shape"
        images[name] = rgb
    names = list(images)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            diff = np.abs(images[a] - images[b]).mean()
            assert diff > 1.0, f"{a} and {b} are (nearly) the same picture: {diff:.2f}"
