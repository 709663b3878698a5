"""The GL layer's words a student reads: where their code is, and what is wrong in it.

The GL layer imports nothing of tplib outside ``gl/``, so it does not choose a language: the
layer above installs its lookup with :func:`use` (:mod:`tplib.i18n` installs its ``_`` when it
is imported), and until then the English is shown.  Messages are marked with :func:`_` and
:func:`N_` as everywhere in tplib, so that extraction puts them in the one catalogue
(``tplib/locale``), whole sentences with named fields.
"""
from __future__ import annotations

from typing import Callable

_lookup: Callable[[str], str] = str


def use(lookup: Callable[[str], str]) -> None:
    """Look the GL layer's messages up with ``lookup`` (a message -> its translation)."""
    global _lookup
    _lookup = lookup


def _(message: str) -> str:
    """``message`` in the language the layer above chose (itself by default)."""
    return _lookup(message)


def N_(message: str) -> str:
    """``message`` itself, marked for the catalogue; look it up with :func:`_` where shown."""
    return message
