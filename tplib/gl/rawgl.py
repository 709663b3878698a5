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
* ``glDrawArraysInstanced``, ``glDispatchCompute``, transform feedback and the compile and link
  of a program: the long work of a pass, *without the GIL* (:func:`draw`, :func:`dispatch`,
  :func:`transform`, :func:`precompile`).

Why the GIL matters: moderngl keeps it for the whole of each call.  On llvmpipe a draw or a
dispatch compiles its shaders to machine code first (LLVM), and a long density takes tens of
seconds there and in the GLSL compiler: for all that time no other Python thread ran (the
widget threads froze) and Ctrl-C waited, since Python runs a signal handler only when the main
thread gets the GIL back.  A ctypes call releases the GIL for as long as the driver works.

Only call these on the GL thread (:mod:`tplib.gl.context`).  This module imports nothing
of tplib, so every other module of the GL layer can use it.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
import time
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


checkpoint = lambda: None  # noqa: E731 - tplib.gl.context sets it: raises if the job is abandoned
"""Called before each long call below; the GL thread's job stops there once its caller has
been interrupted (Ctrl-C), instead of running its remaining passes."""


# -- the driver call in progress -----------------------------------------------------------------
COMPILE_SECONDS_PER_SQUARE_CHAR = 1.2e-10
"""How long Mesa's compiler takes, per square character of source (it grows with the square,
or faster: 38 kB in 0.17 s, 74 kB in 0.67 s, 147 kB in 2.7 s on llvmpipe with 2 cores to
itself; 5 to 9 times that on a loaded machine); the first guess of :func:`in_progress`,
measured again by each compile of the process of at least :data:`LEARN_FROM_CHARS`."""
LEARN_FROM_CHARS = 4000  # below, the compiler's fixed cost hides its rate
FIRST_DRAW_OF_COMPILE = 0.5
"""The first draw or dispatch of a program turns it into machine code on llvmpipe: about this
fraction of its compile's time (0.58 s after a compile of 2.7 s), at most."""

_busy: list = [None]  # (what, started, expected seconds or None) of the call running now
_learned = {"rate": None, "compile": 0.0}  # the rate measured here, once a compile gives it
_drawn: set[int] = set()  # programs drawn or dispatched once (their machine code is made)


class _Running:
    """``with _Running(what, expected):`` around a driver call that cannot be cut."""

    def __init__(self, what: str, expected: float | None):
        self.entry = (what, time.perf_counter(), expected)

    def __enter__(self):
        _busy[0] = self.entry

    def __exit__(self, *exc):
        _busy[0] = None


def in_progress() -> tuple[str, float, float | None] | None:
    """The driver call the GL thread is in now, read from any thread: ``(what, seconds it has
    run, seconds it is expected to take in all or None)``; None between calls."""
    entry = _busy[0]
    if entry is None:
        return None
    what, started, expected = entry
    return what, time.perf_counter() - started, expected


def _first_use(program_glo: int, what: str) -> _Running:
    """The running record of a draw or dispatch: the machine code of a program not run yet is
    made now (see :data:`FIRST_DRAW_OF_COMPILE`)."""
    if program_glo in _drawn:
        return _Running(what, None)
    _drawn.add(program_glo)
    return _Running(f"{what} (its first, which turns the shaders into machine code)",
                    FIRST_DRAW_OF_COMPILE * _learned["compile"] or None)

_uint, _int = ctypes.c_uint, ctypes.c_int
_GEOMETRY_CAPTURE = {0x0000: 0x0000, 0x0001: 0x0001, 0x0003: 0x0001, 0x0004: 0x0004, 0x0005: 0x0004}
# (a geometry shader's output, points, lines or triangles, strips captured as lists)
_INPUT_CAPTURE = {0x0000: 0x0000, 0x0001: 0x0001, 0x0002: 0x0001, 0x0003: 0x0001,
                  0x0004: 0x0004, 0x0005: 0x0004, 0x0006: 0x0004}
# a geometry shader's input primitive: the draw modes that feed it
_GEOMETRY_INPUT = {0x0000: ("POINTS", {0x0000}), 0x0001: ("LINES", {0x0001, 0x0002, 0x0003, 0x000A}),
                   0x000A: ("LINES_ADJACENCY", {0x000A, 0x000B}),
                   0x0004: ("TRIANGLES", {0x0004, 0x0005, 0x0006}),
                   0x000C: ("TRIANGLES_ADJACENCY", {0x000C, 0x000D})}
GL_TRANSFORM_FEEDBACK_BUFFER = 0x8C8E
GL_RASTERIZER_DISCARD = 0x8C89


