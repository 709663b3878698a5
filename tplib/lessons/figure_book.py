"""Every figure of the lab, written as PNG by ``python -m tplib figures --out DIR``.

The parts register their figures with :func:`figure`; each is named after its question
(``q01_colour_map``) and is a function of no argument returning a uint8 image.  The modules
that register figures are listed in :data:`FIGURE_MODULES`.  A figure drawn with an exercise's
step names its question (``needs``): on a student's install, before that answer passed, the
book names the figure and the answer instead of writing it (:mod:`tplib.student.needs`).
"""
from __future__ import annotations

import errno
import html
import importlib
import os
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from tplib.i18n import _
from tplib.student.needs import Needs, missing

FIGURE_MODULES: list[str] = [
    "tplib.lessons.start_here",
    "tplib.lessons.part1.pictures",
    "tplib.lessons.part2.pass_figures",
    "tplib.lessons.part2.shape_figures",
    "tplib.lessons.diagrams.triangle_uv",
    "tplib.lessons.diagrams.cross_section",
    "tplib.lessons.diagrams.one_cell",
    "tplib.lessons.diagrams.case_classes",
    "tplib.lessons.diagrams.host_calls",
    "tplib.lessons.diagrams.occlusion",
    "tplib.lessons.diagrams.stretching",
]


def new_figure(**kwargs):
    """A matplotlib Figure drawn by its own Agg canvas (``layout="constrained"`` unless given):
    no pyplot, so the notebook's backend (inline) is left alone and its later ``plt.show()``
    calls still display."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure as MatplotlibFigure

    fig = MatplotlibFigure(**{"layout": "constrained", **kwargs})
    FigureCanvasAgg(fig)
    return fig


def figure_pixels(fig) -> np.ndarray:
    """The figure's pixels, RGB uint8."""
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()


def needs_picture(waiting, figsize=(9, 3)) -> np.ndarray:
    """A picture saying what ``waiting`` (a :class:`tplib.student.needs.Needs`) says: which
    answer the figure needs and where to pass it, grey on white.

    Returns
    -------
    ndarray (h, w, 3), uint8
    """
    fig = new_figure(figsize=figsize, dpi=80)
    fig.text(0.5, 0.5, str(waiting).replace(": ", ":\n", 1), ha="center", va="center", wrap=True,
             color="#555555", fontsize=11)
    return figure_pixels(fig)


@dataclass(frozen=True)
class Figure:
    """One registered figure: its file name (``q04_parallax``), its title, how to make it, and
    the questions whose steps it draws (:data:`tplib.student.blocks.NEEDS`)."""

    name: str
    title: str
    make: Callable[[], np.ndarray]
    needs: tuple[str, ...] = ()

    def waiting(self) -> Needs | None:
        """What the figure waits for (the answers not passed yet), or None: it can be drawn."""
        absent = missing(self.needs)
        return Needs(absent) if absent else None


_REGISTRY: dict[str, Figure] = {}


def figure(name: str, title: str, needs=()):
    """Register ``fn`` as the figure ``name`` (``qNN_what``) with a one-line title; ``needs``:
    the questions whose steps it draws (``("q05", "q06")``: a surface by the lab's passes)."""
    if not (name[:1] == "q" and name[1:3].isdigit() and name[3:4] == "_"):
        raise ValueError(f"figure names start with the question, like 'q01_colour_map'; got {name!r}")

    def register(fn):
        if name in _REGISTRY and _REGISTRY[name].make.__qualname__ != fn.__qualname__:
            raise ValueError(f"figure {name!r} is registered twice")
        _REGISTRY[name] = Figure(name, title, fn, tuple(needs))
        return fn

    return register


def registry() -> dict[str, Figure]:
    """All figures, sorted by name (importing every part's figure module)."""
    for module in FIGURE_MODULES:
        importlib.import_module(module)
    return dict(sorted(_REGISTRY.items()))


class FiguresOutError(ValueError):
    """The figures cannot be written where ``--out`` says; nothing was left half-written."""


_ADVICE = {
    errno.ENOSPC: "the disk is full: free some space or choose another --out",
    errno.EDQUOT: "your disk quota is used up: free some space or choose another --out",
    errno.EACCES: "you may not write there: choose a folder of yours with --out",
    errno.EPERM: "you may not write there: choose a folder of yours with --out",
    errno.EROFS: "that file system is read-only: choose another --out",
    errno.ENOTDIR: "a part of that path is a file, not a folder: choose another --out",
}


def _write_bytes(path: Path, data: bytes) -> None:
    """Where every byte of the figures is written (tests put a failing disk here)."""
    with open(path, "wb") as f:
        f.write(data)


