"""Checks of the students' answers for Part 1: the tangent frame (Q2) and the parallax offset (Q4).

Each check runs the student's answer, compares it with the reference on test cases, and
returns a :class:`CheckResult` (shown as "PASS" or "FAIL" plus a hint).  A check never
raises because of the answer: an exception or a GLSL compile error becomes a FAIL whose hint
quotes it, so an exercise cell runs top to bottom as shipped.
"""
from __future__ import annotations

import re

import numpy as np

from .. import gl
from ..checks import CheckResult, waiting
from .quad import tangent_frame, triangles

OFFSET_TEMPLATE = "parallax/offset_exercise.frag"
GRID = 16  # test cases per side of the offset grid


# --- Q2: tangent and bitangent in numpy ------------------------------------------------------

def _tangent_cases():
    positions, uvs = triangles()
    rng = np.random.default_rng(2)
    positions = np.concatenate([positions, rng.normal(size=(8, 3, 3))])
    uvs = np.concatenate([uvs, rng.uniform(0, 1, size=(8, 3, 2))])
    return positions, uvs


def check_tangent_frame(student) -> CheckResult:
    """Check ``student(E1, E2, dUV1, dUV2) -> (T, B)`` against Q2's formula.

    Parameters
    ----------
    student : callable
        Called with ``E1``, ``E2``, the edge vectors (3,), and ``dUV1``, ``dUV2``, the UV
        deltas (ΔU, ΔV) of those edges (2,); returns T and B, as the formula gives them (not
        normalised).  Tried on the lab's two triangles and on 8 random ones.

    Returns
    -------
    CheckResult
        PASS, or FAIL with a hint naming the usual mistake (ΔU and ΔV swapped, the sign of
        the determinant, no division by it, normalised vectors) or the exception raised.
    """
    positions, uvs = _tangent_cases()
    expected = tangent_frame(positions, uvs)
    got_t, got_b = [], []
    for p, t in zip(positions, uvs):
        e1, e2, d1, d2 = p[1] - p[0], p[2] - p[0], t[1] - t[0], t[2] - t[0]
        try:
            answer = student(e1.copy(), e2.copy(), d1.copy(), d2.copy())
            tan, bit = (np.asarray(v, dtype=np.float64) for v in answer)
        except NotImplementedError:  # the shipped placeholder
            return waiting("tangent_bitangent in the cell above is not written yet: replace its "
                           "raise line with Q2's formula for T and B, return T, B, then run the "
                           "cell again.")
        except Exception as exc:  # the student's bug, reported as a hint
            return CheckResult(False, f"your function raised {type(exc).__name__}: {exc}. "
                                      "It must return two vectors (T, B).")
        if tan.shape != (3,) or bit.shape != (3,):
            return CheckResult(False, f"T and B must be 3-vectors; got shapes {tan.shape}, "
                                      f"{bit.shape}")
        got_t.append(tan)
        got_b.append(bit)
    tan, bit = np.array(got_t), np.array(got_b)
    ref_t, ref_b = expected.tangent, expected.bitangent

    def close(a, b):
        return np.allclose(a, b, rtol=1e-6, atol=1e-6)

    if close(tan, ref_t) and close(bit, ref_b):
        return CheckResult(True, "T and B solve E1 = ΔU1·T + ΔV1·B, E2 = ΔU2·T + ΔV2·B on the "
                                 "lab's quad and on 8 random triangles.")
    if (close(tan, ref_b) or close(tan, -ref_b)) and (close(bit, ref_t) or close(bit, -ref_t)):
        return CheckResult(False, "your T is the bitangent and your B the tangent: ΔU and ΔV "
                                  "are swapped (ΔU goes with T, ΔV with B).")
    if close(tan, -ref_t) and close(bit, -ref_b):
        return CheckResult(False, "right direction, wrong sign: the determinant is "
                                  "ΔU1·ΔV2 − ΔU2·ΔV1 (in this order).")
    unit_t = ref_t / np.linalg.norm(ref_t, axis=1, keepdims=True)
    unit_b = ref_b / np.linalg.norm(ref_b, axis=1, keepdims=True)
    if close(tan, unit_t) and close(bit, unit_b):
        return CheckResult(False, "right directions, but you normalised T and B: return them as "
                                  "the formula gives them (on the lab's first triangle T = (2, 0, "
                                  "0)); the vertex shader normalises them after the model matrix.")
    det = np.array([(t[1] - t[0])[0] * (t[2] - t[0])[1] - (t[2] - t[0])[0] * (t[1] - t[0])[1]
                    for t in uvs])
    if close(tan, ref_t * det[:, None]) and close(bit, ref_b * det[:, None]):
        return CheckResult(False, "you forgot to divide by the determinant "
                                  "ΔU1·ΔV2 − ΔU2·ΔV1 (on the lab's quad it is 1, so test "
                                  "other triangles too).")
    wrong = "T and B" if not (close(tan, ref_t) or close(bit, ref_b)) else (
        "T" if not close(tan, ref_t) else "B")
    return CheckResult(False, f"{wrong} wrong. Check each term: T = (ΔV2·E1 − ΔV1·E2) / det, "
                              "B = (−ΔU2·E1 + ΔU1·E2) / det. On the lab's first triangle T should "
                              "be (2, 0, 0) and B (0, 2, 0).")


# --- Q4: the parallax offset line in GLSL ----------------------------------------------------

