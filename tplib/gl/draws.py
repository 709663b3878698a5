"""What the lab's passes drew, for whoever listens: a pass that the browser can also draw (the
quad of Part 1, the surface of pass 4) reports its picture and its validated parameters here,
and a view that records (:func:`recording`, the live preview of :mod:`tplib.display`) learns
what to send the browser.  The passes import no display: the display listens.
"""
from __future__ import annotations

import contextlib
import threading

_local = threading.local()


@contextlib.contextmanager
def recording():
    """Collect what the lab's passes draw in this thread: yields a list of
    ``(kind, picture, params)`` filled by :func:`record`."""
    previous = getattr(_local, "calls", None)
    _local.calls = calls = []
    try:
        yield calls
    finally:
        _local.calls = previous


def record(kind: str, picture, **params) -> None:
    """Called by a pass that the browser can also draw (``"quad"`` or ``"surface"``) with the
    picture it returns and its validated parameters, while a view records; nothing otherwise."""
    calls = getattr(_local, "calls", None)
    if calls is not None:
        calls.append((kind, picture, params))