def draw(vao, mode: int, vertices: int, *, first: int = 0, instances: int = 1) -> None:
    """``vao.render(mode, vertices, first, instances)`` with the GIL released.

    Only for vertex arrays without an index buffer (what every pass of tplib draws)."""
    if vao.index_buffer is not None:
        raise ValueError("rawgl.draw draws vertex arrays without an index buffer")
    checkpoint()
    function("glUseProgram", None, _uint)(vao.program.glo)
    function("glBindVertexArray", None, _uint)(vao.glo)
    with _first_use(vao.program.glo, "draw"):
        function("glDrawArraysInstanced", None, _uint, _int, _int, _int)(
            int(mode), int(first), int(vertices), int(instances))


def dispatch(shader, x: int, y: int = 1, z: int = 1) -> None:
    """``compute_shader.run(x, y, z)`` with the GIL released."""
    checkpoint()
    function("glUseProgram", None, _uint)(shader.glo)
    with _first_use(shader.glo, "dispatch"):
        function("glDispatchCompute", None, _uint, _uint, _uint)(int(x), int(y), int(z))


def transform(vao, buffer, mode: int, vertices: int) -> None:
    """``vao.transform(buffer, mode=mode, vertices=vertices)`` with the GIL released: the
    program's varyings captured into ``buffer`` (interleaved, from offset 0)."""
    accepted = _GEOMETRY_INPUT.get(vao.program.geometry_input)
    if accepted is not None and int(mode) not in accepted[1]:
        import moderngl  # the error moderngl's own transform raises
        raise moderngl.Error(f"Geometry shader expects {accepted[0]} as input. Change the "
                             "transform mode.")
    geometry = vao.program.geometry_output
    capture = (_GEOMETRY_CAPTURE.get(geometry) if geometry not in (None, -1)
               else _INPUT_CAPTURE.get(int(mode)))
    if capture is None:
        raise ValueError(f"no transform feedback primitive for mode {mode} / output {geometry}")
    checkpoint()
    function("glUseProgram", None, _uint)(vao.program.glo)
    function("glBindVertexArray", None, _uint)(vao.glo)
    function("glBindBufferRange", None, _uint, _uint, _uint, ctypes.c_ssize_t, ctypes.c_ssize_t)(
        GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffer.glo, 0, buffer.size)
    function("glEnable", None, _uint)(GL_RASTERIZER_DISCARD)
    function("glBeginTransformFeedback", None, _uint)(capture)
    with _first_use(vao.program.glo, "draw"):
        function("glDrawArraysInstanced", None, _uint, _int, _int, _int)(int(mode), 0,
                                                                         int(vertices), 1)
    function("glEndTransformFeedback", None)()
    function("glDisable", None, _uint)(GL_RASTERIZER_DISCARD)
    function("glFlush", None)()


# -- compiling without the GIL ------------------------------------------------------------------
STAGE_TYPES = {"vertex_shader": 0x8B31, "fragment_shader": 0x8B30, "geometry_shader": 0x8DD9,
               "compute_shader": 0x91B9}
_UNDERLINE = {name: "=" * len(name) for name in (*STAGE_TYPES, "Program")}
GL_COMPILE_STATUS, GL_LINK_STATUS, GL_INFO_LOG_LENGTH = 0x8B81, 0x8B82, 0x8B84
GL_INTERLEAVED_ATTRIBS = 0x8C8C

shader_cache_dir: str | None = None
"""The directory of Mesa's shader cache for this process, when tplib made one of its own
(:mod:`tplib.gl.context`); :func:`precompile` does nothing without it."""
mesa_driver = False
"""Whether the live context is Mesa's (set by :mod:`tplib.gl.context` from ``GL_VERSION``):
another vendor's driver keeps no Mesa cache, and :func:`precompile` would only compile twice."""


def _log(kind: str, obj: int) -> str:
    get_iv = function(f"glGet{kind}iv", None, _uint, _uint, ctypes.POINTER(_int))
    length = _int(0)
    get_iv(obj, GL_INFO_LOG_LENGTH, ctypes.byref(length))
    text = ctypes.create_string_buffer(max(length.value, 1))
    function(f"glGet{kind}InfoLog", None, _uint, _int, ctypes.POINTER(_int), ctypes.c_char_p)(
        obj, len(text), None, text)
    return text.value.decode(errors="replace")


def _status(kind: str, obj: int, which: int) -> bool:
    value = _int(0)
    function(f"glGet{kind}iv", None, _uint, _uint, ctypes.POINTER(_int))(obj, which, ctypes.byref(value))
    return bool(value.value)


