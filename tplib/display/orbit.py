"""Drag to orbit: the lab's own render (``render.frag``: triplanar, occlusion, the report's
colour) turned by dragging the mouse on the picture and zoomed by the wheel.

The camera is three sliders, ``yaw``, ``pitch`` and ``zoom``: a drag moves the sliders and the
sliders move the camera, so each follows the other.  The picture is drawn live
(:meth:`tplib.display.image_view.ImageView.request`): while the camera moves, JPEG frames, smaller ones
when a frame at full size would take longer than :data:`FRAME_BUDGET_S`; at rest, the lossless
picture at full size.

>>> view = orbit_render(mesh, style=Style(texturing="triplanar"))   # doctest: +SKIP
>>> view                                                # drag it, turn the wheel
"""
from __future__ import annotations

import math
import threading
import time
from collections import deque
from typing import Callable

import numpy as np

from tplib.validate import finite

DEGREES_PER_PIXEL = 0.5  #: how far a drag of one CSS pixel turns the camera
WHEEL_PER_DOUBLING = 500.0  #: wheel pixels (deltaY) that halve the distance
FRAME_BUDGET_S = 1 / 15  #: the longest a frame may take while the camera moves
PITCH_LIMIT = 85.0  #: degrees above or below the horizon the camera may go
ZOOM_RANGE = (0.25, 4.0)
CAMERA = ("yaw", "pitch", "zoom")
ECHO_S = 1.0  #: how long after a drag a slider value it set is taken as the browser's echo


class OrbitView:
    """A picture turned by the mouse, with its camera sliders.

    Parameters
    ----------
    draw : callable
        ``draw(yaw=, pitch=, zoom=, size=(width, height), **others) -> uint8 image``: the
        camera in degrees, ``zoom`` the inverse of the distance (1: the default framing),
        ``others`` the values of ``controls``.
    yaw, pitch, zoom : float
        The first camera.
    size : (int, int)
        Picture size at rest (width, height).
    controls : dict, optional
        More ``{keyword: ipywidgets control}`` passed to ``draw`` (texturing, wireframe...).

    Attributes
    ----------
    camera : dict
        ``{"yaw", "pitch", "zoom"}``: the camera drawn (a drag moves it by fractions of the
        sliders' steps; the sliders show it rounded).
    yaw, pitch, zoom : ipywidgets.FloatSlider, FloatSlider, FloatLogSlider
    view : tplib.display.image_view.ImageView
    widget : ipywidgets.VBox
        What the notebook displays: the sliders above the picture.
    """

    def __init__(self, draw: Callable[..., np.ndarray], *, yaw: float = 30.0,
                 pitch: float = 25.0, zoom: float = 1.0, size=(384, 384),
                 controls: dict | None = None):
        import ipywidgets as w

        from tplib.display.image_view import ImageView

        if not callable(draw):
            raise ValueError(f"draw must be callable, got {draw!r}")
        self.draw, self.size = draw, (int(size[0]), int(size[1]))
        self.yaw = w.FloatSlider(value=_wrap(finite("yaw", yaw)), min=-180, max=180, step=1,
                                 description="yaw")
        self.pitch = w.FloatSlider(value=float(np.clip(finite("pitch", pitch), -PITCH_LIMIT,
                                                       PITCH_LIMIT)),
                                   min=-PITCH_LIMIT, max=PITCH_LIMIT, step=1, description="pitch")
        self.zoom = w.FloatLogSlider(value=float(np.clip(finite("zoom", zoom), *ZOOM_RANGE)),
                                     base=2, min=np.log2(ZOOM_RANGE[0]), max=np.log2(ZOOM_RANGE[1]),
                                     step=0.05, description="zoom")
        self.controls = {"yaw": self.yaw, "pitch": self.pitch, "zoom": self.zoom,
                         **(controls or {})}
        # The camera itself, in floats; its sliders show it rounded to their steps.  While a
        # drag moves them, the browser sends some of the values it was sent back (snapped to
        # the step, or older than the latest): those echoes are not the student's moves.
        self.camera = {name: self.controls[name].value for name in CAMERA}
        self._echoes = {name: deque(maxlen=64) for name in CAMERA}
        self._last_drag = -float("inf")
        self._scale = 1.0  # of the frames drawn while the camera moves
        self._quiet = False
        self._drag_lock = threading.Lock()
        self.view = ImageView(width=self.size[0])
        self.view.image_widget.orbit = True
        # the browser's preview turns the camera as _move does, while the kernel waits
        self.view.preview.controls = self.controls
        self.view.preview.extra = {"orbit": {
            "degrees_per_pixel": DEGREES_PER_PIXEL, "wheel_per_doubling": WHEEL_PER_DOUBLING,
            "pitch_limit": PITCH_LIMIT, "zoom_range": list(ZOOM_RANGE)}}
        self.view.channel.on("orbit", self._on_orbit)
        for name, control in self.controls.items():
            control.observe(lambda change, name=name: self._on_control(name, change["new"]),
                            names="value")
        first = self.values()
        self.view.update(lambda: self.picture(values=first), values=first)
        self.view.on_rest = self._on_rest
        row = w.HBox(list(self.controls.values()), layout=w.Layout(flex_flow="row wrap"))
        self.widget = w.VBox([row, self.view.widget])
        self.view.owned = [self.widget, row, *self.controls.values()]

    def values(self) -> dict:
        """``{keyword: value}`` of the camera and of every other control."""
        return {**{name: control.value for name, control in self.controls.items()},
                **self.camera}

    def _on_control(self, name, value):
        if self._quiet:
            return
        if name in CAMERA:
            if time.monotonic() - self._last_drag < ECHO_S and self._is_echo(name, value):
                return
            self.camera[name] = value
        self.update()

    def _on_rest(self, values: dict) -> None:
        """The browser's preview rests on ``values`` of the sliders (the last ones the hand
        set, which the sliders' own messages may not have brought yet)."""
        for name, value in values.items():
            control = self.controls.get(name)
            if control is not None and control.value != value:
                control.value = type(control.value)(value)

    def _is_echo(self, name, value) -> bool:
        """Whether ``value`` is the browser sending back one of the values a drag set.

        Echoes come back in the order the drag set them, so once one is seen the values set
        before it are forgotten: a key press right after a drag (the last value ± a step, often
        a value the drag passed through earlier) is the student's move, not an echo.
        """
        sent = self._echoes[name]
        for i in range(len(sent) - 1, -1, -1):
            if math.isclose(value, sent[i], rel_tol=1e-9, abs_tol=1e-9):
                for _ in range(i):
                    sent.popleft()
                return True
        return False

    def picture(self, size=None, values: dict | None = None) -> np.ndarray:
        """The full-quality picture of the current values (or of ``values``)."""
        return self.draw(size=size or self.size, **(values or self.values()))

    def update(self) -> bool | None:
        """Redraw the picture (live when a control moved in the browser)."""
        if self._quiet:
            return None
        now = self.values()

        def draft():
            start = time.perf_counter()
            scale = self._scale
            size = tuple(max(8, int(round(n * scale))) for n in self.size)
            image = self.picture(size, now)
            took = time.perf_counter() - start
            if took > FRAME_BUDGET_S and scale > 0.25:
                self._scale = scale / 2
            elif took < FRAME_BUDGET_S / 4 and scale < 1.0:
                self._scale = scale * 2
            return image

        return self.view.request(lambda: self.picture(values=now), draft=draft, values=now)

    def drag(self, dx: float, dy: float, wheel: float = 0.0) -> None:
        """Move the camera as a mouse drag of ``dx``, ``dy`` CSS pixels over the picture and a
        wheel turn of ``wheel`` pixels would (the sliders follow; one redraw)."""
        dx, dy, wheel = finite("dx", dx), finite("dy", dy), finite("wheel", wheel)
        # The browser's messages may be handled on two threads at once (the kernel's main
        # thread and a subshell's): each drag must read the sliders the last one wrote.
        with self._drag_lock:
            self._move(dx, dy, wheel)
        self.update()

    def _move(self, dx, dy, wheel):
        camera = self.camera
        camera["yaw"] = _wrap(camera["yaw"] - dx * DEGREES_PER_PIXEL)
        camera["pitch"] = float(np.clip(camera["pitch"] + dy * DEGREES_PER_PIXEL,
                                        -PITCH_LIMIT, PITCH_LIMIT))
        camera["zoom"] = float(np.clip(camera["zoom"] * 2 ** (-wheel / WHEEL_PER_DOUBLING),
                                       *ZOOM_RANGE))
        self._last_drag = time.monotonic()
        self._quiet = True
        try:
            for name in CAMERA:
                shown = _on_step(self.controls[name], camera[name])
                self._echoes[name].append(shown)
                self.controls[name].value = shown
        finally:
            self._quiet = False

    def _on_orbit(self, dx, dy, wheel):
        """The browser's drag (finite, in range: :mod:`tplib.display.messages` checked it)."""
        self.drag(dx, dy, wheel)

    def close(self) -> None:
        """Close the picture, the sliders and the boxes (:meth:`ImageView.close`)."""
        self.view.close()

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)


