"""Checks of the students' answers for Part 1: Q1 the normal map decoded and lit (GLSL, in
``quad.frag``), Q2 the tangent frame (numpy), Q3 the values each varying takes on a tilted quad, Q4 the parallax
offset (GLSL).

Each check runs the student's answer, compares it with the reference on test cases, and
returns a :class:`CheckResult` (shown as "PASS" or "FAIL" plus a hint).  A check never
raises because of the answer: an exception or a GLSL compile error (on the student's own line)
becomes a FAIL whose hint quotes it, so an exercise cell runs top to bottom as shipped; the
untouched cell gets :func:`tplib.student.answers.waiting`.  The reference is never the key's code:
each check compares with the key's results stored in the wheel (:mod:`tplib.student.references`,
made by ``tools/make_references.py`` with the ``measure_*`` functions here), and its PASS holds
no answer.
"""
from __future__ import annotations

import sys

import numpy as np

from tplib import gl
from tplib.student import answers
from tplib.student import references
from tplib.student.verdicts import CheckResult
from tplib.i18n import N_, _
from tplib.validate import finite
from tplib.parallax.quad import tangent_frame, triangles
from tplib.parallax.renderer import QuadView, _defaults, _draw, _params


# --- Q1: the normal map, decoded and lit, in GLSL --------------------------------------------

#: the views Q1's check draws: the quad turned by the model matrix (so that world and tangent
#: space differ) under two lights
NORMAL_VIEWS = (
    dict(view=QuadView(rotation=60.0, light=(1.2, 0.4, 0.8), camera_yaw=20.0,
                       camera_pitch=-15.0)),
    dict(view=QuadView(rotation=-35.0, light=(-1.0, -0.9, 0.5), camera_yaw=-10.0,
                       camera_pitch=25.0)),
)
NORMAL_SIZE = 96

# what typical wrong answers draw, to name the mistake (the right lines are in quad.frag); each
# hint names what went wrong and where to look, never the lines that fix it
_NORMAL_MISTAKES = {
    N_("your normals all lean the same way, towards (1, 1, 1): texture() gives the colour, each "
       "channel in 0..1, not the vector it encodes. How was a component in −1..1 written as a "
       "byte (hint 2)?"):
        "vec3 n = normalize(texture(normal_tex, uv).rgb);\n"
        "colour = phong(base, n, light_dir, view_dir, 32.0);",
    N_("your light and your normal are in different spaces: the normal map's normals are in "
       "tangent space, and light_pos and vf_frag_pos are not (Q3's question). Which of the "
       "vectors defined above the exercise are in tangent space?"):
        "vec3 n = normalize(texture(normal_tex, uv).rgb * 2.0 - 1.0);\n"
        "colour = phong(base, n, normalize(light_pos - vf_frag_pos), view_dir, 32.0);",
    N_("your decoded normals are a little shorter than 1 (filtering and 8-bit rounding shorten "
       "them), so the lighting is a little dim: phong takes directions of length 1"):
        "vec3 n = texture(normal_tex, uv).rgb * 2.0 - 1.0;\n"
        "colour = phong(base, n, light_dir, view_dir, 32.0);",
}


#: the misconception each of :data:`_NORMAL_MISTAKES` is, in order (teacher/notes/q01.md)
_NORMAL_MISCONCEPTIONS = ("no_decode", "light_in_world_space", "normal_not_normalised")


def _normal_pictures_gl(ctx, codes):
    out = []
    for view in NORMAL_VIEWS:
        params = _params(**{**_defaults(), "mode": "normal",
                                    "size": NORMAL_SIZE, **view})
        # clipped to 0..1, what the screen shows: a wrong answer's light can overflow far past 1
        out.append([np.clip(_draw(ctx, params, "f4", None if code is None else
                                          {"normal_lighting": code})[..., :3], 0.0, 1.0
                            ).astype(np.float64)
                    for code in codes])
    return out


