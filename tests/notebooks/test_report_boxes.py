"""The «Le rapport dit / En réalité» boxes of notebooks 05 and 06 say what the measurement
says:

* Q12: the report's signed weights n / (n.x + n.y + n.z) leave [0, 1] only for mixed signs:
  (−1, 0, 0) gives (1, 0, 0), (−0.6, 0.8, 0) gives (−3, 4, 0); notebook 06 no longer says a
  face towards −x gets a negative weight, and shows both normals measured;
* Q11: the report's ``color += Noise_MQ_unsigned(...)`` is right (the lab's build_density.frag
  writes the density through ``out vec4 color``): notebook 05 says so, never calls it a
  mistake, and measures what unsigned noise does: it only adds (the solid swells, nothing is
  carved), where a signed octave adds and carves; the GPU's volumes against the numpy twins.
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


def test_05_quotes_the_reports_noise_line_and_does_not_call_it_a_mistake():
    text = _text("05_density_functions.ipynb")
    assert "color += Noise_MQ_unsigned" in text and "out vec4 color" in text
    assert "unsigned_or_signed_noise" in text
    for withdrawn in ("la forme reste celle d'avant", "ajoute le bruit à la **couleur**",
                      "noise_in_colour_or_density"):
        assert withdrawn not in text, withdrawn


def _corner_solids(noise, cells=64):
    """The solid of the report's falloff shape (+ ``noise``) at the corners, from the numpy
    twins of the terms: what the GPU's pass 1 must agree with."""
    from tplib.marching_cubes.densities import terms

    step = "falloff" if noise is None else "noise"
    twin = terms.compose({n: 1.0 for n in terms.REPORT_STEPS[step]}, noise=noise)[1]
    axes = [np.linspace(lo, hi, cells + 1) for lo, hi in zip(*terms.SHAPE_BOUNDS)]
    return twin(np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)) > 0


@pytest.mark.gl
def test_unsigned_noise_only_adds_a_signed_octave_adds_and_carves():
    from tplib.marching_cubes.densities import terms

    m = density_study.unsigned_or_signed_noise(size=(128, 128))
    (unsigned_gained, signed_gained), (unsigned_lost, signed_lost) = m["gained"], m["lost"]
    assert unsigned_lost == 0.0 and unsigned_gained > 0.01      # it swells, carves nothing
    assert signed_lost > 0.001 and signed_gained > 0.001        # both ways
    none, unsigned, signed = m["solid"]
    assert unsigned > 1.3 * none and abs(signed - none) < 0.25 * (unsigned - none)
    assert m["outline_gained"][0] > 0.01 and m["outline_gained"][0] > m["outline_gained"][1]
    # the GPU's solids are the numpy twins' (the box's corners, to a few corners in a thousand)
    noises = (None, terms.noise_term(**terms.REPORT_NOISE),
              terms.noise_term(**{**terms.REPORT_NOISE, "signed": True}))
    for share, noise in zip(m["solid"], noises):
        assert abs(share - _corner_solids(noise).mean()) < 2e-3


PATH_NOTEBOOKS = sorted(NOTEBOOKS.glob("0[0-6]_*.ipynb"))


@pytest.mark.parametrize("path", PATH_NOTEBOOKS, ids=lambda p: p.stem)
def test_every_report_box_shows_its_correction_on_the_page(path):
    """Every « Le rapport dit » box has its « En réalité » in the same markdown cell, for every
    student (a PASS may add the measurement, never the correction itself)."""
    cells = nbformat.read(path, as_version=4).cells
    boxes = [c.source for c in cells if "**Le rapport dit**" in c.source]
    for box in boxes:
        assert "**En réalité**" in box, f"{path.stem}: a box without its correction: {box[:200]}"
        said = box.split("**En réalité**")[1]
        assert len(said.split()) >= 12, f"{path.stem}: the correction says too little: {said}"


def test_the_reports_own_slips_are_corrected_in_their_boxes():
    """The report's slips: glActiveTexture selects a texture *unit* (01's Q2 box, 03's Q7 box)
    and takes one parameter (03); « TexelFetch » is texelFetch (03's Q8 box); « angles du
    cube » are sommets (04's Q10 box)."""
    def box(name, quote):
        cells = nbformat.read(NOTEBOOKS / name, as_version=4).cells
        (source,) = [c.source for c in cells if "**Le rapport dit**" in c.source
                     and quote in c.source]
        return source.split("**En réalité**")[1]

    assert "**unité** de texture" in box("01_normal_mapping.ipynb", "sélectionner une texture")
    q7 = box("03_marching_cubes_passes.ipynb", "deux paramètres")
    assert "**unité** de texture" in q7 and "un seul" in q7
    q8 = box("03_marching_cubes_passes.ipynb", "TexelFetch")
    assert "`texelFetch`" in q8 and "ne se filtre pas" in q8 and "isampler2D" in q8
    assert "**sommets**" in box("04_normals_and_interpolation.ipynb", "les angles v_0")
