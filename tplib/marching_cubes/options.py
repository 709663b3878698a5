"""The surface's options as one object: how the passes place and shade the vertices, which
path runs them, and what the density reads besides ``ws`` (its GLSL library, noise seed and
uniform values).

Every function that makes a surface takes them as ``options=``: :func:`tplib.marching_cubes.extract`,
:func:`~tplib.marching_cubes.extract_passes`, :func:`~tplib.marching_cubes.picture`,
:func:`~tplib.marching_cubes.gen_vertices`, :func:`~tplib.marching_cubes.build_world`,
:func:`~tplib.marching_cubes.shading_surface` and :func:`~tplib.marching_cubes.shading_picture`.

>>> from dataclasses import replace
>>> options = SurfaceOptions(normals="face")
>>> replace(options, interpolation="midpoint").interpolation
'midpoint'
>>> SurfaceOptions(occlusion_rays=100)
Traceback (most recent call last):
ValueError: occlusion_rays must be an integer from 0 (off) to 64, got 100
"""
from __future__ import annotations

from dataclasses import dataclass

from tplib.validate import choice, finite, is_integer
from tplib.marching_cubes.densities.noise import check_seed
from tplib.marching_cubes.grid import check_uniforms

INTERPOLATIONS = ("midpoint", "linear")
"""Where pass 3 puts a vertex on its edge: the edge's middle, or where the density crosses 0."""
NORMALS = ("face", "gradient")
"""A vertex's normal: its triangle's own, or minus the density gradient."""
MAX_RAYS = 64
"""Most ambient-occlusion rays per vertex."""
METHODS = ("auto", "transform_feedback", "compute")
"""How passes 2 and 3 run: ``"transform_feedback"``, the lab's geometry shaders; ``"compute"``,
the compute path (the same triangles); ``"auto"``, the faster of the two for the grid
(:func:`tplib.marching_cubes.auto_method`)."""


@dataclass(frozen=True)
class SurfaceOptions:
    """How a density becomes a surface, validated when made (frozen: change one option with
    :func:`dataclasses.replace`, which validates again).

    Parameters
    ----------
    interpolation : {"linear", "midpoint"}
        Vertex where the density crosses 0 along the edge, or the edge's middle (Q10).  Each
        edge is interpolated from its lower-index corner, so shared vertices are bit-identical.
    normals : {"gradient", "face"}
        Minus the density gradient by central differences (Q9), or each triangle's own normal.
    gradient_step : float
        Central-difference step, in cells: more than 0, at most 8.
    occlusion_rays : int
        Rays per vertex for ambient occlusion, 0 to 64 (Poisson-disc directions over the
        hemisphere above the surface, marched through the density texture); 0 switches it
        off (all 1).  It costs rays × steps texture reads per vertex.
    occlusion_steps : int
        Samples along each ray, 1 to 256.
    occlusion_length : float, optional
        World distance a ray travels, positive (default: 8 cells of the largest spacing).
    method : {"auto", "transform_feedback", "compute"}
        The lab's geometry-shader path, or the compute-shader path: the same triangles,
        faster on big grids; ``"auto"`` picks by grid size
        (:func:`tplib.marching_cubes.auto_method`).  :func:`tplib.marching_cubes.gen_vertices`
        is the lab's pass alone and refuses ``"compute"``.
    library : str
        GLSL functions and declarations placed before the density function.
    seed : int
        Which noise volumes ``noiseVol0..3`` the density reads, 0 to 2**32 - 1.
    uniforms : dict, optional
        ``{name: number or sequence of numbers}``: uniform values of the density shader
        (e.g. :func:`tplib.marching_cubes.densities.terms.weight_uniforms`).  Kept as a
        tuple of ``(name, value)`` sorted by name, so that the options are hashable.

    Raises
    ------
    ValueError, TypeError
        An unknown mode or method, a number outside its range (the message gives the range),
        a library that is not a str, a bad seed, a uniform that is not finite numbers or one
        the passes set themselves (:func:`tplib.marching_cubes.grid.check_uniforms`).
    """

    interpolation: str = "linear"
    normals: str = "gradient"
    gradient_step: float = 1.0
    occlusion_rays: int = 0
    occlusion_steps: int = 16
    occlusion_length: float | None = None
    method: str = "auto"
    library: str = ""
    seed: int = 1
    uniforms: dict | tuple | None = ()

    def __post_init__(self):
        choice("interpolation", self.interpolation, INTERPOLATIONS)
        choice("normals", self.normals, NORMALS)
        step, rays, steps, length = (self.gradient_step, self.occlusion_rays,
                                     self.occlusion_steps, self.occlusion_length)
        if not 0 < finite("gradient_step", step) <= 8:
            raise ValueError(f"gradient_step must be a number of cells in (0, 8], got {step!r}")
        if not (is_integer(rays) and 0 <= rays <= MAX_RAYS):
            raise ValueError(f"occlusion_rays must be an integer from 0 (off) to {MAX_RAYS}, "
                             f"got {rays!r}")
        if not (is_integer(steps) and 1 <= steps <= 256):
            raise ValueError(f"occlusion_steps must be an integer from 1 to 256, got {steps!r}")
        if length is not None and not finite("occlusion_length", length) > 0:
            raise ValueError(f"occlusion_length must be a positive distance, got {length!r}")
        choice("method", self.method, METHODS)
        if not isinstance(self.library, str):
            raise TypeError(f"library must be GLSL source as a str, got "
                            f"{type(self.library).__name__}")
        uniforms = self.uniforms
        if isinstance(uniforms, tuple):  # the sorted items these options keep (or none)
            uniforms = dict(uniforms) if uniforms else None
        set_ = object.__setattr__  # frozen: the validated values replace the given ones
        set_(self, "gradient_step", float(step))
        set_(self, "occlusion_rays", int(rays))
        set_(self, "occlusion_steps", int(steps))
        set_(self, "occlusion_length", None if length is None else float(length))
        set_(self, "seed", check_seed(self.seed))
        set_(self, "uniforms", check_uniforms(uniforms))

    @property
    def uniform_values(self) -> dict:
        """:attr:`uniforms` as the ``{name: value}`` dict the density passes take."""
        return dict(self.uniforms)


def surface_options(options) -> SurfaceOptions:
    """``options`` checked: a :class:`SurfaceOptions` as it is, None as the defaults.

    Raises
    ------
    TypeError
        Anything else (a dict of options is a slip: ``SurfaceOptions(**that_dict)``).
    """
    if options is None:
        return SurfaceOptions()
    if not isinstance(options, SurfaceOptions):
        raise TypeError(f"options must be a SurfaceOptions, e.g. "
                        f"SurfaceOptions(normals='face'), got {type(options).__name__} "
                        f"{options!r}")
    return options
