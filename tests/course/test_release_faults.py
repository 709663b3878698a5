"""``python -m tplib release`` on a course and on notebooks that something went wrong with: it
rewrites only what the last release wrote, leaves the course as it was on any error (one
message, exit 2), and names the notebook at fault."""
import errno
import os
import shutil
from pathlib import Path

import nbformat
import pytest

from tplib.__main__ import main
from tplib.course import release
from tplib.course.release import ASSIGNMENT, MANIFEST, checkout_notebooks

ONE = "02_parallax_mapping.ipynb"


def tree(folder: Path) -> dict:
    """Every path under ``folder``: its bytes, ``"dir"`` or ``"-> target"``."""
    found = {}
    for path in sorted(folder.rglob("*")):
        rel = path.relative_to(folder).as_posix()
        found[rel] = (f"-> {os.readlink(path)}" if path.is_symlink() else "dir"
                      if path.is_dir() else path.read_bytes())
    return found


@pytest.fixture
def notebooks(tmp_path):
    """A notebooks folder holding one lab notebook."""
    folder = tmp_path / "notebooks"
    folder.mkdir()
    shutil.copy(checkout_notebooks() / ONE, folder / ONE)
    return folder


@pytest.fixture
def course(tmp_path, notebooks):
    """A course released once, its gradebook and a student's folder beside it."""
    dest = tmp_path / "course"
    release(dest, notebooks=notebooks, only=["0"])
    (dest / "gradebook.db").write_bytes(b"the teacher's grades")
    (dest / "submitted" / "ada" / ASSIGNMENT).mkdir(parents=True)
    return dest


def run(args, capsys):
    code = main(["release", *map(str, args), "--only", "0"])
    return code, capsys.readouterr().err


def test_force_rewrites_the_last_release_and_nothing_else(course, notebooks, capsys):
    before = tree(course)
    code, err = run([course, "--force", "--notebooks", notebooks, "--cell-timeout", "42"], capsys)
    assert code == 0, err
    after = tree(course)
    assert "c.Execute.timeout = 42" in after["nbgrader_config.py"].decode()
    assert set(after) == set(before)  # no staging folder, no copy left behind
    assert after["gradebook.db"] == b"the teacher's grades"


@pytest.mark.parametrize("change", ["teachers_file", "edited_notebook", "edited_config"])
def test_force_refuses_to_overwrite_what_it_did_not_write(course, notebooks, capsys, change):
    target = {"teachers_file": course / "source" / ASSIGNMENT / "data.csv",
              "edited_notebook": course / "source" / ASSIGNMENT / ONE,
              "edited_config": course / "nbgrader_config.py"}[change]
    with target.open("a", encoding="utf-8") as f:
        f.write("\n# the teacher's own line\n")
    before = tree(course)
    code, err = run([course, "--force", "--notebooks", notebooks], capsys)
    assert code == 2 and "not written by the last release" in err, err
    assert target.relative_to(course).as_posix() in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert tree(course) == before


def test_an_error_while_swapping_leaves_the_course_as_it_was(course, notebooks, capsys,
                                                             monkeypatch):
    before = tree(course)
    real = Path.rename

    def rename(self, target):  # the new source folder cannot be moved in (a full disk...)
        if Path(target).name == ASSIGNMENT and ".release-new-" in str(self):
            raise OSError(errno.ENOSPC, "No space left on device", str(target))
        return real(self, target)

    monkeypatch.setattr(Path, "rename", rename)
    code, err = run([course, "--force", "--notebooks", notebooks], capsys)
    assert code == 2 and "the course is as it was" in err and "No space left" in err, err
    assert tree(course) == before


def test_an_old_copy_that_cannot_be_deleted_is_named_and_the_release_is_done(
        course, notebooks, capsys, monkeypatch):
    real = os.unlink

    def unlink(path, *args, **kwargs):  # one notebook of the last release cannot be deleted
        if str(path).endswith(ONE) and kwargs.get("dir_fd") is not None:
            raise PermissionError(errno.EPERM, "Operation not permitted", str(path))
        return real(path, *args, **kwargs)

    monkeypatch.setattr(os, "unlink", unlink)
    with pytest.warns(UserWarning, match="could not delete"):
        release(course, notebooks=notebooks, force=True, only=["0"])
    monkeypatch.undo()
    after = tree(course)
    assert after["gradebook.db"] == b"the teacher's grades"
    assert nbformat.reads(after[f"source/{ASSIGNMENT}/{ONE}"].decode(), as_version=4).cells


def test_a_linked_source_folder_is_refused_before_anything_is_written(course, notebooks,
                                                                      capsys, tmp_path):
    elsewhere = tmp_path / "elsewhere"
    (course / "source" / ASSIGNMENT).rename(elsewhere)
    (course / "source" / ASSIGNMENT).symlink_to(elsewhere, target_is_directory=True)
    before, outside = tree(course), tree(elsewhere)
    code, err = run([course, "--force", "--notebooks", notebooks], capsys)
    assert code == 2 and "symbolic link" in err and "Traceback" not in err, err
    assert tree(course) == before and tree(elsewhere) == outside


def test_source_on_another_filesystem_is_released_by_renames_within_one_folder(
        course, notebooks, capsys, monkeypatch):
    # course/source is another filesystem: a rename in or out of it fails as across devices
    real, mount = os.rename, (course / "source").resolve()

    def inside(path):
        path = Path(path).resolve()
        return path == mount or mount in path.parents

    def rename(src, dst, *args, **kwargs):
        if inside(src) != inside(dst):
            raise OSError(errno.EXDEV, "Invalid cross-device link", str(src))
        return real(src, dst, *args, **kwargs)

    monkeypatch.setattr(os, "rename", rename)
    before = tree(course)
    code, err = run([course, "--force", "--notebooks", notebooks, "--cell-timeout", "7"], capsys)
    assert code == 0, err
    after = tree(course)
    assert set(after) == set(before) and "timeout = 7" in after["nbgrader_config.py"].decode()


def _not_json(folder):
    (folder / "05_broken.ipynb").write_text('{"cells": [', encoding="utf-8")
    return "05_broken.ipynb is not a notebook"


def _a_folder(folder):
    (folder / "08_x.ipynb").mkdir()
    return "08_x.ipynb in"


def _unknown_question(folder):
    nb = nbformat.read(folder / ONE, as_version=4)
    cell = next(c for c in nb.cells if "q04" in c.metadata.get("tags", []))
    cell.metadata["tags"] = [t if t != "q04" else "q13" for t in cell.metadata["tags"]]
    nbformat.write(nb, folder / ONE)
    return f"{ONE}: an exercise cell is tagged q13"


@pytest.mark.parametrize("fault", [_not_json, _a_folder, _unknown_question],
                         ids=["not_json", "a_folder", "q13"])
def test_a_bad_notebook_is_named_and_nothing_is_written(course, notebooks, capsys, fault):
    named = fault(notebooks)
    before = tree(course)
    code, err = run([course, "--force", "--notebooks", notebooks], capsys)
    assert code == 2 and named in err and "Traceback" not in err, err
    assert tree(course) == before
    code, err = run([course.parent / "new", "--notebooks", notebooks], capsys)
    assert code == 2 and named in err and not (course.parent / "new").exists()


def test_the_manifest_lists_what_the_release_wrote(course):
    import json

    listed = json.loads((course / MANIFEST).read_text())["files"]
    assert set(listed) == {"nbgrader_config.py", "README.md", f"source/{ASSIGNMENT}/{ONE}"}
