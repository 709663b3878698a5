"""The density terms of the lab (Q11), each defined once: a GLSL file, a formula, a numpy twin.

Each term is a GLSL expression in ``ws`` (the world-space position) stored in
``shaders/marching_cubes/terms/<name>.glsl``; the student reads its ``formula``, the tests
compare the GPU volume with its numpy ``twin``.  :func:`compose` adds the enabled terms, each
with a weight, into the body of the ``build_density`` shader, so no shader is edited by hand
for a combination:

>>> body, twin = compose({"pillars": 1.0, "hollow_centre": 1.0})   # doctest: +SKIP
>>> volume = build_density(body, bounds=((-3, -3, -3), (3, 3, 3)), cells=64)  # doctest: +SKIP

The singularities (``1/length`` on a pillar's axis) are guarded the same way in GLSL and in
numpy: the length is clamped to :data:`GUARD` (0.001), so the density stays finite (at most
999) and no NaN or inf reaches the texture.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from tplib import gl
from tplib.validate import finite
from tplib.marching_cubes.densities import noise as _noise

GUARD = 1e-3  #: smallest length 1/length is evaluated at (the ``0.001`` of the GLSL terms)


@dataclass(frozen=True)
class Term:
    """One density term.

    Attributes
    ----------
    name : str
        The file ``shaders/marching_cubes/terms/<name>.glsl`` and the widget label.
    formula : str
        The formula as the report writes it (``p`` for ``ws``).
    twin : callable
        ``twin(ws)`` → density, numpy, for ``ws`` of shape (..., 3).
    expression : str, optional
        GLSL made from parameters (:func:`noise_term`) instead of read from the file.
    """

    name: str
    formula: str
    twin: Callable[[np.ndarray], np.ndarray]
    expression: str | None = None

    @property
    def file(self) -> str:
        """The term's GLSL file, relative to ``shaders/`` (read it with ``gl.read_shader``)."""
        return f"marching_cubes/terms/{self.name}.glsl"

    @property
    def glsl(self) -> str:
        """The GLSL expression, without its comment lines."""
        if self.expression is not None:
            return self.expression
        return _expression(gl.read_shader(self.file))


def _expression(text: str) -> str:
    lines = [line for line in text.splitlines() if line.strip() and not line.lstrip().startswith("//")]
    return "\n".join(lines)


def _inv_length(v):
    return 1.0 / np.maximum(np.linalg.norm(v, axis=-1), GUARD)


def _xy(ws):
    return ws[..., :2]


def _xz(ws):
    return ws[..., [0, 2]]


def _pillars(ws):
    return sum(_inv_length(_xy(ws) - c) - 1.0 for c in ((1, 1), (-1, 1), (-1, -1), (1, -1)))


def _helix(ws):
    z = ws[..., 2]
    return np.cos(z) * ws[..., 0] + np.sin(z) * ws[..., 1]


def _noise_twin(ws):
    return _noise.octaves_numpy(ws, [(1.0, 1.0)], seed=1, quality="MQ", signed=False)


TERMS: dict[str, Term] = {t.name: t for t in (
    Term("sphere", "1 − length(p)", lambda ws: 1.0 - np.linalg.norm(ws, axis=-1)),
    Term("cylinder", "1.5 − length(p.xz − (1, 1))",
         lambda ws: 1.5 - np.linalg.norm(_xz(ws) - (1.0, 1.0), axis=-1)),
    Term("cone", "dot((0.7, 0.3), (length(p.xz), p.y))",
         lambda ws: 0.7 * np.linalg.norm(_xz(ws), axis=-1) + 0.3 * ws[..., 1]),
    Term("pillars", "Σ over c = (±1, ±1) of 1/length(p.xy − c) − 1", _pillars),
    Term("horizontal_pillar", "1/length(p.xz − (1, −1)) − 1",
         lambda ws: _inv_length(_xz(ws) - (1.0, -1.0)) - 1.0),
    Term("hollow_centre", "−(1/length(p.xy) − 2.5)", lambda ws: -(_inv_length(_xy(ws)) - 2.5)),
    Term("helix", "dot((cos p.z, sin p.z), p.xy)", _helix),
    Term("falloff", "−length(p.xy)²", lambda ws: -np.sum(_xy(ws) ** 2, axis=-1)),
    Term("noise", "Noise_MQ_unsigned(p, noiseVol0)", _noise_twin),
)}