def offset_cases():
    """The test cases of the offset grid as numpy, as the template makes them.

    Returns
    -------
    text_coords : ndarray (GRID, GRID, 2)
    viewDir : ndarray (GRID, GRID, 3)
        Unit vectors towards the eye, tangent space.
    height : ndarray (GRID, GRID)
    """
    c = (np.arange(GRID) + 0.5) / GRID
    u, v = np.meshgrid(c, c[::-1])  # rows top to bottom, as render_pass returns them
    uv = np.stack([u, v], axis=-1)
    view = np.stack([2 * u - 1, 2 * v - 1, np.full_like(u, 0.5)], axis=-1)
    view /= np.linalg.norm(view, axis=-1, keepdims=True)
    return uv, view, u * v


def run_parallax_offset(code: str, height_scale: float = 0.1) -> np.ndarray:
    """The texture coordinates after the student's GLSL, for each case (GRID, GRID, 2).

    Parameters
    ----------
    code : str
        GLSL statements compiled into ``shaders/parallax/offset_exercise.frag``.
    height_scale : float
        The uniform's value, a finite number.

    Returns
    -------
    ndarray (GRID, GRID, 2) float64
        ``text_coords`` after the code, one test case per pixel (see :func:`offset_cases`).

    Raises
    ------
    tplib.gl.ShaderError
        When the code does not compile; the error names "your code" and its line.
    TypeError, ValueError
        When ``code`` is not a str or ``height_scale`` not a finite number.
    """
    if not isinstance(code, str):
        raise TypeError(f"the GLSL code must be a str, got {type(code).__name__}")
    if not np.isfinite(height_scale):
        raise ValueError(f"height_scale must be a finite number, got {height_scale!r}")
    return gl.call(_offset_grid, code, float(height_scale))


def _offset_grid(ctx, code, height_scale):
    prog = gl.program(ctx, vertex="common/fullscreen.vert", fragment=OFFSET_TEMPLATE,
                      snippets={"parallax_offset": code})
    gl.set_uniforms(prog, {"height_scale": height_scale})  # dropped if the code ignores it
    image = gl.fullscreen_pass(ctx, prog, (GRID, GRID), dtype="f4", depth=False)
    return image[..., :2].astype(np.float64)


def check_parallax_offset(code: str) -> CheckResult:
    """Check the student's GLSL for Q4: compute ``p`` and move ``text_coords`` by it.

    The code runs inside ``shaders/parallax/offset_exercise.frag`` where ``text_coords``
    (vec2), ``viewDir`` (vec3, tangent space, towards the eye), ``height`` (float: in the lab's
    shader the depth read from the height texture, here one test case's value) and
    ``height_scale`` (uniform float) are defined.  It is run with two values of
    ``height_scale``.

    Parameters
    ----------
    code : str
        GLSL statements: the lab's two lines (``vec2 p = ...;`` and ``text_coords = ...;``).

    Returns
    -------
    CheckResult
        PASS, or FAIL with a hint (a compile error is quoted, with the line of ``code``).
    """
    if not isinstance(code, str):
        return CheckResult(False, f"your answer must be GLSL in a str (between ''' and '''), "
                                  f"got {type(code).__name__}.")
    if not re.sub(r"//[^\n]*|/\*.*?\*/", "", code, flags=re.S).strip():  # comments only: as shipped
        return waiting("the string in the cell above holds no GLSL yet: write the lab's two "
                       "lines between its ''' marks (vec2 p = ...; then text_coords = ...;), "
                       "then run the cell again.")
    scale, other_scale = 0.1, 0.04
    try:
        got = run_parallax_offset(code, scale)
        got_other = run_parallax_offset(code, other_scale)
    except gl.ShaderError as exc:
        return CheckResult(False, f"{exc}")
    uv, view, height = offset_cases()
    h = height[..., None]
    p = view[..., :2] / view[..., 2:] * (h * scale)

    def close(x):
        return np.allclose(got, x, atol=1e-5)

    if close(uv - p):
        if not np.allclose(got_other, uv - p * (other_scale / scale), atol=1e-5):
            return CheckResult(False, f"right for height_scale = {scale} but not for "
                                      f"{other_scale}: use the uniform height_scale, not a number.")
        return CheckResult(True, "text_coords − viewDir.xy / viewDir.z · height · height_scale, "
                                 f"on {GRID * GRID} view directions and heights, for two "
                                 "values of height_scale.")
    if close(uv + p):
        return CheckResult(False, "you added the offset: the lab subtracts it (text_coords = "
                                  "text_coords - p), because the height texture holds depth "
                                  "and the eye looks into the surface.")
    if close(uv):
        return CheckResult(False, "text_coords did not change: compute p, then assign "
                                  "text_coords = text_coords - p.")
    if close(uv - view[..., :2] * (h * scale)):
        return CheckResult(False, "that is offset limiting (no division by viewDir.z); "
                                  "the lab's formula divides viewDir.xy by viewDir.z.")
    if close(uv - view[..., :2] / view[..., 2:] * scale):
        return CheckResult(False, "the offset must grow with the height read from the texture: "
                                  "multiply by (height * height_scale).")
    return CheckResult(False, "text_coords is not text_coords − viewDir.xy / viewDir.z · "
                              "(height · height_scale); largest difference "
                              f"{np.nanmax(np.abs(got - (uv - p))):.3g}.")
