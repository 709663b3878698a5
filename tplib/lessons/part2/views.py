"""One-call views of notebooks 04-06: a row of captioned pictures, or a measurement as a line
of text, so that the cell a student reads is one line and the machinery stays here.

Each view draws what the lesson names (the lab's passes on the lab's shapes) and measures it
with :mod:`.accuracy` or :mod:`.density_study`; none of them shows an exercise's answer.
"""
from __future__ import annotations

from tplib.i18n import _
from tplib.display.image_view import side_by_side
from tplib.marching_cubes import surface_cache as shading
from tplib.marching_cubes.densities import terms
from tplib.camera import OrbitCamera
from tplib.marching_cubes.options import SurfaceOptions
from tplib.marching_cubes.passes.render import Style, render
from tplib.lessons.part2 import accuracy
from tplib.lessons.part2 import density_study
from tplib.student.needs import needs
from tplib.student.checks.shapes import target_picture


def _html(pictures, captions, operators=None, *, height: int = 200):
    from IPython.display import HTML

    return HTML(side_by_side(pictures, captions, operators, height=height))


# ------------------------------------------------------------------------------ notebook 04
@needs(*accuracy.SURFACE)
def smoothing_steps(cells: int = 12, size=(220, 220)):
    """Notebook 04's four spheres at ``cells``³ cells, one per setting of pass 3
    (:data:`.accuracy.COMBINATIONS`): midpoint or linear vertices, face or gradient normals.

    Returns
    -------
    IPython.display.HTML
        The four pictures side by side, captioned.
    """
    captions = [_("midpoint + face (notebook 03)"), _("midpoint + gradient: Q9"),
                _("linear + gradient: Q10"), _("linear + face (not in the report)")]
    pictures = [shading.picture(accuracy.SPHERE, bounds=accuracy.MEASURED_SPHERE_BOUNDS, cells=cells,
                                options=SurfaceOptions(interpolation=i, normals=n), size=size)
                for i, n in accuracy.COMBINATIONS]
    return _html(pictures, captions, ["→", "→", "|"])


@needs(*accuracy.SURFACE, "q09")  # it measures the lab's normals
def gradient_direction_text(cells: int = 24) -> str:
    """The measurement of notebook 04's box on Q9 (:func:`.accuracy.gradient_direction_on_sphere`)
    as one line."""
    m = accuracy.gradient_direction_on_sphere(cells)
    return _("mean cos(the report's normalize(grad), outward radius) = {report:+.3f};   "
             "the lab's normals: {lab:+.3f}").format(report=m["report_cosine"],
                                                     lab=m["lab_cosine"])


@needs(*accuracy.SURFACE, "q10")  # it measures where the lab's vertices lie
def interpolation_weights_text(cells: int = 16) -> str:
    """The measurement of notebook 04's box on Q10 (:func:`.accuracy.interpolation_weights`) as
    one line."""
    m = accuracy.interpolation_weights(cells)
    return _("t − the report's formula fed the distances: up to {gap:.2f}; outside [0, 1] for "
             "{outside:.0%} of the vertices").format(gap=m["with_distances"],
                                                     outside=m["distances_outside"])


# ------------------------------------------------------------------------------ notebook 05
def terms_view():
    """The terms of Q11 (:func:`.density_study.terms_table`) as a displayed table."""
    from IPython.display import HTML

    return HTML(density_study.terms_table())


def basic_shapes_view():
    """The report's sphere, cylinder and cone (:func:`.density_study.basic_shapes`), side by
    side."""
    return _html(*density_study.basic_shapes())


def builder_panel(builder, *controls):
    """Some controls of a :class:`DensityBuilder` next to its one picture (each control in one
    panel only: a widget is shown once)."""
    import ipywidgets as w

    return w.HBox([w.VBox(list(controls)), builder.view.widget])


