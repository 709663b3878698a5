"""The one-call views of notebooks 04-06 (``tplib.lessons.part2.views``) show what
they say: the measurement they print is the measuring function's, the pictures are the passes'
on the settings they caption, and no view's help gives an exercise's answer."""
import base64
import io
import re

import numpy as np
import pydoc
import pytest
from PIL import Image

from tplib.marching_cubes import surface_cache as shading
from tplib.lessons.part2 import accuracy
from tplib.lessons.part2 import density_study
from tplib.lessons.part2 import views as lesson_views
from tplib.marching_cubes import SurfaceOptions


def _images(html) -> list[np.ndarray]:
    """The pictures of an HTML panel (``side_by_side``'s base64 PNGs), decoded."""
    text = getattr(html, "data", html)
    return [np.asarray(Image.open(io.BytesIO(base64.b64decode(b))))
            for b in re.findall(r"data:image/png;base64,([A-Za-z0-9+/=]+)", text)]


def test_the_signed_weights_text_gives_the_measured_weights_and_shares():
    normals = np.array([(-1.0, 0.0, 0.0), (-0.6, 0.8, 0.0), (0.0, 0.0, 1.0), (0.3, -0.4, 0.87)])
    text = lesson_views.signed_weights_text([(-1, 0, 0), (-0.6, 0.8, 0)], normals)
    lines = text.splitlines()
    assert len(lines) == 3
    assert str(accuracy.signed_weights((-1, 0, 0))) in lines[0]
    assert str(accuracy.signed_weights((-0.6, 0.8, 0))) in lines[1]
    share = accuracy.weights_outside_share(normals)  # (-0.6, 0.8, 0) and (0.3, -0.4, 0.87)
    assert share["signed"] == pytest.approx(0.5)
    assert f"{share['signed']:.0%}" in lines[2] and f"{share['abs']:.0%}" in lines[2]


@pytest.mark.parametrize("function", [f for f in dir(lesson_views)
                                      if callable(getattr(lesson_views, f))
                                      and not f.startswith("_")])
def test_no_views_help_gives_an_answer(function):
    doc = pydoc.render_doc(getattr(lesson_views, function), renderer=pydoc.plaintext)
    for leak in ("one-sided", "|n| /", "|n.x|", "minus the gradient", "−normalize", "l0 / (l0",
                 "da / (da", "abs(n)"):
        assert leak not in doc, (function, leak)


@pytest.mark.gl
def test_the_box_texts_of_04_print_the_measured_numbers():
    m = accuracy.gradient_direction_on_sphere(12)
    text = lesson_views.gradient_direction_text(12)
    assert f"{m['report_cosine']:+.3f}" in text and f"{m['lab_cosine']:+.3f}" in text
    w = accuracy.interpolation_weights(8)
    text = lesson_views.interpolation_weights_text(8)
    assert f"{w['with_distances']:.2f}" in text and f"{w['distances_outside']:.0%}" in text


@pytest.mark.gl
def test_the_four_spheres_are_the_passes_on_the_captioned_settings():
    pictures = _images(lesson_views.smoothing_steps(cells=6, size=(48, 48)))
    assert len(pictures) == 4
    for picture, (interpolation, normals) in zip(pictures, accuracy.COMBINATIONS):
        expected = shading.picture(accuracy.SPHERE, bounds=accuracy.MEASURED_SPHERE_BOUNDS,
                                   cells=6, size=(48, 48),
                                   options=SurfaceOptions(interpolation=interpolation, normals=normals))
        assert picture.shape[:2] == expected.shape[:2]
        assert np.abs(picture[..., :3].astype(int) - expected[..., :3]).max() <= 1
    # the settings differ in the picture: midpoint + face is not linear + gradient
    assert np.abs(pictures[0].astype(int) - pictures[2]).mean() > 0.5


@pytest.mark.gl
def test_the_noise_view_prints_the_studys_counts():
    m = density_study.unsigned_or_signed_noise(size=(32, 32))
    view = lesson_views.unsigned_or_signed_noise_view()
    assert len(_images(view)) == 3
    for count in m["triangles"]:  # triangle counts do not depend on the picture size
        assert f"{count} triangles" in view.data
