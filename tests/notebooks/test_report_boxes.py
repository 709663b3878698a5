"""The «Le rapport dit / En réalité» boxes of notebooks 05 and 06 say what the measurement
says:

* Q12: the report's signed weights n / (n.x + n.y + n.z) leave [0, 1] only for mixed signs:
  (−1, 0, 0) gives (1, 0, 0), (−0.6, 0.8, 0) gives (−3, 4, 0); notebook 06 no longer says a
  face towards −x gets a negative weight, and shows both normals measured;
* Q11: the report's ``color += Noise_MQ_unsigned(...)`` adds the noise to the colour, not to
  the density ``f``: notebook 05 quotes it and measures that it leaves the surface as it was.
"""
from pathlib import Path

import nbformat
import numpy as np
import pytest

from tplib.lessons.part2 import accuracy
from tplib.lessons.part2 import density_study

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"


def _text(name):
    nb = nbformat.read(NOTEBOOKS / name, as_version=4)
    return "\n".join(c.source for c in nb.cells)


def test_signed_weights_go_negative_only_with_mixed_signs():
    np.testing.assert_allclose(accuracy.signed_weights([-1.0, 0.0, 0.0]), [1.0, 0.0, 0.0])
    np.testing.assert_allclose(accuracy.signed_weights([-0.6, 0.8, 0.0]), [-3.0, 4.0, 0.0])
    with pytest.raises(ValueError, match="not defined"):
        accuracy.signed_weights([1.0, -1.0, 0.0])


def test_06s_box_measures_the_signed_weights_and_drops_the_wrong_claim():
    text = _text("06_triplanar_texturing.ipynb")
    assert "vers −x recevrait un poids négatif" not in text
    assert "signed_weights" in text and "(-0.6, 0.8, 0" in text and "(-1, 0, 0)" in text


def test_05_quotes_the_reports_noise_line_and_corrects_it():
    text = _text("05_density_functions.ipynb")
    assert "color += Noise_MQ_unsigned" in text
    assert "noise_in_colour_or_density" in text


@pytest.mark.gl
def test_noise_in_the_colour_leaves_the_surface_noise_in_f_changes_it():
    m = density_study.noise_in_colour_or_density(size=(128, 128))
    plain, colour, density = m["triangles"]
    assert colour == plain and density != plain
    in_colour, in_density = m["outline_changed"]
    assert in_colour == 0.0 and in_density > 0.01
    # the colour version is not the plain picture: the noise is in its colour
    a, b = (p[..., :3].astype(float) for p in m["pictures"][:2])
    assert np.abs(a - b).mean() > 2
