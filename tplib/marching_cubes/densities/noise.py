"""Noise volumes made by tplib, standing in for the lab's ``noise_half_16cubed_mips_01.vol``.

The lab loads four 16³ RGBA16F volumes with mipmaps, binds them as ``noiseVol0`` ..
``noiseVol3`` with REPEAT wrapping and samples them with the noise functions of GPU Gems 3
(``Noise_LQ``, ``Noise_MQ``, ...).  Those files are not available, so this module draws
equivalent volumes from a seed: random texels in [0, 1), stored as half floats, mipmapped.

* :func:`noise_volumes`   the four volumes as numpy (the same seed gives the same bytes).
* :func:`bind`            uploads them (cached per seed) and binds them to a program, on the
                          GL thread.
* :func:`octaves_glsl`    the GLSL expression of several octaves, one frequency and amplitude
                          each, each octave rotated (``noise_rotation`` in
                          ``shaders/common/noise.glsl``).
* :func:`lookup`          numpy twins of the GLSL lookups, at mip level 0.

The GLSL side is ``shaders/common/noise.glsl``.  A volume repeats every 1.0 of the lookup
coordinate: ``Noise(p) == Noise(p + 1)``.
"""
from __future__ import annotations

import numpy as np

from tplib import gl
from tplib.camera import axis_rotation
from tplib.validate import choice, is_integer

SIZE = 16            #: texels along each side of a volume (the lab's 16³)
COUNT = 4            #: volumes bound as noiseVol0 .. noiseVol3
FIRST_UNIT = 8       #: texture units 8..11, clear of the units the passes use
QUALITIES = ("LQ", "MQ", "HQ")
_KEEP_SEEDS = 4      # uploaded seeds kept per context
_uploaded = gl.ContextCache("noise volumes", maxsize=_KEEP_SEEDS)


def check_seed(seed) -> int:
    """Validate a noise seed: an integer from 0 to 2**32 - 1."""
    if not is_integer(seed) or not 0 <= seed < 2**32:
        raise ValueError(f"seed must be an integer from 0 to 2**32 - 1, got {seed!r}")
    return int(seed)


def noise_volumes(seed: int = 1) -> np.ndarray:
    """The four noise volumes of ``seed``.

    Parameters
    ----------
    seed : int
        0 to 2**32 - 1; the same seed always gives the same volumes.

    Returns
    -------
    ndarray, shape (4, 16, 16, 16, 4), float16
        Indexed ``[volume, z, y, x, channel]``, values in [0, 1).  A lookup repeats with a
        period of 16 texels because the texture wraps (REPEAT): periodic by construction.
    """
    rng = np.random.default_rng(check_seed(seed))
    # multiples of 1/2048: exact in half precision, so every value stays below 1
    steps = rng.integers(0, 2048, (COUNT, SIZE, SIZE, SIZE, 4))
    return (steps / 2048.0).astype(np.float16)


def bind(ctx, program, seed: int = 1) -> None:
    """Bind the volumes of ``seed`` to the ``noiseVol0..3`` samplers ``program`` uses.

    Runs on the GL thread (inside :func:`tplib.gl.call`).  The textures are uploaded once per
    seed (the last few seeds stay uploaded), mipmapped, with REPEAT wrapping and trilinear
    filtering between mip levels, on the texture units ``FIRST_UNIT`` to ``FIRST_UNIT + 3``.

    Parameters
    ----------
    ctx : moderngl.Context
        The GL thread's context.
    program : moderngl.Program
        A program that may declare ``noiseVol0..3`` (those it does not use are skipped).
    seed : int
        0 to 2**32 - 1.
    """
    import moderngl

    names = [f"noiseVol{i}" for i in range(COUNT)]
    if not any(name in program for name in names):
        return  # nothing to bind: nothing uploaded
    def upload():
        textures = []
        for volume in noise_volumes(seed):
            tex = ctx.texture3d((SIZE, SIZE, SIZE), 4, volume.tobytes(), dtype="f2")
            tex.repeat_x = tex.repeat_y = tex.repeat_z = True
            tex.build_mipmaps()
            tex.filter = (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)
            textures.append(tex)
        return textures

    for i, (name, tex) in enumerate(zip(names, _uploaded.get_or_make(ctx, check_seed(seed), upload))):
        if name in program:
            tex.use(location=FIRST_UNIT + i)
            program[name].value = FIRST_UNIT + i


def _check_quality(quality: str) -> str:
    return choice("quality", quality, QUALITIES)


MAX_OCTAVES = 8
#: the declaration octaves_glsl(..., uniform=True) needs before it: (frequency, amplitude) each
OCTAVE_UNIFORM = f"uniform vec2 noise_octave[{MAX_OCTAVES}];"


def octave_uniforms(octaves) -> dict:
    """The uniform values of :func:`octaves_glsl` with ``uniform=True``.

    Parameters
    ----------
    octaves : sequence of (frequency, amplitude)
        As in :func:`octaves_glsl`.

    Returns
    -------
    dict
        ``{"noise_octave": (f0, a0, f1, a1, ...)}``, zeros past the last octave.
    """
    values = [0.0] * (2 * MAX_OCTAVES)
    for k, (frequency, amplitude) in enumerate(_check_octaves(octaves)):
        values[2 * k:2 * k + 2] = frequency, amplitude
    return {"noise_octave": tuple(values)}


