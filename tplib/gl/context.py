"""The one offscreen OpenGL context of the process, owned by one dedicated thread.

Why a thread of its own
-----------------------
Two hazards break GL *silently* when moderngl shares a Jupyter kernel with pyvista:

* JupyterLab 4.6 with ipykernel 7 delivers widget callbacks on a "subshell" thread, while an
  OpenGL context is current on one thread only: a slider callback would render garbage.
* VTK's offscreen EGL window shares the EGL display with moderngl.  Creating the first pyvista
  plotter, or closing the last one, terminates that display; a context that is not current on
  any thread at that moment dies with it and every later render comes back black.

Both vanish when every GL call runs on one thread that creates the context, keeps it current
for the life of the process and never runs anything else: EGL does not destroy a context that
is current, and callbacks from any thread are marshalled onto the GL thread.  :func:`call` is
the only door into it; moderngl objects never leave it, callers get numpy arrays back.

The thread's stack
------------------
Mesa's GLSL compiler recurses over the expression tree: a long density (about 20 000 terms,
120 kB) overflowed the 8 MiB stack of an ordinary thread and killed the process (SIGSEGV).
The GL thread is started with :data:`GL_THREAD_STACK` (virtual memory, used only as deep as
the compiler goes), and snippets above :data:`tplib.gl.student_code.MAX_SNIPPET_CHARS` are refused.

Mesa's shader cache
-------------------
tplib gives its process a Mesa shader cache of its own, in a folder with room for it, or turns
it off and says so (:mod:`tplib.gl.shader_cache`): set when ``tplib.gl`` is imported, before
any EGL display is opened.  tplib keeps its own in-process program cache as well; the private
Mesa cache is what lets a program compile without the GIL (:func:`tplib.gl.rawgl.precompile`:
compiled once through ctypes, then moderngl's compile of the same source is a cache hit).

Interrupts
----------
The long work of a job (compiling, drawing, dispatching, waiting) runs in ctypes calls, which
release the GIL, so the caller's wait is interrupted by Ctrl-C at once and the other threads
run meanwhile.  The interrupted job is abandoned: it stops at its next long call
(:data:`tplib.gl.rawgl.checkpoint`) and releases what it made; the driver call in progress
cannot be cut, so the next job starts when that one returns, and its caller is told so, with
the time that call has run and the time left (:class:`DriverBusyWarning`, from
:func:`tplib.gl.rawgl.in_progress`).

Fork
----
The GL thread does not exist in a child made by ``fork`` (the default of ``multiprocessing``
on Linux), and a context inherited from the parent cannot be used there.  In such a child
every tplib GL call raises :class:`GLForkedError` at once, naming the ``spawn`` start method,
instead of waiting forever for a thread that is not there.  A child forked before the parent's
first GL call makes its own context as usual.

Runaway loops and lost contexts
-------------------------------
llvmpipe stops every loop after 65 535 iterations, silently: ``while (true) {}`` ends instead
of hanging, and a loop meant to run 100 000 times runs 65 535 times, with no error.  A GPU
driver runs it all, or hangs on a runaway loop and then resets the GPU.  After each job the GL thread
asks ``glGetGraphicsResetStatus``; when the driver reports a reset, the context is made again
(every cached object is dropped with the old one) and the job's caller gets
:class:`GLContextLostError`, so the kernel keeps working.  The context is not created with
the robustness flag (moderngl does not offer it), so a driver may also report nothing.

Backend
-------
``TPLIB_GL_BACKEND`` chooses the glcontext backend: ``egl`` (default, headless, works with
Mesa llvmpipe or a GPU driver) or ``x11`` (GLX; needs a display).  glcontext knows ``x11`` only
as its platform default, not by name (``backend="x11"`` is "Cannot find supported backend"), so
``x11`` is asked for by giving no backend.
"""
from __future__ import annotations

import os
import queue
import threading
import warnings
from concurrent.futures import Future
from dataclasses import dataclass

from tplib.gl import environment, rawgl, shader_cache
from tplib.gl.cache import clear_all
from tplib.gl.messages import _

# Mesa reads these when an EGL display is first opened, perhaps by VTK before tplib's first
# call: so at import
rawgl.shader_cache_dir = shader_cache.private_cache()

BACKENDS = ("egl", "x11")
REQUIRED_GL_VERSION = 430  # compute shaders and SSBOs; 3D textures, GS and TF come with it
GL_THREAD_STACK = 512 * 2**20  # bytes; Mesa's compiler recurses per term of an expression

