"""Part 1 of the lab (Q1–Q4): normal mapping and parallax mapping on a textured quad.

* :func:`tangent_frame` — Q2's formula for T and B, in numpy.
* :func:`render` — the quad drawn by the lab's shaders (``shaders/parallax/``), in every mode.
* :func:`tiles`, :class:`Surface` — the colour, normal and depth maps (made here, or yours).
"""
from .quad import TangentFrame, tangent_frame, triangles
from .renderer import (MODES, SHOW, TEXTURE_UNITS, default_surface, matrices, read_varying, render,
                     shader_frame, shifted_text_coords, texels_shown)
from .textures import Surface, decode_normals, encode_normals, normal_map, tiles

__all__ = [
    "MODES", "SHOW", "Surface", "TEXTURE_UNITS", "TangentFrame", "decode_normals",
    "default_surface", "encode_normals", "matrices", "normal_map", "read_varying", "render",
    "shader_frame", "shifted_text_coords", "tangent_frame", "texels_shown", "tiles", "triangles",
]
