"""Captioned panels of pictures for the notebooks (``widgets.side_by_side``)."""
from __future__ import annotations

import base64
import html

from tplib.display.encode import to_png


def side_by_side(images, captions, operators=None, *, height: int = 200) -> str:
    """A captioned panel, e.g. colour + normals = result, as HTML (display with
    ``IPython.display.HTML``).

    Parameters
    ----------
    images : sequence of ndarray
    captions : sequence of str
    operators : sequence of str, optional
        Written between consecutive pictures ("+", "=").
    height : int
        Height of every picture, in CSS pixels.

    Returns
    -------
    str
        The HTML of the panel.
    """
    images, captions = list(images), list(captions)
    if len(images) != len(captions):
        raise ValueError(f"{len(images)} images but {len(captions)} captions")
    operators = list(operators or [""] * (len(images) - 1))
    if len(operators) != len(images) - 1:
        raise ValueError(f"expected {len(images) - 1} operators, got {len(operators)}")
    cells = []
    for i, (image, caption) in enumerate(zip(images, captions)):
        data = base64.b64encode(to_png(image)).decode()
        cells.append(
            "<figure style='margin:0 6px;text-align:center'>"
            f"<img src='data:image/png;base64,{data}' style='height:{height}px'/>"
            f"<figcaption>{html.escape(caption)}</figcaption></figure>"
        )
        if i < len(operators) and operators[i]:
            cells.append(f"<div style='font-size:32px;align-self:center'>{html.escape(operators[i])}</div>")
    return "<div style='display:flex;flex-wrap:wrap'>" + "".join(cells) + "</div>"
