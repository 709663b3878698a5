"""Checks of the students' answers for Part 2 (Q5-Q8).

* Q5 :func:`check_case_index`   GLSL: the case of a cell, run inside ``list_triangles.geom``.
* Q6 :func:`check_slice_layer`  GLSL: the slice each instanced quad writes, run inside
  ``common/slice.vert`` by ``build_density``, one instanced draw and the loop of draws.
* Q7 :func:`check_texture_units`  which unit each sampler of a pass reads, against the live
  program; the student finds them with :func:`~.gpu_state.bound_textures`, not in a file.
* Q8 :func:`check_integer_table`  how many of the 4096 entries of the triangle table a
  filtered float read gets wrong: a number the student measures, checked against the table
  read back both ways.

Q7 and Q8 can be tried by brute force, so their FAIL says how many are right, not which, and
a tenth try within a minute is refused (:data:`tplib.student.tries.LIMIT`).

Each check runs the student's answer on test cases and returns a
:class:`tplib.student.verdicts.CheckResult` (shown as PASS or FAIL plus a hint).  A check never raises
because of the answer: an exception or a GLSL compile error (on the student's own line) becomes
a FAIL whose hint quotes it, so an exercise cell runs top to bottom as shipped; the untouched
cell gets :func:`tplib.student.answers.waiting`.  A GLSL exercise's PASS shows the lab's lines.
"""
from __future__ import annotations

import numpy as np

from tplib import gl
from tplib.student import answers
from tplib.student import tries
from tplib.student.verdicts import CheckResult
from tplib.i18n import N_, _
from tplib.marching_cubes import tables
from tplib.marching_cubes.passes.build_density import build_density, density_texture_gl, texture_to_volume
from tplib.marching_cubes.passes.gen_vertices import gen_vertices
from tplib.marching_cubes.grid import make_density, make_grid
from tplib.marching_cubes.passes.list_triangles import RECORD, list_triangles, triangle_records_gl
from tplib.marching_cubes.passes.render import Style, render
from tplib.marching_cubes.gpu_state import PASS_FILES, live_units, read_triangle_table


# ------------------------------------------------------------------ Q5: the case in GLSL
CASE_CELLS = 16  #: cells per side of the case test grid (4096 cells: every case appears)


def case_test_volume() -> np.ndarray:
    """The corner densities :func:`check_case_index` runs on: random signs, 8 % exactly 0.

    Returns
    -------
    ndarray (CASE_CELLS + 1,) * 3, float32, indexed [i, j, k]
    """
    rng = np.random.default_rng(5)
    shape = (CASE_CELLS + 1,) * 3
    volume = rng.uniform(0.1, 1.0, shape) * rng.choice([-1.0, 1.0], shape)
    volume[rng.random(shape) < 0.08] = 0.0
    return volume.astype(np.float32)


def _cases(volume, inside=np.greater_equal, bit=lambda c: c):
    """The case of every cell (grid order) for a rule: corner c inside -> bit ``bit(c)``."""
    n = volume.shape[0] - 1
    case = np.zeros((n, n, n), np.int64)
    for c, (dx, dy, dz) in enumerate(tables.CORNERS):
        corner = volume[dx:dx + n, dy:dy + n, dz:dz + n]
        case |= inside(corner, 0.0).astype(np.int64) << bit(c)
    return case


def _records(case):
    """The records list_triangles emits for per-cell cases ``case`` [i, j, k], grid order."""
    table, counts = tables.triangle_table(), tables.triangle_counts()
    order = case.transpose(2, 1, 0).reshape(-1)  # k slowest, i fastest
    n = case.shape[0]
    kk, jj, ii = np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")
    cells = np.stack([ii, jj, kk], axis=-1).reshape(-1, 3)
    repeat = counts[order]
    rec = np.zeros(int(repeat.sum()), RECORD)
    rec["cell"] = np.repeat(cells, repeat, axis=0)
    t = np.concatenate([np.arange(r) for r in repeat]) if len(rec) else np.zeros(0, int)
    rows = table[np.repeat(order, repeat)]
    rec["edges"] = np.stack([rows[np.arange(len(t)), 3 * t + i] for i in range(3)], axis=-1)
    return rec


