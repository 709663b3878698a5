"""Checks of triangle meshes shared by the tests, in numpy (independent of tplib)."""
import numpy as np


def check_closed_and_oriented(tris):
    """Every edge in exactly two triangles (no hole), each directed edge once (the triangles
    agree on their orientation)."""
    tris = np.asarray(tris)
    directed = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    _, counts = np.unique(directed, axis=0, return_counts=True)
    assert (counts == 1).all(), "a directed edge is used twice: orientation flips"
    undirected = np.sort(directed, axis=1)
    _, counts = np.unique(undirected, axis=0, return_counts=True)
    assert (counts == 2).all(), "an edge is not in exactly two triangles: a hole"
