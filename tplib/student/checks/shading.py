"""Exercises of Q9, Q10, Q11 and Q12, each with a check that says pass or fail and gives a hint.

The student writes GLSL into the lab's own shaders (the ``#begin snippet`` blocks, see
:mod:`tplib.student.answers`); compile errors are reported on the student's own line:

* Q10 :func:`check_edge_interpolation`  ``t`` along an edge, in ``include/vertex.glsl`` (gen_vertices).
* Q9  :func:`check_gradient_glsl`       the gradient normal, in ``include/vertex.glsl``.
* Q11 :func:`tplib.student.checks.shapes.check_density_shape`  a density, compared
  with a hidden target shape by the overlap of their solids.
* Q12 :func:`check_triplanar_blend`     the blend, in ``render.frag``, drawn on a floor, a wall
  and a slanted face.

:func:`triplanar_weights` is the blend weights in numpy (with the sharpness exponent as an
extra), for the measurements shown after Q12's check.

A check never raises on a wrong answer (the notebook cells run under nbval): it returns a
:class:`tplib.student.verdicts.CheckResult` whose text says what went wrong.
"""
from __future__ import annotations

import numpy as np

from tplib import gl
from tplib.student import answers
from tplib.student import references
from tplib.student.checks.volumes import density_volume_gl
from tplib.camera import OrbitCamera
from tplib.student.verdicts import CheckResult
from tplib.i18n import _
from tplib.validate import in_range
from tplib.marching_cubes import tables
from tplib.marching_cubes.passes.build_density import upload_volume
from tplib.marching_cubes.options import SurfaceOptions
from tplib.marching_cubes.passes.gen_vertices import VERTEX, vertices_gl
from tplib.marching_cubes.grid import make_grid
from tplib.marching_cubes.passes.render import DrawBuffers, Style, camera_view, draw_gl


# --------------------------------------------------------------------- Q12: triplanar weights
def triplanar_weights(normals, sharpness: float = 1.0) -> np.ndarray:
    """The triplanar blend weights of unit normals: ``|n|^k / Σ|n|^k`` per axis.

    Parameters
    ----------
    normals : array_like, shape (..., 3)
        Surface normals (need not be unit length; the zero vector is refused).
    sharpness : float
        The exponent k, 1 to 64.  k = 1 is the lab's ``|n.x| / (|n.x| + |n.y| + |n.z|)``;
        larger k narrows the zones where two projections blend.

    Returns
    -------
    ndarray, shape (..., 3)
        Weights of the yz, xz and xy projections (x, y, z), each in [0, 1], summing to 1.
    """
    n = np.abs(np.asarray(normals, np.float64))
    if n.shape[-1:] != (3,):
        raise ValueError(f"normals must have shape (..., 3), got {n.shape}")
    if not np.isfinite(n).all():
        raise ValueError("normals must be finite numbers (no NaN or inf)")
    if np.any(n.max(axis=-1) == 0.0):
        raise ValueError("a normal is the zero vector: it has no direction to blend by")
    sharpness = in_range("sharpness", sharpness, 1.0, 64.0)
    # divide by the largest component first: |n|^64 would underflow for small components
    w = (n / n.max(axis=-1, keepdims=True)) ** sharpness
    return w / w.sum(axis=-1, keepdims=True)


# ================================================================ the GLSL exercises
#: the surface Q9 and Q10 run on: an ellipsoid (its normal is not the radius), inside the box
ELLIPSOID = "1.0 - length(ws / vec3(1.3, 1.0, 0.7))"
ELLIPSOID_BOUNDS = ((-1.6, -1.6, -1.6), (1.6, 1.6, 1.6))
ELLIPSOID_CELLS = 20
#: the second surface Q9's check runs on (never shown to the student): normals that do not
#: come from the density (e.g. an analytic normal written for the ellipsoid) differ there
_LUMPY = ("1.0 - length(ws / vec3(0.8, 1.25, 1.1)) "
          "+ 0.12 * sin(4.0 * ws.x) * cos(3.0 * ws.y)")
