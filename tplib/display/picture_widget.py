"""The picture widget of :mod:`tplib.display.image_view`: the Python side of ``picture.js`` (the
``<img>`` replaced in place) and ``preview.js`` (the WebGL2 preview drawn over it,
:mod:`tplib.display.preview`), their messages in :mod:`tplib.display.messages`.

anywidget is given files: ``_esm`` is ``static/widget.js``, the two ES modules and the message
table written as one by ``tools/bundle_widget.py`` (anywidget loads ``_esm`` from a ``blob:``
URL, where a module cannot import a sibling file; the tool says more), ``_css`` is
``static/picture.css``."""
from __future__ import annotations

import functools
from pathlib import Path

STATIC = Path(__file__).parent / "static"


@functools.cache
def _picture_class():
    import anywidget
    import traitlets

    class Picture(anywidget.AnyWidget):
        """An ``<img>`` whose bytes are replaced in place (``format``: "png" or "jpeg"), which
        acknowledges each frame shown and, with ``orbit``, reports drags and wheel turns."""

        _esm = STATIC / "widget.js"  # picture.js, preview.js, messages.json: one module
        _css = STATIC / "picture.css"
        value = traitlets.Bytes(b"").tag(sync=True)
        format = traitlets.Unicode("png").tag(sync=True)
        frame = traitlets.Int(0).tag(sync=True)
        orbit = traitlets.Bool(False).tag(sync=True)
        controls = traitlets.Dict({}).tag(sync=True)  # {name: a linked control's model id}
        scene = traitlets.Dict({}).tag(sync=True)  # what the browser may draw (tplib.display.preview)
        scene_values = traitlets.Dict({}).tag(sync=True)  # the scene's values `value` shows

    return Picture


def Picture(**kwargs):
    """A new picture widget: an anywidget view of ``picture.js`` with the traits ``value``
    (the bytes shown), ``format``, ``frame`` (a counter), ``orbit``, ``controls`` (the
    linked controls, :meth:`tplib.display.image_view.ImageView.link`), ``scene`` and ``scene_values``
    (the live preview, :mod:`tplib.display.preview`).  Its class is made on
    first use, so that ``to_png`` (the figures command) loads neither ipywidgets nor
    anywidget (0.4 s)."""
    return _picture_class()(**kwargs)
