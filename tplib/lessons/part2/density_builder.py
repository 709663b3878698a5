"""The composite of Q11 built term by term with widgets (``05_density_functions``).

One checkbox per term (its description is the term's name, e.g. ``helix``), one weight slider
per term (``helix weight``, 0 to 3: the sign of a term is in its formula), the noise controls
(lookup quality, seed, frequency and amplitude of each octave), the camera (``yaw``, ``pitch``:
look down the hollow centre) and a menu of the report's pictures, which sets the checkboxes.
A change re-runs what it affects: a weight or a noise octave's frequency and amplitude is a
uniform (every pass, nothing compiled), a checkbox, the number of octaves or the lookup quality
makes a new density shader (compiled once, then cached), the shading and the camera re-run the
render alone.  While a slider moves, the browser draws the picture itself where it can
(:mod:`tplib.display.preview`): the camera turns there, and a slider that changes the surface has
the kernel extract the new surface (latest value wins) and send its vertex records once,
with no picture rendered; the exact offscreen picture follows once the hand rests.  The
picture is replaced in place and keeps the last good one;
:meth:`DensityBuilder.on_surface` tells other views (the notebook's 3D view) when the surface
itself changed.  (Q11's exercise is :func:`tplib.student.checks.shapes.check_density_shape`.)
"""
from __future__ import annotations

import time

import numpy as np

from tplib.i18n import _
from tplib.validate import choice, is_integer
from tplib.marching_cubes import surface_cache as shading
from tplib.marching_cubes.densities import terms
from tplib.marching_cubes.densities.noise import QUALITIES, octave_uniforms
from tplib.marching_cubes.passes.gen_vertices import VERTEX
from tplib.marching_cubes.mesh import to_mesh
from tplib.camera import OrbitCamera
from tplib.marching_cubes.options import SurfaceOptions
from tplib.marching_cubes.passes.render import TEXTURINGS, Style, render, render_arguments
from tplib.marching_cubes.chain import auto_method

OCTAVES = 4  #: noise octaves offered (octave k reads noiseVol{k})
FRAME_BUDGET_S = 1 / 15  #: the longest a picture may take while a control moves
SURFACE_BUDGET_S = 1 / 10  #: the longest a surface (no picture) may take while a control moves


