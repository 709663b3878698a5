"""Mesa's shader cache for this process: a folder of its own, with room, or none.

Why a cache of its own
----------------------
Mesa keeps compiled shaders on disk (``~/.cache/mesa_shader_cache``) and, with a warm cache,
has been seen to accept a shader that a cold one refuses (``#version 450`` in a snippet).
So that a result never depends on what an earlier run left there, tplib gives its process a
cache of its own: an empty folder (``MESA_SHADER_CACHE_DIR``, set when ``tplib.gl`` is
imported, before any EGL display is opened), removed by the next tplib process once this one
has ended (not at exit: Mesa may still be writing into it then).  Unless the environment sets
``MESA_SHADER_CACHE_DISABLE`` itself: then its choice stands.  The cache is what lets a program
compile without the GIL (:func:`tplib.gl.rawgl.precompile`).

A full disk
-----------
Mesa maps its cache's index (``mesa_shader_cache/index``, :data:`INDEX_BYTES`) into memory
after sizing it with ``ftruncate``, which reserves no disk: when the folder's file system is
full, the first write into a page of the index kills the process with SIGBUS, at the first
program link (a nearly full ``/tmp``) or later in the session (once ``/tmp`` fills up).  So:

* the index is written whole before Mesa opens it (:func:`reserve`): Mesa finds it at its
  size and keeps it, and its pages are on disk already; a cache entry that no longer fits is
  a failed ``write``, which Mesa shrugs off;
* a folder is used only with :data:`MIN_FREE_BYTES` free once the index is written, and the
  cache is bounded by :data:`MAX_SIZE` (``MESA_SHADER_CACHE_MAX_SIZE``, unless the environment
  sets it), so that it cannot fill that room by itself;
* the folders tried are the temporary folder (``TMPDIR``), then the user's cache folder
  (``XDG_CACHE_HOME``, else ``~/.cache``, in ``tplib/``); when neither has room the cache is
  turned off (``MESA_SHADER_CACHE_DISABLE=true``: every compile holds the GIL, as moderngl's
  do).  Either change is said once, at the first GL call (:func:`notice`).
"""
from __future__ import annotations

import errno
import os
import shutil
import tempfile
import warnings

from tplib.gl.messages import _

PRIVATE = "TPLIB_PRIVATE_SHADER_CACHE"  # the cache directory tplib made for this process
PREFIX = "tplib-shader-cache-"  # + the pid of the process it belongs to + "-"
INDEX_BYTES = 8 + 65_536 * 20
"""Mesa's cache index: a 64-bit total size, then 65 536 keys of 20 bytes (Mesa's
``CACHE_INDEX_MAX_KEYS`` and ``CACHE_KEY_SIZE``)."""
INDEX_PATH = ("mesa_shader_cache", "index")  # where Mesa keeps it under MESA_SHADER_CACHE_DIR
MAX_SIZE = "64M"
"""The bound tplib gives Mesa's cache (``MESA_SHADER_CACHE_MAX_SIZE``); a whole lab's programs
take a few MB."""
MIN_FREE_BYTES = 96 * 2**20
"""What a folder must have free, once the index is written, to hold the cache: more than
:data:`MAX_SIZE`, so that the cache alone never fills it."""


class ShaderCacheWarning(UserWarning):
    """Mesa's shader cache was moved out of a full temporary folder, or turned off."""


_change: dict = {}  # what tplib changed and why, said at the first GL call (see notice())
_said = False


def remove_stale(folder: str) -> None:
    """Remove the private caches, in ``folder``, of processes that have ended."""
    try:
        names = os.listdir(folder)
    except OSError:
        return
    for name in names:
        if not name.startswith(PREFIX):
            continue
        pid = name[len(PREFIX):].split("-", 1)[0]
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            os.kill(int(pid), 0)
        except ProcessLookupError:
            shutil.rmtree(os.path.join(folder, name), ignore_errors=True)
        except OSError:  # alive, another user's
            pass


def reserve(path: str, size: int) -> None:
    """Write ``size`` bytes of zeros at ``path`` with their disk space allocated (OSError,
    ENOSPC among them, when it does not fit)."""
    fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_TRUNC, 0o644)
    try:
        try:
            os.posix_fallocate(fd, 0, size)
            return
        except (AttributeError, OSError) as exc:  # no fallocate here (macOS, some file systems)
            if isinstance(exc, OSError) and exc.errno not in (errno.EOPNOTSUPP, errno.EINVAL):
                raise
        block = bytes(2**16)
        for start in range(0, size, len(block)):
            os.write(fd, block[:min(len(block), size - start)])
        os.fsync(fd)
    finally:
        os.close(fd)


