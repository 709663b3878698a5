"""Every figure of the lab, written as PNG by ``python -m tplib figures --out DIR``.

The parts register their figures with :func:`figure`; each is named after its question
(``q01_colour_map``) and is a function of no argument returning a uint8 image.  The modules
that register figures are listed in :data:`FIGURE_MODULES`.
"""
from __future__ import annotations

import html
import importlib
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

FIGURE_MODULES: list[str] = [
    "tplib.start_figures",
    "tplib.parallax.figures",
    "tplib.marching_cubes.lab.figures",
    "tplib.marching_cubes.lab.shape_figures",
    "tplib.diagrams.triangle_uv",
    "tplib.diagrams.cross_section",
    "tplib.diagrams.one_cell",
    "tplib.diagrams.case_classes",
    "tplib.diagrams.host_calls",
    "tplib.diagrams.occlusion",
    "tplib.diagrams.stretching",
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


@dataclass(frozen=True)
class Figure:
    """One registered figure: its file name (``q04_parallax``), its title and how to make it."""

    name: str
    title: str
    make: Callable[[], np.ndarray]


_REGISTRY: dict[str, Figure] = {}


def figure(name: str, title: str):
    """Register ``fn`` as the figure ``name`` (``qNN_what``) with a one-line title."""
    if not (name[:1] == "q" and name[1:3].isdigit() and name[3:4] == "_"):
        raise ValueError(f"figure names start with the question, like 'q01_colour_map'; got {name!r}")

    def register(fn):
        if name in _REGISTRY and _REGISTRY[name].make.__qualname__ != fn.__qualname__:
            raise ValueError(f"figure {name!r} is registered twice")
        _REGISTRY[name] = Figure(name, title, fn)
        return fn

    return register


def registry() -> dict[str, Figure]:
    """All figures, sorted by name (importing every part's figure module)."""
    for module in FIGURE_MODULES:
        importlib.import_module(module)
    return dict(sorted(_REGISTRY.items()))


def write_figures(out: str | Path, only: str | None = None, log=print) -> list[Path]:
    """Write each figure (or those whose name contains ``only``) as PNG plus ``index.html``.

    Parameters
    ----------
    out : str or Path
        The folder (created if needed).
    only : str, optional
        Write only the figures whose name contains this text.
    log : callable
        Called with one line per figure written.

    Returns
    -------
    list of Path
        The PNG files, in name order.

    Raises
    ------
    ValueError
        When no figure name contains ``only``, or a figure is not a uint8 image.
    """
    from .widgets import to_png

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    figures = [f for f in registry().values() if only is None or only in f.name]
    if not figures:
        raise ValueError(f"no figure name contains {only!r}; names: {', '.join(registry())}")
    written = []
    for fig in figures:
        image = np.asarray(fig.make())
        try:
            png = to_png(image)
        except ValueError as exc:
            raise ValueError(f"figure {fig.name}: {exc}") from None
        path = out / f"{fig.name}.png"
        path.write_bytes(png)
        written.append(path)
        log(f"{path}  {image.shape[1]}x{image.shape[0]}  {fig.title}")
    cards = "".join(
        f"<figure><img src='{p.name}'><figcaption><b>{html.escape(f.name)}</b><br>"
        f"{html.escape(f.title)}</figcaption></figure>"
        for f, p in zip(figures, written)
    )
    (out / "index.html").write_text(
        "<!doctype html><meta charset='utf-8'><title>TP Shaders — figures</title>"
        "<style>body{font-family:sans-serif}figure{display:inline-block;margin:8px;width:300px;"
        "vertical-align:top}img{width:300px}</style>"
        f"<h1>TP Shaders — every figure of the lab</h1>{cards}"
    )
    return written
