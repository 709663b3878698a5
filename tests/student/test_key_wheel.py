"""The wheel carries the teacher's key packed: ``tplib/_key.bin``, made by the build
hook (hatch_build.py) from teacher/key, never written into the source tree; no key line in plain
text in any file of the wheel; the installed copy's key is the folder's."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from key_lines import leaks
from tplib.student import key as _key

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))  # hatch_build.py, at the checkout's root
checkout = pytest.mark.skipif(not (ROOT / "pyproject.toml").exists(),
                              reason="needs the source checkout")

#: key lines that tplib's Python says on purpose, and why (every other one is a leak)
SAID_ON_PURPOSE = {
    ("q01.glsl", "colour=phong(base,n,light_dir,view_dir,32.0)"):
        "the call of phong whose signature Q1's hint 3 gives; the answer is the decoding",
    ("q04.glsl", "text_coords=text_coords-p"):
        "the sign that Q4's FAIL for an added offset gives; the answer is p",
}


def test_pack_and_unpack_give_the_folders_files_back():
    files = _key.read_folder(ROOT / "teacher" / "key")
    assert files and files == _key.files()
    packed = _key.pack(files)
    assert _key.unpack(packed) == files
    assert not leaks(packed.decode("ascii"))  # opening the file shows no answer


@checkout
def test_the_build_hook_packs_the_key_outside_the_tree(tmp_path):
    import hatch_build

    packed = hatch_build.pack_key(ROOT, tmp_path)
    assert packed.parent == tmp_path and packed.name == "_key.bin"
    assert _key.unpack(packed.read_bytes()) == _key.read_folder(ROOT / "teacher" / "key")
    assert not (ROOT / "tplib" / "student" / "_key.bin").exists()
    empty = tmp_path / "tree"
    (empty / "tplib" / "student").mkdir(parents=True)
    (empty / "tplib" / "student" / "key.py").write_text((ROOT / "tplib" / "student" / "key.py").read_text())
    with pytest.raises(FileNotFoundError, match="no teacher's key to pack"):
        hatch_build.pack_key(empty, tmp_path)


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    pytest.importorskip("hatchling")
    out = tmp_path_factory.mktemp("wheel")
    proc = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps",
                           "--no-build-isolation", "-q", "-w", str(out), str(ROOT)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    (path,) = out.glob("tplib-*.whl")
    return path


@checkout
@pytest.mark.full
def test_the_wheel_carries_the_key_packed_and_no_key_line_in_plain_text(wheel):
    archive = zipfile.ZipFile(wheel)
    names = archive.namelist()
    assert "tplib/student/_key.bin" in names
    assert not [n for n in names if n.startswith("teacher/") or "/teacher/" in n]
    found = []
    for name in names:
        try:
            text = archive.read(name).decode("utf-8")
        except UnicodeDecodeError:
            continue
        found += [(name, *leak) for leak in leaks(text) if leak not in SAID_ON_PURPOSE]
    assert not found, found
    assert not (ROOT / "tplib" / "student" / "_key.bin").exists()  # the tree never holds it


@checkout
@pytest.mark.full
def test_the_installed_copy_reads_the_same_key(wheel, tmp_path):
    zipfile.ZipFile(wheel).extractall(tmp_path / "site")
    code = ("import json; from tplib.student import key as _key; assert _key.key_dir() is None; "
            "print(json.dumps(_key.files()))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=tmp_path, env={**os.environ, "PYTHONPATH": str(tmp_path / "site")})
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout) == _key.read_folder(ROOT / "teacher" / "key")
