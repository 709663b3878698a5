"""``python -m tplib release DIR``: an nbgrader course directory holding the lab.

DIR gets ``nbgrader_config.py``, ``README.md`` and ``source/tp_shaders/``: the lab's notebooks
00-07 with nbgrader's metadata (:mod:`tplib.course.assignment`) and the going-further notebooks
(10 and up) without points.  The notebooks need nothing else at run time: tplib is installed
where they run (the hub's image).  No answer is written: the teacher's key stays in tplib.
"""
from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import tempfile
import warnings
from pathlib import Path

import nbformat

from tplib.course import cells, grader
from tplib.course.assignment import POINTS, course_notebook
from tplib.i18n import N_, translator

ASSIGNMENT = "tp_shaders"
#: notebooks numbered below this are the lab (graded); from it on, going further (no points)
GOING_FURTHER = 10
WRITTEN = ("nbgrader_config.py", "README.md", f"source/{ASSIGNMENT}")
#: seconds a cell may run in autograde (the lab's cells render with OpenGL on the CPU)
CELL_TIMEOUT = 600.0

CONFIG = '''\
"""nbgrader's configuration of the TP Shaders course (written by python -m tplib release)."""
from tplib.course.autograde import PREPROCESSORS

c = get_config()  # noqa: F821 (nbgrader provides it)

c.CourseDirectory.course_id = "tp_shaders"
# an answer cell keeps the student's code as shipped: its solution region (### BEGIN/END
# SOLUTION, empty) is replaced by an empty stub, not by "raise NotImplementedError()"
c.ClearSolutions.code_stub = {{"python": ""}}
# autograde runs the notebook (a dead kernel or a stuck cell stops it there, not the whole
# notebook), then grades each question from its answer cell's text, outside the kernel
c.Autograde.autograde_preprocessors = PREPROCESSORS
# seconds a cell may run (the lab's cells render with OpenGL on the CPU when there is no GPU)
c.Execute.timeout = {cell_timeout:g}
# seconds the grading of one question may take
c.CleanGrades.timeout = {question_timeout:g}
'''

#: the course's languages: each has its notebooks (French: the checkout's notebooks/fr/, built
#: from the English by tools/french_edition.py)
LANGUAGES = ("en", "fr")

README = N_('''\
# TP Shaders: an nbgrader course

Made by `python -m tplib release`. `source/tp_shaders/` holds the lab's notebooks with
nbgrader's metadata: each exercise Q1-Q12 is an answer cell (`qNN_answer`) followed by a locked
test cell (`qNN_check`, {points}) that shows the check's verdict in the student's notebook;
the rest of the lesson is read-only (a student who wants to change one copies it into a new
cell; hint cells stay editable). Going-further notebooks carry no points.
The points are given in `nbgrader autograde` by tplib's grader (`nbgrader_config.py` names its
steps): it reads each answer cell's text and runs the check in a process of its own, never in
the student's kernel. Every machine that runs the notebooks (the students' servers, the
grader's) needs tplib installed; nothing else is copied here, and no answer is.
`.tplib-release.json` lists what the release wrote: `python -m tplib release --force` rewrites
those files only.

Run these in this folder, in order:

    nbgrader generate_assignment tp_shaders   # release/tp_shaders/: the students' version
    nbgrader release_assignment tp_shaders    # or hand release/tp_shaders/ out (nbgitpuller)
    nbgrader collect tp_shaders               # or put each student's copy in submitted/STUDENT/tp_shaders/
    nbgrader autograde tp_shaders             # runs every notebook, grades each answer cell
    nbgrader generate_feedback tp_shaders     # feedback/STUDENT/tp_shaders/*.html
    nbgrader export                           # grades.csv
    python -m tplib class-report .            # class_report.html: what the class got wrong

The teacher's answer document: `python -m tplib key --out KEY_DIR` (outside this folder).
''')


def lab_notebooks(folder: Path) -> list[Path]:
    """The numbered notebooks ``NN_name.ipynb`` of ``folder``, in order.

    Raises
    ------
    ValueError
        One of them is a folder, not a file.
    """
    found = sorted(p for p in folder.glob("*.ipynb") if re.match(r"\d\d_", p.name))
    folders = [p.name for p in found if not p.is_file()]
    if folders:
        raise ValueError(f"{', '.join(folders)} in {folder}: a folder, not a notebook; rename "
                         "it or move it out")
    return found


def checkout_notebooks() -> Path:
    """The checkout's ``notebooks/`` folder beside ``tplib/``.

    Raises
    ------
    FileNotFoundError
        tplib is installed from a wheel, which holds no notebooks.
    """
    folder = Path(__file__).resolve().parents[2] / "notebooks"
    if not folder.is_dir():
        raise FileNotFoundError(
            "the lab's notebooks are not beside this tplib (an installed wheel holds none): "
            "run the release from a checkout of tplib, or pass its notebooks folder "
            "(--notebooks PATH)")
    return folder


