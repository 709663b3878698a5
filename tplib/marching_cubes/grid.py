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

import warnings

import functools
import math
import numbers
import re
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from tplib import gl
from tplib.i18n import _
from tplib.validate import is_integer
from tplib.marching_cubes.densities import noise as _noise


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
    lo, hi = _bounds(bounds)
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
    _check_resolution(lo, hi, cells)
    return Grid(lo, hi, cells)


FLOAT32_MAX = float(np.finfo(np.float32).max)


def _bounds(bounds) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """``bounds`` as two float 3-tuples: numbers (not str, not bool), finite, min < max, within
    what the GPU's float32 holds (extent included)."""
    shape = "((xmin, ymin, zmin), (xmax, ymax, zmax))"
    try:
        lo, hi = bounds
        corners = [tuple(lo), tuple(hi)]
    except (TypeError, ValueError):
        raise ValueError(_("bounds must be {shape}, got {got!r}").format(shape=shape, got=bounds)) from None
    if any(len(c) != 3 for c in corners):
        raise ValueError(_("bounds must be {shape}, got {got!r}").format(shape=shape, got=bounds))
    values = []
    for corner, which in zip(corners, ("min", "max")):
        for axis, v in zip("xyz", corner):
            name = f"bounds {axis}{which}"
            if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
                raise ValueError(_("{name} must be a number, got {got!r} (bounds are {shape})")
                                 .format(name=name, got=v, shape=shape))
            v = float(v)
            if not math.isfinite(v):
                raise ValueError(_("bounds must be finite numbers, got {got!r}").format(got=bounds))
            values.append(v)
    lo, hi = tuple(values[:3]), tuple(values[3:])
    for axis, l, h in zip("xyz", lo, hi):
        if not l < h:
            raise ValueError(_("bounds: {axis}min must be below {axis}max, got {l} >= {h}")
                             .format(axis=axis, l=l, h=h))
        if max(abs(l), abs(h), h - l) > FLOAT32_MAX:
            raise ValueError(_(
                "bounds along {axis} ({l:g} to {h:g}) do not fit the GPU's 32-bit floats, whose "
                "largest value is {top:.3g} (the box's width included): use a smaller box, in "
                "units where it is a few units wide").format(axis=axis, l=l, h=h, top=FLOAT32_MAX))
    return lo, hi


def _check_resolution(lo, hi, cells) -> None:
    """Refuse a box whose corners float32 cannot tell apart: they would coincide on the GPU
    and the surface would be empty, silently."""
    for axis, l, h, n in zip("xyz", lo, hi, cells):
        step = (h - l) / n
        ulp = float(np.spacing(np.float32(max(abs(l), abs(h)))))
        if step < 4 * ulp:
            raise ValueError(_(
                "bounds along {axis} ({l!r} to {h!r}) split into {n} cells make cells "
                "{step:.3g} wide, finer than the GPU's 32-bit floats tell apart there (their "
                "resolution at {m:.3g} is {ulp:.3g}): use a wider box, fewer cells, or "
                "coordinates nearer 0").format(axis=axis, l=l, h=h, n=n, step=step,
                                              m=max(abs(l), abs(h)), ulp=ulp))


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
        (:func:`tplib.marching_cubes.densities.noise.bind`).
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
        (e.g. :func:`tplib.marching_cubes.densities.terms.weight_uniforms`); names the shader does not
        use are ignored.

    Raises
    ------
    ValueError, TypeError
        Empty code; array of the wrong shape, non-numeric dtype or with NaN/inf
        (:func:`non_finite_error`: a GLSL density with NaN/inf samples is refused the same
        way by the passes); a bad seed; a uniform that is not finite numbers or one the
        passes set (:func:`check_uniforms`).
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
        warn_unknown_loops(code, library)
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
        bad = ~np.isfinite(volume)
        if bad.any():
            first = tuple(int(i) for i in np.argwhere(bad.transpose(2, 1, 0))[0][::-1])
            raise non_finite_error("the density volume", int(bad.sum()), first, grid,
                                   "replace them, e.g. with np.nan_to_num")
        return Density(volume=volume)
    raise TypeError(f"density must be GLSL code (str) or a numpy array of corner samples, "
                    f"got {type(density).__name__}")


_DENSITY_STAGES = ("marching_cubes/build_density.frag", "marching_cubes/compute/signs.comp",
                   "marching_cubes/compute/vertices.comp", "marching_cubes/compute/generate.comp")


