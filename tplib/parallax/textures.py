"""The three textures of Part 1: colour, normal map and depth ("height") map of a tiled floor.

tplib makes them itself (nothing is downloaded): :func:`tiles` draws square tiles or bricks
with grout between them.  The height profile is drawn first; the normal map is *derived* from
it (so the two agree, as a normal map baked from the same relief would) and the colour map
gives each tile its own shade.  Everything is seeded: same arguments, same bytes.

Conventions (the lab's)
-----------------------
* Images are stored as people read them: row 0 is the top of the picture, which is ``v = 1``.
* ``depth`` is what the lab's ``height_tex`` holds: 0 (black) on the faces of the tiles,
  1 (white) at the bottom of the grout.  The report calls it "la profondeur de chaque
  pixel"; the parallax formula subtracts an offset proportional to it.
* ``normal`` is a tangent-space normal map, RGB = 127 · n + 128 (so 128 is exactly zero and a
  flat texel is (128, 128, 255)); +x is +u (right), +y is +v (up).
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from tplib.validate import choice, is_integer

PATTERNS = ("tiles", "bricks")
MAX_SIZE = 1024


@dataclass(frozen=True, eq=False)
class Surface:
    """The three maps of one surface, all of shape (H, W[, 3]) uint8, rows top to bottom.

    Attributes
    ----------
    colour : ndarray (H, W, 3) uint8
    normal : ndarray (H, W, 3) uint8
        Tangent-space normals, RGB = 127 · n + 128.
    depth : ndarray (H, W) uint8
        The lab's height texture: 0 on top, 255 deepest.

    The maps are copied and made read-only, so a surface never changes after it is made (the
    GL side keeps its textures, keyed by :attr:`digest`).
    """

    colour: np.ndarray
    normal: np.ndarray
    depth: np.ndarray

    def __post_init__(self):
        for name in ("colour", "normal", "depth"):
            array = getattr(self, name)
            if isinstance(array, np.ndarray):
                array = array.copy()
                array.setflags(write=False)
                object.__setattr__(self, name, array)
        _check_map("colour", self.colour, 3)
        _check_map("normal", self.normal, 3)
        _check_map("depth", self.depth, None)
        shapes = {self.colour.shape[:2], self.normal.shape[:2], self.depth.shape}
        if len(shapes) != 1:
            raise ValueError(
                "colour, normal and depth maps must have the same height and width; got "
                f"{self.colour.shape[:2]}, {self.normal.shape[:2]} and {self.depth.shape}"
            )

    @cached_property
    def digest(self) -> str:
        """A hash of the three maps: equal surfaces have equal digests."""
        h = hashlib.blake2b(digest_size=16)
        for a in (self.colour, self.normal, self.depth):
            h.update(str(a.shape).encode())
            h.update(np.ascontiguousarray(a).data)
        return h.hexdigest()

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) in texels."""
        return self.depth.shape[1], self.depth.shape[0]

    @classmethod
    def from_files(cls, colour, depth, normal=None, *, white_is_high: bool = False,
                   bump: float = 8.0) -> "Surface":
        """A surface from your own PNG/JPEG files (or arrays).

        Parameters
        ----------
        colour : path or ndarray
            An RGB image (Pillow mode ``"RGB"``).
        depth : path or ndarray
            A greyscale image (mode ``"L"``): white is deep, as the lab's height texture.
        normal : path or ndarray, optional
            An RGB tangent-space normal map; derived from ``depth`` when left out.
        white_is_high : bool
            ``True`` for a height map whose white is the *top* of the relief (most
            displacement maps): it is inverted into the lab's depth convention.
        bump : float
            Relief used to derive the normal map (see :func:`normal_map`).

        Raises
        ------
        ValueError
            If an image has the wrong mode or shape, naming what was expected.
        """
        colour = _load(colour, "colour", "RGB")
        depth = _load(depth, "depth", "L")
        if white_is_high:
            depth = 255 - depth
        normal = normal_map(depth, bump) if normal is None else _load(normal, "normal", "RGB")
        return cls(colour, normal, depth)