def _check_questions(found: dict[str, list[str]]) -> None:
    missing = [q for q in POINTS if q not in found]
    twice = {q: names for q, names in found.items() if len(names) > 1}
    if missing or twice:
        raise ValueError(
            "every question Q1-Q12 must have exactly one exercise cell (tags exercise + qNN) "
            f"in the lab's notebooks; missing: {', '.join(missing) or 'none'}; more than one: "
            f"{', '.join(f'{q} in {names}' for q, names in twice.items()) or 'none'}")


class ReleaseError(ValueError):
    """The release did not happen: the message says why; the course is as it was."""


#: the list of what a release wrote (relative path: sha256), kept in the course folder so
#: that the next release rewrites those files only
MANIFEST = ".tplib-release.json"


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _read_notebook(path: Path, graded: bool, tr=lambda message: message):
    """The lab notebook ``path`` and its course version, or a ReleaseError naming it."""
    try:
        nb = nbformat.read(path, as_version=4)
    except (ValueError, nbformat.reader.NotJSONError) as exc:  # not JSON, or not a notebook
        raise ReleaseError(f"{path.name} is not a notebook ({str(exc).splitlines()[0][:120]}): "
                           "fix or remove it") from None
    except OSError as exc:
        raise ReleaseError(f"{path.name} cannot be read: {exc.strerror}") from None
    for cell in nb.cells:
        question = cells.question(cell)
        if question and graded and question not in POINTS:
            raise ReleaseError(f"{path.name}: an exercise cell is tagged {question}, which is "
                               f"no question of the lab ({', '.join(POINTS)})")
    return nb, course_notebook(nb, path.name, graded=graded, tr=tr)


def _refuse_links(dest: Path) -> None:
    for part in (*WRITTEN, "source", MANIFEST):
        path = dest / part
        if path.is_symlink():
            raise ReleaseError(f"{path} is a symbolic link (to {os.readlink(path)}): a release "
                               "writes only into the course's own folders; replace the link "
                               "by a folder, or release into another course folder")


def _not_written(dest: Path) -> list[str]:
    """What is in the release's places (:data:`WRITTEN`) that the last release did not write,
    or that was changed since."""
    try:
        wrote = json.loads((dest / MANIFEST).read_text(encoding="utf-8"))["files"]
    except (OSError, ValueError, KeyError, TypeError):
        wrote = {}
    foreign = []
    for part in WRITTEN:
        path = dest / part
        files = ([p for p in sorted(path.rglob("*")) if not p.is_dir()] if path.is_dir()
                 else [path] if path.exists() else [])
        for file in files:
            rel = file.relative_to(dest).as_posix()
            if rel not in wrote or file.is_symlink() or _digest(file) != wrote[rel]:
                foreign.append(rel)
    return foreign


def _stage(dest: Path, made: dict, config: str, readme: str, staged: dict) -> None:
    """Write everything beside its place (same folder: same filesystem, so that the swap is a
    rename), filling ``staged``: ``{part of WRITTEN: its staged copy}``."""
    for part in WRITTEN:
        parent = (dest / part).parent
        parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(dir=parent, prefix=".release-new-"))
        staged[part] = tmp / Path(part).name
    staged_config, staged_readme = staged["nbgrader_config.py"], staged["README.md"]
    staged_config.write_text(config, encoding="utf-8")
    staged_readme.write_text(readme, encoding="utf-8")
    target = staged[f"source/{ASSIGNMENT}"]
    target.mkdir()
    for name, nb in made.items():
        nbformat.validate(nb)
        nbformat.write(nb, target / name)


def _swap(dest: Path, staged: dict[str, Path]) -> list[Path]:
    """Move each staged part into its place, the old one aside (into a folder beside it); on any
    error, put every old part back and raise.  Returns the old parts, now aside (the caller
    deletes their folders)."""
    done: list[list] = []  # [place, aside or None, new, moved in]
    try:
        for part, new in staged.items():
            place = dest / part
            step = [place, None, new, False]
            done.append(step)
            if place.exists() or place.is_symlink():
                step[1] = Path(tempfile.mkdtemp(dir=place.parent, prefix=".release-old-")
                               ) / place.name
                place.rename(step[1])
            new.rename(place)
            step[3] = True
    except OSError:
        for place, aside, new, moved in reversed(done):
            if moved:
                place.rename(new)
            if aside is not None:
                aside.rename(place)
                aside.parent.rmdir()
        raise
    return [aside for _, aside, _, _ in done if aside is not None]


def _write_manifest(dest: Path) -> None:
    files = {}
    for part in WRITTEN:
        path = dest / part
        for file in ([p for p in sorted(path.rglob("*")) if p.is_file()] if path.is_dir()
                     else [path]):
            files[file.relative_to(dest).as_posix()] = _digest(file)
    tmp = dest / (MANIFEST + ".new")
    tmp.write_text(json.dumps({"files": files}, indent=1, sort_keys=True), encoding="utf-8")
    os.replace(tmp, dest / MANIFEST)