def _out_folder(out: Path) -> Path:
    """``out`` checked before any figure is made: a folder, or a path one can be made at."""
    if out.exists() and not out.is_dir():
        raise FiguresOutError(_("--out {out} is a file, not a folder: choose a folder (it is "
                                "made if missing)").format(out=out))
    for parent in out.parents:
        if parent.exists():
            if not parent.is_dir():
                raise FiguresOutError(_("--out {out} lies under {parent}, which is a file, not a "
                                        "folder: choose another --out").format(out=out, parent=parent))
            break
    return out


def _refusal(out: Path, exc: OSError) -> FiguresOutError:
    advice = _ADVICE.get(exc.errno, "choose another --out")
    return FiguresOutError(_("could not write the figures into {out}: {why}; {advice}. Nothing "
                             "was written there.").format(out=out, why=exc.strerror or exc,
                                                          advice=_(advice)))


def write_figures(out: str | Path, only: str | None = None, log=print) -> list[Path]:
    """Write each figure (or those whose name contains ``only``) as PNG plus ``index.html``;
    a figure that needs an answer not passed yet (:meth:`Figure.waiting`) is not drawn: one
    line names it and the answer, and ``index.html`` lists it.

    Every file is written into a temporary folder beside ``out`` first and moved into ``out``
    once all are made, so a full disk or a figure that fails leaves nothing half-written.

    Parameters
    ----------
    out : str or Path
        The folder (created if needed).
    only : str, optional
        Write only the figures whose name contains this text.
    log : callable
        Called with one line per figure written or waiting.

    Returns
    -------
    list of Path
        The PNG files, in name order.

    Raises
    ------
    FiguresOutError
        ``out`` is a file, lies under a file, or cannot be written (read-only, disk full):
        the message says which and what to do.
    ValueError
        When no figure name contains ``only`` (no folder is made), or a figure is not a
        uint8 image.
    """
    from tplib.display.image_view import to_png

    out = _out_folder(Path(out))
    figures = [f for f in registry().values() if only is None or only in f.name]
    if not figures:
        raise ValueError(_("no figure name contains {only!r}; names: {names}").format(
            only=only, names=", ".join(registry())))
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        staging = Path(tempfile.mkdtemp(prefix=f".{out.name}-", dir=out.parent))
    except OSError as exc:
        raise _refusal(out, exc) from None
    try:
        made, waiting = [], []
        for fig in figures:
            why = fig.waiting()
            if why is not None:
                waiting.append((fig, why))
                continue
            image = np.asarray(fig.make())
            try:
                png = to_png(image)
            except ValueError as exc:
                raise ValueError(f"figure {fig.name}: {exc}") from None
            _write_bytes(staging / f"{fig.name}.png", png)
            made.append((fig, image))
        pending = _("not drawn yet: it needs the answers to {where}")
        cards = "".join(
            f"<figure><img src='{f.name}.png'><figcaption><b>{html.escape(f.name)}</b><br>"
            f"{html.escape(f.title)}</figcaption></figure>"
            for f, _image in made
        ) + "".join(
            f"<figure><figcaption><b>{html.escape(f.name)}</b><br>{html.escape(f.title)}<br>"
            f"<i>{html.escape(pending.format(where=why.where()))}</i></figcaption></figure>"
            for f, why in waiting
        )
        _write_bytes(staging / "index.html", (
            "<!doctype html><meta charset='utf-8'><title>TP Shaders — figures</title>"
            "<style>body{font-family:sans-serif}figure{display:inline-block;margin:8px;width:300px;"
            "vertical-align:top}img{width:300px}</style>"
            f"<h1>TP Shaders — every figure of the lab</h1>{cards}").encode())
        _move_into(staging, out)
    except OSError as exc:
        raise _refusal(out, exc) from None
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    written = [out / f"{fig.name}.png" for fig, _image in made]
    for path, (fig, image) in zip(written, made):
        log(f"{path}  {image.shape[1]}x{image.shape[0]}  {fig.title}")
    for fig, why in waiting:
        log(_("{name} not drawn: it needs the answers to {where}; pass their checks, then run "
              "the figures again.").format(name=fig.name, where=why.where()))
    return written


def _move_into(staging: Path, out: Path) -> None:
    """The staged files into ``out``: the whole folder renamed when ``out`` does not exist,
    else file by file (renames within one file system: no copy, no partial file)."""
    if not out.exists():
        os.replace(staging, out)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(out, 0o777 & ~umask)  # a folder as mkdir makes it, not mkdtemp's 0700
        staging.mkdir()  # for the caller's clean-up
        return
    for item in sorted(staging.iterdir()):
        os.replace(item, out / item.name)