def _case_records_gl(ctx, volume, code):
    grid = make_grid(((0, 0, 0), (1, 1, 1)), CASE_CELLS,
                     texture_limit=gl.limits().max_3d_texture_size)
    spec = make_density(volume, grid)
    with gl.Scope() as scope:
        texture = scope.track(density_texture_gl(ctx, spec, grid))
        buffer, count = triangle_records_gl(ctx, texture, grid, cells_per_point=1,
                                            capacity=tables.MAX_TRIANGLES * CASE_CELLS ** 3,
                                            exercise={"case_index": code})
        scope.track(buffer)
        return gl.read_records(buffer, count, RECORD)


def check_case_index(code) -> CheckResult:
    """Check the student's GLSL for Q5: the case of a cell, inside ``list_triangles.geom``.

    The code replaces the ``case_index`` block of the geometry shader, where ``cell`` (ivec3,
    the cell's lowest corner), ``density`` (the sampler3D of pass 1) and ``CORNER[8]`` (the
    corner offsets, :mod:`tplib.marching_cubes.tables`) are defined; it must declare and set
    ``int cube_case``.  The pass then runs on :func:`case_test_volume` (16³ cells with every
    case, corners exactly at 0) and its records are compared with the records of the right
    cases.

    Parameters
    ----------
    code : str
        GLSL statements.

    Returns
    -------
    CheckResult
        PASS with the lab's lines, or FAIL naming the mistake (corners at 0 on the wrong side,
        inverted bits, reversed bit order), the first wrong cell, or the compile error on your
        line.
    """
    early = answers.unrunnable("q05", code)
    if early is not None:
        return early
    volume = case_test_volume()
    got, error = answers.run_gl(_case_records_gl, volume, code)
    if error is not None:
        return error
    right = _records(_cases(volume))
    if len(got) == len(right) and (got == right).all():
        return answers.passed("q05", _("the records of all {n} cells (every one of the 256 "
                                       "cases, corners exactly at 0 among them) are the lab's.")
                              .format(n=CASE_CELLS ** 3))
    # each typical mistake says what the student's code does wrong, not the line that fixes it
    wrong = {
        _("the cells with a corner exactly at density 0 got the wrong case: your code puts "
          "those corners, which lie on the surface, outside the solid, where tplib's "
          "convention (stated with the exercise) puts them inside"): _cases(volume, np.greater),
        _("the bits are inverted: your code sets the bits of the corners outside the solid"):
            _cases(volume, np.less),
        _("the bit order is reversed: your corner 0 lands on the highest bit of cube_case, "
          "corner 7 on the lowest"): _cases(volume, bit=lambda c: 7 - c),
    }
    for (hint, case), misconception in zip(wrong.items(), (
            "corner_at_zero_outside", "bits_inverted", "bit_order_reversed")):
        records = _records(case)
        if len(got) == len(records) and (got == records).all():
            return CheckResult(False, _("your records are not the lab's ({got} triangles, the "
                                        "lab's {right}).\nhint: {hint}.").format(
                got=len(got), right=len(right), hint=hint), misconception=misconception)
    return CheckResult(False, _("{got} triangles listed where the lab lists {right}; {where}\n"
                                "hint: compare that cell's corners with its case, bit by bit: "
                                "which corners did your code count as inside, and on which "
                                "bit?").format(got=len(got), right=len(right),
                                                  where=_first_wrong_cell(got, right, volume)))


def _first_wrong_cell(got, right, volume) -> str:
    def by_cell(records):
        out = {}
        for rec in records:
            out.setdefault(tuple(int(v) for v in rec["cell"]), []).append(tuple(rec["edges"]))
        return out

    g, r = by_cell(got), by_cell(right)
    for cell in sorted(set(g) | set(r), key=lambda c: (c[2], c[1], c[0])):
        if g.get(cell) != r.get(cell):
            i, j, k = cell
            corners = [float(volume[i + dx, j + dy, k + dz]) for dx, dy, dz in tables.CORNERS]
            case = tables.cube_case(corners)
            return _("first wrong cell {cell}, corners {corners}: case {case}, {right} "
                     "triangles; yours gave {got}.").format(
                cell=cell, corners=np.round(corners, 2).tolist(), case=case,
                right=len(r.get(cell, [])), got=len(g.get(cell, [])))
    return _("the records are in another order.")


