"""Notebook display helpers: a picture updated in place, sliders bound to a render function.

Sliders update *one* picture in place.  When a render fails (a student's GLSL does not
compile, a parameter is out of range) the last good picture stays and the error is shown under
it.  A change from the browser (a slider dragged) is drawn by the view's own worker thread,
latest value wins (stale values are dropped, never queued): JPEG frames while the values keep
coming, then, :data:`SETTLE_S` after the last, the lossless PNG of the last value, byte for
byte ``to_png(render())``.  A change made by code (a cell, nbval) is drawn at once, as a PNG.
Rendering happens on tplib's GL thread (:func:`tplib.gl.call`), whichever thread asks.

The picture is a :class:`Picture` (``picture.js``): it acknowledges each frame shown (no
frame waits in the browser behind a newer one), reports drags and wheel turns for
:mod:`tplib.display.orbit`, and carries the values of its linked controls as they move
(:meth:`ImageView.link`), where an ipywidgets slider waits for the kernel's answer.  Where the
browser draws the picture itself (:mod:`tplib.display.preview`: the lab's quad and pass 4 drawn by
WebGL2 with the lab's shaders), a control it follows gets no frames from the kernel while it
moves: the exact PNG comes when the browser says the hand rests.
"""
from __future__ import annotations

import html
import secrets
import threading
import time
from collections import deque
from typing import Callable

import numpy as np

from tplib.display import messages
from tplib.display import preview
from tplib.display import preview_scene
from tplib.i18n import _
from tplib.display.encode import JPEG_QUALITY, _checked, to_jpeg, to_png  # noqa: F401  (widgets.to_png)
from tplib.display.panels import side_by_side  # noqa: F401  (widgets.side_by_side, as notebooks call it)
from tplib.display.picture_widget import Picture


SETTLE_S = 0.08  #: seconds without a new value before the lossless picture follows
REST_TIMEOUT_S = 1.0  #: the longest a previewed value waits for the browser's "rest"
ACK_TIMEOUT_S = 0.25  #: the longest a frame waits for the browser to show the previous one
IN_FLIGHT = 2  #: frames sent and not yet shown, at most (one travels while one is decoded)


def _from_widget_message() -> bool:
    """Whether the code running now handles a widget message from the browser (a comm message,
    on whichever thread the kernel runs it), rather than a cell's code."""
    try:
        from IPython import get_ipython

        kernel = getattr(get_ipython(), "kernel", None)
        parent = kernel.get_parent() if kernel is not None else None
    except Exception:  # no kernel, or one without parents: code, not the browser
        return False
    return bool(parent) and parent.get("header", {}).get("msg_type") == "comm_msg"


class _Job:
    """One value to draw: the arguments of :meth:`ImageView.request` (``draft`` None: the
    ``render`` itself)."""

    def __init__(self, render, draft, done, values=None, scene=None):
        self.render, self.draft, self.done, self.values = render, draft, done, values
        self.scene = scene
        self.image = None  # the full-quality picture, when the draft already made it


