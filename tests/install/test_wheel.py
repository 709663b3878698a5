"""The wheel ships every shader file, under tplib/shaders/, and the LICENSE, and no answer in any
form: no key line in any file, packed, compressed or encoded; the key reaches the grader as its
own distribution (teacher/, tplib-teacher)."""
import base64
import gzip
import io
import json
import os
import re
import subprocess
import sys
import zipfile
import zlib
from pathlib import Path

import pytest

from key_lines import leaks
from tplib.student import key as _key

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    """The wheel built from this checkout (once for the module)."""
    if not (ROOT / "pyproject.toml").exists():
        pytest.skip("needs the source checkout")
    pytest.importorskip("hatchling")
    out = tmp_path_factory.mktemp("wheel")
    proc = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
         "-w", str(out), str(ROOT)],
        capture_output=True, text=True,
    )
    assert proc.returncode == 0, proc.stderr
    (built,) = out.glob("tplib-*.whl")
    return zipfile.ZipFile(built)


def test_wheel_ships_the_mit_license(wheel):
    names = wheel.namelist()
    licenses = [n for n in names if ".dist-info/licenses/" in n]
    assert [n.rsplit("/", 1)[1] for n in licenses] == ["LICENSE"]
    text = wheel.read(licenses[0]).decode()
    assert text.startswith("MIT License") and "the tplib authors" in text
    assert text == (ROOT / "LICENSE").read_text()
    (metadata,) = [n for n in names if n.endswith(".dist-info/METADATA")]
    fields = wheel.read(metadata).decode()
    assert "License-Expression: MIT" in fields and "License-File: LICENSE" in fields


def test_wheel_contains_every_shader(wheel):
    names = set(wheel.namelist())
    shaders = [p.relative_to(ROOT).as_posix() for p in (ROOT / "shaders").rglob("*") if p.is_file()]
    assert shaders, "no shader files found in the checkout"
    missing = [s for s in shaders if f"tplib/{s}" not in names]
    assert not missing, f"shader files missing from the wheel: {missing}"


def test_wheel_ships_the_picture_widgets_browser_files(wheel):
    """anywidget is given files (static/widget.js as _esm, picture.css as _css), and the
    message table both sides read: each is in the wheel, as in the checkout."""
    static = ROOT / "tplib" / "display" / "static"
    for name in ("widget.js", "picture.css", "messages.json"):
        assert wheel.read(f"tplib/display/static/{name}") == (static / name).read_bytes(), name


# ---- what students install holds no answer in any form -------------------------------------

#: key lines that tplib's Python says on purpose, and why (every other one is a leak)
SAID_ON_PURPOSE = {
    ("q01.glsl", "colour=phong(base,n,light_dir,view_dir,32.0)"):
        "the call of phong whose signature Q1's hint 3 gives; the answer is the decoding",
    ("q04.glsl", "text_coords=text_coords-p"):
        "the sign that Q4's FAIL for an added offset gives; the answer is p",
}
_BLOB = re.compile(rb"[A-Za-z0-9+/=_\-!#$%&()*;<>?@^`{|}~]{40,}")


def _decoded(data: bytes, depth: int = 0):
    """``data`` and everything it holds packed: zlib, gzip or a zip archive (an .npz), and
    each base85, base64 or hex run inside it, decoded, decompressed, recursively."""
    yield data
    if depth > 3:
        return
    for unpack in (zlib.decompress, gzip.decompress, lambda b: zlib.decompress(b, -15)):
        try:
            yield from _decoded(unpack(data), depth + 1)
        except Exception:  # noqa: BLE001 - not that packing
            pass
    if data[:2] == b"PK":
        try:
            with zipfile.ZipFile(io.BytesIO(data)) as inner:
                for name in inner.namelist():
                    yield from _decoded(inner.read(name), depth + 1)
        except zipfile.BadZipFile:
            pass
    for run in _BLOB.findall(data):
        for decode in (base64.b85decode, base64.a85decode, base64.b64decode,
                       base64.urlsafe_b64decode, bytes.fromhex):
            try:
                raw = decode(run.decode("ascii"))
            except Exception:  # noqa: BLE001 - not that encoding
                continue
            yield from _decoded(raw, depth + 1)


def _leaks_in(data: bytes) -> list:
    found = []
    for part in _decoded(data):
        text = part.decode("utf-8", errors="ignore")
        found += [leak for leak in leaks(text) if leak not in SAID_ON_PURPOSE]
    return found


def test_the_scanner_finds_a_key_line_however_it_is_packed():
    line = _key.answer("q10").encode()
    for packed in (zlib.compress(line), base64.b85encode(zlib.compress(line)),
                   b"x = '" + base64.b64encode(gzip.compress(line)) + b"'",
                   _zip({"a.npy": zlib.compress(line)})):
        assert _leaks_in(packed), packed[:40]


def _zip(files: dict) -> bytes:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as archive:
        for name, data in files.items():
            archive.writestr(name, data)
    return out.getvalue()


def test_the_wheel_holds_no_key_line_in_any_file_packed_or_not(wheel):
    names = wheel.namelist()
    assert not [n for n in names if "_key.bin" in n or "teacher" in n.split("/")[0]]
    assert any(n.startswith("tplib/student/references/") for n in names)  # what it holds instead
    found = [(name, *leak) for name in names for leak in _leaks_in(wheel.read(name))]
    assert not found, found


def _site(tmp_path, wheel) -> Path:
    site = tmp_path / "site"
    wheel.extractall(site)
    return site


def _python(code_or_args, site, cwd):
    args = ["-c", code_or_args] if isinstance(code_or_args, str) else code_or_args
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(map(str, site))}
    env.pop("TPLIB_DRAW_WITH_KEY", None)
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, cwd=cwd,
                          env=env)


def test_the_installed_wheel_has_no_key_and_says_where_it_is(wheel, tmp_path):
    site = _site(tmp_path, wheel)
    proc = _python("from tplib.student import key\nassert not key.available()\n"
                   "try:\n    key.files()\nexcept key.KeyNotInstalled as e:\n    print(e)\n",
                   [site], tmp_path)
    assert proc.returncode == 0 and "pip install ./teacher" in proc.stdout, proc.stderr
    proc = _python(["-m", "tplib", "key", "--out", str(tmp_path / "doc")], [site], tmp_path)
    assert proc.returncode == 2 and "not on this machine" in proc.stderr, proc.stderr
    assert not (tmp_path / "doc").exists()


def test_the_teachers_distribution_carries_the_key_to_the_grader(wheel, tmp_path):
    out = tmp_path / "teacher-wheel"
    proc = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps",
                           "--no-build-isolation", "-q", "-w", str(out), str(ROOT / "teacher")],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    (built,) = out.glob("tplib_teacher-*.whl")
    grader = tmp_path / "grader"
    zipfile.ZipFile(built).extractall(grader)
    proc = _python("import json\nfrom tplib.student import key\nprint(json.dumps(key.files()))",
                   [_site(tmp_path, wheel), grader], tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout) == _key.read_folder(ROOT / "teacher" / "key")