#: Q9 passes when every normal is within this angle of the lab's.  Measured on the 20³
#: ellipsoid: the lab's own gradient normals are up to 0.79° from the exact analytic normal
#: (a right answer must not fail for being better than the lab), while a one-sided
#: difference is 13.2° off (whatever its step), and normalize(ws) 20° and more.
NORMAL_TOLERANCE_DEG = 2.0


#: Q9 and Q10's surfaces: the ellipsoid, and the second one of Q9 (names of the stored results)
SURFACES = {"ellipsoid": ELLIPSOID, "lumpy": _LUMPY}
#: how each question places and shades the vertices: Q9 at the edges' midpoints (no Q10 in
#: it), Q10 with face normals (no Q9 in it)
OPTIONS = {"q09": dict(interpolation="midpoint", normals="gradient"),
           "q10": dict(interpolation="linear", normals="face")}


def _grid():
    return make_grid(ELLIPSOID_BOUNDS, ELLIPSOID_CELLS,
                     texture_limit=gl.limits().max_3d_texture_size)


def _surface_vertices_gl(ctx, options, exercise, density, records):
    """(vertices of pass 3 with ``exercise`` in its blocks, the corner volume) for the
    triangle ``records`` of ``density``: pass 1 and pass 2 run without any exercise block
    (the density slice by slice, the records stored), so a check judges one answer only."""
    grid = _grid()
    volume = density_volume_gl(ctx, density, grid)
    with gl.Scope() as scope:
        texture = scope.track(upload_volume(ctx, volume))
        buffer = scope.track(ctx.buffer(np.ascontiguousarray(records).tobytes()))
        vbo, n = vertices_gl(ctx, texture, grid, buffer, len(records), options,
                             exercise=exercise)
        if vbo is None:
            return np.zeros(0, VERTEX), volume
        scope.track(vbo)
        return gl.read_records(vbo, n, VERTEX), volume


def measure_vertices(question: str, code: str, records: dict) -> dict:
    """Q9's or Q10's stored results: pass 3's vertices with ``code`` in the question's block,
    on each of :data:`SURFACES` (Q10: the ellipsoid only), for its triangle ``records``
    (``{surface: records}``, what pass 2 gives; ``tools/make_references.py`` stores them with
    the key's vertices)."""
    block = "gradient_normal" if question == "q09" else "edge_interpolation"
    field = "normal" if question == "q09" else "position"
    options = SurfaceOptions(**OPTIONS[question])
    out = {}
    for surface in (SURFACES if question == "q09" else ["ellipsoid"]):
        vertices, _volume = gl.call(_surface_vertices_gl, options, {block: code},
                                    SURFACES[surface], records[surface])
        out[f"records_{surface}"] = records[surface]
        out[f"{field}_{surface}"] = vertices[field]
    return out


def _edge_t(vertices, records, volume):
    """Along which fraction of its edge each vertex lies (from the edge's lower corner a),
    and that edge's corner densities (da, db)."""
    grid = make_grid(ELLIPSOID_BOUNDS, ELLIPSOID_CELLS, texture_limit=gl.limits().max_3d_texture_size)
    corner = np.array(tables.CORNERS)
    edges = np.array(tables.EDGE_CORNERS)
    cell = np.repeat(records["cell"], 3, axis=0)
    edge = records["edges"].reshape(-1)
    a = cell + corner[edges[edge, 0]]
    b = cell + corner[edges[edge, 1]]
    local = (vertices["position"] - np.array(grid.lo)) / np.array(grid.spacing)
    t = np.sum((local - a) * (b - a), axis=-1)
    da, db = volume[tuple(a.T)], volume[tuple(b.T)]
    return t, da, db


