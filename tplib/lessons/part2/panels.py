"""The widget panels of notebooks 03, 04 and 06: the controls and the picture they redraw, built
in one call so that a notebook cell stays short.  Each redraws while a control is dragged
(:func:`tplib.display.image_view.interact`, :func:`tplib.display.orbit.orbit_render`)."""
from __future__ import annotations

from tplib.i18n import _
from tplib.marching_cubes import surface_cache as shading
from tplib.marching_cubes.options import SurfaceOptions
from tplib.marching_cubes.passes.render import Style, render
from tplib.marching_cubes.densities.shapes import COMPOSITE_BOUNDS
from tplib.lessons.part2.accuracy import MEASURED_SPHERE_BOUNDS, SPHERE, SURFACE, sphere_errors
from tplib.student.needs import needs
from tplib.lessons.part2.pass_figures import density_slices_figure
from tplib.lessons.part2.pass_outputs import one_layer
from tplib.lessons.part2.stored import stored_instead


def _stored_slices(waiting):
    from tplib.display.image_view import ImageView

    return ImageView(stored_instead("q06_density_slices")(waiting))


@needs("q06", instead=_stored_slices, made_before=one_layer)  # before it, one layer filled
def density_slices_panel(volume, bounds=COMPOSITE_BOUNDS, *, clip: float = 4.0):
    """Notebook 03's slices of pass 1's 3D texture: a ``slice`` slider (k, from 0 to nz) over
    :func:`~.figures.density_slices_figure` (red solid, blue empty, the surface a black line),
    the density clipped to ``±clip`` so that the colours stay readable near the pillars' axes.

    Returns
    -------
    ipywidgets.VBox
    """
    import ipywidgets as w
    import numpy as np

    from tplib.display.image_view import interact

    volume = np.clip(np.asarray(volume), -clip, clip)
    title = _("density clipped to ±{clip:g}").format(clip=clip)

    def draw(k):
        return density_slices_figure(volume, bounds, [k], title=title)

    last = volume.shape[2] - 1
    box, _view = interact(draw, {"k": w.IntSlider(value=last // 2, min=0, max=last,
                                                  description=_("slice"))})
    return box


@needs(*SURFACE)
def sphere_panel(density: str = SPHERE, bounds=MEASURED_SPHERE_BOUNDS, *, cells: int = 12,
                 size=(320, 320)):
    """Notebook 04's *Try it*: the vertices (midpoint or linear), the normals (face or
    gradient), the gradient step (in cells) and the cells along each axis, over the lab's
    passes; under the picture, :func:`sphere_errors` of the current mesh.

    Returns
    -------
    ipywidgets.VBox
    """
    import ipywidgets as w

    from tplib.display.image_view import interact

    controls = {
        "interpolation": w.ToggleButtons(options=["midpoint", "linear"], value="midpoint",
                                         description=_("vertices")),
        "normals": w.ToggleButtons(options=["face", "gradient"], value="face",
                                   description=_("normals")),
        "gradient_step": w.FloatLogSlider(value=1.0, base=2, min=-3, max=2, step=0.25,
                                          description=_("step (cells)")),
        "cells": w.IntSlider(value=cells, min=4, max=64, description=_("cells")),
    }
    measured = w.HTML()

    def draw(interpolation, normals, gradient_step, cells):
        options = SurfaceOptions(interpolation=interpolation, normals=normals,
                                 gradient_step=gradient_step)
        v = shading.surface(density, bounds=bounds, cells=cells, options=options)
        e = sphere_errors(v)
        measured.value = _(
            "{cells}³ cells; normals: mean {mean_angle:.3f}°, max {max_angle:.3f}° from the "
            "exact ones; vertices: mean {mean_distance:.5f}, max {max_distance:.5f} from the "
            "sphere").format(cells=cells, **e)
        return render(v, size=size)

    box, _view = interact(draw, controls)
    return w.VBox([box, measured])


def rock_panel(vertices, texture, *, size=(384, 384)):
    """Notebook 06's *Try it*: the rock drawn by pass 4, turned by dragging (the ``yaw``,
    ``pitch`` and ``zoom`` sliders follow), with the texturing (naive, triplanar, the weights
    as colours, none), the occlusion factor on or off, the wireframe and the tile size.

    Returns
    -------
    tplib.display.orbit.OrbitView
    """
    import ipywidgets as w

    from tplib.display.orbit import orbit_render

    controls = {
        "texturing": w.ToggleButtons(options=["naive", "triplanar", "weights", "none"],
                                     value="triplanar", description=_("texturing")),
        "occlusion": w.Checkbox(value=True, description=_("occlusion (occ²)")),
        "wireframe": w.Checkbox(value=False, description=_("wireframe")),
        "texture_scale": w.FloatSlider(value=1.5, min=0.25, max=4, step=0.25,
                                       description=_("tile size")),
    }
    return orbit_render(vertices, up="z", style=Style(texture=texture), size=size, yaw=35,
                        pitch=20, controls=controls)