def measure_normal_lighting(code: str) -> dict:
    """Q1's stored results: the turned quad drawn with ``code`` in each of :data:`NORMAL_VIEWS`
    (what ``tools/make_references.py`` stores for the key's lines)."""
    (pictures,) = zip(*gl.call(_normal_pictures_gl, [code]))
    return {"pictures": np.stack(pictures).astype(np.float16)}


def _same_picture(a, b) -> bool:
    difference = np.abs(a - b)
    return difference.mean() < 1.5 / 255 and np.quantile(difference, 0.995) < 12.0 / 255


def check_normal_lighting(code) -> CheckResult:
    """Check the student's GLSL for Q1: decode the normal map and light the fragment.

    The code replaces the ``normal_lighting`` block of ``shaders/parallax/quad.frag`` (the
    modes that read the normal map), where ``uv`` (the texture coordinates), ``base`` (the
    colour map's colour), ``normal_tex`` (the normal map's sampler), ``light_dir`` and
    ``view_dir`` (unit vectors towards the light and the eye, tangent space), ``light_pos`` and
    ``vf_frag_pos`` (in another space, Q3's question) and
    ``phong(base, n, l, v, shininess)`` are defined; it must
    set ``vec3 colour`` (declared before it).  The quad, turned by the model matrix, is drawn
    under two lights with it, and compared with the lab's pictures (stored).

    Returns
    -------
    CheckResult
        PASS, or FAIL naming the mistake (the colour not decoded, the
        light in the wrong space, the normal not of length 1) or the compile error on your
        line.
    """
    early = answers.unrunnable("q01", code)
    if early is not None:
        return early
    codes = [code, *_NORMAL_MISTAKES.values()]
    drawn, error = answers.run_gl(_normal_pictures_gl, codes)
    if error is not None:
        return error
    lab = references.results("q01")["pictures"].astype(np.float64)
    pictures = [[view[0], reference, *view[1:]] for view, reference in zip(drawn, lab)]
    if all(_same_picture(view[0], view[1]) for view in pictures):
        return answers.passed("q01", _("the turned quad, under two lights, is shaded as the lab "
                                       "shades it: the bevels catch the light on the side facing "
                                       "it (shading, not a cast shadow)."))
    for k, hint in enumerate(_NORMAL_MISTAKES, start=2):
        if all(_same_picture(view[0], view[k]) for view in pictures):
            return CheckResult(False, _("your picture is not the lab's.\nhint: {hint}.").format(
                hint=_(hint)), misconception=_NORMAL_MISCONCEPTIONS[k - 2])
    worst = max(float(np.abs(view[0] - view[1]).mean()) for view in pictures)
    return CheckResult(False, _(
        "your picture differs from the lab's by {worst:.0f}/255 on average.\nhint: the normal "
        "comes from normal_tex at uv, as a colour to turn back into a unit vector; the lighting "
        "is phong, with vectors all in tangent space.").format(worst=worst * 255))


OFFSET_TEMPLATE = "parallax/offset_exercise.frag"
GRID = 16  # test cases per side of the offset grid


# --- Q2: tangent and bitangent in numpy ------------------------------------------------------

def _tangent_cases():
    positions, uvs = triangles()
    rng = np.random.default_rng(2)
    positions = np.concatenate([positions, rng.normal(size=(8, 3, 3))])
    uvs = np.concatenate([uvs, rng.uniform(0, 1, size=(8, 3, 2))])
    return positions, uvs


def _watching_reference(student, *args):
    """``(student(*args), True if tangent_frame ran during the call)``: tplib's own numpy
    twin of Q2 is the answer, so calling it is copying, not writing."""
    reference, seen, previous = tangent_frame.__code__, [], sys.getprofile()

    def profile(frame, event, arg):
        if event == "call" and frame.f_code is reference:
            seen.append(True)

    sys.setprofile(profile)
    try:
        answer = student(*args)
    finally:
        sys.setprofile(previous)
    return answer, bool(seen)