class GLUnavailableError(RuntimeError):
    """No OpenGL context with what the lab needs could be created."""


class GLForkedError(RuntimeError):
    """A GL call in a process forked after the parent's GL context was made (see "Fork")."""


class DriverBusyWarning(UserWarning):
    """A call waits for the driver call of a job its caller interrupted (see "Interrupts")."""


class _Abandoned(BaseException):
    """Raised on the GL thread at a checkpoint of a job whose caller was interrupted."""


class GLContextLostError(RuntimeError):
    """The driver reset the GPU during a job (a runaway shader, for example); the context
    has been made again, and the next call works on the new one."""


@dataclass(frozen=True)
class Limits:
    """The GL limits the lab depends on, read once from the live context."""

    renderer: str
    vendor: str
    version: str
    version_code: int
    max_3d_texture_size: int
    max_framebuffer_layers: int
    max_geometry_output_vertices: int
    max_geometry_total_output_components: int
    max_transform_feedback_interleaved_components: int
    max_transform_feedback_separate_attribs: int
    max_shader_storage_block_size: int
    max_compute_shared_memory_size: int
    max_texture_size: int
    compute_shaders: bool = True  # whether a compute shader can be made (see _has_compute)

    @property
    def software(self) -> bool:
        """True on a software rasteriser (llvmpipe, softpipe, swrast)."""
        r = self.renderer.lower()
        return any(name in r for name in ("llvmpipe", "softpipe", "swrast"))


def backend_name() -> str:
    """The backend chosen by ``TPLIB_GL_BACKEND`` (default ``egl``), validated."""
    name = os.environ.get("TPLIB_GL_BACKEND", "egl").strip().lower()
    if name not in BACKENDS:
        raise ValueError(
            f"TPLIB_GL_BACKEND={name!r} is not a known backend; choose one of {BACKENDS} "
            f"(or unset it for 'egl')."
        )
    return name


class _GLThread:
    """A daemon thread that owns the context and runs submitted callables in order."""

    def __init__(self) -> None:
        self._jobs: queue.Queue = queue.Queue()
        self._thread: threading.Thread | None = None
        self._lock = threading.Lock()
        self.ctx = None
        self.limits: Limits | None = None
        self._startup_error: BaseException | None = None
        # contexts lost to a reset, kept referenced so that no new context gets their id():
        # caches keyed by id(ctx) outside ContextCache must never hand their objects on
        self._lost: list = []
        self._current: threading.Event | None = None  # set when the running job's caller left
        self.forked = False

    # -- the thread -------------------------------------------------------------------------
    def _start(self) -> None:
        ready = threading.Event()
        self._thread = threading.Thread(
            target=self._main, args=(ready,), name="tplib-gl", daemon=True
        )
        previous = threading.stack_size(GL_THREAD_STACK)  # applies to threads started now
        try:
            self._thread.start()
        finally:
            threading.stack_size(previous)
        ready.wait()

    def _main(self, ready: threading.Event) -> None:
        try:
            self.ctx, self.limits = _create_context(backend_name())
        except BaseException as exc:  # reported to every caller, never swallowed
            self._startup_error = exc
        ready.set()
        while True:
            fn, args, kwargs, future, abandoned = self._jobs.get()
            if abandoned.is_set() or not future.set_running_or_notify_cancel():
                continue
            self._current = abandoned
            try:
                if self._startup_error is not None:
                    raise self._startup_error
                result = fn(*args, **kwargs)
                self._check_reset()
                future.set_result(result)
            except BaseException as exc:
                try:
                    self._check_reset()
                except GLContextLostError as lost:
                    exc = lost
                future.set_exception(exc)
            finally:
                self._current = None

    def checkpoint(self) -> None:
        """On the GL thread: stop the running job if its caller was interrupted."""
        if self._current is not None and self._current.is_set():
            raise _Abandoned("the caller of this job was interrupted")

    def _check_reset(self) -> None:
        """Make the context again if the driver reports that it was reset."""
        if self.ctx is None or rawgl.graphics_reset_status() == 0:
            return
        old = self.ctx
        self._lost.append(old)
        clear_all(old)  # the objects died with the context
        try:
            old.release()
        except Exception:  # a lost context may refuse even that; it is dropped either way
            pass
        self.ctx, self.limits = _create_context(backend_name())
        raise GLContextLostError(
            "the GPU driver reset the OpenGL context during this call (a shader that runs too "
            "long, e.g. a loop that never ends, can cause it); tplib made a new context, so "
            "the next call works: fix the shader and run it again")

    # -- the door ---------------------------------------------------------------------------
    def call(self, fn, *args, **kwargs):
        if threading.current_thread() is self._thread:
            return fn(*args, **kwargs)  # already on the GL thread (a pass calling a pass)
        if self.forked:
            raise GLForkedError(FORK_ADVICE)
        with self._lock:
            if self._thread is None:
                self._start()
        shader_cache.warn_once()  # a cache moved or turned off: said once, to the caller
        self._say_if_still_interrupted()
        future: Future = Future()
        abandoned = threading.Event()
        self._jobs.put((fn, args, kwargs, future, abandoned))
        try:
            return future.result()
        except BaseException:
            abandoned.set()  # Ctrl-C (or any exception) while waiting: the job stops early
            raise

    def _say_if_still_interrupted(self) -> None:
        """Warn (:class:`DriverBusyWarning`) when this call must wait for the driver call of a
        job whose caller was interrupted (it cannot be cut), with the time it has run and the
        time left, instead of a silent wait."""
        current = self._current
        running = rawgl.in_progress()
        if current is None or not current.is_set() or running is None:
            return
        what, elapsed, expected = running
        if expected is None:
            left = _("tplib cannot tell how long it still takes")
        elif expected > elapsed:
            left = _("about {left:.0f} s left").format(left=max(1.0, expected - elapsed))
        else:
            left = _("that is longer than this machine's earlier compiles suggested (about "
                     "{expected:.0f} s: it may be busy), so tplib cannot tell how long it still "
                     "takes").format(expected=expected)
        warnings.warn(_("this call waits for the one you interrupted: the driver's {what} cannot "
                        "be cut and has run {elapsed:.0f} s; {left}. Your call runs right "
                        "after.").format(what=what, elapsed=elapsed, left=left),
                      DriverBusyWarning, stacklevel=4)

    def after_fork_in_child(self) -> None:
        """The child of a fork has no GL thread: refuse GL calls if the parent had one."""
        if self._thread is not None:
            self.forked = True
        self._lock = threading.Lock()  # perhaps held by another thread of the parent


