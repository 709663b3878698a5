"""Pictures as bytes: the PNG of an exact picture, the JPEG of a frame shown while a control
moves (what :mod:`tplib.display.image_view` sends to the browser)."""
from __future__ import annotations

import io
import struct
import zlib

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

    Lossless, made for speed (the exact picture a slider shows once it rests): every row but
    the first filtered by its difference with the row above (PNG's "up" filter), deflated at
    zlib's fastest level.  About three times faster than Pillow's encoder at its fastest level
    on 02's 400² picture (18 against 57 ms on a loaded 2-core machine), 5 % larger.

    Raises
    ------
    ValueError
        Another dtype or shape (the message says which are allowed).
    """
    image = _checked(image)
    if image.ndim == 3 and image.shape[2] == 1:
        image = image[..., 0]
    height, width = image.shape[:2]
    channels = 1 if image.ndim == 2 else image.shape[2]
    rows = np.ascontiguousarray(image).reshape(height, width * channels)
    raw = np.empty((height, width * channels + 1), np.uint8)
    raw[:, 0] = _PNG_UP
    raw[0, 0] = 0  # the first row has no row above
    raw[0, 1:] = rows[0]
    np.subtract(rows[1:], rows[:-1], out=raw[1:, 1:])  # modulo 256, as PNG's filter
    header = struct.pack(">IIBBBBB", width, height, 8, _PNG_COLOUR[channels], 0, 0, 0)
    return b"".join((b"\x89PNG\r\n\x1a\n", _chunk(b"IHDR", header),
                     _chunk(b"IDAT", zlib.compress(raw.tobytes(), 1)), _chunk(b"IEND", b"")))


_PNG_UP = 2
_PNG_COLOUR = {1: 0, 3: 2, 4: 6}  # grey, RGB, RGBA


def _chunk(kind: bytes, data: bytes) -> bytes:
    return (struct.pack(">I", len(data)) + kind + data
            + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))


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
