"""Occlusion made visible (tplib.diagrams.occlusion): the rays marched in numpy through
build_density's volume block the same rays as gen_vertices (its outocc), and the term
converges to the 64-ray one as the rays grow."""
import numpy as np
import pytest

from tplib.diagrams import occlusion
from tplib.marching_cubes import build_density

pytestmark = pytest.mark.gl


def test_numpy_rays_block_what_the_pass_blocked():
    density, grid = occlusion.rock()
    volume = build_density(density, **grid)
    for rays in (8, 32):
        vertices = occlusion.occlusion_of(rays)
        picks = np.linspace(0, len(vertices) - 1, 60).astype(int)
        fractions = np.array([occlusion.vertex_rays(int(i), vertices, rays, volume=volume)
                              .open_fraction for i in picks])
        gpu = vertices["occlusion"][picks]
        # trilinear weights on the GPU have a few bits: a ray grazing a surface may flip
        assert (np.abs(fractions - gpu) < 1e-6).mean() > 0.9
        assert np.abs(fractions - gpu).max() <= 1.0 / rays + 1e-6
        assert 0.05 < gpu.std()  # not all open or all blocked: the check can see a difference


def test_occlusion_converges_as_rays_grow():
    errors = occlusion.convergence()
    means = [errors[n][0] for n in occlusion.RAY_COUNTS]
    assert all(a > b for a, b in zip(means, means[1:]))
    assert means[-1] < 0.5 * means[0]


def test_occlusion_is_a_fraction_of_the_rays():
    v = occlusion.occlusion_of(8)["occlusion"]
    np.testing.assert_allclose(v * 8, np.round(v * 8), atol=1e-5)
    assert v.min() >= 0 and v.max() <= 1


def test_sample_trilinear_is_scipys_linear_interpolation_clamped_to_the_grid():
    """numpy's trilinear read (the pass's sample_density) against scipy's order-1
    map_coordinates with edge values past the grid, on a random volume and points inside
    and outside it."""
    from scipy.ndimage import map_coordinates

    from tplib.diagrams.occlusion import _grid, sample_trilinear

    rng = np.random.default_rng(0)
    volume = rng.normal(size=(9, 7, 5))
    grid = {"bounds": ((-1.0,) * 3, (1.0,) * 3), "cells": (8, 6, 4)}
    g = _grid(grid)
    points = rng.uniform(-1.5, 1.5, size=(1000, 3))
    coords = (points - np.array(g.lo)) / np.array(g.spacing)
    expected = map_coordinates(volume, coords.T, order=1, mode="nearest")
    np.testing.assert_allclose(sample_trilinear(volume, grid, points), expected, atol=1e-12)
