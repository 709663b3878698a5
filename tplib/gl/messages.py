"""The GL layer's door to tplib's one message catalogue.

The GL layer imports nothing of tplib outside ``tplib.gl``, yet the messages it writes for a
student (a refused snippet, a shader cache moved, a driver still busy) must go through the
catalogue (:func:`tplib.i18n._`).  So tplib registers its lookup here when it is imported
(:func:`set_catalogue`), as it registers the exercise blocks' source; the GL layer marks each
such message with :func:`_` where it is written, with named fields filled after the lookup::

    _("{label}, line {line}: ...").format(label=label, line=line)

Without a registered catalogue (the GL layer used on its own) the English text is used.
"""
from __future__ import annotations

_lookup = None  # callable(message) -> message in the chosen language


def set_catalogue(lookup) -> None:
    """Look every GL message up with ``lookup(message) -> str`` (``None``: English as written).

    Raises
    ------
    TypeError
        ``lookup`` is neither callable nor None.
    """
    global _lookup
    if lookup is not None and not callable(lookup):
        raise TypeError(f"a catalogue lookup must be callable(message) -> str, got {lookup!r}")
    _lookup = lookup


def _(message: str) -> str:
    """``message`` in the chosen language (itself without a catalogue)."""
    return message if _lookup is None else _lookup(message)


def N_(message: str) -> str:
    """``message`` itself: marks a message defined before it is shown (a table), looked up
    with :func:`_` where it is shown."""
    return message