def release(dest, lang: str = "en", *, force: bool = False, notebooks=None,
            only=None, cell_timeout: float = CELL_TIMEOUT,
            question_timeout: float = grader.TIMEOUT) -> list[Path]:
    """Write the nbgrader course directory ``dest``.

    Parameters
    ----------
    dest : path
        The course directory: new or empty, or (``force``) one made by an earlier release.
    lang : str
        The notebooks' language, one of :data:`LANGUAGES`: ``"fr"`` releases the French
        edition (``notebooks/fr/``, or ``notebooks`` when given), with the course's README and
        the test cells' comments in French.
    force : bool
        Rewrite what the last release wrote (``nbgrader_config.py``, ``README.md``,
        ``source/tp_shaders/``, as its list :data:`MANIFEST` has them) in a non-empty
        ``dest``; the gradebook and the students' folders stay.  Everything is written beside
        its place first, then swapped in: on any error the course is as it was.
    notebooks : path, optional
        The lab's notebooks folder (default: the checkout's ``notebooks/``).
    only : iterable of str, optional
        Release only the notebooks whose names start with these prefixes (``["02"]``), without
        checking that every question is there (a short course, or a test).
    cell_timeout : float
        Seconds a cell may run in ``nbgrader autograde`` (``c.Execute.timeout``).
    question_timeout : float
        Seconds the grading of one question may take (``c.CleanGrades.timeout``).

    Returns
    -------
    list of Path
        The notebooks written.

    Raises
    ------
    ReleaseError
        (a ValueError) ``lang`` is not one of :data:`LANGUAGES`; a notebook is not one
        (named); a question has no exercise cell, more than one, or is not one of Q1-Q12;
        ``dest`` holds, in the release's places, files the last release did not write, or
        links; writing failed (the course is as it was).
    FileExistsError
        ``dest`` is not empty and ``force`` is False.
    """
    if lang not in LANGUAGES:
        raise ReleaseError(f"--lang {lang}: the course is released in {' or '.join(LANGUAGES)}")
    tr = translator(lang)
    for name, value in (("cell_timeout", cell_timeout), ("question_timeout", question_timeout)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not value > 0:
            raise ReleaseError(f"{name} must be a number of seconds > 0, got {value!r}")
    dest = Path(dest)
    if dest.exists() and not dest.is_dir():
        raise FileExistsError(f"{dest} is a file: choose a folder for the course")
    if dest.is_dir() and any(dest.iterdir()) and not force:
        raise FileExistsError(
            f"{dest} is not empty: choose a new folder, or pass --force to rewrite its "
            f"{', '.join(WRITTEN)} (its gradebook and students' folders stay)")
    folder = Path(notebooks) if notebooks is not None else checkout_notebooks()
    if notebooks is None and lang != "en":
        folder = folder / lang
    sources = lab_notebooks(folder)
    if only is not None:
        only = tuple(only)
        sources = [p for p in sources if p.name.startswith(only)]
    if not sources:
        raise ReleaseError(f"no notebook NN_name.ipynb to release in {folder}")
    made, found = {}, {}
    for path in sources:
        graded = int(path.name[:2]) < GOING_FURTHER
        nb, made[path.name] = _read_notebook(path, graded, tr)
        for cell in nb.cells:
            if graded and cells.question(cell):
                found.setdefault(cells.question(cell), []).append(path.name)
    if only is None:
        _check_questions(found)
    if dest.is_dir():
        _refuse_links(dest)
        foreign = _not_written(dest)
        if foreign:
            raise ReleaseError(
                f"{dest}: {', '.join(foreign[:6])}{' ...' if len(foreign) > 6 else ''} "
                f"{'was' if len(foreign) == 1 else 'were'} not written by the last release, "
                "or changed since: a release rewrites only its own files. Move "
                f"{'it' if len(foreign) == 1 else 'them'} out of the way (or into another "
                "folder) and release again; nothing was changed")
    total = sum(POINTS[q] for q in found)
    config = CONFIG.format(cell_timeout=cell_timeout, question_timeout=question_timeout)
    readme = tr(README).format(points=tr(N_("{total:g} points in all, {each:g} each")).format(
        total=total, each=POINTS["q01"]))
    staged: dict[str, Path] = {}
    try:
        dest.mkdir(parents=True, exist_ok=True)
        _stage(dest, made, config, readme, staged)
        aside = _swap(dest, staged)
    except OSError as exc:
        raise ReleaseError(f"the release could not write into {dest} "
                           f"({exc.strerror or exc}: {exc.filename or ''}); the course is as "
                           "it was") from None
    finally:
        for new in staged.values():
            shutil.rmtree(new.parent, ignore_errors=True)  # the staging folders: ours
    _write_manifest(dest)
    for old in aside:  # the last release's files, checked against its manifest above
        failed = []
        shutil.rmtree(old.parent, onerror=lambda *args: failed.append(args[1]))
        if failed:
            warnings.warn(f"the release is done, but it could not delete the last release's "
                          f"copy {old.parent} ({Path(failed[0]).name} and {len(failed) - 1} "
                          "more): delete that folder by hand", stacklevel=2)
    return [dest / "source" / ASSIGNMENT / name for name in made]
