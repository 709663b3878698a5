"""Notebook 05's Q11 target: a shape no picture of the report shows, so that neither the density
builder's menu nor the body it prints passes the check; the check still passes the target's
own density and names a missing or an extra term."""
import numpy as np
import pytest

from tplib.marching_cubes.densities import terms
from tplib.marching_cubes.lab import shape_exercises as shapes
from tplib.marching_cubes.lab.density_builder import DensityBuilder

pytestmark = pytest.mark.gl

TARGET = shapes.NOTEBOOK_TARGET


def body(names):
    return terms.compose({n: 1.0 for n in names})[0]


def test_the_notebook_target_is_no_picture_of_the_report():
    chosen = set(shapes.shape_targets()[TARGET])
    assert all(chosen != set(step) for step in terms.REPORT_STEPS.values())
    assert shapes.check_density_shape(body(chosen), TARGET).passed


def test_no_preset_of_the_builders_menu_passes_the_notebook_target():
    builder = DensityBuilder(step="pillars", cells=8, size=(32, 32))
    for step in terms.REPORT_STEPS:
        builder.preset.value = step
        printed = builder.body()   # as the notebook prints it: weights read from uniforms
        assert not shapes.check_density_shape(printed, TARGET).passed, step
        # the same setting with its weights written as numbers (the noise as the report's)
        by_hand = terms.compose(builder.weights())[0]
        result = shapes.check_density_shape(by_hand, TARGET)
        assert not result.passed and "overlap" in result.message, step


def test_a_missing_or_an_extra_term_is_named():
    chosen = shapes.shape_targets()[TARGET]
    missing = shapes.check_density_shape(body(chosen[:-1] if chosen[-1] != "falloff"
                                              else [n for n in chosen if n != "helix"]), TARGET)
    assert not missing.passed and "everything but one term" in missing.message
    extra = shapes.check_density_shape(body([*chosen, "horizontal_pillar"]), TARGET)
    assert not extra.passed and "one term too many" in extra.message


def test_the_notebook_target_is_drawn_and_differs_from_the_reports_last_shape():
    ours = shapes.target_picture(TARGET, size=(64, 64)).astype(float)
    report = shapes.target_picture("falloff", size=(64, 64)).astype(float)
    background = ours[0, 0, :3]
    shape = np.any(np.abs(ours[..., :3] - background) > 2, axis=-1)
    assert 0.1 < shape.mean() < 0.9          # a shape, framed
    assert np.abs(ours - report).mean() > 5  # not the report's picture
