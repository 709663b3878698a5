"""``python -m tplib release DIR``: an nbgrader course directory holding the lab.

DIR gets ``nbgrader_config.py``, ``README.md`` and ``source/tp_shaders/``: the lab's notebooks
00-07 with nbgrader's metadata (:mod:`tplib.course.assignment`) and the going-further notebooks
(10 and up) without points.  The notebooks need nothing else at run time: tplib is installed
where they run (the hub's image).  No answer is written: the teacher's key stays in tplib.
"""
from __future__ import annotations

import re
import shutil
import tempfile
from pathlib import Path

import nbformat

from tplib.course import cells
from tplib.course.assignment import POINTS, course_notebook
from tplib.i18n import N_, translator

ASSIGNMENT = "tp_shaders"
#: notebooks numbered below this are the lab (graded); from it on, going further (no points)
GOING_FURTHER = 10
WRITTEN = ("nbgrader_config.py", "README.md", f"source/{ASSIGNMENT}")

CONFIG = '''\
"""nbgrader's configuration of the TP Shaders course (written by python -m tplib release)."""
c = get_config()  # noqa: F821 (nbgrader provides it)

c.CourseDirectory.course_id = "tp_shaders"
# an answer cell keeps the student's code as shipped: its solution region (### BEGIN/END
# SOLUTION, empty) is replaced by an empty stub, not by "raise NotImplementedError()"
c.ClearSolutions.code_stub = {"python": ""}
# the lab's cells render with OpenGL on the CPU when the hub has no GPU: give each cell time
c.Execute.timeout = 600
'''

#: the course's languages: each has its notebooks (French: the checkout's notebooks/fr/, built
#: from the English by tools/french_edition.py)
LANGUAGES = ("en", "fr")

README = N_('''\
# TP Shaders: an nbgrader course

Made by `python -m tplib release`. `source/tp_shaders/` holds the lab's notebooks with
nbgrader's metadata: each exercise Q1-Q12 is an answer cell (`qNN_answer`) followed by a locked
test cell (`qNN_check`, {points}) that imports the check again from tplib and scores it;
the rest of the lesson is read-only (a student who wants to change one copies it into a new
cell; hint cells stay editable). Going-further notebooks carry no points.
Every machine that runs the notebooks (the students' servers, the grader's) needs tplib
installed; nothing else is copied here, and no answer is.

Run these in this folder, in order:

    nbgrader generate_assignment tp_shaders   # release/tp_shaders/: the students' version
    nbgrader release_assignment tp_shaders    # or hand release/tp_shaders/ out (nbgitpuller)
    nbgrader collect tp_shaders               # or put each student's copy in submitted/STUDENT/tp_shaders/
    nbgrader autograde tp_shaders             # runs every notebook, scores the test cells
    nbgrader generate_feedback tp_shaders     # feedback/STUDENT/tp_shaders/*.html
    nbgrader export                           # grades.csv

The teacher's answer document: `python -m tplib key --out KEY_DIR` (outside this folder).
''')


def lab_notebooks(folder: Path) -> list[Path]:
    """The numbered notebooks ``NN_name.ipynb`` of ``folder``, in order."""
    return sorted(p for p in folder.glob("*.ipynb") if re.match(r"\d\d_", p.name))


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


def release(dest, lang: str = "en", *, force: bool = False, notebooks=None,
            only=None) -> list[Path]:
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
        Rewrite what a release writes (``nbgrader_config.py``, ``README.md``,
        ``source/tp_shaders/``) in a non-empty ``dest``; the gradebook and the students'
        folders stay.
    notebooks : path, optional
        The lab's notebooks folder (default: the checkout's ``notebooks/``).
    only : iterable of str, optional
        Release only the notebooks whose names start with these prefixes (``["02"]``), without
        checking that every question is there (a short course, or a test).

    Returns
    -------
    list of Path
        The notebooks written.

    Raises
    ------
    ValueError
        ``lang`` is not one of :data:`LANGUAGES`, or a question has no exercise cell or more
        than one.
    FileExistsError
        ``dest`` is not empty and ``force`` is False.
    """
    if lang not in LANGUAGES:
        raise ValueError(f"--lang {lang}: the course is released in {' or '.join(LANGUAGES)}")
    tr = translator(lang)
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
        raise ValueError(f"no notebook NN_name.ipynb to release in {folder}")
    made, found = {}, {}
    for path in sources:
        nb = nbformat.read(path, as_version=4)
        graded = int(path.name[:2]) < GOING_FURTHER
        made[path.name] = course_notebook(nb, path.name, graded=graded, tr=tr)
        for cell in nb.cells:
            if graded and cells.question(cell):
                found.setdefault(cells.question(cell), []).append(path.name)
    if only is None:
        _check_questions(found)
    dest.mkdir(parents=True, exist_ok=True)
    # everything is written beside dest first, then moved in: an error leaves dest as it was
    with tempfile.TemporaryDirectory(dir=dest, prefix=".release-") as tmp:
        staged = Path(tmp)
        (staged / "nbgrader_config.py").write_text(CONFIG, encoding="utf-8")
        total = sum(POINTS[q] for q in found)
        (staged / "README.md").write_text(tr(README).format(
            points=tr(N_("{total:g} points in all, {each:g} each")).format(
                total=total, each=POINTS["q01"])), encoding="utf-8")
        target = staged / "source" / ASSIGNMENT
        target.mkdir(parents=True)
        for name, nb in made.items():
            nbformat.validate(nb)
            nbformat.write(nb, target / name)
        for part in WRITTEN:
            old = dest / part
            if old.is_dir():
                shutil.rmtree(old)
            elif old.exists():
                old.unlink()
            old.parent.mkdir(parents=True, exist_ok=True)
            (staged / part).rename(old)
    return [dest / "source" / ASSIGNMENT / name for name in made]