FORK_ADVICE = (
    "this process was forked from one that had already used tplib's OpenGL context (the "
    "'fork' start method, multiprocessing's default on Linux), and that context cannot be "
    "used in the child. Start worker processes with the 'spawn' start method instead: "
    "multiprocessing.get_context('spawn').Pool(...), or "
    "concurrent.futures.ProcessPoolExecutor(mp_context=multiprocessing.get_context('spawn')); "
    "or make the first GL call only after forking.")


_GL = _GLThread()
rawgl.checkpoint = _GL.checkpoint
if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_GL.after_fork_in_child)


def call(fn, *args, **kwargs):
    """Run ``fn(ctx, *args, **kwargs)`` on the GL thread and return its result.

    ``fn`` receives the moderngl context as first argument.  Exceptions raised on the GL
    thread are re-raised in the caller.  Call from any thread; nested calls run inline.

    Parameters
    ----------
    fn : callable
        ``fn(ctx, *args, **kwargs)``; it must not return a moderngl object that the caller
        would use off the GL thread (return numpy arrays).

    Returns
    -------
    object
        What ``fn`` returned.

    Raises
    ------
    GLUnavailableError
        When no context could be made (every call raises it, with the install hint).
    """
    return _GL.call(lambda: fn(_GL.ctx, *args, **kwargs))


def limits() -> Limits:
    """The limits of the live context (creates it on first use)."""
    return call(lambda ctx: _GL.limits)


def known_limits() -> Limits | None:
    """The limits of the live context, or None before it is made (starts nothing)."""
    return _GL.limits


def on_gl_thread() -> bool:
    """True when the calling code runs on the GL thread."""
    return threading.current_thread() is _GL._thread


def _offered(settings: dict) -> str | None:
    """What the driver offers when asked for any context (its version and renderer), or None
    when not even that can be made: measured for the advice of a failure."""
    import moderngl

    try:
        ctx = moderngl.create_standalone_context(**settings)
    except Exception:
        return None
    try:
        return f"{ctx.info['GL_VERSION']}, {ctx.info['GL_RENDERER']}"
    except Exception:  # a context that cannot even say what it is
        return None
    finally:
        ctx.release()


