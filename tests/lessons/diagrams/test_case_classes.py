"""The 15 classes (tplib.lessons.diagrams.case_classes): the rotations are the cube's, the classes
partition the 256 cases as Burnside's lemma counts, and the tables' ambiguous faces leave no
hole between two cells."""
import numpy as np

from tplib.lessons.diagrams import case_classes as cc
from tplib.marching_cubes import tables

EDGES = {frozenset(e) for e in tables.EDGE_CORNERS}


def test_rotations_are_24_distinct_symmetries_of_the_cube():
    rots = cc.rotations()
    assert len(set(rots)) == 24
    corners = np.array(tables.CORNERS)
    for perm in rots:
        assert {frozenset((perm[a], perm[b])) for a, b in tables.EDGE_CORNERS} == EDGES
        # a rotation keeps handedness: the frame at corner 0 stays right-handed
        o = corners[perm[0]]
        frame = np.array([corners[perm[c]] - o for c in (1, 3, 4)])
        assert round(np.linalg.det(frame)) == 1


def _burnside(group):
    return sum(sum(1 for case in range(256) if g(case) == case) for g in group) / len(group)


def test_15_classes_summing_to_256_as_burnside_counts():
    classes = cc.case_classes()
    members = [m for k in classes for m in k.members]
    assert len(classes) == 15 and len(members) == 256 == len(set(members))
    rotate = [lambda c, p=p: cc.rotate_case(c, p) for p in cc.rotations()]
    invert = [lambda c, r=r: 255 - r(c) for r in rotate]
    assert _burnside(rotate + invert) == 15
    assert len(cc.case_classes(inversion=False)) == _burnside(rotate) == 23
    assert sorted(len(k.members) for k in classes) == sorted(
        [2, 16, 24, 24, 8, 48, 16, 48, 2, 6, 8, 12, 6, 12, 24])


def test_rotated_cases_have_the_table_triangle_counts_of_their_class():
    counts = tables.triangle_counts()
    for k in cc.case_classes(inversion=False):
        assert len({counts[m] for m in k.members}) == 1, k.representative


def _shared_face_segments(case, axis, side, shift):
    """A case's segments on one face, as pairs of grid edges (lower corner + axis) of a cell at
    ``shift``."""
    corners = np.array(tables.CORNERS)
    out = set()
    for seg in cc.face_segments(case, axis, side):
        ends = []
        for e in seg:
            a = tables.EDGE_CORNERS[e][0]
            ends.append((tuple(corners[a] + shift), tables.EDGE_AXIS[e]))
        out.add(frozenset(ends))
    return out


def test_two_cells_sharing_an_ambiguous_face_agree_no_hole():
    faces = cc.ambiguous_faces()
    assert faces and all(not v["join"] for v in faces.values())
    corners = np.array(tables.CORNERS)
    checked = 0
    for axis in range(3):
        shift = np.eye(3, dtype=int)[axis]
        top = cc.face_corners(axis, 1)
        for a in range(256):
            for b in range(256):
                # cell a below, cell b above along axis: a's face side 1 is b's side 0
                if any((a >> c & 1) != (b >> int(np.flatnonzero(
                        (corners == corners[c] - shift).all(axis=1))[0]) & 1) for c in top):
                    continue
                ring = [a >> c & 1 for c in top]
                if ring not in ([1, 0, 1, 0], [0, 1, 0, 1]):
                    continue
                assert _shared_face_segments(a, axis, 1, np.zeros(3, int)) == \
                    _shared_face_segments(b, axis, 0, shift), (a, b, axis)
                checked += 1
    assert checked > 1000