class ImageView:
    """A picture in a notebook that is replaced in place.

    Parameters
    ----------
    image : ndarray, optional
        The first picture.
    width : int, optional
        Display width in CSS pixels (defaults to the image's own width).

    Attributes
    ----------
    widget : ipywidgets.VBox
        What the notebook displays: the picture and an error line under it.
    image : ndarray or None
        The full-quality picture shown now (the last good one).
    image_widget : Picture
        The picture's widget (its ``value`` holds the bytes shown).
    timings : collections.deque
        The last frames sent by the live loop: ``(kind, render_s, encode_s, wait_s, send_s,
        bytes, started)``, kind "draft", "surface" or "final", ``wait_s`` the time spent waiting
        for the browser to show the frame before, ``started`` its ``time.perf_counter()``.
    channel : tplib.display.messages.Channel
        The picture's messages: the browser's are checked against the table, then handed to
        the view's handlers (``shown``, ``pong``, ``values``, ``rest``), its preview's
        (``need``, ``preview``) and, for an orbit, ``orbit``.
    preview : tplib.display.preview_scene.Link
        The browser's preview of the picture: while it draws the scene of the last exact
        picture, a change of the controls it follows gets no draft from the kernel, only the
        exact picture once the controls rest (:meth:`request` with ``values``).
    """

    def __init__(self, image: np.ndarray | None = None, width: int | None = None):
        import ipywidgets as w

        self.image_widget = Picture()
        # Without a width of its own the picture is stretched to the cell's width (a 320-pixel
        # picture blown up to 900): show it at its width unless told otherwise.
        self._width = int(width) if width else None
        if self._width:
            self.image_widget.layout.width = f"{self._width}px"
        self.error = w.HTML("")
        self.widget = w.VBox([self.image_widget, self.error])
        self.image = None
        self.timings = deque(maxlen=512)
        self._cond = threading.Condition()
        self._send_lock = threading.Lock()
        self._job = self._unsettled = None
        self._last_request = 0.0
        self._sent = self._shown = 0
        self._followups = {}
        self._thread = None
        self._linked = self._controls = {}
        self._closed = False
        self._resting = True  # False while the browser's preview draws and the hand moves
        self.on_rest = None  # rest_values -> None: the values the browser drew last
        self.owned = []  # more widgets closed with the view (close())
        self._redraw = None
        self._carried = set()  # linked values the picture sent since the controls' last message
        self._last_key = None  # the values of the last linked redraw
        self.channel = messages.Channel(self.image_widget)
        self.preview = preview_scene.Link(self.image_widget, self.channel)
        self._requested = None  # the values of the last request
        self.at_rest = frozenset()  # controls whose moves are drawn at rest only (interact)
        for kind, handler in (("rest", self._on_rest), ("shown", self._on_shown),
                              ("values", self._on_linked_values), ("pong", self._on_pong)):
            self.channel.on(kind, handler)
        if image is not None:
            self.show(image)

    # -- drawing now (from code)
    def show(self, image: np.ndarray, scene_values: dict | None = None) -> None:
        """Replace the picture (lossless) and clear any error message."""
        image = _checked(image)
        self._send(to_png(image), "png", image, scene_values)
        self.error.value = ""

    def show_error(self, exc: BaseException) -> None:
        """Keep the last good picture and print the error under it."""
        self.error.value = (
            "<pre style='color:#b00020;white-space:pre-wrap'>"
            f"{html.escape(type(exc).__name__)}: {html.escape(str(exc))}\n"
            + html.escape(_("(the picture above is the last one that worked)")) + "</pre>")

    def update(self, render: Callable[[], np.ndarray], values: dict | None = None) -> bool:
        """Show ``render()`` now; on an exception keep the old picture and show the error.

        Returns True when the picture was replaced.  A picture that cannot be shown (not a
        uint8 image) is an error too: from a slider callback it would otherwise go to the
        kernel's log, where nobody sees it.  ``values``: the controls' values drawn (the
        preview's scene follows those it can).
        """
        if values is not None:
            self._requested = values
        try:
            self.show(*self._exact(render, values))
        except Exception as exc:  # shown to the student, not swallowed
            self.show_error(exc)
            return False
        return True

    def _exact(self, render, values):
        """``render()`` and the scene values of the preview (None when it has none)."""
        with preview.recording() as calls:
            picture = render()
        return _checked(picture), self.preview.drawn(calls, values, picture)

    # -- drawing live (from the browser)
    def request(self, render: Callable[[], np.ndarray], *, draft: Callable | None = None,
                done: Callable[[], None] | None = None, values: dict | None = None,
                scene: Callable[[], dict | None] | None = None) -> bool | None:
        """Draw ``render()``, live when the request comes from the browser.

        From a widget message (a control moved in the browser) the view's worker draws it,
        latest request wins: a request replaces the one waiting, and the picture goes out as
        a JPEG of ``draft()`` (default ``render()``), then, :data:`SETTLE_S` after the last
        request, as the PNG of ``render()`` (the draft's own picture when there is no
        ``draft``).  From code (a cell, nbval, a test) it is :meth:`update`, at once.

        Parameters
        ----------
        render : callable
            ``render() -> uint8 image``, the full-quality picture.
        draft : callable, optional
            ``draft() -> uint8 image``, a cheaper picture of the same value (smaller, coarser
            grid) shown while the control moves.
        done : callable, optional
            Called with no argument once the full-quality picture of this request is shown,
            in a widget message's handler (where an ``Output`` widget captures what it
            displays), or at once from code; not called when the render failed or a newer
            request replaced this one.
        values : dict, optional
            The controls' values drawn: when the browser's preview follows all those that
            changed, no draft, only the exact picture once the browser says they rest.
        scene : callable, optional
            ``scene() -> dict or None``, instead of a draft while the browser draws the view's
            surface: the new surface's pass parameters (``render_arguments`` of pass 4), drawn
            by the browser (:meth:`tplib.display.preview_scene.Link.swap`), exact once they rest.

        Returns
        -------
        bool or None
            From code, whether the picture was replaced (as :meth:`update`); None when the
            worker will draw it.
        """
        before, self._requested = self._requested, values
        if not _from_widget_message():
            shown = self.update(render, values)
            if shown and done is not None:
                done()
            return shown
        job = _Job(render, draft, done, values, scene)
        with self._cond:
            # the browser draws it meanwhile, and says when the hand rests ("rest")
            follows = values is not None and self.preview.previews(before, values)
            reshapes = scene is not None and values is not None and self.preview.previews(
                before, values, self.preview.surface_controls)  # the browser draws the surface
            self._resting = not (follows or reshapes)  # not: the exact one at the browser's rest
            if follows or self._drawn_at_rest(before, values):
                self._job, self._unsettled = None, job
            else:
                self._job = job
            self._last_request = time.monotonic()
            if self._thread is None:
                self._thread = threading.Thread(target=self._loop, name="tplib-live", daemon=True)
                self._thread.start()
            self._cond.notify_all()

    def _drawn_at_rest(self, before, after) -> bool:
        """Whether every control that changed is one of :attr:`at_rest`."""
        changed = {n for n, v in (after or {}).items() if (before or {}).get(n, v) != v}
        return before is not None and bool(changed) and changed <= self.at_rest

    def _loop(self):
        while True:
            with self._cond:
                while True:
                    if self._closed:
                        return
                    if self._job is not None:
                        job, self._job, final = self._job, None, False
                        break
                    if self._unsettled is not None:
                        wait = (SETTLE_S if self._resting else REST_TIMEOUT_S)
                        wait += self._last_request - time.monotonic()
                        if wait <= 0:
                            job, self._unsettled, final = self._unsettled, None, True
                            break
                        self._cond.wait(wait)
                    else:
                        self._cond.wait()
            try:
                self._final(job) if final else self._draft(job)
            except Exception as exc:  # shown to the student; this value gets no final picture
                self.show_error(exc)

    def _draft(self, job: _Job):
        if job.scene is not None and self.preview.ready and self._swap(job):
            return
        t0 = time.perf_counter()
        image = _checked((job.draft or job.render)())
        t1 = time.perf_counter()
        data = to_jpeg(image)
        t2 = time.perf_counter()
        job.image = image if job.draft is None else None
        self._wait_shown()
        t3 = time.perf_counter()
        self._send(data, "jpeg")
        self.timings.append(("draft", t1 - t0, t2 - t1, t3 - t2, time.perf_counter() - t3,
                             len(data), t0))
        with self._cond:
            if self._job is None:
                self._unsettled = job

    def _swap(self, job: _Job) -> bool:
        """The job's new surface sent for the browser to draw (False: it cannot)."""
        t0 = time.perf_counter()
        if (params := job.scene()) is None:
            return False
        t1 = time.perf_counter()
        self._wait_shown()
        t2 = time.perf_counter()
        with self._send_lock:
            if not self.preview.swap(params, self._sent + 1):
                return False
            self._sent += 1
        self.timings.append(("surface", t1 - t0, 0.0, t2 - t1, time.perf_counter() - t2,
                             params["vertices"].nbytes, t0))
        with self._cond:
            if self._job is None:
                self._unsettled = job
        return True

    def _final(self, job: _Job):
        t0 = time.perf_counter()
        if job.image is not None:
            image, scene_values = job.image, None
        else:
            image, scene_values = self._exact(job.render, job.values)
        t1 = time.perf_counter()
        data = to_png(image)
        t2 = time.perf_counter()
        with self._cond:
            if self._job is not None:  # a newer value came while this was drawn: drop it
                return
        self._wait_shown()
        t3 = time.perf_counter()
        self._send(data, "png", image, scene_values)
        self.error.value = ""
        self.timings.append(("final", t1 - t0, t2 - t1, t3 - t2, time.perf_counter() - t3,
                             len(data), t0))
        if job.done is not None:
            self._follow_up(job.done)

    def _send(self, data: bytes, kind: str, image: np.ndarray | None = None,
              scene_values: dict | None = None):
        with self._send_lock:
            self._sent += 1
            with self.image_widget.hold_sync():
                if scene_values is not None:
                    self.image_widget.scene_values = scene_values
                self.image_widget.format = kind
                self.image_widget.frame = self._sent
                self.image_widget.value = data
            if image is not None:
                self.image = np.asarray(image)
                if self._width is None:
                    self.image_widget.layout.width = f"{self.image.shape[1]}px"

    def _wait_shown(self):
        """Wait (a little) until fewer than :data:`IN_FLIGHT` frames are on their way."""
        deadline = time.monotonic() + ACK_TIMEOUT_S
        with self._cond:
            while self._sent - self._shown >= IN_FLIGHT and time.monotonic() < deadline:
                self._cond.wait(deadline - time.monotonic())

    def _follow_up(self, callback):
        """Run ``callback`` in the handler of a widget message: ask the browser for a pong."""
        key = secrets.token_hex(4)
        self._followups[key] = callback
        self.channel.send("ping", id=key)

    # -- the browser's messages (tplib.display.messages: checked before they come here)
    def _on_rest(self, values):
        """The hand rests: the exact picture of the values drawn, now."""
        values = self._known(values, "rest")
        if values and self.on_rest is not None:
            self.on_rest(values)
        elif values and self._linked:
            self._on_values(values)
        with self._cond:
            self._resting = True
            self._last_request = time.monotonic() - SETTLE_S
            self._cond.notify_all()

    def _on_shown(self, frame):
        with self._cond:
            self._shown = max(self._shown, int(frame))
            self._cond.notify_all()

    def _on_linked_values(self, values):
        if self._linked and (values := self._known(values, "values")):
            self._on_values(values)

    def _known(self, values: dict, kind: str) -> dict:
        """``values`` of the view's controls, each within its control's range: a value of a
        control the view does not have, or out of its range, is ignored (and logged)."""
        controls, kept = {**self.preview.controls, **self._controls}, {}
        for name, value in values.items():
            control = controls.get(name)
            low, high = getattr(control, "min", None), getattr(control, "max", None)
            if hasattr(control, "base"):  # a log slider: its min and max are exponents
                low, high = control.base ** low, control.base ** high
            ranged = isinstance(low, (int, float)) and isinstance(high, (int, float))
            if control is None or ranged and not (
                    low - 1e-9 * abs(low) <= value <= high + 1e-9 * abs(high)):
                self.channel.ignore(kind, f"{name}={value!r} is no value of this view's controls")
                continue
            kept[name] = value
        return kept

    def _on_pong(self, id):
        callback = self._followups.pop(id, None)
        if callback is not None:
            try:
                callback()
            except Exception as exc:  # shown to the student
                self.show_error(exc)

    # -- controls linked to the picture
    def link(self, controls: dict, redraw: Callable[[dict], None]) -> None:
        """Let the picture carry the values of ``controls`` while they move in the browser.

        An ipywidgets control sends its next value only once the kernel answered the last;
        ``picture.js`` sends the linked controls' values as they change, without waiting, to
        ``redraw(values)`` (which calls :meth:`request`).  The controls keep their own sync
        both ways.  A control's own message is not drawn when the picture sent its values
        since that control's last message (it trails: drawing it would step back); the
        picture's is not drawn when it asks for the values drawn last (a key press).

        Parameters
        ----------
        controls : dict
            ``{name: ipywidgets control}``; those whose ``value`` is a number or a bool are
            linked (a dropdown's value is not what its browser model holds).
        redraw : callable
            ``redraw({name: value of every control})``.
        """
        self._redraw = redraw
        self._controls = dict(controls)
        self._linked = {name: c for name, c in controls.items()
                        if isinstance(c.value, (int, float)) and hasattr(c, "model_id")}
        self.image_widget.controls = {name: c.model_id for name, c in self._linked.items()}

        def on_change(_change):
            now, from_browser = self._values(), _from_widget_message()
            if from_browser and self._linked:
                with self._cond:
                    behind, self._carried = self._key(now) in self._carried, set()
                if behind:
                    return  # the picture sent these values already
            self._draw_linked(now, from_browser=from_browser)

        for control in controls.values():
            control.observe(on_change, names="value")

    def _values(self) -> dict:
        return {name: control.value for name, control in self._controls.items()}

    def _key(self, values: dict):
        return tuple(values[name] for name in self._linked)

    def _on_values(self, sent: dict):
        now = self._values()
        for name, value in sent.items():
            control = self._linked.get(name)
            if control is not None:  # the type the control's own trait gives it
                now[name] = type(control.value)(value)
        with self._cond:
            self._carried.add(self._key(now))
        self._draw_linked(now, from_browser=True)

    def _draw_linked(self, values: dict, from_browser: bool):
        """``redraw(values)``, unless the browser asks again for the values asked last."""
        key = self._key(values) + tuple(v for n, v in values.items() if n not in self._linked)
        if from_browser and key == self._last_key:
            return
        self._last_key = key
        self._redraw(values)

    def close(self) -> None:
        """Close the picture's widgets and those it was given to own (an :func:`interact`'s
        controls and boxes), with their layouts and styles, and stop the live worker: the
        browser forgets them and the kernel holds no widget of this view any more."""
        with self._cond:
            self._closed, self._job, self._unsettled = True, None, None
            self._cond.notify_all()
        close_widgets(self.widget, self.image_widget, self.error, *self.owned)
        self.owned = []

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)


