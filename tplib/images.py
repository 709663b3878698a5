"""Pictures as bytes: the PNG of an exact picture, the JPEG of a frame shown while a control
moves (what :mod:`tplib.widgets` sends to the browser)."""
from __future__ import annotations

import io

import numpy as np


def _checked(image) -> np.ndarray:
    """``image`` as an array, refused unless it is an (H, W), (H, W, 1), (H, W, 3) or
    (H, W, 4) uint8 image (the message says which are allowed)."""
    image = np.asarray(image)
    if image.dtype != np.uint8:
        raise ValueError(f"expected a uint8 image, got dtype {image.dtype}; scale and cast it first")
    if image.ndim not in (2, 3) or (image.ndim == 3 and image.shape[2] not in (1, 3, 4)):
        raise ValueError(f"expected shape (H, W), (H, W, 3) or (H, W, 4), got {image.shape}")
    return image


def to_png(image: np.ndarray) -> bytes:
    """Encode an (H, W), (H, W, 1), (H, W, 3) or (H, W, 4) uint8 image as PNG bytes.

    Raises
    ------
    ValueError
        Another dtype or shape (the message says which are allowed).
    """
    from PIL import Image

    image = _checked(image)
    if image.ndim == 3 and image.shape[2] == 1:
        image = image[..., 0]
    buffer = io.BytesIO()
    Image.fromarray(image).save(buffer, format="PNG", compress_level=1)
    return buffer.getvalue()


JPEG_QUALITY = 85  #: of the frames shown while a control moves


def to_jpeg(image: np.ndarray, quality: int = JPEG_QUALITY) -> bytes:
    """Encode a uint8 image as JPEG bytes (the frames shown while a control moves; alpha is
    dropped)."""
    from PIL import Image

    image = _checked(image)
    if image.ndim == 3 and image.shape[2] in (1, 4):  # grey as (H, W); RGBA as RGB
        image = image[..., 0] if image.shape[2] == 1 else image[..., :3]
    buffer = io.BytesIO()
    Image.fromarray(image).save(buffer, format="JPEG", quality=quality)
    return buffer.getvalue()
