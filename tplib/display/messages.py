"""The messages between a picture widget and its browser side: one table, one place that
handles them.

The table is ``static/messages.json``: each message type, its direction (``to_kernel``:
sent by ``picture.js``; ``to_browser``: sent by the kernel) and its fields, with their kinds
and ranges.  The browser's side reads the same file (``tools/bundle_widget.py`` puts it in
the widget's module as ``MESSAGES``), so both sides name the same messages.  Why a JSON file
and not a Python table turned into JavaScript: it is data that two languages read, and
neither side has to run the other's code to get it.

A view's messages go through its :class:`Channel`: the view and its parts (the preview's
:class:`tplib.display.preview_scene.Link`, the orbit's drags) register a handler per message
type; a message from the browser is checked against the table first.  A malformed one (not
an object, an unknown type, a missing or unexpected field, a field of the wrong kind, NaN,
out of range) is ignored and logged through :mod:`logging`, once per message type and
channel: a handler gets only well-formed fields, and never raises on the browser's input.
"""
from __future__ import annotations

import json
import logging
import math
from collections import Counter
from pathlib import Path
from typing import Callable

TABLE_PATH = Path(__file__).parent / "static" / "messages.json"
TABLE = json.loads(TABLE_PATH.read_text())
TO_KERNEL: dict = TABLE["to_kernel"]  #: the browser's messages, by type
TO_BROWSER: dict = TABLE["to_browser"]  #: the kernel's messages, by type

log = logging.getLogger(__name__)


def _finite(value: int | float) -> bool:
    """Whether a number is finite and a float can hold it (``10 ** 400`` cannot)."""
    try:
        return math.isfinite(value)
    except OverflowError:
        return False


def _problem_of_field(name: str, spec: dict, value) -> str | None:
    """What is wrong with ``value`` as the field ``name`` of the table (None: nothing)."""
    kind = spec["kind"]
    if kind in ("integer", "number"):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return f"{name} must be a number, got {type(value).__name__}"
        if not _finite(value):
            return f"{name} must be finite, got {value!r}"
        if kind == "integer" and not (isinstance(value, int) or float(value).is_integer()):
            return f"{name} must be a whole number, got {value!r}"
        if not spec.get("min", -math.inf) <= value <= spec.get("max", math.inf):
            return f"{name} must be within {spec.get('min')}..{spec.get('max')}, got {value!r}"
        return None
    if kind == "boolean":
        return None if isinstance(value, bool) else (
            f"{name} must be true or false, got {type(value).__name__}")
    if kind == "string":
        if not isinstance(value, str):
            return f"{name} must be a string, got {type(value).__name__}"
        if len(value) > spec.get("max_length", math.inf):
            return f"{name} is longer than {spec['max_length']} characters"
        return None
    if kind == "strings":
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            return f"{name} must be a list of strings"
        if len(value) > spec.get("max_items", math.inf) or any(
                len(v) > spec.get("max_length", math.inf) for v in value):
            return f"{name} holds more or longer strings than allowed"
        return None
    if kind == "controls":
        if not isinstance(value, dict):
            return f"{name} must be an object of control values, got {type(value).__name__}"
        if len(value) > spec.get("max_items", math.inf):
            return f"{name} names more than {spec['max_items']} controls"
        for control, v in value.items():
            if not isinstance(control, str) or len(control) > spec.get("max_length", math.inf):
                return f"{name} names a control that is not a short string"
            if isinstance(v, bool):
                continue
            if not isinstance(v, (int, float)) or not _finite(v):
                return f"{name}[{control!r}] must be a finite number or a boolean, got {v!r}"
        return None
    raise ValueError(f"messages.json: field {name} has an unknown kind {kind!r}")


def problem(content, table: dict = TO_KERNEL) -> str | None:
    """What is wrong with ``content`` as a message of ``table`` (None: it is well-formed).

    Parameters
    ----------
    content : object
        The message as it came (the widget message's JSON content).
    table : dict
        :data:`TO_KERNEL` (the browser's messages) or :data:`TO_BROWSER`.
    """
    if not isinstance(content, dict):
        return f"a message must be an object, got {type(content).__name__}"
    kind = content.get("type")
    if not isinstance(kind, str) or kind not in table:
        return f"unknown message type {kind!r}"
    fields = table[kind]["fields"]
    extra = sorted(str(k) for k in content if k != "type" and k not in fields)
    if extra:
        return f"{kind}: unexpected fields {', '.join(extra)}"
    for name, spec in fields.items():
        if name not in content:
            if spec.get("optional"):
                continue
            return f"{kind}: missing field {name}"
        if (what := _problem_of_field(name, spec, content[name])) is not None:
            return f"{kind}: {what}"
    return None


class Channel:
    """One picture widget's messages: the browser's checked, then handed to the handlers
    registered for their type; the kernel's checked, then sent.

    Parameters
    ----------
    widget : ipywidgets.DOMWidget
        The picture widget (:func:`tplib.display.picture_widget.Picture`).

    Attributes
    ----------
    ignored : collections.Counter
        ``{message type (or "unknown"): count}`` of the browser's messages ignored as
        malformed.
    """

    def __init__(self, widget):
        self.widget = widget
        self.ignored: Counter = Counter()
        self._handlers: dict[str, list[Callable]] = {}
        widget.on_msg(lambda _widget, content, buffers: self.receive(content, buffers))

    def on(self, kind: str, handler: Callable[..., None]) -> None:
        """Call ``handler(**fields)`` for each well-formed message ``kind`` from the browser
        (an optional field left out is None)."""
        if kind not in TO_KERNEL:
            raise ValueError(f"{kind!r} is not a message the browser sends; "
                             f"messages.json names {', '.join(TO_KERNEL)}")
        self._handlers.setdefault(kind, []).append(handler)

    def receive(self, content, buffers=()) -> bool:
        """Handle one message from the browser; False when it was ignored as malformed."""
        if (what := problem(content)) is not None:
            kind = content.get("type") if isinstance(content, dict) else None
            self.ignore(kind if isinstance(kind, str) and kind in TO_KERNEL else "unknown", what)
            return False
        fields = {name: content.get(name) for name in TO_KERNEL[content["type"]]["fields"]}
        for handler in self._handlers.get(content["type"], ()):
            handler(**fields)
        return True

    def ignore(self, kind: str, what: str) -> None:
        """Count a message of type ``kind`` ignored for ``what`` (logged the first time for
        this type): for the table's checks, and a handler's own (a value out of its
        control's range)."""
        if not self.ignored[kind]:
            log.warning("tplib: ignored a malformed message from the browser (%s); further "
                        "%s messages that are malformed are ignored silently", what, kind)
        self.ignored[kind] += 1

    def send(self, kind: str, buffers: list | None = None, **fields) -> None:
        """Send the message ``kind`` of :data:`TO_BROWSER` with ``fields`` (and ``buffers``,
        as many as the table says); a message the table does not allow is a ValueError."""
        content = {"type": kind, **fields}
        if (what := problem(content, TO_BROWSER)) is not None:
            raise ValueError(f"not a message for the browser: {what}")
        if len(buffers or ()) != TO_BROWSER[kind].get("buffers", 0):
            raise ValueError(f"{kind} carries {TO_BROWSER[kind].get('buffers', 0)} buffers, "
                             f"got {len(buffers or ())}")
        self.widget.send(content, buffers=buffers)
