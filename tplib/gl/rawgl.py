"""The few raw OpenGL entry points moderngl does not wrap, loaded through ctypes.

* ``glNamedFramebufferTexture``: moderngl refuses a 3D texture as a framebuffer attachment
  (``ctx.framebuffer([tex3d])`` fails with "invalid color attachment").  The lab's
  ``build_density`` writes a 3D texture through an FBO, one slice per instance, with
  ``gl_Layer`` picking the slice; that needs the whole texture attached *layered*, which is
  exactly what this GL 4.5 call does on a framebuffer moderngl made.
* ``glGetIntegerv``: limits moderngl's ``ctx.info`` leaves out.
* ``glIs*``, ``glCreateProgram``, ``glDelete*``: counting and releasing GL objects in the
  driver, independently of moderngl (:mod:`tplib.gl.objects`).
* ``glFinish``: waiting for the driver *without the GIL* (:func:`finish`).

Only call these on the GL thread (:mod:`tplib.gl.context`).  This module imports nothing
of tplib, so every other module of the GL layer can use it.
"""
from __future__ import annotations

import ctypes
import ctypes.util
from functools import lru_cache

GL_COLOR_ATTACHMENT0 = 0x8CE0

_GETINTEGER_NAMES = {
    "GL_MAX_GEOMETRY_TOTAL_OUTPUT_COMPONENTS": 0x8DE1,
    "GL_MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS": 0x8C8A,
    "GL_MAX_TRANSFORM_FEEDBACK_SEPARATE_ATTRIBS": 0x8C8B,
    "GL_MAX_COMPUTE_SHARED_MEMORY_SIZE": 0x8262,
}


@lru_cache(maxsize=None)
def _loader():
    """A ``name -> address`` function: eglGetProcAddress, else glXGetProcAddressARB."""
    for libname, symbol in (("EGL", "eglGetProcAddress"), ("GL", "glXGetProcAddressARB")):
        path = ctypes.util.find_library(libname) or f"lib{libname}.so.1"
        try:
            lib = ctypes.CDLL(path)
            fn = getattr(lib, symbol)
        except (OSError, AttributeError):
            continue
        fn.restype = ctypes.c_void_p
        fn.argtypes = [ctypes.c_char_p]
        return fn
    raise OSError("neither libEGL nor libGL could be loaded to look up GL functions")


@lru_cache(maxsize=None)
def function(name: str, restype, *argtypes):
    """The GL function ``name`` as a ctypes callable."""
    address = _loader()(name.encode())
    if not address:
        raise OSError(f"the GL driver does not provide {name}")
    return ctypes.CFUNCTYPE(restype, *argtypes)(address)


def get_integer(name: str) -> int:
    """``glGetIntegerv`` for one of the limits moderngl's ``ctx.info`` omits."""
    value = ctypes.c_int(0)
    function("glGetIntegerv", None, ctypes.c_uint, ctypes.POINTER(ctypes.c_int))(
        _GETINTEGER_NAMES[name], ctypes.byref(value)
    )
    return value.value


def attach_layered(framebuffer_glo: int, texture_glo: int, level: int = 0) -> None:
    """Attach every layer of a 3D texture as colour attachment 0 of a framebuffer."""
    function("glNamedFramebufferTexture", None, ctypes.c_uint, ctypes.c_uint, ctypes.c_uint,
             ctypes.c_int)(framebuffer_glo, GL_COLOR_ATTACHMENT0, texture_glo, level)


def graphics_reset_status() -> int:
    """``glGetGraphicsResetStatus``: 0 (``GL_NO_ERROR``) unless the driver reset the context."""
    return int(function("glGetGraphicsResetStatus", ctypes.c_uint)())


def finish() -> None:
    """``glFinish`` through ctypes, which releases the GIL while the driver works.

    moderngl keeps the GIL for the whole of a call, and a read-back (``texture.read()``,
    ``buffer.read()``, ``query.primitives``) first waits for every queued draw: on llvmpipe
    that wait is the frame's whole render, during which no other Python thread of the kernel
    (its widget messages, a live view's worker) runs.  Calling this just before the read-back
    does the wait here, GIL released, and the read-back finds the work done.
    """
    function("glFinish", None)()