def _run_on_ellipsoid(question: str, block: str, code, *, surface: str = "ellipsoid"):
    """Pass 3 on the ellipsoid (or ``surface``) with the student's ``code`` in ``block``:
    ``(yours, lab, records, volume)`` (the lab's vertices stored, only the measured field
    filled), or the CheckResult that ends the check (the untouched cell, code that does not
    compile, a different vertex count)."""
    early = answers.unrunnable(question, code)
    if early is not None:
        return early
    stored = references.results(question)
    records = stored[f"records_{surface}"]
    options = SurfaceOptions(**OPTIONS[question])
    got, error = answers.run_gl(_surface_vertices_gl, options, {block: code},
                                SURFACES[surface], records)
    if error is not None:
        return error
    yours, volume = got
    field = "normal" if question == "q09" else "position"
    lab = np.zeros(len(stored[f"{field}_{surface}"]), VERTEX)
    lab[field] = stored[f"{field}_{surface}"]
    if len(yours) != len(lab):
        return CheckResult(False, _("{n} vertices where the lab makes {lab}.").format(
            n=len(yours), lab=len(lab)))
    return yours, lab, records, volume


def _q10_report() -> str:
    """What Q10's PASS adds: the report's formula, quoted, and what is wrong with it (without
    the answer: the PASS holds none)."""
    return _(
        "Le rapport dit : « Interpolation = v_0 + (v_1 − v_0) · l_0 / (l_0 − l_1) […] Avec l_0 et "
        "l_1, la distance respective entre notre point et les angles v_0 et v_1. »\n"
        "En réalité : v_0 et v_1 sont les sommets de l'arête, pas des « angles ». Avec des "
        "distances, toutes deux positives, l_0 / (l_0 − l_1) sort de [0, 1] (la mesure du "
        "notebook) : le point quitterait l'arête ; votre t, lui, y reste.")


def check_edge_interpolation(code) -> CheckResult:
    """Check the student's GLSL for Q10: where along an edge the vertex goes.

    The code replaces the ``edge_interpolation`` block of ``include/vertex.glsl`` (pass 3,
    gen_vertices), where ``da`` and ``db`` (floats, the densities at the edge's two corners
    ``a`` and ``b``, of opposite signs) and ``float t`` (0.5 before it) are defined; it must set
    ``t``, the fraction of the edge from ``a``.  Run on a surface of 20³ cells, the vertices
    are compared with the lab's (stored).

    Returns
    -------
    CheckResult
        PASS, or FAIL saying how far the vertices are and what is wrong
        with them, or the compile error on your line.
    """
    got = _run_on_ellipsoid("q10", "edge_interpolation", code)
    if isinstance(got, CheckResult):
        return got
    yours, lab, records, volume = got
    spacing = (ELLIPSOID_BOUNDS[1][0] - ELLIPSOID_BOUNDS[0][0]) / ELLIPSOID_CELLS
    worst = float(np.abs(yours["position"] - lab["position"]).max()) / spacing
    if worst < 1e-4:
        return answers.passed(
            "q10", _("all {n} vertices of the ellipsoid where the lab puts them: where the "
                     "density, linear along the edge, crosses 0.").format(n=len(lab)),
            answer=_q10_report())
    t, da, db = _edge_t(yours, records, volume)
    right = da / (da - db)
    misconception = ("midpoint" if np.allclose(t, 0.5, atol=1e-4) else
                     "one_minus_t" if np.allclose(t, 1.0 - right, atol=1e-4) else
                     "t_off_the_edge" if np.any(t < -1e-4) or np.any(t > 1 + 1e-4) else None)
    if np.allclose(t, 0.5, atol=1e-4):
        hint = _("t is 0.5 on every edge: the midpoint, the jagged sphere of Q10. Where along the "
                 "edge the surface crosses depends on da and db")
    elif np.allclose(t, 1.0 - right, atol=1e-4):
        hint = _("you get 1 − t: t is measured from corner a, so it is small when da is close "
                 "to 0")
    elif np.any(t < -1e-4) or np.any(t > 1 + 1e-4):
        hint = _("t goes from {lo:.3g} to {hi:.3g}: the vertex leaves its edge. da and db have "
                 "opposite signs: look at the signs in your formula, which must give a t in "
                 "[0, 1] for every such pair").format(lo=t.min(), hi=t.max())
    else:
        hint = _("t is off by up to {off:.3g}. Take the density as linear along the edge, from "
                 "da at a to db at b: at which t is it 0?").format(off=np.abs(t - right).max())
    return CheckResult(False, _("vertices up to {worst:.3g} cells from the lab's.\nhint: "
                                "{hint}.").format(worst=worst, hint=hint),
                       misconception=misconception)