def measure_tangent_frame(function) -> dict:
    """Q2's stored results: T and B of ``function(E1, E2, dUV1, dUV2)`` on each test case
    (what ``tools/make_references.py`` stores for the key's function)."""
    positions, uvs = _tangent_cases()
    pairs = [function(p[1] - p[0], p[2] - p[0], t[1] - t[0], t[2] - t[0])
             for p, t in zip(positions, uvs)]
    return {name: np.array([np.asarray(pair[k], dtype=np.float64) for pair in pairs])
            for k, name in enumerate(("T", "B"))}


def _reference_frames():
    """The lab's T and B on each test case (stored): two arrays (n, 3)."""
    stored = references.results("q02")
    return stored["T"], stored["B"]


def _student_frames(student, positions, uvs):
    """``(T, B, None)`` of the student's function on each case, or ``(None, None, verdict)``
    when it cannot be judged (not written, raised, copied tplib's own, wrong shape)."""
    got_t, got_b = [], []
    for p, t in zip(positions, uvs):
        e1, e2, d1, d2 = p[1] - p[0], p[2] - p[0], t[1] - t[0], t[2] - t[0]
        try:
            answer, copied = _watching_reference(student, e1.copy(), e2.copy(), d1.copy(),
                                                 d2.copy())
            if copied:
                return None, None, CheckResult(False, _(
                    "your function calls px.tangent_frame, tplib's own answer to Q2: write T "
                    "and B from the equations, with E1, E2, dUV1 and dUV2."))
            if answer is None:
                return None, None, CheckResult(False, _("your function returned None: end it "
                                                        "with return T, B."),
                                               misconception="returned_none")
            tan, bit = (np.asarray(v, dtype=np.float64) for v in answer)
        except NotImplementedError:  # the shipped stub
            return None, None, answers.waiting("q02")
        except Exception as exc:  # the student's bug, reported as a hint
            return None, None, CheckResult(False, _(
                "your function raised {kind}: {error}. It must return two vectors (T, B)."
            ).format(kind=type(exc).__name__, error=exc))
        if tan.shape != (3,) or bit.shape != (3,):
            return None, None, CheckResult(False, _(
                "T and B must be 3-vectors; got shapes {t}, {b}").format(t=tan.shape,
                                                                         b=bit.shape))
        got_t.append(tan)
        got_b.append(bit)
    return np.array(got_t), np.array(got_b), None


def check_tangent_frame(student) -> CheckResult:
    """Check ``student(E1, E2, dUV1, dUV2) -> (T, B)`` against the lab's T and B (stored).

    Parameters
    ----------
    student : callable
        Called with ``E1``, ``E2``, the edge vectors (3,), and ``dUV1``, ``dUV2``, the UV
        deltas (ΔU, ΔV) of those edges (2,); returns T and B, as the equations give them (not
        normalised).  Tried on the lab's two triangles and on 8 random ones.

    Returns
    -------
    CheckResult
        PASS, or FAIL with a hint naming the usual mistake (ΔU and ΔV
        swapped, the sign of the determinant, no division by it, normalised vectors), the
        exception raised, or that the function calls :func:`tangent_frame`.
    """
    if answers.untouched(student):
        return answers.waiting("q02")
    if not callable(student):
        return CheckResult(False, _("your answer must be a function (E1, E2, dUV1, dUV2) -> "
                                    "(T, B), got {kind}.").format(kind=type(student).__name__))
    positions, uvs = _tangent_cases()
    tan, bit, verdict = _student_frames(student, positions, uvs)
    if verdict is not None:
        return verdict
    ref_t, ref_b = _reference_frames()

    def close(a, b):
        return np.allclose(a, b, rtol=1e-6, atol=1e-6)

    if close(tan, ref_t) and close(bit, ref_b):
        return answers.passed("q02", _("T and B solve E1 = ΔU1·T + ΔV1·B, E2 = ΔU2·T + ΔV2·B on "
                                       "the lab's quad and on 8 random triangles."))
    if (close(tan, ref_b) or close(tan, -ref_b)) and (close(bit, ref_t) or close(bit, -ref_t)):
        return CheckResult(False, _("your T is the bitangent and your B the tangent: ΔU and ΔV "
                                    "are swapped (ΔU goes with T, ΔV with B)."),
                           misconception="uv_swapped")
    if close(tan, -ref_t) and close(bit, -ref_b):
        return CheckResult(False, _("right direction, wrong sign: your T and B point backwards. "
                                    "Look at the order of the two products in your "
                                    "determinant."), misconception="determinant_sign")
    unit_t = ref_t / np.linalg.norm(ref_t, axis=1, keepdims=True)
    unit_b = ref_b / np.linalg.norm(ref_b, axis=1, keepdims=True)
    if close(tan, unit_t) and close(bit, unit_b):
        return CheckResult(False, _(
            "right directions, but you normalised T and B: return them as the equations give "
            "them (on the lab's first triangle T = (2, 0, 0)); the vertex shader normalises "
            "them after the model matrix."), misconception="normalised")
    det = np.array([(t[1] - t[0])[0] * (t[2] - t[0])[1] - (t[2] - t[0])[0] * (t[1] - t[0])[1]
                    for t in uvs])
    if close(tan, ref_t * det[:, None]) and close(bit, ref_b * det[:, None]):
        return CheckResult(False, _("you forgot to divide by the determinant of the 2 × 2 "
                                    "system (on the lab's quad it is 1, so test other "
                                    "triangles too)."), misconception="no_determinant")
    wrong = "T and B" if not (close(tan, ref_t) or close(bit, ref_b)) else (
        "T" if not close(tan, ref_t) else "B")
    return CheckResult(False, _(
        "{wrong} wrong. Check that your T and B solve E1 = ΔU1·T + ΔV1·B and E2 = ΔU2·T + "
        "ΔV2·B: on the lab's first triangle T should be (2, 0, 0) and B (0, 2, 0); write the "
        "2 × 2 system as a matrix and invert it.").format(wrong=wrong))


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
    return gl.call(_offset_grid, code, finite("height_scale", height_scale))