#: the terms of the report's composite shape, in the order the report adds them
COMPOSITE = ("pillars", "horizontal_pillar", "hollow_centre", "helix", "falloff", "noise")

#: each picture of the report's composite (Q11) as the set of enabled terms, all of weight 1
REPORT_STEPS: dict[str, tuple[str, ...]] = {
    "pillars": COMPOSITE[:2],          # four vertical pillars + the horizontal one
    "hollow_centre": COMPOSITE[:3],
    "helix": COMPOSITE[:4],
    "falloff": COMPOSITE[:5],
    "noise": COMPOSITE,
}

#: the box the shapes of Q11 are drawn in (world units; the pillars stand along z)
SHAPE_BOUNDS = ((-3.0, -3.0, -3.0), (3.0, 3.0, 3.0))

#: the report's noise line at the scale of tplib's pictures: a 64³ grid over 6 world units has
#: cells of 0.094, wider than a noise texel at frequency 1 (1/16), which would alias into
#: speckle; at frequency 0.5 a texel spans 1.3 cells
REPORT_NOISE = dict(octaves=((0.5, 1.0),), quality="MQ", signed=False)


def noise_term(octaves=((1.0, 1.0),), quality: str = "MQ", signed: bool = False,
               seed: int = 1, *, uniform: bool = False) -> Term:
    """A noise term with its own octaves (frequency, amplitude each) and lookup quality.

    The default is the report's ``Noise_MQ_unsigned(ws, noiseVol0)``.

    Parameters
    ----------
    octaves : sequence of (frequency, amplitude)
        1 to 8 pairs, frequency > 0 (see :func:`tplib.marching_cubes.densities.noise.octaves_glsl`).
    quality : {"LQ", "MQ", "HQ"}
        The lookup.
    signed : bool
        ``Noise_MQ`` (values in [-1, 1)) or ``Noise_MQ_unsigned`` ([0, 1)).
    seed : int
        Which volumes the numpy twin reads (the GPU reads those bound with
        :func:`tplib.marching_cubes.densities.noise.bind`: pass the same seed to the pass).
    uniform : bool
        Read the octaves from ``noise_octave[k]`` (values from
        :func:`tplib.marching_cubes.densities.noise.octave_uniforms`): a frequency or amplitude change
        then compiles nothing.

    Returns
    -------
    Term
        Named ``"noise"``: give it to :func:`compose` as ``noise=``.
    """
    glsl = _noise.octaves_glsl(octaves, quality, signed, uniform=uniform)
    octaves = [tuple(map(float, o)) for o in octaves]
    name = f"Noise_{quality}{'' if signed else '_unsigned'}"
    if uniform:  # no number in the text: it goes into the shader, which must not change
        formula = f"Σ over k < {len(octaves)} of a_k·{name}(R_k·p·f_k)"
    else:
        formula = " + ".join(f"{a:g}·{name}(R{k}·p·{f:g})" for k, (f, a) in enumerate(octaves))
    return Term("noise", formula,
                lambda ws: _noise.octaves_numpy(ws, octaves, seed, quality, signed), glsl)


