"""GL objects as the driver sees them: counting the live ones, and releasing what a failed
compile leaves behind.

moderngl creates the program object (``glCreateProgram``) before it compiles the stages, and
when a stage fails it raises without deleting the program: every typo a student makes would
leave one program alive in the driver.  :func:`release_on_failure` deletes exactly the objects
that appeared during a failed build.

Both run on the GL thread only (:func:`tplib.gl.call`).
"""
from __future__ import annotations

import ctypes

from tplib.gl import rawgl
from tplib.gl.context import on_gl_thread

_KINDS = ("Buffer", "Texture", "Framebuffer", "VertexArray", "Program", "Query", "Sampler")
_WINDOW = 32  # names probed after the next free one: a build creates 1 program + <= 4 shaders


def live_objects(max_name: int = 4096) -> dict[str, int]:
    """Count GL objects alive in the driver, per kind, by asking ``glIs<Kind>`` for each name.

    Independent of moderngl and of tplib's bookkeeping: a pass that forgets to release an
    object makes one of these counts grow.  Runs on the GL thread only (off it no context is
    current and every count would read 0): ``gl.call(lambda ctx: gl.live_objects())``.
    """
    _require_gl_thread("live_objects")
    counts = {}
    for kind in _KINDS:
        is_kind = rawgl.function(f"glIs{kind}", ctypes.c_ubyte, ctypes.c_uint)
        counts[kind] = sum(1 for name in range(1, max_name) if is_kind(name))
    return counts


def release_on_failure(build):
    """``build()``, and if it raises, delete the programs and shaders it created, then re-raise.

    Programs and shaders share one name space.  The next free name is found by creating and
    deleting a probe program; the names from there on that were free before ``build()`` and
    hold a program or shader after it are what the failed build left.  This holds for drivers
    that hand out increasing names (Mesa) and for those that reuse the lowest free one.
    """
    _require_gl_thread("objects.release_on_failure")
    create = rawgl.function("glCreateProgram", ctypes.c_uint)
    probe = create()
    rawgl.function("glDeleteProgram", None, ctypes.c_uint)(probe)
    window = range(probe, probe + _WINDOW)
    taken = {name for name in window if _kind_of(name)}
    try:
        return build()
    except BaseException:
        for name in window:
            kind = _kind_of(name)
            if kind and name not in taken:
                rawgl.function(f"glDelete{kind}", None, ctypes.c_uint)(name)
        raise


def _kind_of(name: int) -> str | None:
    for kind in ("Program", "Shader"):
        if rawgl.function(f"glIs{kind}", ctypes.c_ubyte, ctypes.c_uint)(name):
            return kind
    return None


def _require_gl_thread(what: str) -> None:
    if not on_gl_thread():
        raise RuntimeError(f"tplib.gl.{what}() works on the GL thread's objects: run it as "
                           f"tplib.gl.call(lambda ctx: tplib.gl.{what}())")
