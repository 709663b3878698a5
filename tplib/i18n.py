"""The one message catalogue: every message a student reads goes through :func:`_`.

Messages are looked up in the gettext domain ``tplib`` under ``tplib/locale`` (catalogues
``tplib/locale/LANG/LC_MESSAGES/tplib.mo``).  Without a catalogue for the chosen language
the English text is used as it is.

Write messages as whole sentences with named fields, translated before they are filled::

    _("{n} of {total} entries are right.").format(n=n, total=total)

never ``_(f"...")`` (an f-string is filled before the catalogue can see it).

A message defined before it is shown (a table of hints) is marked where it is written with
:func:`N_`, which returns it unchanged, and looked up with :func:`_` where it is shown, so
that it follows :func:`set_language`; extraction (``pybabel extract``, whose default keywords
include both) sees it.

The language follows Python's conventions (``LANGUAGE``, ``LC_ALL``, ``LC_MESSAGES``,
``LANG``), or :func:`set_language`.
"""
from __future__ import annotations

import gettext
from pathlib import Path

DOMAIN = "tplib"
LOCALE_DIR = Path(__file__).resolve().parent / "locale"

_translation: gettext.NullTranslations = gettext.translation(DOMAIN, LOCALE_DIR, fallback=True)


def set_language(language: str | None) -> None:
    """Read messages in ``language`` (``"fr"``, ``"en"``; ``None``: from the environment).

    Raises
    ------
    ValueError
        ``language`` is not a non-empty str or None.
    """
    global _translation
    if language is not None and (not isinstance(language, str) or not language.strip()):
        raise ValueError(f"language must be a language code such as 'fr' or 'en', or None, "
                         f"got {language!r}")
    languages = None if language is None else [language]
    _translation = gettext.translation(DOMAIN, LOCALE_DIR, languages=languages, fallback=True)


def translator(language: str):
    """The lookup of ``language``'s catalogue (``"fr"``, ``"en"``) as a function of a message,
    leaving the chosen language as it is: what the teacher's commands write in a course's
    language.

    Raises
    ------
    ValueError
        ``language`` is not a non-empty str.
    """
    if not isinstance(language, str) or not language.strip():
        raise ValueError(f"language must be a language code such as 'fr' or 'en', got "
                         f"{language!r}")
    return gettext.translation(DOMAIN, LOCALE_DIR, languages=[language], fallback=True).gettext


def _(message: str) -> str:
    """``message`` in the chosen language (itself when the catalogue lacks it)."""
    return _translation.gettext(message)


def N_(message: str) -> str:
    """``message`` itself: marks a message for the catalogue where it is defined; look it up
    with :func:`_` where it is shown."""
    return message

