"""tplib — the "TP Shaders" graphics lab, as notebooks that run the real shaders offscreen.

Part 1 (Q1–Q4): :mod:`tplib.parallax`.  Part 2 (Q5–Q12): :mod:`tplib.marching_cubes`.
The GL layer (one offscreen context on its own thread): :mod:`tplib.gl`.
"""
import os as _os

# VTK must pick its EGL window before it loads, or it prints "bad X server connection"
# into notebook outputs on a machine with no display.
_os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

__version__ = "0.1.0"

# The exercise blocks of the shaders are blank: the lab without that step (or the student's own
# lines, once they passed) fills them, registered before any pass can run.
from tplib.student import blocks as _blocks  # noqa: E402

_blocks.register()

# The GL layer's messages go through the one catalogue (it imports nothing of tplib itself).
from tplib import i18n as _i18n  # noqa: E402
from tplib.gl import messages as _gl_messages  # noqa: E402

_gl_messages.set_catalogue(_i18n._)

from tplib.display.kernel_memory import after_each_cell as _after_each_cell  # noqa: E402

_after_each_cell()  # in a kernel: freed memory goes back to the system after each cell