def _offset_grid(ctx, code, height_scale):
    prog = gl.program(ctx, vertex="common/fullscreen.vert", fragment=OFFSET_TEMPLATE,
                      snippets={"parallax_offset": code})
    gl.set_uniforms(prog, {"height_scale": height_scale})  # dropped if the code ignores it
    image = gl.fullscreen_pass(ctx, prog, (GRID, GRID), dtype="f4", depth=False)
    return image[..., :2].astype(np.float64)


#: the two values of height_scale Q4's check runs with
SCALES = (0.1, 0.04)


def measure_parallax_offset(code: str) -> dict:
    """Q4's stored results: the texture coordinates after ``code`` on the grid of cases, for
    each of :data:`SCALES` (what ``tools/make_references.py`` stores for the key's lines)."""
    return {"offset": run_parallax_offset(code, SCALES[0]),
            "offset_other": run_parallax_offset(code, SCALES[1])}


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
    early = answers.unrunnable("q04", code)
    if early is not None:
        return early
    scale, other_scale = SCALES
    try:
        got = run_parallax_offset(code, scale)
        got_other = run_parallax_offset(code, other_scale)
    except gl.ShaderError as exc:
        return CheckResult(False, f"{exc}")
    uv, view, height = offset_cases()
    h = height[..., None]
    stored = references.results("q04")
    lab = stored["offset"]
    p = uv - lab  # the lab's shift of each case

    def close(x):
        return np.allclose(got, x, atol=1e-5)

    if close(lab):
        if not np.allclose(got_other, stored["offset_other"], atol=1e-5):
            return CheckResult(False, _("right for height_scale = {scale} but not for {other}: "
                                        "your offset must follow the uniform height_scale, not "
                                        "a number.").format(scale=scale, other=other_scale))
        return answers.passed("q04", _("your offset is the lab's on {n} view directions and "
                                       "heights, for two values of height_scale.").format(
            n=GRID * GRID))
    # each FAIL says what the offset does wrong, in the lesson's terms, never the fix
    if close(uv + p):
        return CheckResult(False, _(
            "your offset moves the point the pixel reads the wrong way. The eye's ray goes down "
            "into the surface, away from the eye: which way along the surface does it travel, "
            "compared with viewDir.xy, which points towards the eye?"),
            misconception="offset_added")
    if close(uv):
        return CheckResult(False, _(
            "text_coords did not change: your lines must move text_coords by the offset."))
    if close(uv - view[..., :2] * (h * scale)):
        return CheckResult(False, _(
            "your offset points the right way but does not grow enough at a grazing view. Draw "
            "the ray in the plane of the normal and viewDir: going down to the depth "
            "height * height_scale, how far does it travel sideways when it is nearly parallel "
            "to the surface?"), misconception="no_division_by_z")
    if close(uv - p / h):
        return CheckResult(False, _(
            "your offset is the same on the tile faces (depth 0) as in the grout (depth 1): how "
            "deep does the ray go before the pixel reads the texture?"),
            misconception="height_missing")
    return CheckResult(False, _("your text_coords are not the lab's: the largest difference, "
                                "over the {n} cases, is {worst:.3g} (texture units).\nhint: run "
                                "the hint cell below, one hint at a time.").format(
        n=GRID * GRID, worst=np.nanmax(np.abs(got - lab))))


