"""Settings for the whole test run (unit tests and notebooks under nbval)."""
import os
import tempfile

# The passes draw the finished lab (the teacher's key in every block, as on the teacher's
# machine), so that the engine's and the lessons' tests measure the lab's pictures; what a
# student sees before an answer is tested on its own (tests/student/test_key_pictures.py,
# tests/student/test_no_key_compiled.py), in processes without this setting.  The students'
# passed lines go to a folder of this run's own, never the home's (the kernels inherit both).
os.environ.setdefault("TPLIB_DRAW_WITH_KEY", "1")
# one folder per test process (each xdist worker imports this file itself): a check passed in
# one process never draws another process's pictures
os.environ["TPLIB_PASSED_DIR"] = tempfile.mkdtemp(prefix="tplib-passed-")

KERNEL_STARTS = 3
"""Tries nbval gets to start a notebook's kernel.  jupyter_client picks the kernel's five TCP
ports as free ones, closes them and hands them to the kernel, which binds them a moment later:
with two test processes (pytest-xdist) and the browser tests' servers opening sockets at once,
another socket can take one in between, and the kernel dies before its first reply ("Kernel died
before replying to kernel_info": every cell of the notebook an error; seen once in a run of the
suite on a loaded machine).  A kernel that dies for another reason dies every time."""

try:
    import nbval.kernel
except ImportError:  # no notebook tests without nbval
    pass
else:
    _start_new_kernel = nbval.kernel.start_new_kernel

    def _start_kernel_again_if_it_died(*args, **kwargs):
        for attempt in range(1, KERNEL_STARTS + 1):
            try:
                return _start_new_kernel(*args, **kwargs)
            except RuntimeError as error:
                if "died" not in str(error) or attempt == KERNEL_STARTS:
                    raise

    nbval.kernel.start_new_kernel = _start_kernel_again_if_it_died