def octaves_glsl(octaves, quality: str = "MQ", signed: bool = True, *,
                 uniform: bool = False) -> str:
    """The GLSL expression (in ``ws``) of a sum of noise octaves.

    Parameters
    ----------
    octaves : sequence of (frequency, amplitude)
        One pair per octave; octave k reads ``noiseVol{k % 4}`` at
        ``noise_rotation(k) * ws * frequency``.  At most 8 octaves.
    quality : {"LQ", "MQ", "HQ"}
        Which lookup: one trilinear fetch, the smoothstep-warped fetch, or eight fetches with
        quintic weights.
    signed : bool
        ``Noise_MQ`` (values in [-1, 1)) or ``Noise_MQ_unsigned`` ([0, 1)).
    uniform : bool
        Read octave k's frequency and amplitude from ``noise_octave[k]`` (declared by
        :data:`OCTAVE_UNIFORM`, values from :func:`octave_uniforms`): the text then depends on
        the number of octaves only, so a frequency slider does not recompile the shader.

    Examples
    --------
    >>> octaves_glsl([(1.0, 1.0)], signed=False)
    'Noise_MQ_unsigned(ws * 1.0, noiseVol0) * 1.0'
    """
    octaves = _check_octaves(octaves)
    name = f"Noise_{_check_quality(quality)}" + ("" if signed else "_unsigned")
    parts = []
    for k, (frequency, amplitude) in enumerate(octaves):
        if uniform:
            frequency, amplitude = f"noise_octave[{k}].x", f"noise_octave[{k}].y"
        else:
            frequency, amplitude = repr(frequency), repr(amplitude)
        where = f"ws * {frequency}" if k == 0 else f"noise_rotation({k}) * (ws * {frequency})"
        parts.append(f"{name}({where}, noiseVol{k % COUNT}) * {amplitude}")
    return "\n+ ".join(parts)


def _check_octaves(octaves) -> list[tuple[float, float]]:
    pairs = [tuple(float(x) for x in pair) for pair in octaves]
    if not 1 <= len(pairs) <= MAX_OCTAVES or any(len(p) != 2 for p in pairs):
        raise ValueError(f"octaves must be 1 to {MAX_OCTAVES} (frequency, amplitude) pairs, "
                         f"got {octaves!r}")
    for frequency, amplitude in pairs:
        if not (np.isfinite(frequency) and np.isfinite(amplitude)) or frequency <= 0:
            raise ValueError(f"each octave needs a frequency > 0 and a finite amplitude, "
                             f"got ({frequency}, {amplitude})")
    return pairs


def rotation(octave: int) -> np.ndarray:
    """The 3×3 rotation of octave ``octave`` (numpy twin of ``noise_rotation``).

    Rodrigues' formula: ``1.1 · octave`` radians around the axis (1, 2, 3)/√14; octave 0 is the
    identity.
    """
    if not is_integer(octave) or octave < 0:
        raise ValueError(f"octave must be an integer >= 0, got {octave!r}")
    return axis_rotation(np.array([1.0, 2.0, 3.0]) / np.sqrt(14.0), 1.1 * octave)


def lookup(points, volume: np.ndarray, quality: str = "MQ") -> np.ndarray:
    """Numpy twin of ``Noise_<quality>_unsigned(p, vol)`` at mip level 0.

    Parameters
    ----------
    points : array_like, shape (..., 3)
        Lookup coordinates ``p`` (x, y, z); one period is 1.0.
    volume : ndarray, shape (n, n, n) or (n, n, n, 4)
        One volume indexed ``[z, y, x]`` (channel 0 is used).
    quality : {"LQ", "MQ", "HQ"}

    Returns
    -------
    ndarray, shape (...)
        The lookup at each point, in [0, 1).
    """
    _check_quality(quality)
    volume = np.asarray(volume, np.float64)
    if volume.ndim == 4:
        volume = volume[..., 0]
    if volume.ndim != 3 or len(set(volume.shape)) != 1:
        raise ValueError(f"volume must be a cube of texels (n, n, n) or (n, n, n, 4), got "
                         f"shape {np.shape(volume)}")
    points = np.asarray(points, np.float64)
    if points.shape[-1:] != (3,):
        raise ValueError(f"points must have shape (..., 3), got {points.shape}")
    n = volume.shape[0]
    s = points * n - 0.5
    cell = np.floor(s)
    t = s - cell
    if quality == "MQ":
        t = t * t * (3.0 - 2.0 * t)
    elif quality == "HQ":
        t = t * t * t * (t * (t * 6.0 - 15.0) + 10.0)
    c = cell.astype(np.int64)
    result = np.zeros(s.shape[:-1])
    for dz in (0, 1):
        for dy in (0, 1):
            for dx in (0, 1):
                w = ((t[..., 0] if dx else 1 - t[..., 0]) * (t[..., 1] if dy else 1 - t[..., 1])
                     * (t[..., 2] if dz else 1 - t[..., 2]))
                result += w * volume[(c[..., 2] + dz) % n, (c[..., 1] + dy) % n,
                                     (c[..., 0] + dx) % n]
    return result


def octaves_numpy(ws, octaves, seed: int = 1, quality: str = "MQ", signed: bool = True):
    """Numpy twin of :func:`octaves_glsl` evaluated at world positions ``ws`` (..., 3).

    ``octaves``, ``quality`` and ``signed`` as in :func:`octaves_glsl`; ``seed`` picks the
    volumes (:func:`noise_volumes`).  Returns an array of shape ``ws.shape[:-1]``.
    """
    octaves = _check_octaves(octaves)
    volumes = noise_volumes(seed)
    ws = np.asarray(ws, np.float64)
    total = np.zeros(ws.shape[:-1])
    for k, (frequency, amplitude) in enumerate(octaves):
        p = ws * frequency
        if k:
            p = p @ rotation(k).T
        value = lookup(p, volumes[k % COUNT], quality)
        total += (2.0 * value - 1.0 if signed else value) * amplitude
    return total
