"""Give memory the kernel has freed back to the system (a class shares one node).

glibc's allocator keeps what a process frees for its next allocations: after a 128³ grid, a
3D view or the lab's world, a kernel's resident memory stays at its peak although most of it is
free (``benchmarks/bench_class.py``: 85 MiB of notebook 03's 650).  ``malloc_trim(0)`` returns
the free pages.  In a Jupyter kernel tplib calls it after each cell (a few milliseconds, nothing
during a slider's drag: widget callbacks are not cells), and :func:`tplib.display.view3d.show` after a
3D view.  Elsewhere (another C library, no kernel) it does nothing.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import functools
import sys


@functools.lru_cache(maxsize=1)
def _malloc_trim():
    name = ctypes.util.find_library("c")
    try:
        return ctypes.CDLL(name).malloc_trim if name else None
    except (OSError, AttributeError):  # not glibc (musl, macOS)
        return None


def give_back(*_ignored) -> bool:
    """Return freed heap pages to the system; True where the C library can (glibc)."""
    trim = _malloc_trim()
    if trim is None:
        return False
    trim(0)
    return True


def after_each_cell() -> bool:
    """In an IPython kernel, run :func:`give_back` after every cell (once); True if set."""
    if "IPython" not in sys.modules:  # a script: not a kernel, and no IPython to load
        return False
    shell = sys.modules["IPython"].get_ipython()
    if shell is None or getattr(shell, "kernel", None) is None or _malloc_trim() is None:
        return False
    if give_back not in shell.events.callbacks["post_run_cell"]:
        shell.events.register("post_run_cell", give_back)
    return True
