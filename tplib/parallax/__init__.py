"""Part 1 of the lab's engine (Q1-Q4): normal mapping and parallax mapping on a textured quad.

``from tplib import parallax as p1``; :data:`__all__` holds the engine only:

* :func:`render` — the quad drawn by the lab's shaders (``shaders/parallax/``), in every mode,
  seen as a :class:`QuadView` says (camera, light, the quad's rotation), and what a draw reads
  back (:func:`read_varying`, :func:`shader_frame`, :func:`texels_shown`);
* :func:`tiles`, :class:`Surface` — the colour, normal and depth maps (made here, or yours);
* :func:`tangent_frame`, :class:`TangentFrame` — Q2's frame from a triangle's edges and UVs.

What notebooks 01, 02 and 10 show of it lives in :mod:`tplib.lessons`, the checks of the
students' answers in :mod:`tplib.student.checks.quad`.
"""
from tplib.parallax.quad import TangentFrame, tangent_frame, triangles
from tplib.parallax.renderer import (MODES, SHOW, TEXTURE_UNITS, QuadView, default_surface,
                                     matrices, read_varying, render, shader_frame,
                                     shifted_text_coords, texels_shown)
from tplib.parallax.textures import Surface, decode_normals, encode_normals, normal_map, tiles

__all__ = ["MODES", "QuadView", "SHOW", "Surface", "TEXTURE_UNITS", "TangentFrame", "decode_normals",
           "default_surface", "encode_normals", "matrices", "normal_map", "read_varying",
           "render", "shader_frame", "shifted_text_coords", "tangent_frame", "texels_shown",
           "tiles", "triangles"]