def tiles(size: int = 512, *, pattern: str = "tiles", count: int = 4, seed: int = 0,
          bump: float = 8.0) -> Surface:
    """A tiled floor: depth map, the normal map derived from it, colour with per-tile variation.

    Parameters
    ----------
    size : int
        Width and height in texels, 16 to 1024.
    pattern : {"tiles", "bricks"}
        Square tiles, or bricks (twice as wide as high, every other row shifted by half).
    count : int
        Tiles (or bricks) across the texture, 1 to 64.
    seed : int
        Seeds the colour of each tile and the grain of its surface (0 or more).
    bump : float
        Relief of the tiles in texels, for the normal map, 0.01 to 1000: larger gives steeper
        bevels.

    Returns
    -------
    Surface
    """
    if not isinstance(size, (int, np.integer)) or not 16 <= size <= MAX_SIZE:
        raise ValueError(f"size must be an integer from 16 to {MAX_SIZE}, got {size!r}")
    choice("pattern", pattern, PATTERNS)
    if not isinstance(count, (int, np.integer)) or not 1 <= count <= 64:
        raise ValueError(f"count must be an integer from 1 to 64, got {count!r}")
    if not is_integer(seed) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    bump = _check_bump(bump)
    height, tile_id = _relief(int(size), pattern, int(count))
    depth = np.round((1.0 - height) * 255).astype(np.uint8)
    colour = _colour(height, tile_id, np.random.default_rng(seed))
    return Surface(colour, normal_map(depth, bump), depth)