def _cache_entries() -> int:
    """How many finished entries Mesa's cache directory holds (``*.tmp`` are being written)."""
    count = 0
    for _, _, files in os.walk(shader_cache_dir):
        count += sum(1 for name in files if not name.endswith(".tmp") and name != "index")
    return count


def _build(program: int, shaders: list[int], stages: dict[str, str], varyings) -> str | None:
    """Compile ``stages`` into ``program`` (each shader made appended to ``shaders``) and link
    it: None, or the failure as moderngl words it."""
    for stage, text in stages.items():
        shader = function("glCreateShader", _uint, _uint)(STAGE_TYPES[stage])
        shaders.append(shader)
        source = (ctypes.c_char_p * 1)(text.encode())
        function("glShaderSource", None, _uint, _int, ctypes.POINTER(ctypes.c_char_p),
                 ctypes.c_void_p)(shader, 1, source, None)
        function("glCompileShader", None, _uint)(shader)
        if not _status("Shader", shader, GL_COMPILE_STATUS):
            return (f"GLSL Compiler failed\n\n{stage}\n{_UNDERLINE[stage]}\n"
                    f"{_log('Shader', shader)}\n")
        function("glAttachShader", None, _uint, _uint)(program, shader)
    if varyings:
        names = (ctypes.c_char_p * len(varyings))(*(v.encode() for v in varyings))
        function("glTransformFeedbackVaryings", None, _uint, _int,
                 ctypes.POINTER(ctypes.c_char_p), _uint)(program, len(varyings), names,
                                                          GL_INTERLEAVED_ATTRIBS)
    function("glLinkProgram", None, _uint)(program)
    if not _status("Program", program, GL_LINK_STATUS):
        return f"GLSL Linker failed\n\nProgram\n=======\n{_log('Program', program)}\n"
    return None


def _compile_rate() -> float:
    """Seconds per square character: the last long compile's here; before one, the quiet
    machine's rate times the machine's load per core (a compile shares the cores with the
    processes that wait for them: 5 to 9 times slower at a load of 14 to 18 on 2 cores)."""
    if _learned["rate"] is not None:
        return _learned["rate"]
    try:
        load = os.getloadavg()[0] / (os.cpu_count() or 1)
    except OSError:  # no load average here
        load = 1.0
    return COMPILE_SECONDS_PER_SQUARE_CHAR * max(1.0, load)


def _learn(stages: dict[str, str], seconds: float) -> None:
    """Keep this compile's time: the next first draw's guess, and, for a source of at least
    :data:`LEARN_FROM_CHARS`, the compiler's rate on this machine now."""
    _learned["compile"] = seconds
    if sum(len(text) for text in stages.values()) >= LEARN_FROM_CHARS:
        _learned["rate"] = seconds / sum(len(text) ** 2 for text in stages.values())


def precompile(stages: dict[str, str], varyings: tuple[str, ...] = ()) -> str | None:
    """Compile and link ``stages`` (moderngl's stage names to GLSL) as moderngl would, with the
    GIL released, so that moderngl's own compile of the same program, next, is a hit in Mesa's
    shader cache and takes milliseconds with the GIL held instead of seconds.

    Returns
    -------
    str or None
        ``None`` when the program linked (or nothing was done: no private cache); otherwise
        the failure as moderngl words it (its ``moderngl.Error`` text), for the caller to
        report without compiling again.
    """
    if shader_cache_dir is None or not mesa_driver:
        return None
    checkpoint()
    before = _cache_entries()
    start = time.perf_counter()
    program = function("glCreateProgram", _uint)()
    shaders: list[int] = []
    size = sum(len(text) for text in stages.values())
    expected = _compile_rate() * sum(len(text) ** 2 for text in stages.values())
    try:
        with _Running(f"compile of a {size:,}-character shader", expected):
            failed = _build(program, shaders, stages, varyings)
    finally:
        for shader in shaders:
            function("glDeleteShader", None, _uint)(shader)
        function("glDeleteProgram", None, _uint)(program)
        _learn(stages, time.perf_counter() - start)
    if failed is not None:
        return failed
    # Mesa writes the linked program into its cache on a thread of its own: wait for the entry
    # (a link that was itself a hit writes none, so the wait is bounded by the link's time)
    linked = time.perf_counter() - start
    deadline = time.perf_counter() + max(0.05, 2.0 * linked)
    while _cache_entries() <= before and time.perf_counter() < deadline:
        time.sleep(0.002)
    return None
