"""Pictures of the finished lab that notebook 03 needs before the student can draw them: the
density slices of pass 1 (Q6 comes after them) and the cells per case of pass 2 (Q5 comes after
them).  Each is stored as a PNG made by the teacher's ``tools/make_stored_pictures.py`` with
the key in every block (the picture of the result, never its code); a lesson function shows
it, with a note saying which answer draws the student's own, while that answer waits
(:func:`stored_instead`).  ``tests/lessons/test_stored_pictures.py`` checks they are current.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

FOLDER = Path(__file__).resolve().parent / "stored"

NAMES = ("q05_cases", "q06_density_slices")
"""The stored pictures; what draws each is :data:`.pass_outputs.STORED_PICTURES`."""


def stored_picture(name: str) -> np.ndarray:
    """The stored picture ``name`` (one of :data:`NAMES`), RGB uint8.

    Raises
    ------
    ValueError
        ``name`` is not a stored picture.
    FileNotFoundError
        Its file is missing: tplib's install is incomplete.
    """
    from PIL import Image

    if name not in NAMES:
        raise ValueError(f"no stored picture {name!r}; they are {', '.join(NAMES)}")
    path = FOLDER / f"{name}.png"
    if not path.is_file():
        raise FileNotFoundError(f"tplib's stored picture {name} is missing ({path}); "
                                "reinstall tplib")
    with Image.open(path) as image:
        return np.asarray(image.convert("RGB"))


def with_note(picture: np.ndarray, waiting) -> np.ndarray:
    """``picture`` above a band saying it is stored, and what ``waiting`` (a
    :class:`tplib.student.needs.Needs`) says: which answer draws the student's own."""
    from tplib.i18n import _
    from tplib.lessons.figure_book import figure_pixels, new_figure

    import textwrap

    width = picture.shape[1]
    said = [_("A stored picture of the finished lab (the teacher's answers)."),
            *str(waiting).splitlines()]
    lines = [part for line in said for part in textwrap.wrap(line, max(20, width // 6))]
    fig = new_figure(figsize=(width / 80, 0.2 * (len(lines) + 1)), dpi=80, layout=None)
    fig.text(0.01, 0.5, "\n".join(lines), ha="left", va="center", color="#555555", fontsize=9)
    band = figure_pixels(fig)[:, :width]
    if band.shape[1] < width:
        band = np.pad(band, ((0, 0), (0, width - band.shape[1]), (0, 0)), constant_values=255)
    return np.vstack([picture[..., :3], band])


def stored_instead(name: str):
    """For :func:`tplib.student.needs.needs`' ``instead``: the stored picture ``name`` with
    its note (:func:`with_note`)."""
    def instead(waiting) -> np.ndarray:
        return with_note(stored_picture(name), waiting)
    return instead
