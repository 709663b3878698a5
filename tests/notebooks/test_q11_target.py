"""Notebook 05's Q11 target: a shape no picture of the report shows, so that neither the density
builder's menu nor the body it prints passes the check; the check still passes the target's
own density and names a missing or an extra term.  The target's density is the teacher's key's
(``teacher/key/q11.glsl``): tplib stores only its solids and pictures (made from the key by
tools/make_references.py), and no public call hands it out."""
import numpy as np
import pytest

from tplib.student import key as _key
from tplib.marching_cubes.densities import terms
from tplib.student.checks import shapes
from tplib.lessons.part2.density_builder import DensityBuilder

pytestmark = pytest.mark.gl

TARGET = shapes.NOTEBOOK_TARGET


def body(names):
    return terms.compose({n: 1.0 for n in names})[0]


KEY_TERMS = ("horizontal_pillar", "hollow_centre", "falloff")  # what teacher/key/q11.glsl adds up


def test_the_notebook_target_is_no_picture_of_the_report():
    assert all(set(KEY_TERMS) != set(step) for step in terms.REPORT_STEPS.values())
    assert shapes.check_density_shape(_key.answer("q11"), TARGET).passed
    # the key and the same terms composed by tplib are one solid (the key is what it says)
    assert shapes.check_density_shape(body(KEY_TERMS), TARGET).passed


def test_the_target_is_stored_from_the_key_and_nothing_public_hands_it_out(monkeypatch):
    assert TARGET not in shapes.shape_targets()
    assert not any(hasattr(shapes, name) for name in ("_NOTEBOOK_TERMS", "NOTEBOOK_TERMS"))
    with pytest.raises(ValueError, match="teacher's key"):
        shapes._target_body(TARGET)
    # the check and the pictures read the stored results, not the key
    monkeypatch.setattr(_key, "answer", lambda q: pytest.fail("the key was read"))
    assert not shapes.check_density_shape("return 2.0 - length(ws);", TARGET).passed
    assert shapes.check_density_shape(body(KEY_TERMS), TARGET).passed
    for view in shapes.TARGET_VIEWS:
        picture = shapes.target_picture(TARGET, **view)
        assert picture.shape == (*view["size"][::-1], 4) and picture[..., :3].std() > 10
    with pytest.raises(ValueError, match="stored as pictures"):
        shapes.target_picture(TARGET, size=(48, 48))


def test_the_stored_target_is_the_keys_solid():
    """The stored solid is what the key's density makes (pass 1 on the corners, here again)."""
    from tplib.student.checks.volumes import density_volume

    solid = density_volume(_key.answer("q11"), bounds=terms.SHAPE_BOUNDS,
                           cells=shapes.SHAPE_CELLS) >= 0
    stored = shapes._target_masks(TARGET, shapes._corner_positions())["wanted"]
    np.testing.assert_array_equal(stored, solid)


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


@pytest.mark.full  # ~25 s: every preset of the menu, one click each
def test_one_click_from_a_preset_of_the_menu_does_not_pass_the_notebook_target():
    """The menu sets a report picture in one click; one more tick or untick from there must not
    reach the target, or the exercise is "pick a preset, untick the odd term, copy body()"."""
    for step, chosen in terms.REPORT_STEPS.items():
        for name in terms.COMPOSITE:
            toggled = set(chosen) ^ {name}
            if not toggled:
                continue
            weights = {n: 1.0 for n in toggled}
            assert not shapes.check_density_shape(terms.compose(weights)[0], TARGET).passed, (
                f"the preset {step!r} with {name!r} toggled passes the notebook's target")


def test_a_missing_or_an_extra_term_is_named():
    chosen = KEY_TERMS
    missing = shapes.check_density_shape(body(chosen[1:]), TARGET)
    assert not missing.passed and "everything but one term" in missing.message
    spare = next(n for n in terms.COMPOSITE if n not in chosen and n != "noise")
    extra = shapes.check_density_shape(body([*chosen, spare]), TARGET)
    assert not extra.passed and "one term too many" in extra.message


def test_the_notebook_target_is_drawn_and_differs_from_the_reports_last_shape():
    ours = shapes.target_picture(TARGET, size=(300, 300), pitch=20.0).astype(float)  # stored
    report = shapes.target_picture("falloff", size=(300, 300), pitch=20.0).astype(float)
    background = ours[0, 0, :3]
    shape = np.any(np.abs(ours[..., :3] - background) > 2, axis=-1)
    assert 0.1 < shape.mean() < 0.9          # a shape, framed
    assert np.abs(ours - report).mean() > 5  # not the report's picture
