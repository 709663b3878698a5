"""The densities of the lab's report, as GLSL (surface at 0, solid where positive)."""
import numpy as np

from tplib.marching_cubes.densities import terms

SPHERE = "1.0 - length(ws)"
"""The lab's starting density: a sphere of radius 1 at the origin."""

SPHERE_BOUNDS = ((-1.2, -1.2, -1.2), (1.2, 1.2, 1.2))
"""The box the notebooks sample :data:`SPHERE` in."""

COMPOSITE, _composite_twin = terms.compose({name: 1.0 for name in terms.COMPOSITE
                                            if name != "noise"})
"""The lab's composite shape of Q11 without its noise term (pillars run along z): the terms of
:mod:`tplib.marching_cubes.densities.terms` (``terms.COMPOSITE`` but noise), each of weight 1, composed
by :func:`tplib.marching_cubes.densities.terms.compose`, ``1/length`` guarded on the axes."""


def composite_numpy(x, y, z):
    """:data:`COMPOSITE` evaluated in numpy (float64), for checks: the terms' numpy twins.

    Parameters
    ----------
    x, y, z : array_like
        World coordinates (broadcast together).

    Returns
    -------
    ndarray, float64
        The density at each point.
    """
    x, y, z = np.broadcast_arrays(*(np.asarray(v, np.float64) for v in (x, y, z)))
    return _composite_twin(np.stack([x, y, z], axis=-1))


COMPOSITE_BOUNDS = ((-3.1, -3.1, -2.0), (3.0, 3.0, 2.0))
"""A box around the composite whose usual grids (32, 48, 64, 128 cells) put no corner on a
pillar's axis, where ``1/length`` is infinite."""