def _has_compute(ctx) -> bool:
    """Whether this context makes a compute shader: not always so in a 4.3 context, e.g. with
    ``MESA_EXTENSION_OVERRIDE=-GL_ARB_compute_shader`` and ``MESA_GL_VERSION_OVERRIDE=4.5``."""
    try:
        shader = ctx.compute_shader("#version 430\nlayout(local_size_x = 1) in;\nvoid main() {}\n")
    except Exception:
        return False
    shader.release()
    return True


def _create_context(backend: str):
    """Make the context on the calling (GL) thread, read its limits, check what the lab needs."""
    try:
        import moderngl
    except ImportError as exc:  # pragma: no cover - moderngl is a hard dependency
        raise GLUnavailableError(f"moderngl is not importable ({exc}).\n"
                                 f"{environment.install_hint()}") from exc
    settings = {"backend": backend} if backend != "x11" else {}  # x11: glcontext's default
    try:
        ctx = moderngl.create_standalone_context(require=REQUIRED_GL_VERSION, **settings)
    except Exception as exc:
        advice = environment.failure_advice(backend, _offered(settings))
        raise GLUnavailableError(
            f"Could not create an OpenGL {REQUIRED_GL_VERSION // 100}.{REQUIRED_GL_VERSION % 100 // 10} "
            f"context with backend {backend!r}: {exc}\n{advice}"
        ) from exc
    try:
        lim = _read_limits(ctx)
    except Exception as exc:  # e.g. no glGetIntegerv entry point: not a usable context
        try:
            offered = f"{ctx.info['GL_VERSION']}, {ctx.info['GL_RENDERER']}"
        except Exception:
            offered = None
        ctx.release()
        raise GLUnavailableError(
            f"The OpenGL context was made but its limits could not be read: {exc}\n"
            f"{environment.failure_advice(backend, offered, str(exc))}"
        ) from exc
    missing = [
        what
        for what, ok in (
            ("3D textures of at least 256^3", lim.max_3d_texture_size >= 256),
            ("geometry shaders emitting at least 15 vertices", lim.max_geometry_output_vertices >= 15),
            ("transform feedback of at least 8 components",
             lim.max_transform_feedback_interleaved_components >= 8),
            ("layered framebuffers", lim.max_framebuffer_layers >= 256),
        )
        if not ok
    ]
    if missing:
        ctx.release()
        raise GLUnavailableError(
            f"The OpenGL context ({lim.renderer}, {lim.version}) lacks: {', '.join(missing)}.\n"
            f"{environment.failure_advice(backend, f'{lim.version}, {lim.renderer}', ', '.join(missing))}"
        )
    rawgl.mesa_driver = "mesa" in lim.version.lower()  # Mesa's cache makes precompile pay
    return ctx, lim


def _read_limits(ctx) -> Limits:
    info = ctx.info

    def geti(name: str) -> int:
        value = info.get(name, 0)
        return int(value[0] if isinstance(value, tuple) else value)

    return Limits(
        renderer=str(info["GL_RENDERER"]),
        vendor=str(info["GL_VENDOR"]),
        version=str(info["GL_VERSION"]),
        version_code=ctx.version_code,
        max_3d_texture_size=geti("GL_MAX_3D_TEXTURE_SIZE"),
        max_framebuffer_layers=geti("GL_MAX_FRAMEBUFFER_LAYERS"),
        max_geometry_output_vertices=geti("GL_MAX_GEOMETRY_OUTPUT_VERTICES"),
        max_geometry_total_output_components=rawgl.get_integer("GL_MAX_GEOMETRY_TOTAL_OUTPUT_COMPONENTS"),
        max_transform_feedback_interleaved_components=rawgl.get_integer(
            "GL_MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS"
        ),
        max_transform_feedback_separate_attribs=rawgl.get_integer("GL_MAX_TRANSFORM_FEEDBACK_SEPARATE_ATTRIBS"),
        max_shader_storage_block_size=geti("GL_MAX_SHADER_STORAGE_BLOCK_SIZE"),
        max_compute_shared_memory_size=rawgl.get_integer("GL_MAX_COMPUTE_SHARED_MEMORY_SIZE"),
        max_texture_size=geti("GL_MAX_TEXTURE_SIZE"),
        compute_shaders=_has_compute(ctx),
    )
