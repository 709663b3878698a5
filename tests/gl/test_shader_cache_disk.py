"""A nearly full disk never kills the kernel through Mesa's shader cache (tplib.gl.shader_cache):
the cache moves to a folder with room, or is turned off, and tplib says so once; a cache whose
disk fills up later in the session keeps working.  Each run in a fresh process, since the
fault it guards against is a SIGBUS."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tplib.gl import shader_cache

pytestmark = pytest.mark.gl

# a fresh process whose disk_usage reports FREE bytes free in the folders named by FULL
# (a colon-separated list): the free space tplib reads, everything else real
FAKE_FULL = """
import os, shutil
real = shutil.disk_usage
full = [p for p in os.environ["FULL"].split(":") if p]
def usage(path):
    found = real(path)
    if any(os.path.realpath(path).startswith(os.path.realpath(f)) for f in full):
        return found._replace(free=int(os.environ["FREE"]))
    return found
shutil.disk_usage = usage
"""

RENDER = """
import os, warnings
warnings.simplefilter("always")
import tplib.gl as gl
from tplib.lessons.start_here import first_picture
image = first_picture(45.0, 64)
print("LIT", int(image[32, 32, :3].astype(int).sum()))
print("CACHE", os.environ.get("MESA_SHADER_CACHE_DISABLE"), gl.rawgl.shader_cache_dir)
"""


def _env(tmp_path, **extra):
    env = {k: v for k, v in os.environ.items()
           if not k.startswith("MESA_") and k != shader_cache.PRIVATE}
    (tmp_path / "tmp").mkdir(exist_ok=True)
    env.update({"TMPDIR": str(tmp_path / "tmp"), "XDG_CACHE_HOME": str(tmp_path / "cache"),
                "HOME": str(tmp_path), **extra})
    return env


def _run(code, env):
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=env, timeout=600)
    assert proc.returncode == 0, (proc.returncode, proc.stderr[-3000:])
    return proc, dict(line.split(" ", 1) for line in proc.stdout.splitlines() if " " in line)


def test_a_nearly_full_temporary_folder_moves_the_cache_and_says_so(tmp_path):
    env = _env(tmp_path, FULL=str(tmp_path / "tmp"), FREE="16384")
    proc, out = _run(FAKE_FULL + RENDER, env)
    assert int(out["LIT"]) > 100
    disable, folder = out["CACHE"].split()
    assert disable == "false" and Path(folder).parent == tmp_path / "cache" / "tplib"
    assert (Path(folder) / "mesa_shader_cache" / "index").stat().st_size == shader_cache.INDEX_BYTES
    assert proc.stderr.count("ShaderCacheWarning") == 1, proc.stderr  # said once
    assert f"{tmp_path / 'tmp'} (16 KiB free)" in proc.stderr and folder in proc.stderr
    assert not list((tmp_path / "tmp").iterdir())  # nothing left in the full folder


@pytest.mark.full  # ~2 s: a fresh process
def test_no_folder_with_room_turns_the_cache_off_and_says_so(tmp_path):
    env = _env(tmp_path, FULL=f"{tmp_path / 'tmp'}:{tmp_path / 'cache'}", FREE="16384")
    proc, out = _run(FAKE_FULL + RENDER, env)
    assert int(out["LIT"]) > 100
    assert out["CACHE"].split() == ["true", "None"]
    assert proc.stderr.count("ShaderCacheWarning") == 1, proc.stderr
    assert "turned off" in proc.stderr and "16 KiB free" in proc.stderr


@pytest.mark.full  # ~2 s: a fresh process
def test_the_cache_choice_of_the_environment_is_not_reported(tmp_path):
    env = _env(tmp_path, MESA_SHADER_CACHE_DISABLE="true")
    proc, out = _run(RENDER, env)
    assert out["CACHE"].split() == ["true", "None"] and "ShaderCacheWarning" not in proc.stderr


@pytest.fixture
def tmpfs(tmp_path):
    """``mount(size)``: a tmpfs of ``size`` at a fresh folder (root only), unmounted after."""
    mounted = []

    def mount(size: str) -> Path:
        where = tmp_path / f"tmpfs{len(mounted)}"
        where.mkdir()
        if os.geteuid() != 0 or shutil.which("mount") is None:
            pytest.skip("mounting a small tmpfs needs root")
        proc = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(where)],
                              capture_output=True, text=True)
        if proc.returncode != 0:
            pytest.skip(f"cannot mount a tmpfs here: {proc.stderr.strip()}")
        mounted.append(where)
        return where

    yield mount
    for where in mounted:
        subprocess.run(["umount", "-l", str(where)], capture_output=True)


def _fill(folder: Path, leave: int) -> None:
    """Fill ``folder``'s file system until ``leave`` bytes are free."""
    with open(folder / "fill", "wb") as out:
        while shutil.disk_usage(folder).free > leave:
            out.write(bytes(min(2**20, shutil.disk_usage(folder).free - leave)))
            out.flush()


@pytest.mark.full  # ~2 s: a fresh process (the faked folder above runs by default)
def test_a_real_temporary_folder_with_16_kib_free_does_not_kill_the_first_link(tmp_path, tmpfs):
    # what killed the kernel (SIGBUS at the first program link): a nearly full /tmp
    small = tmpfs("256k")
    _fill(small, 16 * 1024)
    proc, out = _run(RENDER, _env(tmp_path, TMPDIR=str(small)))
    assert int(out["LIT"]) > 100 and "ShaderCacheWarning" in proc.stderr


FILL_LATER = RENDER + """
import shutil
from pathlib import Path
folder = Path(os.environ["TMPDIR"])
with open(folder / "fill", "wb") as out:
    try:
        while True:
            out.write(bytes(2**20))
            out.flush()
    except OSError:
        pass
print("FREE", shutil.disk_usage(folder).free)
import moderngl
def programs(ctx):  # new programs: each link looks its key up in the index, and stores it
    for i in range(200):
        ctx.program(vertex_shader=f"#version 430\\nvoid main() {{ gl_Position = vec4({i}.0); }}",
                    fragment_shader=f"#version 430\\nout vec4 c;\\nvoid main() {{ c = vec4({i}.0); }}"
                    ).release()
    return 200
print("LINKED", gl.call(programs))
"""


def test_a_cache_whose_disk_fills_up_later_keeps_the_kernel_alive(tmp_path, tmpfs):
    room = tmpfs(f"{(shader_cache.INDEX_BYTES + shader_cache.MIN_FREE_BYTES) // 2**20 + 8}m")
    proc, out = _run(FILL_LATER, _env(tmp_path, TMPDIR=str(room)))
    disable, folder = out["CACHE"].split()
    assert disable == "false" and Path(folder).parent == room  # the cache was there
    assert int(out["FREE"]) < 2**20 and out["LINKED"] == "200"
