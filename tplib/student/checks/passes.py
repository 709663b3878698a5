"""Checks of the students' answers for Part 2 (Q5-Q8).

* Q5 :func:`check_case_index`   GLSL: the case of a cell, run inside ``list_triangles.geom``.
* Q6 :func:`check_slice_layer`  GLSL: the slice each instanced quad writes, run inside
  ``common/slice.vert`` by ``build_density``, one instanced draw and the loop of draws.
* Q7 (the host calls that bind the pass's textures) is :mod:`tplib.student.checks.binding`.
* Q8 :func:`check_filtered_read`  what a LINEAR-filtered read returns for each entry of a table
  (numpy), against the GPU's own read of tables of edge numbers.

No check reads the teacher's key: each compares with numpy or the GPU's own results.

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
from tplib.student.verdicts import CheckResult
from tplib.i18n import N_, _
from tplib.marching_cubes import tables
from tplib.marching_cubes.passes.build_density import density_texture_gl, texture_to_volume
from tplib.marching_cubes.grid import make_density, make_grid
from tplib.marching_cubes.passes.list_triangles import RECORD, triangle_records_gl
from tplib.marching_cubes.gpu_state import read_triangle_table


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
    the cell's lowest corner) and ``density`` (the sampler3D of pass 1) are defined; it must
    declare and set ``int cube_case``.  The pass then runs on :func:`case_test_volume` (16³
    cells with every case, some corners exactly at 0) and its records are compared with the
    records numpy makes from the same corners (:mod:`tplib.marching_cubes.tables`).

    Parameters
    ----------
    code : str
        GLSL statements.

    Returns
    -------
    CheckResult
        PASS, or FAIL saying what the bits of your cases hold (which corner, which side of
        the surface), or the compile error on your line.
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
    return CheckResult(False, _("{got} triangles listed where the lab lists {right}.\n"
                                "{diagnosis}").format(got=len(got), right=len(right),
                                                      diagnosis=_case_diagnosis(got, volume)),
                       misconception=_case_misconception(got, volume))


# what a bit of the student's case can hold: (rule on the corner's density, what it means)
_RULES = {"inside": np.greater_equal, "strict": np.greater, "outside": np.less,
          "outside_or_zero": np.less_equal}


def _student_cases(got, n):
    """The case each cell's records say (-1: no triangle, case 0 or 255, or not a case)."""
    table, counts = tables.triangle_table(), tables.triangle_counts()
    by_rows = {tuple(tuple(int(e) for e in table[c, 3 * t:3 * t + 3]) for t in range(counts[c])): c
               for c in range(1, 255)}
    cells = {}
    for rec in got:
        cells.setdefault(tuple(int(v) for v in rec["cell"]), []).append(
            tuple(int(e) for e in rec["edges"]))
    case = np.full((n, n, n), -1, np.int64)
    for (i, j, k), rows in cells.items():
        if 0 <= min(i, j, k) and max(i, j, k) < n:
            case[i, j, k] = by_rows.get(tuple(rows), -1)
    return case


#: the corner a binary count along x, y, z would give each bit (c = i + 2 j + 4 k)
_BINARY = tuple(tables.CORNERS.index(((c & 1), (c >> 1) & 1, (c >> 2) & 1)) for c in range(8))


def _bits_held(got, volume) -> list | None:
    """For each bit of the student's cases, ``(corner, rule)`` it follows over every cell
    (its own corner first), ``None`` for a bit that follows no one corner; ``None`` when most
    cells' records are not those of any case."""
    n = volume.shape[0] - 1
    case = _student_cases(got, n)
    known = case >= 0
    if known.sum() < 64:
        return None
    corners = [volume[dx:dx + n, dy:dy + n, dz:dz + n][known] for dx, dy, dz in tables.CORNERS]
    held = []
    for bit in range(8):
        value = ((case[known] >> bit) & 1).astype(bool)
        found = [(c, rule) for c in [bit, *(c for c in range(8) if c != bit)]
                 for rule, test in _RULES.items() if np.array_equal(value, test(corners[c], 0.0))]
        held.append(found[0] if found else None)
    return held


