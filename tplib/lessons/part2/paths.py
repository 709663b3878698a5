"""The two ways tplib runs passes 2 and 3, compared in numpy (appendix, notebook 07).

Passes 2 and 3 (``list_triangles``, ``gen_vertices``) run either as the lab wrote them, geometry
shaders with transform feedback (``method="transform_feedback"``), or as tplib's compute-shader
path (``method="compute"``), faster on big grids.  :func:`compare_paths` runs both on one grid
and says, in numbers, whether they give the same triangles; :func:`compare_cells_per_point`
does the same for the runs of cells one ``list_triangles`` invocation handles.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from tplib import gl
from tplib.marching_cubes.passes.build_density import density_texture_gl
from tplib.marching_cubes.extraction import extract_passes
from tplib.marching_cubes.grid import make_density, make_grid
from tplib.marching_cubes.options import SurfaceOptions, surface_options
from tplib.marching_cubes.passes.list_triangles import CELLS_PER_POINT, RECORD, triangle_records_gl
from tplib.marching_cubes.tables import cell_cases, triangle_counts


def _largest_difference(a: np.ndarray, b: np.ndarray) -> float:
    if a.shape != b.shape:
        return float("inf")
    return float(np.abs(a.astype(np.float64) - b).max()) if a.size else 0.0


def compare_paths(density, *, bounds, cells, options: SurfaceOptions | None = None) -> dict:
    """Passes 1-3 by the lab's transform-feedback passes and by the compute path, compared.

    Parameters
    ----------
    density, bounds, cells
        As in :func:`tplib.marching_cubes.extract_passes`.
    options : SurfaceOptions, optional
        The options of both runs (:class:`tplib.marching_cubes.SurfaceOptions`); their
        ``method`` is set to each path in turn.

    Returns
    -------
    dict
        ``triangles``: {path: count}; ``numpy_triangles``: the count numpy gives from the
        density volume (each cell's case, the table's triangles per case);
        ``same_records``: every (cell, edges) record equal, in the same order;
        ``position_difference`` / ``normal_difference`` / ``occlusion_difference``: the largest
        difference between the two vertex buffers, vertex by vertex (``inf`` when the counts
        differ); ``milliseconds``: {path: {pass: ms}} of this one run (not a benchmark).
    """
    options = surface_options(options)
    runs = {method: extract_passes(density, bounds=bounds, cells=cells,
                                   options=replace(options, method=method))
            for method in ("transform_feedback", "compute")}
    lab, fast = runs["transform_feedback"], runs["compute"]
    return {
        "triangles": {m: len(p.records) for m, p in runs.items()},
        "numpy_triangles": int(triangle_counts()[cell_cases(lab.volume)].sum()),
        "same_records": bool(np.array_equal(lab.records, fast.records)),
        **{f"{field}_difference": _largest_difference(fast.vertices[field], lab.vertices[field])
           for field in ("position", "normal", "occlusion")},
        "milliseconds": {m: dict(p.milliseconds) for m, p in runs.items()},
    }


def compare_cells_per_point(density, *, bounds, cells, library: str = "") -> dict:
    """``list_triangles`` with the lab's one cell per geometry-shader invocation and with
    runs of :data:`~tplib.marching_cubes.passes.list_triangles.CELLS_PER_POINT` cells, compared.

    Returns
    -------
    dict
        ``records``: {cells per invocation: record count}; ``same_records``: the records equal,
        in the same order.
    """
    grid = make_grid(bounds, cells, texture_limit=gl.limits().max_3d_texture_size)
    spec = make_density(density, grid, library)
    runs = gl.call(_records_gl, spec, grid, (1, CELLS_PER_POINT))
    one, runs_of = runs[1], runs[CELLS_PER_POINT]
    return {"records": {k: len(r) for k, r in runs.items()},
            "same_records": bool(np.array_equal(one, runs_of))}


def _records_gl(ctx, spec, grid, per_point):
    out = {}
    with gl.Scope() as scope:
        volume = scope.track(density_texture_gl(ctx, spec, grid))
        for k in per_point:
            buffer, count = triangle_records_gl(ctx, volume, grid, cells_per_point=k)
            scope.track(buffer)
            out[k] = gl.read_records(buffer, count, RECORD)
    return out
