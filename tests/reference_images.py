"""Stored reference pictures: compare, or (re)write them with ``pytest --update-references``.

llvmpipe is deterministic, so on the machine that wrote them the pictures match byte for
byte; the tolerance leaves room for another driver's rounding, not for a changed shader.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

REFERENCE_DIR = Path(__file__).parent / "reference"
UPDATE = False
"""Set by ``pytest --update-references`` (tests/conftest.py)."""


def check_reference(name: str, image: np.ndarray, *, level: int = 8,
                    fraction: float = 0.01) -> None:
    """Assert ``image`` equals ``reference/NAME.png`` up to the tolerance.

    The tolerance: at most ``fraction`` of the pixels may differ, in any channel, by more than
    ``level`` (of 255).  With ``pytest --update-references`` the file is written instead.
    """
    from PIL import Image

    path = REFERENCE_DIR / f"{name}.png"
    if UPDATE:
        REFERENCE_DIR.mkdir(exist_ok=True)
        Image.fromarray(image).save(path, optimize=True)
        return
    assert path.exists(), f"{path} is missing; write it with pytest --update-references"
    expected = np.asarray(Image.open(path))
    assert expected.shape == image.shape, f"{name}: shape {image.shape}, reference {expected.shape}"
    error = np.abs(expected.astype(np.int16) - image.astype(np.int16)).max(axis=-1)
    bad = float((error > level).mean())
    assert bad <= fraction, (
        f"{name}: {bad:.2%} of the pixels differ from {path.name} by more than {level} "
        f"(allowed {fraction:.0%}); largest difference {int(error.max())}"
    )