def _q9_report() -> str:
    """What Q9's PASS adds: the « En réalité » of notebook 04's box on the report's last line,
    without the answer (the PASS holds none)."""
    return _(
        "En réalité : pour la densité 1 − length(ws), positive à l'intérieur, la densité croît vers "
        "le centre : le gradient pointe vers l'intérieur et normalize(grad) est la normale "
        "rentrante (la mesure du notebook : cosinus −1 avec le rayon) ; vos normales, elles, "
        "sortent.")


def _normal_angles(got):
    """``(angles in degrees, lengths)`` of the student's normals against the lab's, or the
    FAIL of normals that are zero or not a number."""
    yours, lab = got[0]["normal"].astype(np.float64), got[1]["normal"].astype(np.float64)
    length = np.linalg.norm(yours, axis=-1)
    with np.errstate(all="ignore"):
        cosine = np.clip(np.sum(yours * lab, axis=-1) / length, -1.0, 1.0)
    if not np.isfinite(cosine).all():
        return CheckResult(False, _("some normals are zero or not a number: normalising a zero "
                                    "vector gives NaN. Does every axis of your gradient get "
                                    "its own difference of densities?"))
    return np.degrees(np.arccos(cosine)), length, yours, lab


def check_gradient_glsl(code) -> CheckResult:
    """Check the student's GLSL for Q9: the normal from the gradient of the density.

    The code is the body of ``vec3 gradient_normal(vec3 ws)`` in ``include/vertex.glsl`` (pass 3),
    after ``vec3 h = gradient_step * spacing;`` (the step, world units per axis); it can call
    ``float sample_density(vec3 p)`` (the density texture, trilinear) and must ``return`` the
    unit outward normal.  Run on two surfaces (an ellipsoid, positive inside, and another),
    at the midpoints of the edges, the normals are compared with the lab's (stored).

    Returns
    -------
    CheckResult
        PASS, or FAIL saying how far the normals are and where, or the
        compile error on your line.
    """
    got = _run_on_ellipsoid("q09", "gradient_normal", code)
    if isinstance(got, CheckResult):
        return got
    measured = _normal_angles(got)
    if isinstance(measured, CheckResult):
        return measured
    angles, length, yours, lab = measured
    if np.median(angles) > 171.9:  # cos < −0.99
        return CheckResult(False, _("the normals point inward, into the solid. Which way does "
                                    "the density grow, given that it is positive inside, and "
                                    "which way does its gradient point? The exercise asks for "
                                    "the normal that points out."), misconception="points_inward")
    worst = float(angles.max())
    if worst > NORMAL_TOLERANCE_DEG:
        # which component of the unit normal is furthest from the lab's: the axis to look at
        unit = yours / np.where(length > 0, length, 1.0)[:, None]
        axis = "xyz"[int(np.argmax(np.abs(unit - lab).mean(axis=0)))]
        return CheckResult(False, _(
            "the normals are up to {worst:.2f}° from the lab's (mean {mean:.2f}°), most in "
            "their {axis} component.\nhint: on each axis, where are your samples of the "
            "density, and on which sides of ws? A difference on one side only is exact to "
            "first order only (see answers.hint(\"q09\", 3)).").format(
                worst=worst, mean=angles.mean(), axis=axis))
    if not np.allclose(length, 1.0, atol=1e-3):
        return CheckResult(False, _("the right directions, but lengths from {lo:.3g} to "
                                    "{hi:.3g}: the lighting takes a unit normal, normalise "
                                    "it.").format(lo=length.min(), hi=length.max()),
                           misconception="not_normalised")
    # the same code on a second surface: normals that do not come from the density differ
    other = _run_on_ellipsoid("q09", "gradient_normal", code, surface="lumpy")
    measured = other if isinstance(other, CheckResult) else _normal_angles(other)
    if isinstance(measured, CheckResult):
        return measured
    if float(measured[0].max()) > NORMAL_TOLERANCE_DEG:
        return CheckResult(False, _(
            "right on the ellipsoid, but up to {worst:.1f}° from the lab's on another surface "
            "the check also draws: your normals do not follow the density. Your code must "
            "work for every density, through sample_density.").format(
                worst=float(measured[0].max())), misconception="not_from_the_density")
    return answers.passed("q09", _("{n} normals of the ellipsoid within {worst:.1e}° of the "
                                   "lab's, unit length, outward, and right on a second "
                                   "surface too.").format(n=len(lab), worst=worst),
                          answer=_q9_report())


