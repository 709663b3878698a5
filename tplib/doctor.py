"""``python -m tplib doctor``: can this machine run the lab?"""
from __future__ import annotations

import sys
import time

import numpy as np

from tplib import __version__
from tplib.gl import context
from tplib.lessons.start_here import first_picture


def doctor(out=print) -> int:
    """Print the renderer, GL version and the limits the lab depends on, run one smoke pass.

    Returns the process exit status: 0 when everything the lab needs works, 1 otherwise.
    """
    try:
        out(f"tplib {__version__}, Python {sys.version.split()[0]}, "
            f"backend {context.backend_name()!r}")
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
    ]
    width = max(len(k) for k, _ in rows)
    for key, value in rows:
        out(f"  {key:<{width}}  {value}")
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
        out("FAILED: the smoke pass rendered a wrong picture (black, unlit or not repeatable)."
            f"\n{context.INSTALL_HINT}")
        return 1
    out(f"smoke pass (shaded sphere, 128x128): first {first * 1000:.1f} ms "
        f"(compiles the program), then {warm * 1000:.1f} ms — OK")
    return 0
