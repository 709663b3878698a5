"""The 256 marching-cubes cases grouped into the classic 15 classes (Q5), from the lab's tables.

Two cases are in one class when a rotation of the cube, possibly followed by swapping inside and
outside, turns one into the other.  :func:`rotations` makes the cube's 24 rotations as
permutations of the corners, :func:`case_classes` the classes (each case's class and size), and
:func:`ambiguous_faces` reads from ``tables.TRIANGLES`` how each face with two diagonal inside
corners is cut: the lab's tables cut the same face pattern both ways, depending on the cell's
other corners (what :func:`ambiguous_faces` reports).  The lab's tables (VTK's) always cut the
inside corners of such a face apart: two cells sharing the face agree, so no hole opens; the
price is that a case and its complement are not mirror images (case 5 has 2 triangles, 250 has
4), which is why one class can hold members with different triangle counts.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from itertools import permutations, product

import numpy as np
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from tplib.i18n import _
from tplib.lessons.figure_book import figure, figure_pixels, new_figure
from tplib.marching_cubes import tables

_CORNERS = np.array(tables.CORNERS)
#: The six faces: (axis, side) and their four corners in order around the face.
FACES = tuple((axis, side) for axis in range(3) for side in (0, 1))


@lru_cache(maxsize=1)
def rotations() -> tuple[tuple[int, ...], ...]:
    """The 24 rotations of the cube, each as ``perm`` with corner c going to corner perm[c]."""
    centred = 2 * _CORNERS - 1
    out = []
    for axes in permutations(range(3)):
        for signs in product((1, -1), repeat=3):
            m = np.zeros((3, 3), int)
            for row, (col, s) in enumerate(zip(axes, signs)):
                m[row, col] = s
            if round(np.linalg.det(m)) != 1:
                continue
            moved = (centred @ m.T + 1) // 2
            out.append(tuple(int(np.flatnonzero((_CORNERS == q).all(axis=1))[0]) for q in moved))
    return tuple(out)


def rotate_case(case: int, perm) -> int:
    """The case after moving corner c to ``perm[c]``."""
    return sum(1 << perm[c] for c in range(8) if case >> c & 1)


@dataclass(frozen=True)
class CaseClass:
    """One class: its smallest case (the representative), every member, the triangle counts
    of its members in ``tables.TRIANGLES``."""

    representative: int
    members: tuple[int, ...]
    triangle_counts: tuple[int, ...]

    @property
    def inside_corners(self) -> int:
        """Inside corners of the representative (the class drawn with the fewer, 0 to 4)."""
        return bin(self.representative).count("1")


@lru_cache(maxsize=2)
def case_classes(inversion: bool = True) -> tuple[CaseClass, ...]:
    """The orbits of the 256 cases under the cube's rotations (and inside/outside swap).

    Returns
    -------
    tuple of CaseClass
        Sorted by representative, the one with the fewest inside corners (15 classes with
        ``inversion``, 23 without).
    """
    seen, classes = set(), []
    for case in range(256):
        if case in seen:
            continue
        orbit = {rotate_case(case, p) for p in rotations()}
        if inversion:
            orbit |= {255 - c for c in orbit}
        seen |= orbit
        members = tuple(sorted(orbit))
        rep = min(members, key=lambda c: (bin(c).count("1"), c))
        classes.append(CaseClass(rep, members,
                                 tuple(len(tables.TRIANGLES[c]) for c in members)))
    return tuple(sorted(classes,
                        key=lambda k: (k.inside_corners, len(k.members), k.representative)))


def face_corners(axis: int, side: int) -> tuple[int, ...]:
    """The four corners of a face, in order around it."""
    on = [c for c in range(8) if _CORNERS[c][axis] == side]
    a, b = [x for x in range(3) if x != axis]
    key = {(0, 0): 0, (1, 0): 1, (1, 1): 2, (0, 1): 3}
    return tuple(sorted(on, key=lambda c: key[(_CORNERS[c][a], _CORNERS[c][b])]))


def face_segments(case: int, axis: int, side: int) -> set[frozenset]:
    """The segments the case's triangles draw on one face, as pairs of edges."""
    corners = set(face_corners(axis, side))
    on_face = {e for e, (a, b) in enumerate(tables.EDGE_CORNERS) if {a, b} <= corners}
    segments = set()
    for tri in tables.TRIANGLES[case]:
        for n in range(3):
            pair = frozenset((tri[n], tri[(n + 1) % 3]))
            if pair <= on_face:
                segments.add(pair)
    return segments


def ambiguous_faces() -> dict:
    """How the tables cut every ambiguous face (two inside corners on a diagonal).

    Returns
    -------
    dict
        ``{(axis, side, inside diagonal): {"separate": [cases], "join": [cases]}}``:
        "separate" when the segments cut the two inside corners off one by one (no solid across
        the face), "join" when they cut off the two outside corners (solid across the face).
    """
    out = {}
    for case in range(256):
        for axis, side in FACES:
            ring = face_corners(axis, side)
            inside = tuple(c for c in ring if case >> c & 1)
            if len(inside) != 2 or abs(ring.index(inside[0]) - ring.index(inside[1])) != 2:
                continue
            cut_off = set()
            for seg in face_segments(case, axis, side):
                shared = set(tables.EDGE_CORNERS[min(seg)]) & set(tables.EDGE_CORNERS[max(seg)])
                cut_off |= shared
            way = "separate" if cut_off == set(inside) else "join"
            entry = out.setdefault((axis, side, inside), {"separate": [], "join": []})
            entry[way].append(case)
    return out