# --- Q3: the space of each varying ------------------------------------------------------------

#: the varyings of ``quad.vert`` Q3 asks about
VARYINGS = ("vf_text_coords", "vf_frag_pos", "vf_tangent_light_pos", "vf_tangent_view_pos",
            "vf_tangent_frag_pos")
#: how Q3's quad is tilted in its own (object) space, so that its tangent frame T, B, N is not
#: the object's axes x, y, z: (axis, degrees)
TILT = ((1.0, 1.0, 0.0), 40.0)
#: its model matrix: turned by 50° about z after 20° about x, then moved
MODEL_TURN, MODEL_MOVE = ((-20.0, 50.0)), (0.4, -0.3, 0.2)
#: the light and the eye, world space
LIGHT, EYE = (1.2, 0.8, 1.5), (-0.5, -1.0, 2.6)
#: which vertex of the quad's six Q3 asks about
VERTEX_INDEX = 2


def _model() -> np.ndarray:
    from tplib.camera import axis_rotation

    about_x, about_z = (np.radians(a) for a in MODEL_TURN)
    m = np.eye(4)
    m[:3, :3] = axis_rotation((0, 0, 1), about_z) @ axis_rotation((1, 0, 0), about_x)
    m[:3, 3] = MODEL_MOVE
    return m


def tilted_mesh() -> np.ndarray:
    """The lab's quad tilted in object space by :data:`TILT`: its six vertices with positions,
    normals and the frame of Q2's formula (:func:`tangent_frame`) recomputed, so that T, B, N
    are not the object's x, y, z.

    Returns
    -------
    ndarray of :data:`tplib.parallax.quad.VERTEX_DTYPE` (6,)
    """
    from tplib.camera import axis_rotation
    from tplib.parallax.quad import VERTEX_DTYPE

    axis, degrees = TILT
    turn = axis_rotation(np.asarray(axis) / np.linalg.norm(axis), np.radians(degrees))
    positions, uvs = triangles()
    positions = positions @ turn.T
    frame = tangent_frame(positions, uvs)
    mesh = np.zeros(6, VERTEX_DTYPE)
    mesh["position"] = positions.reshape(6, 3)
    mesh["text_coords"] = uvs.reshape(6, 2)
    for name, value in zip(("tangent", "bitangent", "normal"), frame):
        mesh[name] = np.repeat(value, 3, axis=0)
    return mesh


def q3_vertex() -> dict:
    """Q3's vertex, as ``quad.vert`` receives it: its attributes (object space), the model
    matrix, and the light and eye positions (world space).

    Returns
    -------
    dict
        ``position``, ``normal``, ``tangent``, ``bitangent`` (3,), ``text_coords`` (2,): the
        vertex's attributes; ``model`` (4, 4) as maths writes it (row i, column j; its
        translation in the last column); ``light_pos``, ``view_pos`` (3,).  Numpy arrays.
    """
    vertex = tilted_mesh()[VERTEX_INDEX]
    out = {name: np.array(vertex[name], dtype=np.float64) for name in
           ("position", "normal", "text_coords", "tangent", "bitangent")}
    out.update(model=_model(), light_pos=np.array(LIGHT), view_pos=np.array(EYE))
    return out


