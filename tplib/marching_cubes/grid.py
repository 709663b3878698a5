"""The sampling grid of a block and the density given by the student, both validated in plain
Python before anything reaches the GL thread.

Sample positions
----------------
A grid of ``cells = (nx, ny, nz)`` cells over ``bounds = ((xmin, ymin, zmin), (xmax, ymax,
zmax))`` has ``(nx + 1) * (ny + 1) * (nz + 1)`` corners; corner ``(i, j, k)`` sits at
``xmin + i * (xmax - xmin) / nx`` (same for y with j, z with k).  Density volumes are numpy
arrays indexed ``volume[i, j, k]``, shape ``(nx + 1, ny + 1, nz + 1)``.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from .. import gl
from ..validate import is_integer
from .densities import noise as _noise


MAX_CORNERS = 512 ** 3
"""Most corner samples one grid may have (512 MiB of float32 density texture)."""


@dataclass(frozen=True)
class Grid:
    """Where the corners of a block are: corner ``(i, j, k)`` at ``lo + (i, j, k) * spacing``.

    Made by :func:`make_grid`, which validates.

    Attributes
    ----------
    lo, hi : (float, float, float)
        The lowest and highest corners (``bounds``).
    cells : (int, int, int)
        Cells along x, y, z.
    """

    lo: tuple[float, float, float]
    hi: tuple[float, float, float]
    cells: tuple[int, int, int]

    @property
    def corners(self) -> tuple[int, int, int]:
        """Number of corner samples along x, y, z."""
        return tuple(n + 1 for n in self.cells)

    @property
    def spacing(self) -> tuple[float, float, float]:
        """World size of one cell along x, y, z."""
        return tuple((h - l) / n for l, h, n in zip(self.lo, self.hi, self.cells))

    @property
    def cell_count(self) -> int:
        """Number of cells, nx * ny * nz."""
        return self.cells[0] * self.cells[1] * self.cells[2]

    def axes(self) -> list[np.ndarray]:
        """The corner coordinates along x, y and z (float64)."""
        return [l + np.arange(n + 1) * ((h - l) / n) for l, h, n in zip(self.lo, self.hi, self.cells)]

    def points(self) -> np.ndarray:
        """All corner positions, shape (nx+1, ny+1, nz+1, 3)."""
        return np.stack(np.meshgrid(*self.axes(), indexing="ij"), axis=-1)


def make_grid(bounds, cells, *, texture_limit: int) -> Grid:
    """Validate ``bounds`` and ``cells`` into a :class:`Grid`.

    Parameters
    ----------
    bounds : ((xmin, ymin, zmin), (xmax, ymax, zmax))
    cells : int or (nx, ny, nz)
    texture_limit : int
        The GL's largest 3D texture side (``tplib.gl.limits().max_3d_texture_size``): given by
        the caller, so that checking arguments does not start the GL thread.

    Raises
    ------
    ValueError
        Bounds not two finite 3-vectors with min < max; cells not positive integers; more
        corners than the GL 3D-texture limit.
    """
    try:
        lo, hi = (tuple(float(v) for v in corner) for corner in bounds)
        if len(lo) != 3 or len(hi) != 3:
            raise TypeError
    except (TypeError, ValueError):
        raise ValueError(
            f"bounds must be ((xmin, ymin, zmin), (xmax, ymax, zmax)), got {bounds!r}"
        ) from None
    if not all(map(math.isfinite, lo + hi)):
        raise ValueError(f"bounds must be finite numbers, got {bounds!r}")
    for axis, l, h in zip("xyz", lo, hi):
        if not l < h:
            raise ValueError(f"bounds: {axis}min must be below {axis}max, got {l} >= {h}")
    if is_integer(cells):
        cells = (cells,) * 3
    try:
        cells = tuple(cells)
    except TypeError:
        raise ValueError(f"cells must be an int or (nx, ny, nz), got {cells!r}") from None
    if len(cells) != 3 or not all(is_integer(n) for n in cells):
        raise ValueError(f"cells must be an int or three ints (nx, ny, nz), got {cells!r}")
    cells = tuple(int(n) for n in cells)
    limit = int(texture_limit)
    for axis, n in zip("xyz", cells):
        if not 1 <= n <= limit - 1:
            raise ValueError(
                f"cells along {axis} must be from 1 to {limit - 1} (the density texture has "
                f"cells + 1 corners and this GL's 3D-texture limit is {limit}), got {n}"
            )
    corners = (cells[0] + 1) * (cells[1] + 1) * (cells[2] + 1)
    if corners > MAX_CORNERS:
        raise ValueError(
            f"cells={cells} needs {corners:,} corner samples ({corners * 4 / 2**30:.1f} GiB of "
            f"density texture); at most {MAX_CORNERS:,} (e.g. 511³ cells): use fewer cells or "
            "split the volume into blocks (tplib.marching_cubes.build_world)"
        )
    return Grid(lo, hi, cells)


@dataclass(frozen=True)
class Density:
    """A density ready for the GPU: GLSL code (``glsl``, a function body) or corner samples.

    Attributes
    ----------
    glsl : str or None
        The body of the density function.
    library : str
        GLSL placed before it (with ``shaders/common/noise.glsl`` when the code uses noise).
    volume : ndarray or None
        Corner samples, uploaded as they are.
    seed : int
        Which noise volumes the pass binds as ``noiseVol0..3``
        (:func:`tplib.marching_cubes.noise.bind`).
    uniforms : tuple of (name, float or tuple of floats)
        Uniform values the density pass sets (sorted by name).
    """

    glsl: str | None = None
    library: str = ""
    volume: np.ndarray | None = None
    seed: int = 1
    uniforms: tuple = ()


_RETURN = re.compile(r"\breturn\b")
_NOISE = re.compile(r"\b(Noise_\w+|noiseVol[0-3]|noise_rotation)\b")
_NOISE_LIBRARY = "common/noise.glsl"


def make_density(density, grid: Grid, library: str = "", *, seed: int = 1,
                 uniforms: dict | None = None) -> Density:
    """Validate a density: a GLSL expression in ``ws``, a GLSL body ending with ``return ...;``,
    or a numpy array of corner samples of shape ``grid.corners``.

    Code that calls the noise lookups (``Noise_MQ(ws, noiseVol0)``, ...) gets
    ``shaders/common/noise.glsl`` placed before it, and the density pass binds the noise
    volumes of ``seed``.

    Parameters
    ----------
    density : str or ndarray
    grid : Grid
    library : str
        GLSL functions and declarations placed before the density function.
    seed : int
        The noise volumes, 0 to 2**32 - 1.
    uniforms : dict, optional
        ``{name: number or sequence of numbers}``: uniform values of the density shader
        (e.g. :func:`tplib.marching_cubes.terms.weight_uniforms`); names the shader does not
        use are ignored.

    Raises
    ------
    ValueError, TypeError
        Empty code; array of the wrong shape, non-numeric dtype or with NaN/inf; a bad seed;
        a uniform that is not finite numbers.
    """
    if not isinstance(library, str):
        raise TypeError(f"library must be GLSL source as a str, got {type(library).__name__}")
    seed = _noise.check_seed(seed)
    uniforms = check_uniforms(uniforms)
    if isinstance(density, str):
        code = density.strip()
        if not code:
            raise ValueError("the density is empty: give a GLSL expression such as "
                             "'1.0 - length(ws)' or statements ending with 'return ...;'")
        if not _RETURN.search(gl.strip_comments(code)):  # 'return' in a comment is no statement
            code = gl.expression_body(code)  # 'return ...;', errors quoted as the student wrote
        if _NOISE.search(code + library):
            library = gl.snippet_after(_NOISE_LIBRARY, library)  # its lines stay the student's
        return Density(glsl=code, library=library, seed=seed, uniforms=uniforms)
    if isinstance(density, np.ndarray):
        if density.dtype.kind not in "fiub":
            raise TypeError(f"a density volume must hold numbers, got dtype {density.dtype}; "
                            "convert it with volume.astype(np.float32)")
        if density.shape != grid.corners:
            raise ValueError(
                f"a density volume for cells={grid.cells} must have one sample per corner, "
                f"shape {grid.corners}, got {density.shape}"
            )
        volume = np.ascontiguousarray(density, dtype=np.float32)
        if not np.isfinite(volume).all():
            bad = np.argwhere(~np.isfinite(volume))[0]
            raise ValueError(f"the density volume has NaN or infinite samples (first at index "
                             f"{tuple(int(i) for i in bad)}); replace them, e.g. with np.nan_to_num")
        return Density(volume=volume)
    raise TypeError(f"density must be GLSL code (str) or a numpy array of corner samples, "
                    f"got {type(density).__name__}")


def check_uniforms(uniforms) -> tuple:
    """``{name: number or sequence of numbers}`` → a hashable, validated tuple of items, sorted
    by name.

    Raises
    ------
    ValueError
        A name that is not a str, or a value that is not finite numbers (the message names
        the uniform).
    """
    items = []
    for name, value in (uniforms or {}).items():
        try:
            values = np.atleast_1d(np.asarray(value, dtype=np.float64))
        except (TypeError, ValueError):
            values = np.array([np.nan])  # not numbers: refused below
        if not isinstance(name, str) or values.ndim != 1 or not np.isfinite(values).all():
            raise ValueError(f"uniform {name!r} must be a finite number or a sequence of them, "
                             f"got {value!r}")
        items.append((name, tuple(values.tolist()) if np.ndim(value) else float(values[0])))
    return tuple(sorted(items))


def vector3(name: str, value, low: float = -math.inf, high: float = math.inf):
    """Three finite numbers from ``low`` to ``high`` as a tuple of floats.

    Raises
    ------
    ValueError
        Not three numbers, or one not finite or outside the range; the message names
        ``name`` and the range.
    """
    try:
        v = tuple(float(x) for x in value)
    except (TypeError, ValueError):
        v = ()
    if len(v) != 3 or not all(math.isfinite(x) and low <= x <= high for x in v):
        what = "finite numbers" if math.isinf(low) else f"numbers from {low:g} to {high:g}"
        raise ValueError(f"{name} must be three {what}, got {value!r}")
    return v