class DensityBuilder:
    """Widgets over :func:`tplib.marching_cubes.densities.terms.compose` and :mod:`shading`, drawn by
    :func:`tplib.marching_cubes.render`.

    Parameters
    ----------
    step : str
        The report picture to start from, a key of ``terms.REPORT_STEPS``.
    cells : int
        Grid cells along each axis, 4 to 256 (64: about 50 ms a picture on llvmpipe); the
        surface is made by the path :func:`tplib.marching_cubes.auto_method` picks.
    size : (int, int)
        Picture size (width, height).

    Attributes
    ----------
    checkboxes, sliders : dict
        ``{term name: ipywidgets control}``.
    view : tplib.display.image_view.ImageView
    widget : ipywidgets.VBox
        What the notebook displays.
    """

    def __init__(self, step: str = "noise", cells: int = 64, size=(384, 384)):
        import ipywidgets as w

        from tplib.display.image_view import ImageView

        choice("step", step, tuple(terms.REPORT_STEPS))
        if not is_integer(cells) or not 4 <= cells <= 256:
            raise ValueError(f"cells must be an integer from 4 to 256, got {cells!r}")
        self.cells, self.size = int(cells), tuple(size)
        self._listeners, self._shown = [], None
        self._draft_cells = self.cells  # the grid of the pictures shown while a control moves
        self.checkboxes = {name: w.Checkbox(value=False, description=name, indent=False,
                                            layout=w.Layout(width="150px"))
                           for name in terms.COMPOSITE}
        self.sliders = {name: w.FloatSlider(value=1.0, min=0.0, max=3.0, step=0.05,
                                            description=_("{name} weight").format(name=name),
                                            style={"description_width": "175px"},  # whole names
                                            layout=w.Layout(width="400px"))
                        for name in terms.COMPOSITE}
        (frequency, amplitude), = terms.REPORT_NOISE["octaves"]
        self.octaves = w.IntSlider(value=1, min=1, max=OCTAVES, description=_("octaves"))
        self.frequencies = [w.FloatLogSlider(value=frequency * 2 ** k, base=2, min=-4, max=3,
                                             step=0.25, description=_("frequency {k}").format(k=k))
                            for k in range(OCTAVES)]
        self.amplitudes = [w.FloatSlider(value=amplitude / 2 ** k, min=0.0, max=3.0, step=0.05,
                                         description=_("amplitude {k}").format(k=k))
                           for k in range(OCTAVES)]
        self.quality = w.Dropdown(options=QUALITIES, value=terms.REPORT_NOISE["quality"],
                                  description=_("lookup"))
        self.signed = w.Checkbox(value=terms.REPORT_NOISE["signed"], description=_("signed noise"))
        self.seed = w.BoundedIntText(value=1, min=0, max=2**31, description=_("seed"))
        self.texturing = w.Dropdown(options=TEXTURINGS, value="none", description=_("texturing"))
        self.occlusion = w.IntSlider(value=0, min=0, max=32, step=4, description=_("occlusion rays"),
                                     style={"description_width": "110px"})
        self.yaw = w.FloatSlider(value=35.0, min=-180, max=180, step=5, description=_("yaw"))
        self.pitch = w.FloatSlider(value=20.0, min=-60, max=85, step=5, description=_("pitch"))
        self.preset = w.Dropdown(options=list(terms.REPORT_STEPS), value=step,
                                 description=_("report picture"), style={"description_width": "initial"})
        self.info = w.HTML()
        self.view = ImageView()
        self.view.preview.controls = self.named_controls()  # yaw and pitch turn in the browser
        self.view.preview.surface_controls = tuple(sorted(  # the others make a new surface
            set(self.named_controls()) - {"yaw", "pitch", "texturing", "quality"}))
        self._apply_preset(step)
        self.preset.observe(lambda change: self._apply_preset(change["new"]), names="value")
        # the picture carries the controls' values while they move (as interact's does)
        self.view.link(self.named_controls(), self.update)
        rows = [w.HBox([self.checkboxes[n], self.sliders[n]]) for n in terms.COMPOSITE]
        noise = [w.HBox([self.octaves, self.quality, self.signed, self.seed])] + [
            w.HBox([f, a]) for f, a in zip(self.frequencies, self.amplitudes)]
        self.widget = w.VBox([
            self.preset,
            w.HBox([w.VBox(rows), self.view.widget]),
            w.HTML("<b>noise</b> (the <code>noise</code> term)"), *noise,
            w.HBox([self.texturing, self.occlusion]), w.HBox([self.yaw, self.pitch]),
            self.info,
        ])

    def controls(self) -> list:
        """Every control whose change redraws the picture."""
        return list(self.named_controls().values())

    def named_controls(self) -> dict:
        """``{name: control}`` of :meth:`controls`: ``"<term> on"``, ``"<term> weight"``,
        ``"octaves"``, ``"frequency <k>"``, ``"amplitude <k>"``, ``"quality"``, ``"signed"``,
        ``"seed"``, ``"texturing"``, ``"occlusion"``, ``"yaw"``, ``"pitch"``."""
        return {**{f"{n} on": c for n, c in self.checkboxes.items()},
                **{f"{n} weight": c for n, c in self.sliders.items()},
                "octaves": self.octaves,
                **{f"frequency {k}": f for k, f in enumerate(self.frequencies)},
                **{f"amplitude {k}": a for k, a in enumerate(self.amplitudes)},
                "quality": self.quality, "signed": self.signed, "seed": self.seed,
                "texturing": self.texturing, "occlusion": self.occlusion, "yaw": self.yaw,
                "pitch": self.pitch}

    def _values(self, values: dict | None) -> dict:
        """``values`` (a redraw's, as the picture carried them), or the controls' own."""
        if values is None:
            return {name: c.value for name, c in self.named_controls().items()}
        return values

    def _apply_preset(self, step):
        """Tick the terms of one report picture, all at weight 1 (one redraw)."""
        self._quiet = True
        try:
            for name in terms.COMPOSITE:
                self.checkboxes[name].value = name in terms.REPORT_STEPS[step]
                self.sliders[name].value = 1.0
        finally:
            self._quiet = False
        self.update()

    # -- what the widgets say
    def weights(self, values: dict | None = None) -> dict:
        """``{term: weight}`` of the ticked terms (of the controls, or of ``values``, as
        :meth:`named_controls` names them)."""
        v = self._values(values)
        return {n: v[f"{n} weight"] for n in terms.COMPOSITE if v[f"{n} on"]}

    def noise(self, values: dict | None = None) -> terms.Term:
        """The noise term the noise controls describe (octaves read from uniforms)."""
        v = self._values(values)
        return terms.noise_term(self._octaves(v), v["quality"], v["signed"], v["seed"],
                                uniform=True)

    @staticmethod
    def _octaves(v: dict):
        return [(v[f"frequency {k}"], v[f"amplitude {k}"]) for k in range(v["octaves"])]

    def body(self, values: dict | None = None) -> str:
        """The GLSL body given to ``build_density`` (weights and octaves read from uniforms)."""
        v = self._values(values)
        return terms.compose(self.weights(v), noise=self.noise(v), uniform=True)[0]

    @property
    def method(self) -> str:
        """The extraction path for the grid, :func:`tplib.marching_cubes.auto_method`
        (the same triangles either way; the compute path is faster above 16³ cells)."""
        return auto_method(self.cells)

    def vertices(self, cells: int | None = None, values: dict | None = None) -> np.ndarray:
        """The surface of the current setting (:func:`shading.surface`; cached, do not modify),
        on ``cells`` cells per axis (default: the builder's)."""
        v = self._values(values)
        weights = self.weights(v)
        if not weights:
            return _NO_SURFACE
        cells = self.cells if cells is None else cells
        options = SurfaceOptions(occlusion_rays=v["occlusion"], method=auto_method(cells),
                                 seed=v["seed"],
                                 uniforms={**terms.weight_uniforms(weights),
                                           **octave_uniforms(self._octaves(v))})
        return shading.surface(self.body(v), bounds=terms.SHAPE_BOUNDS, cells=cells,
                               options=options)

    def picture(self) -> np.ndarray:
        """The picture of the current setting (:func:`tplib.marching_cubes.render`, the z axis
        up)."""
        return self._draw(self.vertices())

    def _draw(self, vertices, values: dict | None = None) -> np.ndarray:
        return render(vertices, **self._view(values))

    def _view(self, values: dict | None = None) -> dict:
        """The keywords of :func:`tplib.marching_cubes.render` for the controls' values."""
        v = self._values(values)
        return dict(size=self.size, camera=OrbitCamera(v["yaw"], v["pitch"], up="z"),
                    style=Style(texturing=v["texturing"]))

    def mesh(self):
        """The current surface as a pyvista mesh (vertices shared: ready for STL)."""
        return to_mesh(None, None, self.vertices(), welded=False).clean()

    def on_surface(self, callback) -> None:
        """Call ``callback(builder)`` after each redraw whose surface changed.

        A change of shading or camera redraws the picture but leaves the surface as it was: the
        callback is not called (a preset, which moves several controls, calls it once).
        """
        if not callable(callback):
            raise ValueError(f"callback must be callable, got {callback!r}")
        self._listeners.append(callback)

    def update(self, values: dict | None = None) -> bool | None:
        """Redraw (the picture stays as it was, with the error under it, on a failure).

        From code the picture is drawn now (returns whether it was replaced); a control moved
        in the browser is drawn live (:meth:`tplib.display.image_view.ImageView.request`, returns None):
        while it moves on a grid coarser than ``cells`` when a picture at ``cells`` would take
        longer than :data:`FRAME_BUDGET_S` (a surface alone, drawn by the browser's preview:
        :data:`SURFACE_BUDGET_S`), then at ``cells``.  ``values`` (``{name: value}``
        of :meth:`named_controls`) are those the picture carried (:meth:`ImageView.link`);
        None: the controls' own.
        """
        if getattr(self, "_quiet", False):
            return False
        values = self._values(values)  # now: the values of this request, not of its drawing
        drawn = []  # the surface of the picture: made once per redraw

        def draw(cells=self.cells):
            drawn.append(self.vertices(cells, values))
            return self._draw(drawn[-1], values)

        def coarser(make, budget):  # make(cells) on the draft grid, kept within budget
            start = time.perf_counter()
            made = make(self._draft_cells)
            took = time.perf_counter() - start
            if took > budget and self._draft_cells > 16:
                self._draft_cells //= 2
            elif took < budget / 4 and self._draft_cells < self.cells:
                self._draft_cells = min(self.cells, self._draft_cells * 2)
            return made

        def scene():  # the surface alone, for the browser to draw (None: no triangle)
            drawn.append(coarser(lambda cells: self.vertices(cells, values), SURFACE_BUDGET_S))
            return render_arguments(drawn[-1], **self._view(values)) if len(drawn[-1]) else None

        def done():
            v = drawn[-1]
            self.info.value = _("{n} triangles; terms: {terms}").format(
                n=len(v) // 3, terms=", ".join(self.weights(values)) or _("none"))
            if v is not self._shown:  # surface() gives the same array back for the same inputs
                self._shown = v
                for callback in self._listeners:
                    callback(self)

        return self.view.request(draw, draft=lambda: coarser(draw, FRAME_BUDGET_S), done=done,
                                 values=values, scene=scene)


_NO_SURFACE = np.zeros(0, VERTEX)
_NO_SURFACE.setflags(write=False)