def q3_vertex_text() -> str:
    """:func:`q3_vertex` as the lines notebook 01 prints."""
    v = q3_vertex()

    def fmt(a):
        return np.array2string(np.asarray(a), precision=4, suppress_small=True, separator=", ")

    lines = [_("Q3's vertex, as quad.vert receives it (the quad tilted in its own space, so "
               "that T, B, N are not x, y, z):")]
    lines += [f"  {name:12s} = {fmt(v[name])}" for name in
              ("position", "normal", "text_coords", "tangent", "bitangent")]
    lines.append(_("uniforms (the light and the eye in world space):"))
    lines.append("  model        = " + fmt(v["model"]).replace("\n", "\n" + " " * 17))
    lines += [f"  {name:12s} = {fmt(v[name])}" for name in ("light_pos", "view_pos")]
    return "\n".join(lines)


def _gpu_varyings() -> dict[str, np.ndarray]:
    """What ``quad.vert`` writes for Q3's vertex, captured from the GPU: the truth."""
    from tplib.parallax.renderer import vertex_varyings

    v = q3_vertex()
    record = vertex_varyings(tilted_mesh()[VERTEX_INDEX:VERTEX_INDEX + 1], v["model"],
                             v["light_pos"], v["view_pos"])[0]
    return {name: np.array(record[name], dtype=np.float64) for name in VARYINGS}


def _misreadings() -> dict[str, list[tuple[np.ndarray, str, str]]]:
    """For each varying, what typical misreadings of its space give, what each shows, and its
    misconception's id (teacher/notes/q03.md)."""
    v = q3_vertex()
    m3, move = v["model"][:3, :3], v["model"][:3, 3]
    p, light, eye = v["position"], v["light_pos"], v["view_pos"]
    world = m3 @ p + move

    def unit(a):
        return a / np.linalg.norm(a)

    t, b = unit(m3 @ v["tangent"]), unit(m3 @ v["bitangent"])
    n = unit(np.linalg.inv(m3).T @ v["normal"])
    tbn = np.stack([t, b, n])                      # rows T, B, N: world -> tangent
    mesh_tbn = np.stack([unit(v["tangent"]), unit(v["bitangent"]), unit(v["normal"])])
    raw_tbn = np.stack([m3 @ v["tangent"], m3 @ v["bitangent"], n])
    inverse = np.linalg.inv(v["model"])
    object_of = {"light": (inverse @ [*light, 1.0])[:3], "view": (inverse @ [*eye, 1.0])[:3],
                 "frag": p}
    world_of = {"light": light, "view": eye, "frag": world}
    out = {
        "vf_text_coords": [],
        "vf_frag_pos": [
            (p, N_("your vf_frag_pos is the position in object space, as the mesh gives it: "
                   "it would not move when the model matrix turns the quad (the report's "
                   "mistake). Look again at the rotation slider"), "frag_pos_in_object_space"),
            (m3 @ p, N_("your vf_frag_pos turned with the quad but did not move with it: a "
                        "position takes the whole model matrix, its last column too"), "frag_pos_not_moved"),
        ],
    }
    for kind in ("light", "view", "frag"):
        name = f"vf_tangent_{kind}_pos"
        out[name] = [
            (world_of[kind], N_("your {name} is the world-space value: tangent space is a "
                                "frame of its own, whose axes are T, B and N"), "tangent_vectors_in_world_space"),
            (object_of[kind], N_("your {name} is in object space, along the mesh's x, y, z: "
                                 "on this tilted quad the mesh's axes are not T, B, N"),
             "tangent_vectors_in_object_space"),
            (mesh_tbn @ world_of[kind], N_("your {name} uses the frame T, B, N as the mesh "
                                           "gives it, before the model matrix turned it: the "
                                           "surface turned, and its frame with it"),
             "frame_before_model_matrix"),
            (tbn.T @ world_of[kind], N_("your {name} uses the frame the other way round: the "
                                        "matrix whose columns are T, B, N takes tangent "
                                        "components back to world space"), "frame_transposed"),
            (raw_tbn @ world_of[kind], N_("your {name} uses T and B of length 2, as the mesh "
                                          "gives them: components along an axis come from a "
                                          "unit vector (how does quad.vert build vf_T?)"),
             "frame_not_normalised"),
        ]
    out["vf_tangent_frag_pos"].append(
        (tbn @ p, N_("your vf_tangent_frag_pos starts from the position in object space: the "
                     "TBN line of quad.vert takes a position that is already in another "
                     "space"), "tbn_on_object_position"))
    return out