def close_widgets(*widgets) -> None:
    """Close ``widgets`` and their ``layout`` and ``style`` (ipywidgets closes neither with the
    widget, nor a box's children with the box)."""
    for widget in widgets:
        for part in (getattr(widget, "layout", None), getattr(widget, "style", None), widget):
            if part is not None and getattr(part, "comm", None) is not None:
                part.close()


def interact(render: Callable[..., np.ndarray], controls: dict, *, width: int | None = None,
             draft: Callable[..., np.ndarray] | None = None, at_rest=()):
    """Bind widgets to a render function; the picture updates in place when one changes.

    A slider moved in the browser redraws while it is dragged (unless it was made with
    ``continuous_update=False``), latest value wins: JPEG frames while it moves, the PNG of the
    last value once it rests (:meth:`ImageView.request`).  The picture carries the sliders'
    values to the kernel as they move (:meth:`ImageView.link`).

    Parameters
    ----------
    render : callable
        Called as ``render(**{name: control.value})``, returns a uint8 image.
    controls : dict
        ``{parameter name: ipywidgets control}``.
    width : int, optional
        Display width of the picture in CSS pixels.
    draft : callable, optional
        Called as ``render`` is: a cheaper picture shown while a control moves.
    at_rest : iterable of str
        Controls whose moves redraw this picture only once they rest (:data:`SETTLE_S`), no
        draft: a panel that follows the sliders of another picture leaves the kernel's time to
        that one while the hand moves.

    Returns
    -------
    (ipywidgets.VBox, ImageView)
        The box to display (controls above the picture) and the view; ``view.close()``
        closes the box, the controls and the picture.
    """
    import ipywidgets as w

    view = ImageView(width=width)
    view.preview.controls = controls
    view.at_rest = frozenset(at_rest) & set(controls)
    first = {name: c.value for name, c in controls.items()}
    view.update(lambda: render(**first), values=first)
    # now: the values of this request, not of whenever it is drawn
    view.link(controls, lambda now: view.request(
        lambda: render(**now), draft=None if draft is None else lambda: draft(**now),
        values=now))
    for control in controls.values():
        if hasattr(control.style, "description_width"):  # "camera pitch", not "camera pi…"
            control.style.description_width = "initial"
    row = w.HBox(list(controls.values()), layout=w.Layout(flex_flow="row wrap"))
    box = w.VBox([row, view.widget])
    view.owned = [box, row, *controls.values()]  # view.close() closes them too
    return box, view
