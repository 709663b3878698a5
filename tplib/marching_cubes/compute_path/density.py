"""How the compute passes read the density: build_density's texture, or the GLSL density itself
evaluated in place (:func:`evaluates_in_place`), and binding either to a program."""
from __future__ import annotations

import re

from tplib import gl
from tplib.marching_cubes.densities import noise as _noise
from tplib.marching_cubes.grid import Density, Grid
from tplib.marching_cubes.passes.build_density import set_density_uniforms
from tplib.marching_cubes.passes.gen_vertices import set_grid_uniforms, use_density_texture

NO_FORMULA = {"density": "return 0.0;  // not called: the samples come from the texture",
               "library": ""}


_IMPLICIT_LOD = re.compile(r"\btexture(?:Proj)?(?:Offset)?\s*\(")
_NOT_IN_PLACE: dict = {}  # (code, library) -> why, for densities refused in place (LRU)


IN_PLACE_MAX_CHARS = 4000
"""Longer densities take pass 1's texture on the compute path: in place, 15 kB compiled in 26 s
against 2.7 s for pass 1 (benchmarks/bench_limits.py); the lab's longest density is 1.2 kB."""


def evaluates_in_place(spec: Density) -> bool:
    """Whether the compute passes can evaluate this GLSL density themselves, with the values
    build_density would write.

    Not when its code samples a texture with an implicit level of detail (``texture(...)``:
    in build_density's fragment shader the mip level comes from the screen derivatives
    between neighbouring corners, in a compute shader it is level 0, so the values differ;
    tplib's noise uses ``textureLod``), nor when its code failed to compile among the compute
    passes' own names before (:func:`refuse_in_place`), nor when it is longer than
    :data:`IN_PLACE_MAX_CHARS` (it would compile several times over), nor when it holds a loop: llvmpipe
    stops an invocation's loops after 65 535 iterations *in all*, and a compute invocation
    evaluates the density at many corners, so a loop of 4 000 iterations was cut there (a wrong
    surface, silently) where build_density's one evaluation per sample runs it whole.
    """
    if spec.glsl is None:
        return False
    if len(spec.glsl) + len(spec.library) > IN_PLACE_MAX_CHARS:
        return False
    if gl.loops.loops_in(gl.strip_comments(spec.library + "\n" + spec.glsl)):
        return False
    key = (spec.glsl, spec.library)
    if key in _NOT_IN_PLACE:
        return False
    return not (_IMPLICIT_LOD.search(spec.glsl) or _IMPLICIT_LOD.search(spec.library))


def refuse_in_place(spec: Density) -> None:
    """Remember that ``spec``'s code does not compile in the compute passes (a name of the
    student's that they use too, such as ``cells``): it then takes the density texture."""
    _NOT_IN_PLACE[(spec.glsl, spec.library)] = True
    while len(_NOT_IN_PLACE) > 64:
        _NOT_IN_PLACE.pop(next(iter(_NOT_IN_PLACE)))


def bind_density(ctx, program, density, grid: Grid) -> None:
    """Give ``program`` the density of compute/density.glsl: the texture on unit 0, or the
    formula's uniforms and noise volumes, and the grid's uniforms."""
    set_grid_uniforms(program, grid)
    if isinstance(density, Density):
        _noise.bind(ctx, program, density.seed)
        set_density_uniforms(program, density)
        return
    use_density_texture(program, density)
    density.bind_to_image(0, read=True, write=False)  # signs.comp reads it as an image