def _case_misconception(got, volume) -> str | None:
    """The misconception of teacher/notes/q05.md that the student's cases show, or None."""
    held = _bits_held(got, volume) if len(got) else None
    if held is None:
        return None
    corners = [f[0] if f else None for f in held]
    rules = {f[1] for f in held if f}
    if corners == list(range(7, -1, -1)):
        return "bit_order_reversed"
    if corners == list(_BINARY):
        return "corners_in_binary"
    if rules & {"outside", "outside_or_zero"}:
        return "bits_inverted"
    if "strict" in rules:
        return "corner_at_zero_outside"
    return None


def _case_diagnosis(got, volume) -> str:
    """What the bits of the student's cases hold, bit by bit, and the misconception that
    explains it, in the lesson's words (never the lines that would fix it)."""
    if len(got) == 0:
        return _("hint: every cell of yours is case 0 or 255, all its corners on one side: do "
                 "your 8 bits read 8 different corners?")
    held = _bits_held(got, volume)
    if held is None:
        return _("hint: for most cells your records are not those of any case: does your "
                 "code give each cell one case from 0 to 255, one bit per corner?")
    said, reasons = [], []
    for bit, found in enumerate(held):
        if found is None:
            said.append(_("bit {bit} follows no single corner").format(bit=bit))
        elif found[0] != bit:
            said.append(_("bit {bit} holds corner {corner}").format(bit=bit, corner=found[0]))
    corners = [f[0] if f else None for f in held]
    if corners == list(range(7, -1, -1)):
        reasons.append(_("the bit order is reversed: which corner is the lowest bit?"))
    elif corners == list(_BINARY):
        reasons.append(_("your corners count in binary along x, y, z; the figure of one cell "
                         "numbers them round each face"))
    elif any(c is not None and c != b for b, c in enumerate(corners)):
        reasons.append(_("your corner numbers are not the figure's: find each corner's place "
                         "on the cube again"))
    if None in corners:
        reasons.append(_("each bit must say whether one corner, always the same one, is "
                         "inside"))
    rules = {f[1] for f in held if f}
    if "strict" in rules or "outside_or_zero" in rules:
        said.append(_("corners exactly at density 0 count as outside"))
        reasons.append(_("a corner exactly at density 0 lies on the surface: tplib's "
                         "convention, stated above the exercise, says on which side"))
    if rules & {"outside", "outside_or_zero"}:
        said.append(_("a bit is set when its corner is outside the solid"))
        reasons.append(_("the bits are inverted: what does a set bit say about its corner?"))
    if not said:
        return _("hint: each bit holds its own corner, yet the records differ: look at cells "
                 "whose corners are all inside or all outside.")
    reasons = "; ".join(reasons)
    return _("What your bits hold: {said}.\nhint: {reasons}").format(
        said="; ".join(said), reasons=reasons if reasons.endswith("?") else reasons + ".")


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
    ``gl_InstanceID`` and the uniform ``slice_offset`` (set by the host before each draw) are
    defined; it must set ``v_slice``, which the geometry shader writes to ``gl_Layer``.  Pass 1
    then fills an 8³ volume with ``1 + x + 10 y + 100 z`` both ways, compared with numpy.

    Returns
    -------
    CheckResult
        PASS, or FAIL saying, for each way that went wrong, which slice each layer received
        (what your line did with the host's values), or the compile error on your line.
    """
    early = answers.unrunnable("q06", code)
    if early is not None:
        return early
    volumes, error = answers.run_gl(_slice_volumes_gl, code)
    if error is not None:
        if "slice_offset" in error.message:
            return CheckResult(False, _("the one instanced draw ran, but your code never reads "
                                        "slice_offset, and the loop of glDrawArrays cannot run "
                                        "without it: in each of its draws gl_InstanceID is 0, "
                                        "so what else can tell a draw which slice it is?"),
                               misconception="slice_offset_unread")
        return error
    n = SLICE_CELLS + 1
    z = np.arange(n) / SLICE_CELLS
    wrong, hints, right = [], [], []
    misconception = None  # the first wrong way's, as teacher/notes/q06.md names it
    for way, volume in zip((_("the one instanced draw"), _("the loop of draws")), volumes):
        held = volume[0, 0, :] - 1.0  # at x = y = 0: 100 z of the slice the layer holds
        if np.allclose(held, 100.0 * z, atol=1e-3):
            right.append(way)
            continue
        said = ", ".join(_("layer {k} ← {what}").format(
            k=k, what=_("slice {m:.0f}").format(m=m) if abs(m - round(m)) < 1e-2
            and 0 <= round(m) < n else _("nothing"))
            for k, m in enumerate(held / (100.0 / SLICE_CELLS)))
        wrong.append(_("{way}: {said}").format(way=way, said=said))
        written = volume[0, 0, :] != 0  # a quad one slice on misses layer 0
        own = np.isclose(held, 100.0 * z, atol=1e-3)
        misconception = misconception or ("all_in_layer_0" if np.allclose(volume[0, 0, 1:], 0)
                                          else "off_by_one_slice"
                                          if not written[0] and own[1:-1].all() else None)
        hints.append(_("in {way} every quad wrote layer 0: the value your line reads is the "
                       "same for all its quads").format(way=way)
                     if np.allclose(volume[0, 0, 1:], 0) else
                     _("in {way} a layer was never written: the quads must reach every layer "
                       "from 0 to {last}, each its own").format(way=way, last=n - 1))
    if not wrong:
        return answers.passed("q06", _("every layer k of the {n}³ texture holds slice k, for "
                                       "one instanced draw and for the loop of draws.")
                              .format(n=n))
    wrong += [_("{way}: every layer holds its slice").format(way=way) for way in right]
    return CheckResult(False, _("{said}.\nhint: {hint}.").format(said=";\n".join(wrong),
                                                                 hint="; ".join(hints)),
                       misconception=misconception)


# ---------------------------------------------- Q8: what a filtered read does to an integer table
def integer_table_measurement() -> dict:
    """The triangle table read back through the GPU both ways: the measurement after Q8.

    Returns
    -------
    dict
        ``exact``: texelFetch on the isampler2D equals :func:`tables.triangle_table`;
        ``wrong``: entries (of 4096) the filtered float read gets wrong; ``not_whole``: of
        those, entries that are not whole numbers; ``wrong_at_centres``: entries the filtered
        read gets wrong with the half texel added.
    """
    table = tables.triangle_table()
    exact = read_triangle_table()
    blurred = read_triangle_table(filtered=True)
    centred = read_triangle_table(filtered=True, half_texel=True)
    wrong = ~np.isclose(blurred, table, atol=1e-4)
    return {"exact": bool(np.array_equal(exact, table)), "wrong": int(wrong.sum()),
            "not_whole": int((np.abs(blurred - np.round(blurred)) > 1e-4).sum()),
            "wrong_at_centres": int((~np.isclose(centred, table, atol=1e-4)).sum())}


def integer_table_text() -> str:
    """:func:`integer_table_measurement` in a sentence (what notebook 03 prints after Q8)."""
    m = integer_table_measurement()
    return _("Read as a filtered float texture, {wrong} of the 4096 entries of the triangle "
             "table come back wrong, {not_whole} of them not even whole numbers; texelFetch on "
             "the isampler2D gives {exact}.").format(
        wrong=m["wrong"], not_whole=m["not_whole"],
        exact=_("the table exactly") if m["exact"] else _("something else (this GL is broken)"))


def filter_test_tables() -> list[np.ndarray]:
    """The tables :func:`check_filtered_read` reads: edge numbers and −1, as the triangle
    table holds, in three shapes (the triangle table's among them), never the triangle table
    itself."""
    rng = np.random.default_rng(8)
    return [rng.integers(-1, 12, shape).astype(np.float64) for shape in ((256, 16), (9, 6),
                                                                          (5, 11))]


def _shifted(t, rows, cols, wrap=True):
    """``t`` moved by ``rows`` and ``cols`` (each 0, 1 or -1): repeated past the edge, or
    clamped to it."""
    if wrap:
        return np.roll(np.roll(t, rows, 0), cols, 1)
    out = t
    for axis, step in ((0, rows), (1, cols)):
        if step:
            index = np.clip(np.arange(t.shape[axis]) - step, 0, t.shape[axis] - 1)
            out = np.take(out, index, axis=axis)
    return out


#: typical misreadings of what LINEAR filtering returns at (column, row) / (columns, rows):
#: what each computes, and the misconception it shows (never the blend that is right)
_FILTER_MISTAKES = (
    (lambda t: t, N_("your read returns every entry unchanged, as if filtering were "
                     "harmless: the GPU's read does not")),
    (lambda t: (t + _shifted(t, 0, 1)) / 2, N_("you blend along a row only: the point falls "
                                               "between two rows as well as two columns")),
    (lambda t: (t + _shifted(t, 1, 0)) / 2, N_("you blend across rows only: the point falls "
                                               "between two columns as well as two rows")),
    (lambda t: (t + _shifted(t, -1, 0) + _shifted(t, 0, -1) + _shifted(t, -1, -1)) / 4,
     N_("you blend the right number of texels, but not the right ones: where does (column, "
        "row) / (columns, rows) lie, compared with the centre of texel (column, row)?")),
    (lambda t: (t + _shifted(t, 1, 0, False) + _shifted(t, 0, 1, False)
                + _shifted(t, 1, 1, False)) / 4,
     N_("right inside the table, wrong along its first row and column: what does the texture "
        "read past its edge? Look at its wrap mode")),
    (lambda t: np.round((t + _shifted(t, 1, 0) + _shifted(t, 0, 1) + _shifted(t, 1, 1)) / 4),
     N_("your blend is right, then rounded: texture() hands the shader the blend itself, a "
        "float, and a rounded blend still names an edge that is not the entry's")),
)


def check_filtered_read(student) -> CheckResult:
    """Check the student's answer to Q8: ``student(table)`` gives, for every entry of
    ``table``, what ``texture()`` with LINEAR filtering returns when the table is a float
    texture (GL's default wrap, REPEAT) read at ``(column, row) / (columns, rows)``.

    The truth is the GPU's own read of the same tables
    (:func:`tplib.marching_cubes.gpu_state.filtered_read`), on :func:`filter_test_tables`.

    Parameters
    ----------
    student : callable
        ``student(table) -> array`` of ``table``'s shape (rows, columns); ``table`` is a float
        numpy array of edge numbers and −1.

    Returns
    -------
    CheckResult
        PASS, with what it means for the triangle table; FAIL naming the misreading of the
        filter, or where the student's read first differs from the GPU's; WAITING as shipped.
    """
    if answers.untouched(student):
        return answers.waiting("q08")
    if not callable(student):
        return CheckResult(False, _("your answer must be a function table -> array, got "
                                    "{kind}.").format(kind=type(student).__name__))
    from tplib.marching_cubes.gpu_state import filtered_read

    for table in filter_test_tables():
        try:
            got = student(table.copy())
        except NotImplementedError:  # the shipped stub
            return answers.waiting("q08")
        except Exception as exc:  # the student's bug, reported as a hint
            return CheckResult(False, _("your function raised {kind}: {error}.").format(
                kind=type(exc).__name__, error=exc))
        try:
            got = None if got is None else np.asarray(got, dtype=np.float64)
        except (TypeError, ValueError):
            got = None
        if got is None or got.shape != table.shape:
            return CheckResult(False, _("for a table of shape {shape} your function returned "
                                        "{got}: return one value per entry, an array of the "
                                        "table's shape.").format(
                shape=table.shape, got="None" if got is None else _("shape {s}").format(
                    s=got.shape)))
        truth = filtered_read(table).astype(np.float64)
        if np.allclose(got, truth, atol=1e-4):
            continue
        for mistake, what in _FILTER_MISTAKES:
            if np.allclose(got, mistake(table), atol=1e-4):
                what = _(what)
                return CheckResult(False, _("your read is not the GPU's.\nhint: {what}")
                                   .format(what=what if what.endswith("?") else what + "."))
        differs = ~np.isclose(got, truth, atol=1e-4)
        row, column = (int(v) for v in np.argwhere(differs)[0])
        return CheckResult(False, _("on a table of shape {shape}, your read differs from the "
                                    "GPU's at {n} of {total} entries; the first, row {row}, "
                                    "column {column}: the GPU returns {gpu:.3g}, yours "
                                    "{yours:.3g}.\nhint: run the hint cell below, one hint at a "
                                    "time.").format(
            shape=table.shape, n=int(differs.sum()), total=differs.size, row=row,
            column=column, gpu=truth[row, column], yours=got[row, column]))
    return answers.passed("q08", _(
        "on three tables your read is the GPU's. Each result is a blend of entries: the average "
        "of edge 3 and edge 11 is 7, an edge neither of them names, and a blend with −1 is no "
        "edge at all. So an integer table is read as integers (isampler2D), one texel at a "
        "time, unfiltered (texelFetch)."))
