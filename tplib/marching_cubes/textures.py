"""The surface texture of :func:`tplib.marching_cubes.render` (Q12): a procedural rock.

:func:`rock_texture` makes it (numpy, seeded, periodic); :func:`default_texture` is the tile
``render`` uses when it is given none.  Any uint8 RGB image can replace it, e.g. the student's
own photo: ``np.asarray(PIL.Image.open("my_rock.jpg").convert("RGB"))``.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from tplib.validate import is_integer
from tplib.marching_cubes.densities.noise import check_seed

DEFAULT_SIZE = 256
DEFAULT_SEED = 3


def _check_size(size) -> None:
    if not is_integer(size) or not 16 <= size <= 2048:
        raise ValueError(f"size must be an integer from 16 to 2048, got {size!r}")


def rock_texture(size: int = DEFAULT_SIZE, seed: int = DEFAULT_SEED) -> np.ndarray:
    """A procedural rock: layered value noise, grey-brown, with dark cracks.

    Parameters
    ----------
    size : int
        Width and height in texels, 16 to 2048.
    seed : int
        Seed of the noise lattices: the same seed gives the same bytes.

    Returns
    -------
    ndarray (size, size, 3), uint8
        Periodic: it tiles without seams.
    """
    _check_size(size)
    return _rock(int(size), check_seed(seed)).copy()


def default_texture() -> np.ndarray:
    """The tile :func:`tplib.marching_cubes.render` uses by default: ``rock_texture()``
    (read-only, shared: copy it to modify it)."""
    return _rock(DEFAULT_SIZE, DEFAULT_SEED)


@lru_cache(maxsize=4)
def _rock(size: int, seed: int) -> np.ndarray:
    image = _make_rock(size, seed)
    image.setflags(write=False)
    return image


def _make_rock(size, seed):
    rng = np.random.default_rng(seed)
    u = np.arange(size) / size
    total = np.zeros((size, size))
    for octave, cells in enumerate((4, 8, 16, 32, 64)):
        lattice = rng.random((cells, cells))
        s = u * cells
        i = np.floor(s).astype(int)
        t = s - i
        t = t * t * (3 - 2 * t)
        a, b = i % cells, (i + 1) % cells
        rows = lattice[a][:, a] * (1 - t)[None, :] + lattice[a][:, b] * t[None, :]
        rows2 = lattice[b][:, a] * (1 - t)[None, :] + lattice[b][:, b] * t[None, :]
        total += (rows * (1 - t)[:, None] + rows2 * t[:, None]) * 0.5 ** octave
    total = (total - total.min()) / (total.max() - total.min())
    cracks = np.abs(total - 0.5) < 0.025          # thin dark lines along one level of the noise
    grain = 0.12 + 0.45 * total
    grain[cracks] = 0.03
    colour = grain[..., None] * np.array([1.0, 0.88, 0.74])
    return (np.clip(colour, 0, 1) * 255).astype(np.uint8)


def grid_texture(size: int = DEFAULT_SIZE, cells: int = 8) -> np.ndarray:
    """A texture with structure, for seeing stretching (Q12): a checkerboard of two light
    tones with dark grid lines, ``cells`` squares each way.

    Parameters
    ----------
    size : int
        Width and height in texels, 16 to 2048, a multiple of ``cells``.
    cells : int
        Squares along each side, 1 to size / 4.

    Returns
    -------
    ndarray (size, size, 3), uint8
        Periodic: it tiles without seams.
    """
    _check_size(size)
    if not is_integer(cells) or not 1 <= cells <= size // 4 or size % cells:
        raise ValueError(f"cells must be an integer from 1 to {size // 4} dividing size={size}, "
                         f"got {cells!r}")
    step = size // cells
    i = np.arange(size)
    checker = ((i[:, None] // step + i[None, :] // step) % 2).astype(bool)
    image = np.where(checker[..., None], np.array([235, 200, 120]), np.array([120, 170, 220]))
    line = np.maximum(1, step // 10)
    on_line = (i % step < line)
    image[on_line, :] = (30, 30, 30)
    image[:, on_line] = (30, 30, 30)
    return image.astype(np.uint8)