# ------------------------------------------------------------ Q12: the triplanar blend in GLSL
#: the faces Q12's check draws: (name, unit normal, camera yaw and pitch looking at it).  The
#: slope's normal has components of both signs, so the report's signed weights
#: n / (n.x + n.y + n.z) leave [0, 1] there and fail.
TRIPLANAR_FACES = (
    ("floor (normal +z)", (0.0, 0.0, 1.0), 0.0, 0.0),
    ("wall (normal −x)", (-1.0, 0.0, 0.0), -90.0, 0.0),
    ("slope (normal (−0.6, 0.8, 0))", (-0.6, 0.8, 0.0), -90.0, 53.13),
)


def _face(normal):
    """Two triangles of :data:`VERTEX`: a 2 × 2 square through (0.3, 0.2, 0.1), facing
    ``normal``."""
    n = np.asarray(normal, np.float64)
    u = np.cross(n, (0.0, 0.0, 1.0) if abs(n[2]) < 0.9 else (1.0, 0.0, 0.0))
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    centre = np.array([0.3, 0.2, 0.1])
    quad = [centre + a * u + b * v for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    data = np.zeros(6, VERTEX)
    data["position"] = [quad[i] for i in (0, 1, 2, 0, 2, 3)]
    data["normal"] = n
    data["occlusion"] = 1.0
    return data


#: two bodies of the lab's helper triplanar_weights that the check swaps in while it runs the
#: student's blend: code that uses the helper (called, through a macro or a function of its
#: own) draws two different pictures, code that works the weights out draws the same one
_POISONED_WEIGHTS = ("return vec3(1.0, 0.0, 0.0);", "return vec3(0.0, 0.5, 0.5);")


def _triplanar_pictures_gl(ctx, exercises, size=48):
    """For each face of :data:`TRIPLANAR_FACES`, the picture drawn with each of
    ``exercises`` (snippets of render.frag)."""
    pictures = []
    for _name, normal, yaw, pitch in TRIPLANAR_FACES:
        data = _face(normal)
        lo, hi = data["position"].min(axis=0), data["position"].max(axis=0)
        view = camera_view(OrbitCamera(yaw, pitch), lo, hi, (size, size))
        row = []
        for exercise in exercises:
            with gl.Scope() as scope:
                vbo = scope.track(ctx.buffer(data.tobytes()))
                row.append(draw_gl(ctx, scope, DrawBuffers(vbo, None, len(data)), view,
                                   (size, size), Style("triplanar", texture_scale=0.7),
                                   exercise=exercise).astype(np.float64) / 255.0)
        pictures.append(row)
    return pictures


def measure_triplanar_blend(code: str) -> dict:
    """Q12's stored results: each face of :data:`TRIPLANAR_FACES` drawn with ``code`` (what
    ``tools/make_references.py`` stores for the key's lines), as bytes."""
    (pictures,) = zip(*gl.call(_triplanar_pictures_gl, [{"triplanar_blend": code}]))
    return {"pictures": np.rint(np.stack(pictures) * 255.0).astype(np.uint8)}


def check_triplanar_blend(code) -> CheckResult:
    """Check the student's GLSL for Q12: the triplanar blend of the rock texture.

    The code replaces the ``triplanar_blend`` block of ``render.frag`` (pass 4), the body of
    ``vec3 surface_colour(vec3 n)``: ``n`` (the unit normal), ``p`` (the position in texture
    tiles) and ``sampler2D surface_texture`` are defined; it must ``return`` the colour.  A
    floor, a wall facing −x and a slope are drawn with it and compared with the lab's pictures
    (stored).

    Returns
    -------
    CheckResult
        PASS, or FAIL naming the faces that differ and what to look at
        there, a call to the lab's ``triplanar_weights``, or the compile error on your line.
    """
    early = answers.unrunnable("q12", code)
    if early is not None:
        return early
    exercises = [{"triplanar_blend": code, "triplanar_weights": body}
                 for body in _POISONED_WEIGHTS]
    drawn, error = answers.run_gl(_triplanar_pictures_gl, exercises)
    if error is not None:
        return error
    lab = references.results("q12")["pictures"].astype(np.float64) / 255.0
    pictures = [[*row, reference] for row, reference in zip(drawn, lab)]
    if any(np.any(row[0] != row[1]) for row in pictures):  # judged on what it does
        return CheckResult(False, _("your code calls triplanar_weights (by its name, through a "
                                    "macro or a function of yours), the lab's own weights, "
                                    "which this check replaces: the exercise is to work the "
                                    "three weights out from n yourself."))
    wrong = []
    for (name, *_face_view), (yours, _other, lab) in zip(TRIPLANAR_FACES, pictures):
        difference = np.abs(yours[..., :3] - lab[..., :3])
        if difference.mean() > 1.0 / 255 or difference.max() > 12.0 / 255:
            brighter = (yours[..., :3] - lab[..., :3]).mean()
            wrong.append((name, difference.mean(), brighter))
    if not wrong:
        return answers.passed("q12", _("the floor, the wall facing −x and the slope look as "
                                       "the lab draws them."), answer=_q12_report())
    names = [w[0] for w in wrong]
    said = "; ".join(_("{face}: off by {off:.0f}/255 on average").format(face=n, off=m * 255)
                     for n, m, _b in wrong)
    if names == [TRIPLANAR_FACES[2][0]]:
        hint = (_("only the slope differs, where two weights are not 0, and it is brighter: the "
                  "three projections add up to more light than one texture has. Look at what "
                  "your weights add up to there, and at their signs, with a normal that points "
                  "down one axis and up another") if wrong[0][2] > 0 else
                _("only the slope differs, where two weights are not 0, and it is darker: how "
                  "much of each projection does it take? Look at your weights there, and at their "
                  "signs, with a normal that points down one axis and up another"))
    elif TRIPLANAR_FACES[1][0] in names and TRIPLANAR_FACES[0][0] not in names:
        hint = _("the wall faces −x: a face looking down an axis uses that axis' projection "
                 "as much as one looking up it")
    else:
        hint = _("on a face looking straight along one axis only that axis' weight is not 0: "
                 "which projection shows such a face without stretching it?")
    return CheckResult(False, _("{said}.\nhint: {hint}.").format(said=said, hint=hint))


def _q12_report() -> str:
    """What Q12's PASS adds: the « En réalité » of notebook 06's box on the report's prose
    weights, without the answer (the PASS holds none)."""
    return _(
        "En réalité : avec les composantes signées, une face tournée vers −x seule reçoit encore "
        "(1, 0, 0) : −1 / −1 = 1. Les poids sortent de [0, 1] dès que les signes se mélangent : "
        "n = (−0.6, 0.8, 0) donne (−3, 4, 0), et quand n.x + n.y + n.z passe près de 0 ils "
        "explosent : le check de Q12 rejette les poids signés sur la pente, que vos poids "
        "passent.")
