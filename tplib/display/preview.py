"""The live preview: the lab's own shaders drawn in the student's browser (WebGL2) while a
camera or shading slider moves; the exact offscreen picture replaces it on release.

How a picture gets a preview
----------------------------
A view (:class:`tplib.display.image_view.ImageView`, made by :func:`tplib.display.image_view.interact` or
:class:`tplib.display.orbit.OrbitView`) draws its exact picture by calling a render function.  While it
does, :func:`recording` listens: the lab's two drawing passes, :func:`tplib.parallax.render`
(Part 1's quad) and :func:`tplib.marching_cubes.render` (Part 2's pass 4), tell it what they
drew (:func:`record`).  When one render call drew exactly one of them, the view knows the
*scene*: the pass, its shaders as tplib's loader expands them (``gl.load_source``: includes,
snippets, the key's or the student's lines), its parameters, its textures and vertex records.
A control whose name is one of the pass's parameters, and whose value is the one drawn, is
*previewed*: the browser redraws the scene for its new value itself (``preview.js``).

The shaders are sent as GLSL ES 3.00 (:func:`es300`: the version header and precisions; the
``#line`` bookkeeping dropped; ``noperspective`` dropped, ES has no such qualifier, so the
wireframe's edges are interpolated with perspective).  Textures and vertex records are sent
once (a binary message per digest, kept by the browser).  The exact picture is still the
offscreen moderngl one, sent once the control rests; nbval, the checks and every stored
figure use only those.  Where WebGL2 is missing or a shader does not compile in the browser,
the browser says so and the view draws every picture on the kernel, as before.

Why WebGL2 by hand, not pythreejs or a vendored three.js: the preview must draw *the lab's*
passes, compiled from the sources the offscreen pictures use, to within 2/255 of them
(``tests/display/test_preview.py``).  three.js draws its own materials; its ``RawShaderMaterial``
would take our GLSL, but then all it adds is a scene graph and a camera whose maths would
have to equal :mod:`tplib.camera` anyway, for some 600 KB of JavaScript shipped in the wheel
and sent to every page (about 220 lines do the work here: one program, one vertex buffer, the
pass's textures, one draw call).  pythreejs adds a JupyterLab extension of its own to install
and keep in step with JupyterLab and ipywidgets, for the same materials.  ``preview.js`` is an
ES module of the picture widget's own (``static/``; ``picture.js`` imports it, and
``tools/bundle_widget.py`` writes both as the widget's one module, no JavaScript toolchain).
"""
from __future__ import annotations

import hashlib
import re

import numpy as np

from tplib.gl.draws import recording  # noqa: F401  (what a view's render drew, for its scene)


#: ES 3.00 header: the desktop ``#version`` line is replaced by these lines.
ES_HEADER = ("#version 300 es\nprecision highp float;\nprecision highp int;\n"
             "precision highp sampler2D;\n")
_VERSION = re.compile(r"^\s*#\s*version\b.*$", re.M)
_LINE = re.compile(r"^\s*#\s*line\b.*$", re.M)


def es300(text: str) -> str:
    """A desktop GLSL source (``#version 330``-``460``, as ``gl.load_source`` expands it) as
    GLSL ES 3.00 for WebGL2: the version header and default precisions, no ``#line``
    bookkeeping (the browser's errors are not shown to the student: the kernel's are), no
    ``noperspective`` qualifier (ES 3.00 has none)."""
    if not _VERSION.search(text):
        raise ValueError("a GLSL source must start with a '#version' line")
    text = _VERSION.sub("", text, count=1)
    text = _LINE.sub("", text)
    text = re.sub(r"\bnoperspective\s+", "", text)
    return ES_HEADER + text.lstrip("\n")


def digest(*arrays) -> str:
    """A short hex digest of arrays (dtype, shape and bytes): the key of a blob or a scene."""
    h = hashlib.blake2b(digest_size=12)
    for a in arrays:
        a = np.ascontiguousarray(a)
        h.update(str((a.dtype.str, a.shape)).encode())
        h.update(a.tobytes())
    return h.hexdigest()