def _draw_case(ax, case: int, title: str, face=None, corners_of=None):
    p = _CORNERS.astype(float)
    for e, (a, b) in enumerate(tables.EDGE_CORNERS):
        ax.plot(*zip(p[a], p[b]), color="0.6", lw=0.7)
    corners_of = case if corners_of is None else corners_of
    inside = np.array([corners_of >> c & 1 for c in range(8)], bool)
    ax.scatter(*p[inside].T, s=18, c="tab:red", depthshade=False)
    mid = np.array([(p[a] + p[b]) / 2 for a, b in tables.EDGE_CORNERS])
    tris = [mid[list(t)] for t in tables.TRIANGLES[case]]
    if tris:
        ax.add_collection3d(Poly3DCollection(tris, facecolor=(0.35, 0.7, 0.45, 0.8),
                                             edgecolor="darkgreen", lw=0.6))
    if face is not None:
        ring = face_corners(*face)
        ax.add_collection3d(Poly3DCollection([p[list(ring)]], facecolor=(1, 0.8, 0, 0.25),
                                             edgecolor="orange", lw=1.5))
        for seg in face_segments(case, *face):
            a, b = sorted(seg)
            ax.plot(*zip(mid[a], mid[b]), color="k", lw=2.5)
    ax.set_title(title, fontsize=8)
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_zlim(0, 1)
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_zticks([])
    ax.view_init(elev=20, azim=-62)


def case_classes_figure() -> np.ndarray:
    """The 15 classes, each drawn once with its triangles (vertices at edge midpoints), its
    member count and triangle count; then how the tables cut an ambiguous face (always the
    same way: no hole) and what reusing a case's triangles for its complement would do.

    Returns
    -------
    ndarray (h, w, 3) uint8
    """
    classes = case_classes()
    fig = new_figure(figsize=(13, 9.6), dpi=80)
    grid = fig.add_gridspec(4, 6)
    for n, k in enumerate(classes):
        ax = fig.add_subplot(grid[n // 5, n % 5], projection="3d")
        counts = sorted(set(k.triangle_counts))
        _draw_case(ax, k.representative,
                   _("class {n}: case {case}\n{members} cases, {counts} triangle(s)").format(
                       n=n, case=k.representative, members=len(k.members),
                       counts="/".join(map(str, counts))))
    axl = fig.add_subplot(grid[0:3, 5])
    axl.axis("off")
    total = sum(len(k.members) for k in classes)
    axl.text(0, 1, _("red dot: corner inside\n(solid)\n\ngreen: the table's\ntriangles, "
                     "vertices at\nedge midpoints\n\n{classes} classes under the\n24 "
                     "rotations + swapping\ninside/outside;\nmembers sum to {total}\n\n"
                     "without the swap:\n{unswapped} classes").format(
                         classes=len(classes), total=total,
                         unswapped=len(case_classes(False))), va="top", fontsize=9)
    faces = ambiguous_faces()
    ways = {way: sum(len(v[way]) for v in faces.values()) for way in ("separate", "join")}
    unequal = sum(len(tables.TRIANGLES[c]) != len(tables.TRIANGLES[255 - c]) for c in range(256))
    face = (2, 0)  # the bottom face: corners 0 and 2 inside in case 5, 1 and 3 in case 250
    ax = fig.add_subplot(grid[3, 0], projection="3d")
    _draw_case(ax, 5, _("case 5 (table): the face\nseparates inside 0, 2"), face)
    ax = fig.add_subplot(grid[3, 1], projection="3d")
    _draw_case(ax, 250, _("case 250 = 255 - 5 (table):\nseparates inside 1, 3"), face)
    ax = fig.add_subplot(grid[3, 2], projection="3d")
    _draw_case(ax, 5, _("case 250 as case 5's mirror\n(not used): joins 1, 3"), face, 250)
    axt = fig.add_subplot(grid[3, 3:])
    axt.axis("off")
    axt.text(0, 0.95, _(
        "Orange: an ambiguous face (two inside corners on a diagonal).\n"
        "Black: the segments the triangles draw on it.\n"
        "Over all 256 cases the lab's tables cut {separate} ambiguous faces\n"
        "by separating the inside corners and {join} by joining them:\n"
        "always the same way, so two cells sharing a face agree: no hole.\n"
        "Had case 250 reused case 5's triangles (right), its face would join\n"
        "1 and 3 while the cell below (case 160) separates them: a hole.\n"
        "The price: {unequal} cases have a different triangle count from\n"
        "their complement, so a class can mix counts (2/4).").format(
            separate=ways["separate"], join=ways["join"], unequal=unequal),
        va="top", fontsize=9)
    return figure_pixels(fig)


@figure("q05_case_classes", "Q5: the 256 cases in 15 classes (rotations + inside/outside swap), "
        "counts from the lab's tables, and how they cut an ambiguous face (no hole) "
        "(03_marching_cubes_passes)")
def _q05_case_classes():
    return case_classes_figure()
