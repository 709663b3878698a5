"""The wheel ships every shader file, under tplib/shaders/, and the LICENSE."""
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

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


def test_wheel_ships_the_french_catalogue_compiled(wheel):
    """The French .mo (committed beside its .po, compiled by tools/french_edition.py) is in the
    wheel, byte for byte: an installed tplib speaks French without Babel."""
    mo = "tplib/locale/fr/LC_MESSAGES/tplib.mo"
    assert mo in wheel.namelist()
    assert wheel.read(mo) == (ROOT / mo).read_bytes()