@functools.lru_cache(maxsize=1)
def pass_uniforms() -> frozenset:
    """The uniforms the passes that run a density set themselves (``origin``, ``spacing``, the
    noise volumes, the compute path's grid, ...): read from the stage files that compile the
    density, so ``uniforms=`` cannot override them."""
    empty = {"density": "return 0.0;", "library": ""}
    return gl.source_uniforms(gl.read_shader(_NOISE_LIBRARY),
                              *(gl.load_source(name, snippets=empty) for name in _DENSITY_STAGES))


def non_finite_error(what: str, count: int, corner, grid: Grid, fix: str) -> ValueError:
    """The one refusal of a density with NaN or infinite samples, for numpy volumes and GLSL
    densities alike: how many samples, and the first (x fastest) as a corner and a world
    position, so the student can evaluate their formula there."""
    ws = ", ".join(f"{lo + i * step:.6g}" for lo, i, step in zip(grid.lo, corner, grid.spacing))
    total = int(np.prod(grid.corners))
    return ValueError(f"{what} is NaN or infinite at {count} of {total} samples (the first at "
                      f"corner {tuple(corner)}, ws = ({ws})); {fix}")


GLSL_NON_FINITE_FIX = ("keep it finite everywhere in the bounds: the argument of sqrt, log or "
                       "pow must not be negative there, nor a divisor 0 (e.g. "
                       "sqrt(max(1.0 - dot(ws, ws), 0.0)))")


def check_uniforms(uniforms) -> tuple:
    """``{name: number or sequence of numbers}`` → a hashable, validated tuple of items, sorted
    by name.

    Raises
    ------
    TypeError
        ``uniforms`` is not a dict.
    ValueError
        A name that is not a str, one the passes set themselves (:func:`pass_uniforms`), or a
        value that is not finite numbers (the message names the uniform).
    """
    if uniforms is None:
        return ()
    if not isinstance(uniforms, Mapping):
        raise TypeError(f"uniforms must be a dict {{name: value}}, e.g. {{'k': 0.5}}, got "
                        f"{type(uniforms).__name__} {uniforms!r}")
    taken = sorted(pass_uniforms() & set(uniforms))
    if taken:
        raise ValueError(f"uniforms= cannot set {', '.join(map(repr, taken))}: the passes set "
                         f"{'it' if len(taken) == 1 else 'them'} for the grid themselves (their "
                         f"uniforms: {', '.join(sorted(pass_uniforms()))}); give yours "
                         "another name in your library")
    items = []
    for name, value in uniforms.items():
        try:  # numbers only: '0.5' is a slip, not a number
            values = np.atleast_1d(np.asarray(value))
            values = values.astype(np.float64) if values.dtype.kind in "fiub" else np.array([np.nan])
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


def warn_unknown_loops(code: str, library: str) -> None:
    """On llvmpipe, warn about a density whose loops tplib cannot count: llvmpipe stops a
    shader's loops after 65 535 iterations in all, silently (:mod:`tplib.gl.loops`; loops
    with literal bounds are counted and refused above the limit when the code compiles)."""
    lines = gl.student_code.unknown_loops(library + "\n" + code)
    if lines and gl.limits().software:
        warnings.warn(_("your density has a loop whose number of iterations tplib cannot read "
                        "from the code; llvmpipe (this machine's OpenGL) stops a shader's loops "
                        "after 65 535 iterations in all, silently, which would give a wrong "
                        "surface: keep its iterations below that, or write its bounds as numbers "
                        "(for (int i = 0; i < 100; i++)) so that tplib can check them"),
                      UserWarning, stacklevel=3)


def too_big_advice(grid: Grid, triangles: int, limit: int, other: str | None) -> str:
    """What to do about a surface of ``triangles`` that a path holds only ``limit`` of: the
    other path by name only when it holds this surface (``other``; None: it does not either,
    so the advice never sends the student back and forth), and a number of cells that would
    fit (a surface's triangles grow as the square of the cells per axis)."""
    scale = math.sqrt(limit / max(triangles, 1)) * 0.9
    fewer = tuple(max(1, int(n * scale)) for n in grid.cells)
    advice = _("use fewer cells (about cells={fewer} would fit)").format(fewer=fewer)
    if other is not None:
        advice = _("use method='{other}', which holds this surface, or {advice}").format(
            other=other, advice=advice)
    return advice