def user_cache_folder() -> str:
    """The user's cache folder for tplib: ``$XDG_CACHE_HOME/tplib``, else ``~/.cache/tplib``."""
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "tplib")


def _size(n: int) -> str:
    return f"{n / 2**20:.1f} MiB" if n >= 2**20 else f"{n / 1024:.0f} KiB"


def _make_in(folder: str) -> tuple[str | None, int | str]:
    """A private cache in ``folder`` with its index written and room left: ``(path, "")``, or
    ``(None, the bytes free or the error)``."""
    try:
        os.makedirs(folder, exist_ok=True)
        free = shutil.disk_usage(folder).free
    except OSError as exc:
        return None, exc.strerror or str(exc)
    if free < INDEX_BYTES + MIN_FREE_BYTES:
        return None, free
    path = None
    try:
        path = tempfile.mkdtemp(prefix=f"{PREFIX}{os.getpid()}-", dir=folder)
        os.makedirs(os.path.join(path, *INDEX_PATH[:-1]))
        reserve(os.path.join(path, *INDEX_PATH), INDEX_BYTES)
        free = shutil.disk_usage(folder).free
    except OSError as exc:
        if path is not None:
            shutil.rmtree(path, ignore_errors=True)
        return None, exc.strerror or str(exc)
    if free < MIN_FREE_BYTES:
        shutil.rmtree(path, ignore_errors=True)
        return None, free
    remove_stale(folder)
    return path, ""


def private_cache() -> str | None:
    """Make this process's own Mesa shader cache and point Mesa at it (see the module's
    docstring); None when the environment chose itself, or when no folder had room (the
    cache is then off).  A child process inherits the parent's variables: it is told apart by
    ``TPLIB_PRIVATE_SHADER_CACHE`` and makes its own."""
    inherited = os.environ.get(PRIVATE)
    if "MESA_SHADER_CACHE_DISABLE" in os.environ and (
            inherited is None or os.environ.get("MESA_SHADER_CACHE_DIR") != inherited):
        return None
    tried = []
    for folder in (tempfile.gettempdir(), user_cache_folder()):
        path, why = _make_in(folder)
        if path is not None:
            break
        tried.append((folder, why))
    if tried:
        _change.update(path=path, tried=tried)
    if path is None:
        os.environ.update(MESA_SHADER_CACHE_DISABLE="true")
        os.environ.pop(PRIVATE, None)
        return None
    os.environ.update(MESA_SHADER_CACHE_DISABLE="false", MESA_SHADER_CACHE_DIR=path,
                      **{PRIVATE: path})
    os.environ.setdefault("MESA_SHADER_CACHE_MAX_SIZE", MAX_SIZE)
    return path


def notice() -> str | None:
    """What tplib changed about the cache and why, in the chosen language (None: nothing)."""
    if not _change:
        return None
    need = _size(INDEX_BYTES + MIN_FREE_BYTES)
    tried = "; ".join(_("{folder} ({why})").format(
        folder=f, why=_("{free} free").format(free=_size(w)) if isinstance(w, int) else w)
        for f, w in _change["tried"])
    if _change["path"] is None:
        return _("Mesa's shader cache is turned off: it needs {need} free, and no folder had "
                 "that: {tried}. On a full disk it would stop the kernel at the first shader "
                 "(SIGBUS). Shaders still compile, but a long compile now holds the kernel's "
                 "other threads (widgets) while it runs: free some space and restart the "
                 "kernel.").format(need=need, tried=tried)
    return _("Mesa's shader cache is in {path}, since it needs {need} free and {tried} had "
             "less: on a full disk it would stop the kernel at the first shader (SIGBUS). "
             "Nothing else changes.").format(path=_change["path"], need=need, tried=tried)


def warn_once() -> None:
    """Say, once per process, what tplib changed about the cache (:class:`ShaderCacheWarning`);
    called at the first GL call, in the caller's thread."""
    global _said
    text = notice()
    if text is not None and not _said:
        _said = True
        warnings.warn(text, ShaderCacheWarning, stacklevel=4)