def _vector(value, size):
    try:
        array = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        return None
    return array if array.shape == (size,) and np.isfinite(array).all() else None


def _unanswered(answer) -> bool:
    return answers.untouched(answer) or (isinstance(answer, dict) and bool(answer) and all(
        answers.untouched(v) for v in answer.values()))


def check_varying_spaces(answer) -> CheckResult:
    """Check the student's answer to Q3: the values ``quad.vert`` writes into each varying for
    Q3's vertex (:func:`q3_vertex`: a tilted quad, turned and moved by its model matrix, so
    that object, world and tangent space all differ).

    The truth is the GPU's: the vertex shader run on that vertex, its varyings captured by
    transform feedback.  Nothing to choose from a list: the numbers follow from knowing which
    space each varying is in.

    Parameters
    ----------
    answer : dict
        ``{varying: numbers}`` for each of :data:`VARYINGS`: 2 numbers for
        ``vf_text_coords``, 3 for the others (a tuple, a list or a numpy array).

    Returns
    -------
    CheckResult
        PASS; FAIL naming, for the first wrong varying, the space its numbers are in instead
        (object space, world space, the mesh's frame, ...), or saying it is none of them;
        FAIL saying what shape the answer must have; WAITING as shipped.
    """
    if _unanswered(answer):
        return answers.waiting("q03")
    if not isinstance(answer, dict):
        return CheckResult(False, _("answer with a dict {{varying: its numbers}}, got "
                                    "{kind}.").format(kind=type(answer).__name__))
    missing = [v for v in VARYINGS if v not in answer or answers.untouched(answer[v])]
    if missing:
        return CheckResult(False, _("give the numbers of {names} too.").format(
            names=", ".join(missing)))
    values = {}
    for name in VARYINGS:
        size = 2 if name == "vf_text_coords" else 3
        values[name] = _vector(answer[name], size)
        if values[name] is None:
            return CheckResult(False, _("{name}: give {size} finite numbers, got {value!r}.")
                               .format(name=name, size=size, value=answer[name]))
    truth = _gpu_varyings()
    misreadings = _misreadings()
    for name in VARYINGS:
        if np.allclose(values[name], truth[name], atol=2e-3):
            continue
        for value, what, misconception in misreadings[name]:
            if np.allclose(values[name], value, atol=2e-3):
                return CheckResult(False, _("{name} is not what quad.vert writes.\nhint: "
                                            "{what}.").format(name=name,
                                                              what=_(what).format(name=name)),
                                   misconception=misconception)
        if name == "vf_text_coords":
            return CheckResult(False, _("vf_text_coords is not what quad.vert writes: does "
                                        "any matrix touch the texture coordinates?"))
        return CheckResult(False, _("{name} is not what quad.vert writes, and not one of the "
                                    "usual misreadings either.\nhint: say first in which "
                                    "space it is, then which of the vertex's numbers, and "
                                    "which matrix, take it there.").format(name=name))
    return answers.passed("q03", _(
        "the texture coordinates stay as the mesh gives them (UV space, no matrix); the "
        "fragment position goes to world space by the model matrix; the light, eye and "
        "fragment positions go into tangent space by TBN, whose rows are the surface's T, B "
        "and N after the model matrix, the space of the normal map's normals: the lighting "
        "compares vectors in one space."))
