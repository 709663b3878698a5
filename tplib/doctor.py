"""``python -m tplib doctor``: can this machine run the lab?

It prints what it measured, then derives its advice from that alone
(:mod:`tplib.gl.environment`): the environment variables that change what Mesa offers, the
libraries that load, where Mesa's shader cache is, the context and its limits, whether it has
compute shaders, and one smoke pass.
"""
from __future__ import annotations

import sys
import time

import numpy as np

from tplib import __version__
from tplib.gl import context, environment, shader_cache
from tplib.i18n import _
from tplib.lessons.start_here import first_picture


def _facts(out) -> None:
    """What decides the context, before it is made."""
    found = environment.overrides()
    if found:
        out(_("environment: these variables change the OpenGL Mesa offers:"))
        for name, value, effect in found:
            out(f"  {name}={value}: {effect}")
    else:
        out(_("environment: no variable changes the OpenGL Mesa offers"))
    missing = environment.missing_libraries()
    loaded = [name for name in environment.LIBRARIES if name not in dict(missing)]
    out(_("libraries: {loaded} load").format(loaded=", ".join(loaded) or "-")
        + (_("; missing: {missing}").format(missing=", ".join(n for n, _p in missing))
           if missing else ""))
    cache = context.rawgl.shader_cache_dir
    out(_("Mesa's shader cache: {where}").format(where=cache or _("off")))
    if shader_cache.notice():
        out(f"  {shader_cache.notice()}")


def doctor(out=print) -> int:
    """Print what decides this machine's OpenGL, the renderer, GL version and the limits the
    lab depends on, run one smoke pass.

    Returns the process exit status: 0 when everything the lab needs works (compute shaders
    missing included: the marching cubes take the transform-feedback path, said so), 1
    otherwise, with advice derived from what was measured.
    """
    try:
        backend = context.backend_name()
        out(f"tplib {__version__}, Python {sys.version.split()[0]}, backend {backend!r}")
        _facts(out)
        lim = context.limits()
    except (context.GLUnavailableError, ValueError) as exc:
        out(f"FAILED: {exc}")
        return 1
    rows = [
        ("renderer", lim.renderer + ("  (software: no GPU used)" if lim.software else "")),
        ("vendor", lim.vendor),
        ("OpenGL", lim.version),
        ("max 3D texture size", lim.max_3d_texture_size),
        ("max framebuffer layers", lim.max_framebuffer_layers),
        ("geometry shader: max output vertices", lim.max_geometry_output_vertices),
        ("geometry shader: max total output components", lim.max_geometry_total_output_components),
        ("transform feedback: interleaved components", lim.max_transform_feedback_interleaved_components),
        ("transform feedback: separate attributes", lim.max_transform_feedback_separate_attribs),
        ("shader storage block size", f"{lim.max_shader_storage_block_size // 2**20} MiB"),
        ("compute shared memory", f"{lim.max_compute_shared_memory_size // 1024} KiB"),
        ("compute shaders", _("yes") if lim.compute_shaders else _("no")),
    ]
    width = max(len(k) for k, _v in rows)
    for key, value in rows:
        out(f"  {key:<{width}}  {value}")
    if not lim.compute_shaders:
        out(_("NOTE: {advice}.").format(advice=environment.compute_advice()))
    try:
        start = time.perf_counter()
        image = first_picture(45.0, 128)
        first = time.perf_counter() - start
        start = time.perf_counter()
        again = first_picture(45.0, 128)
        warm = time.perf_counter() - start
    except Exception as exc:  # the smoke pass is the point of the doctor
        out(f"FAILED: smoke pass raised {type(exc).__name__}: {exc}")
        return 1
    lit = image[64, 64, :3].astype(int)
    if not np.array_equal(image, again) or lit.sum() < 100 or image[2, 2, :3].sum() > 150:
        advice = environment.failure_advice(
            backend, f"{lim.version}, {lim.renderer}",
            _("a right picture (the smoke pass came back black, unlit or not repeatable)"))
        out(f"FAILED: the smoke pass rendered a wrong picture (black, unlit or not "
            f"repeatable).\n{advice}")
        return 1
    out(f"smoke pass (shaded sphere, 128x128): first {first * 1000:.1f} ms "
        f"(compiles the program), then {warm * 1000:.1f} ms — OK")
    return 0