def compose(weights: dict, noise: Term | None = None, *,
            uniform: bool = False) -> tuple[str, Callable]:
    """The GLSL body for ``build_density`` and the numpy twin of a weighted sum of terms.

    Parameters
    ----------
    weights : dict
        ``{term name or Term: weight}``; a term left out (or weight 0) is not in the shader.
    noise : Term, optional
        Replaces the ``"noise"`` term (see :func:`noise_term`).
    uniform : bool
        Read each weight from the uniform ``term_weight[i]`` (i: the term's place in
        :data:`TERMS`; declared by :data:`WEIGHT_UNIFORM`, values from
        :func:`weight_uniforms`) instead of writing it as a number: the shader then depends
        only on which terms are listed, so a weight slider does not recompile it.  Every
        listed term stays in, even at weight 0.

    Returns
    -------
    (str, callable)
        The body (``float f = 0.0; f += w * (term); ... return f;``) and ``twin(ws)``.

    Raises
    ------
    ValueError
        An unknown term name or a weight that is not a finite number.
    """
    chosen = []
    for key, weight in weights.items():
        term = key if isinstance(key, Term) else TERMS.get(key)
        if term is None:
            raise ValueError(f"unknown density term {key!r}; the terms are {', '.join(TERMS)}")
        if noise is not None and term.name == "noise":
            term = noise
        weight = _check_weight(term.name, weight)
        if uniform and term.name not in TERMS:
            raise ValueError(f"uniform weights exist for the named terms only ({', '.join(TERMS)}), "
                             f"not {term.name!r}")
        if weight != 0.0 or uniform:
            chosen.append((term, weight))
    lines = ["float f = 0.0;"]
    for term, weight in chosen:
        expression = term.glsl.replace("\n", "\n        ")
        factor = f"term_weight[{list(TERMS).index(term.name)}]" if uniform else repr(weight)
        lines.append(f"// {term.name}: {term.formula}")
        lines.append(f"f += {factor} * (\n        {expression});")
    lines.append("return f;")

    def twin(ws):
        ws = np.asarray(ws, np.float64)
        total = np.zeros(ws.shape[:-1])
        for term, weight in chosen:
            total = total + weight * term.twin(ws)
        return total

    return "\n".join(lines), twin


def _check_weight(name: str, weight) -> float:
    return finite(f"the weight of {name!r}", weight)


#: the declaration the bodies of ``compose(..., uniform=True)`` need before them
WEIGHT_UNIFORM = f"uniform float term_weight[{len(TERMS)}];"


def weight_uniforms(weights: dict) -> dict:
    """The uniform values of a body made by :func:`compose` with ``uniform=True``.

    Parameters
    ----------
    weights : dict
        ``{term name or Term: weight}`` (finite numbers); a term not listed gets 0.

    Returns
    -------
    dict
        ``{"term_weight": (w0, w1, ...)}``, one value per term of :data:`TERMS`, in order: the
        ``uniforms=`` of :func:`tplib.marching_cubes.surface_cache.surface`.
    """
    values = [0.0] * len(TERMS)
    for key, weight in weights.items():
        name = key.name if isinstance(key, Term) else key
        if name not in TERMS:
            raise ValueError(f"unknown density term {name!r}; the terms are {', '.join(TERMS)}")
        values[list(TERMS).index(name)] = _check_weight(name, weight)
    return {"term_weight": tuple(values)}


def evaluate_plane(body: str, origin, axis_u, axis_v, size: tuple[int, int], *,
                   seed: int = 1) -> np.ndarray:
    """A density body evaluated on a plane of world space (one value per pixel).

    Pixel (row i, column j) is at ``origin + (j + 0.5)/width · axis_u + (i + 0.5)/height ·
    axis_v`` (rows in GL order: row 0 at ``origin``).

    Parameters
    ----------
    body : str
        GLSL in ``ws``: statements ending with ``return ...;`` (what :func:`compose` makes).
    origin, axis_u, axis_v : 3 finite numbers each
        A corner of the plane and its two sides (world units).
    size : (int, int)
        (width, height) in pixels, 1 to 4096 each.
    seed : int
        Which noise volumes are bound as ``noiseVol0..3``.

    Returns
    -------
    ndarray, shape (height, width), float32
    """
    vectors = [np.asarray(v, np.float64).reshape(-1) for v in (origin, axis_u, axis_v)]
    if any(v.shape != (3,) or not np.all(np.isfinite(v)) for v in vectors):
        raise ValueError("origin, axis_u and axis_v must each be 3 finite numbers")
    width, height = (int(n) for n in size)
    if not (1 <= width <= 4096 and 1 <= height <= 4096):
        raise ValueError(f"size must be (width, height) from 1 to 4096, got {size!r}")
    return gl.call(_plane, body, [tuple(v) for v in vectors], (width, height), seed)


def _plane(ctx, body, vectors, size, seed):
    prog = gl.program(ctx, vertex="common/fullscreen.vert",
                      fragment="marching_cubes/tools/density_plane.frag", snippets={"density": body})
    gl.set_uniforms(prog, dict(zip(("origin", "axis_u", "axis_v"), vectors)))
    _noise.bind(ctx, prog, seed)
    image = gl.fullscreen_pass(ctx, prog, size, dtype="f4", depth=False, flip=False)
    return image[..., 0]
