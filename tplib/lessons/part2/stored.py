"""Pictures of the finished lab that notebook 03 needs before the student can draw them: the
density slices of pass 1 (Q6 comes after them) and the cells per case of pass 2 (Q5 comes after
them).  Each is stored as a PNG made by the teacher's ``tools/make_references.py`` with the key
in every block (the picture of the result, never its code); a lesson function shows it, with a
note saying which answer draws the student's own, while that answer waits
(:func:`stored_instead`).  ``tests/lessons/test_stored_pictures.py`` checks they are current.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

FOLDER = Path(__file__).resolve().parent / "stored"

DENSITY_CELLS = (48, 48, 32)  #: notebook 03's composite grid
DENSITY_SLICES = (4, 12, 20, 28)  #: the slices of the stored picture, z from −2 to 2
CASES_CELLS = 32  #: notebook 03's sphere grid


def density_slices() -> np.ndarray:
    """Pass 1's slices of notebook 03's composite, as its panel draws them (clipped to ±4)."""
    from tplib.lessons.part2.pass_figures import density_slices_figure
    from tplib.marching_cubes.densities import shapes
    from tplib.marching_cubes.passes.build_density import build_density

    volume = build_density(shapes.COMPOSITE, bounds=shapes.COMPOSITE_BOUNDS, cells=DENSITY_CELLS)
    return density_slices_figure(np.clip(volume, -4.0, 4.0), shapes.COMPOSITE_BOUNDS,
                                 list(DENSITY_SLICES))


def cases() -> np.ndarray:
    """The cells per case of notebook 03's sphere (:func:`.pass_outputs.cases_figure`)."""
    from tplib.lessons.part2.pass_outputs import cases_figure
    from tplib.marching_cubes.densities import shapes
    from tplib.marching_cubes.extraction import extract_passes
    from tplib.marching_cubes.options import SurfaceOptions

    passes = extract_passes(shapes.SPHERE, bounds=shapes.SPHERE_BOUNDS, cells=CASES_CELLS,
                            options=SurfaceOptions(method="transform_feedback"))
    return cases_figure.__wrapped__(passes)


#: name -> what draws it (with the key in the blocks: tools/make_references.py)
PICTURES = {"q06_density_slices": density_slices, "q05_cases": cases}


def stored_picture(name: str) -> np.ndarray:
    """The stored picture ``name`` (one of :data:`PICTURES`), RGB uint8.

    Raises
    ------
    ValueError
        ``name`` is not a stored picture.
    FileNotFoundError
        Its file is missing: tplib's install is incomplete.
    """
    from PIL import Image

    if name not in PICTURES:
        raise ValueError(f"no stored picture {name!r}; they are {', '.join(sorted(PICTURES))}")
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
