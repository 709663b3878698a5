"""``python -m tplib figures --out`` refuses what it cannot write with a clean message, no
traceback, and leaves nothing half-written."""
import errno
import subprocess
import sys

import pytest

from tplib.lessons import figure_book as figures
from tplib.__main__ import main

ONLY = "q00_"  # the cheapest figures


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "tplib", "figures", *args], capture_output=True,
                          text=True, timeout=600)


def test_an_existing_file_is_refused_without_a_traceback(tmp_path):
    target = tmp_path / "figures.png"
    target.write_bytes(b"mine")
    proc = _cli("--out", str(target), "--only", ONLY)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr and "is a file, not a folder" in proc.stderr
    assert target.read_bytes() == b"mine"


def test_a_path_under_a_file_is_refused(tmp_path, capsys):
    (tmp_path / "notes.txt").write_text("x")
    assert main(["figures", "--out", str(tmp_path / "notes.txt" / "figs"), "--only", ONLY]) == 2
    err = capsys.readouterr().err
    assert "lies under" in err and "notes.txt" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.txt"]


def test_only_matching_nothing_leaves_no_folder(tmp_path, capsys):
    out = tmp_path / "figs"
    assert main(["figures", "--out", str(out), "--only", "no-such-figure"]) == 2
    assert "no figure name contains 'no-such-figure'" in capsys.readouterr().err
    assert not out.exists() and list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("code, words", [
    (errno.ENOSPC, "the disk is full"),
    (errno.EROFS, "read-only"),
    (errno.EACCES, "you may not write there"),
])
def test_a_failing_disk_leaves_nothing_half_written(tmp_path, monkeypatch, capsys, code, words):
    writes = []
    real = figures._write_bytes

    def failing(path, data):  # the second file hits the failure, as a disk fills up
        if writes:
            raise OSError(code, __import__("os").strerror(code))
        writes.append(path)
        real(path, data)

    monkeypatch.setattr(figures, "_write_bytes", failing)
    fresh, existing = tmp_path / "fresh", tmp_path / "existing"
    existing.mkdir()
    (existing / "old.png").write_bytes(b"old")
    for out in (fresh, existing):
        writes.clear()
        assert main(["figures", "--out", str(out), "--only", ONLY]) == 2
        err = capsys.readouterr().err
        assert words in err and "Nothing was written there" in err and "Traceback" not in err
    assert not fresh.exists()
    assert sorted(p.name for p in existing.iterdir()) == ["old.png"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["existing"]  # no staging left


def test_the_figures_land_whole_in_a_new_and_in_an_existing_folder(tmp_path):
    for out in (tmp_path / "new" / "figs", tmp_path):
        paths = figures.write_figures(out, only=ONLY, log=lambda line: None)
        assert paths and all(p.parent == out and p.stat().st_size > 0 for p in paths)
        assert "q00_" in (out / "index.html").read_text()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]
    assert (tmp_path / "new" / "figs").stat().st_mode & 0o777 != 0o700