# --------------------------------------------------------------- Q6: the layer of a slice
SLICE_BOUNDS = ((0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
SLICE_CELLS = 7
_SLICE_DENSITY = "return 1.0 + ws.x + 10.0 * ws.y + 100.0 * ws.z;"  # no layer holds 0


def _slice_volumes_gl(ctx, code):
    grid = make_grid(SLICE_BOUNDS, SLICE_CELLS, texture_limit=gl.limits().max_3d_texture_size)
    spec = make_density(_SLICE_DENSITY, grid)
    out = []
    for instanced in (True, False):
        texture = density_texture_gl(ctx, spec, grid, instanced=instanced,
                                     exercise={"slice_layer": code})
        try:
            out.append(texture_to_volume(texture))
        finally:
            texture.release()
    return out


def check_slice_layer(code) -> CheckResult:
    """Check the student's GLSL for Q6: which slice (layer) each quad of ``build_density``
    writes.

    The code replaces the ``slice_layer`` block of ``common/slice.vert``, where
    ``gl_InstanceID`` and the uniform ``slice_offset`` (0 for the one instanced draw, the
    slice for each draw of the loop) are defined; it must set ``v_slice``, which the geometry
    shader writes to ``gl_Layer``.  Pass 1 then fills an 8³ volume with ``1 + x + 10 y + 100 z``
    both ways, compared with numpy.

    Returns
    -------
    CheckResult
        PASS with the lab's lines, or FAIL saying which layer got which slice (off by one,
        all in layer 0, the loop of draws forgotten) or the compile error on your line.
    """
    early = answers.unrunnable("q06", code)
    if early is not None:
        return early
    volumes, error = answers.run_gl(_slice_volumes_gl, code)
    if error is not None:
        if "slice_offset" in error.message:
            return CheckResult(False, _("right or not for the one instanced draw, your code "
                                        "never reads slice_offset, so the loop of glDrawArrays "
                                        "(one slice per draw, gl_InstanceID = 0 each time) "
                                        "cannot choose its slice."),
                               misconception="slice_offset_unread")
        return error
    n = SLICE_CELLS + 1
    z = np.arange(n) / SLICE_CELLS
    for way, volume in zip((_("the one instanced draw"), _("the loop of draws")), volumes):
        expected = 1.0 + 100.0 * z
        held = volume[0, 0, :] - 1.0  # at x = y = 0: 100 z of the slice the layer holds
        if not np.allclose(held + 1.0, expected, atol=1e-3):
            said = ", ".join(_("layer {k} ← {what}").format(
                k=k, what=_("slice {m:.0f}").format(m=m) if abs(m - round(m)) < 1e-2
                and 0 <= round(m) < n else _("nothing"))
                for k, m in enumerate(held / (100.0 / SLICE_CELLS)))
            written = volume[0, 0, :] != 0  # a quad one slice on misses layer 0
            own = np.isclose(held, 100.0 * z, atol=1e-3)
            misconception = ("all_in_layer_0" if np.allclose(volume[0, 0, 1:], 0) else
                             "off_by_one_slice" if not written[0] and own[1:-1].all()
                             else None)
            hint = (_("every quad writes layer 0, whichever slice it is")
                    if np.allclose(volume[0, 0, 1:], 0) else
                    _("a layer was never written: follow the first quad of a draw, and the "
                      "layers from 0 to {last}: which layer does your v_slice send it "
                      "to?").format(last=n - 1))
            return CheckResult(False, _("{way}: {said}.\nhint: {hint}.").format(
                way=way, said=said, hint=hint), misconception=misconception)
    return answers.passed("q06", _("every layer k of the {n}³ texture holds slice k, for one "
                                   "instanced draw and for the loop of draws.").format(n=n))


# ------------------------------------------------- what a refused try of Q7 or Q8 asks instead
_THINK = {
    "q07": N_("each sampler holds the unit where the host bound the texture it means; "
              "bound_textures() shows what is on each unit, the sampler declarations say which "
              "texture each sampler means."),
    "q08": N_("compare, entry by entry, the filtered read with the table read by texelFetch, "
              "and count the entries that differ."),
}


# ------------------------------------------------------------ Q7: the units of the samplers
def _run_pass(pass_name):
    """Run ``pass_name`` (and those before it) once on a small sphere, so that its program is
    live for Q7's check."""
    kw = dict(bounds=((-1.2,) * 3, (1.2,) * 3), cells=8)
    if pass_name == "build_density":
        build_density("1.0 - length(ws)", **kw)
    elif pass_name == "list_triangles":
        list_triangles("1.0 - length(ws)", **kw)
    else:
        vertices = gen_vertices("1.0 - length(ws)", **kw)
        if pass_name == "render":
            render(vertices, size=(16, 16), style=Style(texturing="triplanar"))


def check_texture_units(answer, pass_name: str = "list_triangles", *,
                        clock=tries.clock) -> CheckResult:
    """Check the student's answer to Q7: which texture unit each sampler of a pass reads.

    Parameters
    ----------
    answer : dict
        ``{sampler uniform name: unit}`` for every sampler of the pass, e.g. for
        ``list_triangles`` its ``density``, ``case_triangles`` and ``triangle_table``.
    pass_name : str
        A key of :data:`tplib.lessons.part2.gpu_state.PASS_FILES`.
    clock : callable, optional
        Seconds, for the limit on tries (:data:`tplib.student.tries.LIMIT`; tests pass a fake one).

    Returns
    -------
    CheckResult
        PASS when the answer is what the live program reports (the pass is run once first);
        FAIL naming a sampler missing or extra, else saying how many samplers are right (not
        which); a tenth try within a minute is refused.
    """
    if pass_name not in PASS_FILES:
        raise ValueError(f"pass_name must be one of {', '.join(PASS_FILES)}, got {pass_name!r}")
    if answers.untouched(answer):
        return answers.waiting("q07")
    if not isinstance(answer, dict):
        return CheckResult(False, _("answer with a dict {{sampler name: unit}}, got {kind}.")
                           .format(kind=type(answer).__name__))
    _run_pass(pass_name)
    truth = live_units(pass_name)
    missing = sorted(set(truth) - set(answer))
    extra = sorted(set(answer) - set(truth))
    if missing or extra:
        return CheckResult(False, _("{pass_name}'s samplers are {names}{missing}{extra}. Read "
                                    "the uniform declarations of the pass's listing.").format(
            pass_name=pass_name, names=", ".join(sorted(truth)),
            missing=_("; you left out {names}").format(names=", ".join(missing)) if missing else "",
            extra=_("; it has no sampler {names}").format(names=", ".join(extra)) if extra else ""),
            misconception="sampler_left_out" if missing else None)
    for name, unit in answer.items():
        if not isinstance(unit, (int, np.integer)) or isinstance(unit, bool):
            return CheckResult(False, _("{name}: a texture unit is an int (0, 1, ...), got "
                                        "{unit!r}.").format(name=name, unit=unit))
    refused = tries.LIMIT.refuse("q07", clock(), _THINK["q07"])
    if refused is not None:
        return refused
    right = sum(answer[n] == u for n, u in truth.items())
    if right < len(truth):
        swapped = sorted(answer.values()) == sorted(truth.values())
        misconception = ("two_units_swapped" if swapped and right == len(truth) - 2 else
                         "units_in_declaration_order"
                         if [answer[n] for n in truth] == list(range(len(truth))) else None)
        return CheckResult(False, _("{right} of {total} samplers right{swapped}.\nhint: run "
                                    "bound_textures() and match each unit's texture with the "
                                    "sampler that means it (its type, and the size its "
                                    "comment gives).").format(
            right=right, total=len(truth),
            swapped=_(": the units are the pass's, two units swapped") if swapped and
            right == len(truth) - 2 else ""), misconception=misconception)
    return answers.passed("q07", _("{pass_name}: {units} — what the live program reports.")
                          .format(pass_name=pass_name, units=", ".join(
                              _("{name} reads unit {unit}").format(name=n, unit=u)
                              for n, u in sorted(truth.items(), key=lambda x: x[1]))))


# ---------------------------------------------- Q8: what a filtered read does to an integer table
def _integer_table_measurement() -> dict:
    """The triangle table read back through the GPU both ways (what Q8's check rests on).

    Returns
    -------
    dict
        ``exact``: texelFetch on the isampler2D equals :func:`tables.triangle_table`;
        ``wrong``: entries (of 4096) the filtered float read gets wrong; ``not_whole``: of
        those, entries that are not whole numbers; ``minus_one_kept``: the filtered read
        still holds -1 where the table has it and its neighbours do; ``wrong_at_centres``:
        entries the filtered read gets wrong with the half texel added.
    """
    table = tables.triangle_table()
    exact = read_triangle_table()
    blurred = read_triangle_table(filtered=True)
    centred = read_triangle_table(filtered=True, half_texel=True)
    wrong = ~np.isclose(blurred, table, atol=1e-4)
    return {"exact": bool(np.array_equal(exact, table)), "wrong": int(wrong.sum()),
            "not_whole": int((np.abs(blurred - np.round(blurred)) > 1e-4).sum()),
            "minus_one_kept": bool(np.any(np.isclose(blurred, -1.0))),
            "wrong_at_centres": int((~np.isclose(centred, table, atol=1e-4)).sum())}


def check_integer_table(count, *, clock=tries.clock) -> CheckResult:
    """Check the student's answer to Q8: how many of the 4096 entries of the triangle table
    the filtered float read (``read_triangle_table(filtered=True)``) gets wrong.

    The truth is measured live (:func:`_integer_table_measurement`): the table read through
    ``texelFetch`` on the ``isampler2D``, against the same numbers read with ``texture()`` and
    LINEAR filtering.

    Parameters
    ----------
    count : int
        The student's count.
    clock : callable, optional
        Seconds, for the limit on tries (:data:`tplib.student.tries.LIMIT`; tests pass a fake one).

    Returns
    -------
    CheckResult
        PASS with the measured numbers; FAIL with a hint for the typical miscounts
        ("filtering is harmless": 0; only the fractions counted; every entry); a tenth try
        within a minute is refused.
    """
    if answers.untouched(count):
        return answers.waiting("q08")
    if isinstance(count, bool) or not isinstance(count, (int, np.integer)):
        return CheckResult(False, _("answer with a whole number of entries (0 to 4096), got "
                                    "{count!r}.").format(count=count))
    refused = tries.LIMIT.refuse("q08", clock(), _THINK["q08"])
    if refused is not None:
        return refused
    m = _integer_table_measurement()
    if int(count) == m["wrong"]:
        return answers.passed("q08", _(
            "{wrong} of 4096 entries are wrong, {not_whole} of them not whole numbers; "
            "texelFetch on the isampler2D gives the table exactly. Every entry is an edge "
            "number (0-11) or -1: an average of two of them names another edge, so the table "
            "must be read one texel at a time, as integers. With the half texel added, the "
            "filtered read lands on texel centres: {wrong_at_centres} entries wrong.").format(**m))
    if int(count) == 0:
        hint = _("the measurement says otherwise: filtering is not harmless, and texelFetch is "
                 "not only faster. Compare the two tables of the figure entry by entry.")
    elif int(count) == m["not_whole"]:
        hint = _("you counted the fractions only: a whole number can be wrong too (the "
                 "average of 3 and 11 is 7, an edge of neither).")
    elif int(count) >= 4096:
        hint = _("not every entry is wrong: where the neighbours the filter blends are equal, "
                 "their average is the entry itself.")
    else:
        hint = _("compare each entry of the filtered read with the table read by texelFetch, "
                 "and count those that differ.")
    return CheckResult(False, _("{count} is not the count measured.\nhint: {hint}").format(
        count=int(count), hint=hint))
