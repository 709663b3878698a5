"""Occlusion made visible (tplib.lessons.diagrams.occlusion): the rays marched in numpy through
build_density's volume block the same rays as gen_vertices (its outocc), and the term
converges to the 64-ray one as the rays grow; its pictures show the term alone and the rays'
colours."""
from dataclasses import replace

import numpy as np
import pytest

from tplib.lessons.diagrams import occlusion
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

    from tplib.lessons.diagrams.occlusion import _grid, sample_trilinear

    rng = np.random.default_rng(0)
    volume = rng.normal(size=(9, 7, 5))
    grid = {"bounds": ((-1.0,) * 3, (1.0,) * 3), "cells": (8, 6, 4)}
    g = _grid(grid)
    points = rng.uniform(-1.5, 1.5, size=(1000, 3))
    coords = (points - np.array(g.lo)) / np.array(g.spacing)
    expected = map_coordinates(volume, coords.T, order=1, mode="nearest")
    np.testing.assert_allclose(sample_trilinear(volume, grid, points), expected, atol=1e-12)


def test_grey_picture_is_the_occlusion_alone_unlit():
    """Drawn without VTK (matplotlib's 3D axes): every rock pixel is grey, as light as the
    occlusion (no lighting on top), so a rock all open is white and one half open mid-grey."""
    vertices = occlusion.occlusion_of(4).copy()
    for value, low, high in ((0.0, 0, 8), (0.5, 120, 136)):
        vertices["occlusion"] = value
        image = occlusion.grey_picture(vertices, size=(160, 160)).astype(int)
        rock = np.any(image != 255, axis=-1)
        assert rock.mean() > 0.1  # the rock fills part of the picture
        inner = image[rock & (np.abs(image - image.mean(-1, keepdims=True)).max(-1) == 0)]
        assert len(inner) > 0.8 * rock.sum()  # grey: R = G = B
        assert low <= np.median(inner[:, 0]) <= high, (value, np.median(inner[:, 0]))


def test_rays_picture_colours_blocked_rays_red_and_open_ones_green():
    vertices = occlusion.occlusion_of(8)
    rays = occlusion.vertex_rays(occlusion.chosen_vertex(vertices), vertices, 8)
    seen = {}
    for blocked in (True, False):
        forced = replace(rays, blocked=np.full(len(rays.blocked), blocked),
                         hits=rays.position + 0.5 * rays.length * rays.directions)
        image = occlusion.rays_picture(vertices, forced, size=(200, 200)).astype(int)
        r, g, b = image[..., 0], image[..., 1], image[..., 2]
        seen[blocked] = ((r > 180) & (g < 80) & (b < 80)).sum(), ((g > 170) & (r < 90) & (b < 90)).sum()
    assert seen[True][0] > 50 and seen[True][1] == 0
    assert seen[False][1] > 50 and seen[False][0] == 0