def _on_step(slider, value: float) -> float:
    """``value`` rounded to the slider's step (of the exponent, for a log slider)."""
    if hasattr(slider, "base"):
        exponent = round(math.log(value, slider.base) / slider.step) * slider.step
        return float(slider.base ** exponent)
    return float(round(value / slider.step) * slider.step)


def _wrap(yaw: float) -> float:
    """``yaw`` in degrees brought into -180..180."""
    return float((yaw + 180.0) % 360.0 - 180.0)


def orbit_render(vertices, *, size=(384, 384), yaw: float = 30.0, pitch: float = 25.0,
                 zoom: float = 1.0, up: str = "y", style=None,
                 controls: dict | None = None) -> OrbitView:
    """An :class:`OrbitView` of :func:`tplib.marching_cubes.render` (the lab's pass 4).

    Parameters
    ----------
    vertices : ndarray of VERTEX or pyvista.PolyData
        What :func:`tplib.marching_cubes.render` draws.
    size, yaw, pitch, zoom, controls
        As :class:`OrbitView`; ``zoom`` 1 is ``render``'s own framing (the mesh fills the
        picture), 2 half its distance.  A control named after a field of
        :class:`tplib.marching_cubes.Style` (``texturing``, ``wireframe``...) sets it.
    up : {"y", "z"}
        The world axis drawn upward (:class:`tplib.camera.OrbitCamera`).
    style : tplib.marching_cubes.Style, optional
        How the surface is shaded, where no control says otherwise.

    Returns
    -------
    OrbitView
    """
    from dataclasses import replace

    from tplib.camera import OrbitCamera
    from tplib.marching_cubes.passes.render import (_as_vertices, bounding_box, render,
                                                    render_style)

    data, style = _as_vertices(vertices), render_style(style)
    base = None
    if len(data):
        lo, hi = bounding_box(data)
        _, eye = OrbitCamera(up=up).matrices(lo, hi, 1.0)
        base = float(np.linalg.norm(eye - (lo + hi) / 2))

    def draw(yaw, pitch, zoom, size, **others):
        distance = None if base is None else base / zoom
        return render(data, size=size, camera=OrbitCamera(yaw, pitch, distance, up=up),
                      style=replace(style, **others) if others else style)

    return OrbitView(draw, yaw=yaw, pitch=pitch, zoom=zoom, size=size, controls=controls)