def normal_map(depth: np.ndarray, bump: float = 8.0) -> np.ndarray:
    """The tangent-space normal map of a depth map (uint8, white deep).

    The surface is ``z = bump · (1 − depth / 255)`` in texel units; its normal is
    ``normalize(−∂z/∂u, −∂z/∂v, 1)`` with central differences that wrap around the edges
    (the texture repeats).  Flat texels encode exactly as (128, 128, 255).

    Parameters
    ----------
    depth : ndarray (H, W) uint8
        The lab's height texture: 0 on top, 255 deepest, rows top to bottom.
    bump : float
        Relief in texels between depth 0 and depth 255, 0.01 to 1000: larger gives steeper
        normals.

    Returns
    -------
    ndarray (H, W, 3) uint8

    Raises
    ------
    ValueError
        If ``depth`` is not a 2-D uint8 array or ``bump`` is out of range.
    """
    depth = np.asarray(depth)
    _check_map("depth", depth, None)
    bump = _check_bump(bump)
    z = bump * (1.0 - depth.astype(np.float64) / 255.0)
    dz_du = (np.roll(z, -1, axis=1) - np.roll(z, 1, axis=1)) / 2.0
    dz_dv = -(np.roll(z, -1, axis=0) - np.roll(z, 1, axis=0)) / 2.0  # row 0 is the top, v = 1
    n = np.stack([-dz_du, -dz_dv, np.ones_like(z)], axis=-1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    return encode_normals(n)


def encode_normals(n: np.ndarray) -> np.ndarray:
    """Unit vectors → RGB bytes, 127 · n + 128 (the inverse of the shader's decoding).

    Parameters
    ----------
    n : array_like (..., 3)
        Vectors with components in [−1, 1] (larger ones are clipped to 0 or 255).

    Returns
    -------
    ndarray (..., 3) uint8
    """
    return np.clip(np.round(127.0 * np.asarray(n) + 128.0), 0, 255).astype(np.uint8)


def decode_normals(rgb: np.ndarray) -> np.ndarray:
    """RGB bytes → vectors, as the fragment shader decodes them (how: Q1's exercise).

    Parameters
    ----------
    rgb : array_like (..., 3)
        A normal map's bytes.

    Returns
    -------
    ndarray (..., 3) float64
        Not renormalised.
    """
    return (np.asarray(rgb, dtype=np.float64) - 128.0) / 127.0


def _relief(size: int, pattern: str, count: int):
    """Height in [0, 1] (1 on the tile faces, 0 in the grout) and the id of each texel's tile."""
    y, x = np.mgrid[0:size, 0:size].astype(np.float64) + 0.5  # texel centres
    cell = size / count
    if pattern == "tiles":
        rows = np.floor(y / cell)
        cols = np.floor(x / cell)
        w = h = cell
        fx = x - cols * w
    else:  # bricks: half as high as wide, odd rows shifted by half a brick
        h = cell / 2
        rows = np.floor(y / h)
        w = cell
        shifted = x + (rows % 2) * (w / 2)
        cols = np.floor(shifted / w) % count
        fx = shifted - np.floor(shifted / w) * w
    fy = y - rows * h
    edge = np.minimum(np.minimum(fx, w - fx), np.minimum(fy, h - fy))  # texels to the border
    grout = 0.05 * cell
    bevel = 0.06 * cell
    t = np.clip((edge - grout) / bevel, 0.0, 1.0)
    height = t * t * (3.0 - 2.0 * t)  # smoothstep: a rounded bevel from the grout to the face
    tile_id = (rows * count + cols).astype(np.int64)
    return height, tile_id


def _colour(height, tile_id, rng) -> np.ndarray:
    tiles = tile_id.max() + 1
    base = np.array([0.72, 0.38, 0.24])  # terracotta
    shade = rng.uniform(0.75, 1.15, size=(tiles, 1))
    tint = rng.normal(0.0, 0.05, size=(tiles, 3))
    tile_rgb = np.clip(base * shade + tint, 0.0, 1.0)[tile_id]
    grain = rng.normal(0.0, 0.025, size=height.shape + (1,))
    grout_rgb = np.array([0.78, 0.76, 0.72])
    m = height[..., None]
    rgb = np.clip(tile_rgb * m + grout_rgb * (1.0 - m) + grain, 0.0, 1.0)
    return np.round(rgb * 255).astype(np.uint8)


def _check_bump(bump) -> float:
    try:
        bump = float(bump)
    except (TypeError, ValueError):
        raise ValueError(f"bump must be a number from 0.01 to 1000 (texels), got {bump!r}") from None
    if not 0.01 <= bump <= 1000.0:  # also refuses NaN
        raise ValueError(f"bump must be a number from 0.01 to 1000 (texels), got {bump!r}")
    return bump


def _check_map(name: str, array: np.ndarray, channels: int | None) -> None:
    want = "(H, W, 3)" if channels else "(H, W)"
    if not isinstance(array, np.ndarray) or array.dtype != np.uint8:
        raise ValueError(f"the {name} map must be a uint8 numpy array of shape {want}, got "
                         f"{type(array).__name__} {getattr(array, 'dtype', '')}")
    ok = array.ndim == 3 and array.shape[2] == channels if channels else array.ndim == 2
    if not ok:
        raise ValueError(f"the {name} map must have shape {want}, got {array.shape}")
    if min(array.shape[:2]) < 2 or max(array.shape[:2]) > MAX_SIZE:
        raise ValueError(f"the {name} map must be 2 to {MAX_SIZE} texels wide and high, "
                         f"got {array.shape[1]}x{array.shape[0]}")


def _load(image, name: str, mode: str) -> np.ndarray:
    from PIL import Image

    channels = 3 if mode == "RGB" else None
    if isinstance(image, np.ndarray):
        _check_map(name, image, channels)
        return image
    path = Path(image)
    with Image.open(path) as im:
        if im.mode != mode:
            raise ValueError(
                f"the {name} map {path.name} has Pillow mode {im.mode!r}; expected {mode!r} "
                f"({'RGB colour' if mode == 'RGB' else '8-bit greyscale'}). Convert it with "
                f"Image.open(...).convert({mode!r})"
            )
        array = np.asarray(im).copy()
    _check_map(name, array, channels)
    return array