def unsigned_or_signed_noise_view():
    """Notebook 05's box on the report's noise line
    (:func:`.density_study.unsigned_or_signed_noise`): the three pictures, then for each the
    solid's volume and, for the noises, what the solid and the outline gained and lost."""
    from IPython.display import HTML

    m = density_study.unsigned_or_signed_noise()
    row = side_by_side(m["pictures"], [_("no noise"), _("the report's unsigned noise"),
                                       _("one signed octave")])
    lines = [_("no noise: {triangles} triangles, solid {solid:.1%} of the box's corners").format(
        triangles=m["triangles"][0], solid=m["solid"][0])]
    for k, name in enumerate((_("unsigned noise"), _("signed octave"))):
        lines.append(_("{name}: {triangles} triangles, solid {solid:.1%} of the corners "
                       "({gained:.1%} gained, {lost:.1%} lost); outline: {outline_gained:.1%} of "
                       "the picture gained, {outline_lost:.1%} lost").format(
            name=name, triangles=m["triangles"][k + 1], solid=m["solid"][k + 1],
            gained=m["gained"][k], lost=m["lost"][k], outline_gained=m["outline_gained"][k],
            outline_lost=m["outline_lost"][k]))
    return HTML(f"{row}<pre>{chr(10).join(lines)}</pre>")


def target_views(target: str = "q11", size=(300, 300)):
    """An exercise's target shape (:func:`.shape_exercises.target_picture`) from the side and
    from above, without its formula."""
    return _html([target_picture(target, size=size), target_picture(target, size=size, pitch=80)],
                 [_("the target, from the side"), _("the target, from above")])


def report_steps_view():
    """Each picture of the report's composite and its table (:func:`.density_study.report_steps`)."""
    from IPython.display import HTML

    pictures, table = density_study.report_steps()
    row = side_by_side(pictures, ["pillars", "hollow centre", "helix", "falloff", "noise"],
                       ["+"] * 4, height=180)
    return HTML(f"{row}<pre>{table}</pre>")


# ------------------------------------------------------------------------------ notebook 06
#: the camera of notebook 06's rock, and its size and texture scale
ROCK_CAMERA = OrbitCamera(yaw=35, pitch=20, up="z")
ROCK_SIZE, ROCK_TEXTURE_SCALE = (320, 320), 1.5


def rock_surface(cells: int = 64, occlusion_rays: int = 16):
    """The rock of notebook 06: Q11's composite with the report's noise, through the lab's
    passes (positions, normals, occlusion)."""
    from tplib.lessons.part2.shape_figures import composite_body

    return shading.surface(composite_body("noise"), bounds=terms.SHAPE_BOUNDS, cells=cells,
                           options=SurfaceOptions(occlusion_rays=occlusion_rays))


def naive_and_triplanar(rock, texture):
    """The rock drawn with the texture projected along z (naive), with the lab's triplanar
    blend, and with the three weights as colours."""
    pictures = [render(rock, size=ROCK_SIZE, camera=ROCK_CAMERA,
                       style=Style(texturing=t, texture=texture,
                                   texture_scale=ROCK_TEXTURE_SCALE))
                for t in ("naive", "triplanar", "weights")]
    return _html(pictures, [_("naive: texture(x, y)"), _("triplanar"),
                            _("the weights: R of x, G of y, B of z")])


def signed_weights_text(examples, normals) -> str:
    """Notebook 06's box: the report's signed weights (:func:`.accuracy.signed_weights`) of
    each normal of ``examples``, and the share of ``normals`` (an (N, 3) array) for which they
    leave [0, 1]."""
    lines = [_("n = {n}: the report's signed weights {w}").format(
        n=tuple(n), w=accuracy.signed_weights(n)) for n in examples]
    share = accuracy.weights_outside_share(normals)
    lines.append(_("on the rock, the signed weights leave [0, 1] on {signed:.0%} of the "
                   "vertices (the lab's weights: {abs:.0%})").format(**share))
    return "\n".join(lines)
