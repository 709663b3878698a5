"""tplib.display.kernel_memory: a kernel gives freed memory back after each cell (bench_class measures how much)."""
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

PROBE = """
import sys
from IPython.core.interactiveshell import InteractiveShell
from tplib.display import kernel_memory as _memory
shell = InteractiveShell.instance()
print("no kernel:", _memory.after_each_cell(), _memory.give_back in shell.events.callbacks["post_run_cell"])
shell.kernel = object()          # as in ipykernel
print("kernel:", _memory.after_each_cell(), _memory.after_each_cell(),
      shell.events.callbacks["post_run_cell"].count(_memory.give_back))
shell.run_cell("x = 1")          # the hook runs after a cell without error
print("ran:", shell.user_ns["x"])
"""


def test_a_kernel_gets_the_hook_once_and_a_plain_shell_none():
    out = subprocess.run([sys.executable, "-c", PROBE], cwd=REPO, capture_output=True, text=True,
                         timeout=120, env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"})
    assert out.returncode == 0, out.stderr[-2000:]
    lines = out.stdout.splitlines()
    assert lines[0] == "no kernel: False False"
    glibc = "True" if sys.platform.startswith("linux") else "False"
    assert lines[1] == ("kernel: True True 1" if glibc == "True" else "kernel: False False 0")
    assert lines[2] == "ran: 1"


def test_give_back_says_whether_the_c_library_can():
    from tplib.display import kernel_memory as _memory

    assert _memory.give_back() is (_memory._malloc_trim() is not None)
