"""Every pass's output that an exercise block of the shaders feeds, drawn with the lines that
fill the blocks: what tests/student/test_key_pictures.py compares, byte for byte, with the
outputs recorded with the teacher's key (tests/reference/key_pictures.json, from before the
answers moved out of the shaders) and before any answer (tests/reference/before_answers.json).
``TPLIB_DRAW_WITH_KEY=1 python tests/key_pictures.py OUT.json`` records the first,
``TPLIB_DRAW_WITH_KEY=0 python tests/key_pictures.py OUT.json`` the second."""
from __future__ import annotations

import hashlib
import json
import sys

import numpy as np
from tplib.parallax import QuadView

SPHERE = "1.0 - length(ws)"
BOUNDS = ((-1.2,) * 3, (1.2,) * 3)
PARALLAX_VIEWS = {"oblique": dict(view=QuadView(camera_pitch=35.0, camera_yaw=20.0), size=96),
                  "grazing": dict(view=QuadView(camera_pitch=70.0, camera_yaw=-30.0), size=96)}


def outputs() -> dict[str, np.ndarray]:
    """``{name: array}``: the parallax modes (Q1, Q4's blocks), pass 1 (Q6), pass 2 (Q5),
    pass 3 (Q9, Q10) and pass 4 (Q12) on both extraction paths."""
    from tplib import marching_cubes as mc
    from tplib.parallax import render
    out = {}
    for view, kw in PARALLAX_VIEWS.items():
        for mode in ("flat", "normal", "parallax", "offset_limited", "steep", "pom"):
            out[f"parallax_{mode}_{view}"] = render(mode, height_scale=0.08, **kw)
        out[f"parallax_pom_self_shadow_{view}"] = render("pom", height_scale=0.08,
                                                         self_shadow=True, **kw)
    grid = dict(bounds=BOUNDS, cells=12)
    for instanced in (True, False):
        out[f"build_density_instanced_{instanced}"] = mc.build_density(
            SPHERE, instanced=instanced, **grid)
    out["list_triangles"] = mc.list_triangles(SPHERE, **grid)
    for interpolation in ("midpoint", "linear"):
        for normals in ("face", "gradient"):
            options = mc.SurfaceOptions(interpolation=interpolation, normals=normals,
                                        occlusion_rays=4)
            out[f"gen_vertices_{interpolation}_{normals}"] = mc.gen_vertices(
                SPHERE, options=options, **grid)
    for method in ("transform_feedback", "compute"):
        for texturing in ("none", "naive", "triplanar", "weights"):
            out[f"picture_{method}_{texturing}"] = mc.picture(
                SPHERE, bounds=BOUNDS, cells=16, size=(96, 96),
                options=mc.SurfaceOptions(method=method), style=mc.Style(texturing=texturing))
        for interpolation in ("midpoint", "linear"):
            options = mc.SurfaceOptions(method=method, normals="gradient",
                                        interpolation=interpolation)
            out[f"extract_{method}_{interpolation}"] = np.asarray(
                mc.extract(SPHERE, bounds=BOUNDS, cells=20, options=options).points)
    return out


def digest(array: np.ndarray) -> str:
    array = np.ascontiguousarray(array)
    return hashlib.sha256(f"{array.dtype.str}{array.shape}".encode() + array.tobytes()).hexdigest()


def renderer() -> str:
    """The GL renderer and version the digests hold for (they are exact on one driver only)."""
    from tplib import gl
    return gl.call(lambda ctx: f"{ctx.info['GL_RENDERER']} | {ctx.info['GL_VERSION']}")


if __name__ == "__main__":
    record = {"renderer": renderer(),
              "digests": {name: digest(a) for name, a in sorted(outputs().items())}}
    with open(sys.argv[1], "w") as f:
        json.dump(record, f, indent=1, sort_keys=True)
