"""Drawing the lab's quad offscreen: normal mapping (Q1), the varyings (Q3), parallax (Q4).

The public functions validate their arguments in plain Python, then run on the GL thread
(:func:`tplib.gl.call`) and return numpy arrays only.

Textures go to the shader the moderngl way: ``texture.use(location=i)`` binds the texture to
unit ``i`` (the lab's ``glActiveTexture(GL_TEXTURE0 + i)`` then ``glBindTexture``) and the
sampler uniform is set to ``i`` (the lab's ``glUniform1i``).

References
----------
.. [1] T. Kaneko, T. Takahei, M. Inami, N. Kawakami, Y. Yanagida, T. Maeda and S. Tachi,
   "Detailed shape representation with parallax mapping", Proceedings of ICAT 2001,
   205-208, 2001 (the ``parallax`` mode).
.. [2] N. Tatarchuk, "Dynamic parallax occlusion mapping with approximate soft shadows",
   Proceedings of the 2006 Symposium on Interactive 3D Graphics and Games (I3D), 63-69,
   2006 (the ``steep`` and ``pom`` modes, ``self_shadow``).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import moderngl

from tplib import gl
from tplib.gl import draws
from tplib.camera import look_at, orbit_eye, perspective, rotation_z
from tplib.validate import choice, finite, in_range, is_integer, picture_size
from tplib.parallax.quad import VERTEX_DTYPE, vertices
from tplib.parallax.textures import Surface, tiles

#: Shading modes, in the order of the shader's ``mode`` uniform.
MODES = ("flat", "normal", "parallax", "offset_limited", "steep", "pom")
#: Varyings ``show=`` can paint, in the order of the shader's ``show`` uniform (1, 2, ...).
SHOW = ("text_coords", "frag_pos", "tangent_light_dir", "tangent_view_dir", "tangent_frag_pos",
        "tangent", "bitangent", "normal")
#: Texture units: the sampler uniform of each map and the unit it reads.
TEXTURE_UNITS = {"colour_tex": 0, "normal_tex": 1, "height_tex": 2}

VERTEX = "parallax/quad.vert"
FRAGMENT = "parallax/quad.frag"
FOV_DEGREES = 45.0
DEFAULT_LIGHT = (0.5, 1.0, 0.6)
NEAR, FAR = 0.1, 100.0
QUAD_VERTICES = 6  # two triangles (:func:`tplib.parallax.quad.vertices`)


@lru_cache(maxsize=1)
def default_surface() -> Surface:
    """The surface drawn when none is given: :func:`tiles` at 512², seed 0."""
    return tiles(512)


@dataclass(frozen=True)
class QuadView:
    """Where the eye, the light and the quad are, validated when made.

    Parameters
    ----------
    camera_yaw, camera_pitch : float
        Camera direction in degrees around the quad's centre: (0, 0) looks straight at it;
        pitch −85 to 85 (towards ±85 is a grazing view).
    camera_distance : float
        From the quad's centre, 0.5 to 50.
    light : 3 numbers
        Light position, world space (the quad is [−1, 1]² in the plane z = 0).
    rotation : float
        Model matrix: the quad turned by this many degrees about its normal (z).

    Raises
    ------
    ValueError
        A value that is not a finite number or outside its range (the message gives it), a
        light that is not three finite numbers.
    """

    camera_yaw: float = 0.0
    camera_pitch: float = 0.0
    camera_distance: float = 2.8
    light: tuple[float, float, float] = DEFAULT_LIGHT
    rotation: float = 0.0

    def __post_init__(self):
        light = np.asarray(self.light, dtype=np.float64)
        if light.shape != (3,) or not np.isfinite(light).all():
            raise ValueError(f"light must be 3 finite numbers (x, y, z), got {light.tolist()!r}")
        set_ = object.__setattr__  # frozen: the validated values replace the given ones
        set_(self, "camera_yaw", finite("camera_yaw", self.camera_yaw))
        set_(self, "camera_pitch", in_range("camera_pitch", self.camera_pitch, -85.0, 85.0,
                                            " degrees"))
        set_(self, "camera_distance", in_range("camera_distance", self.camera_distance, 0.5,
                                               50.0))
        set_(self, "light", tuple(light.tolist()))
        set_(self, "rotation", finite("rotation", self.rotation))


def render(mode: str = "normal", *, view: QuadView | None = None, height_scale: float = 0.1,
           size=256, self_shadow: bool = False, layers: int = 32, show: str | None = None,
           surface: Surface | None = None) -> np.ndarray:
    """The quad drawn by the lab's shaders, as an RGBA image.

    Parameters
    ----------
    mode : {"flat", "normal", "parallax", "offset_limited", "steep", "pom"}
        ``flat``: colour map only, lit with the quad's own normal.  ``normal``: the normal map
        (Q1).  ``parallax``: the lab's offset of the texture coordinates along the view (Q4).
        ``offset_limited``: the same offset, bounded at grazing angles.  ``steep``:
        the view ray walked down in layers.  ``pom``: steep plus interpolation between the last
        two layers (parallax occlusion mapping).  The parallax modes discard fragments whose
        shifted texture coordinates leave [0, 1].
    view : QuadView, optional
        The camera, the light and the quad's rotation (:class:`QuadView`; default: the camera
        straight in front at 2.8, the light at :data:`DEFAULT_LIGHT`, no rotation).
    height_scale : float
        Depth of the relief, 0 to 1 (the lab's 'e'/'E' keys).
    size : int or (int, int)
        Image width and height in pixels, 8 to 4096 each.
    self_shadow : bool
        For ``steep`` and ``pom``: the relief casts shadows (a ray walked towards the light).
    layers : int
        Most layers walked by ``steep``/``pom`` (at normal incidence a quarter of them), 4 to 256.
    show : str, optional
        Paint one varying of Q3 instead of the picture, as false colour ``0.5 · v + 0.5``
        (texture coordinates as (u, v, 0)); one of :data:`SHOW`.
    surface : Surface, optional
        The maps (default :func:`default_surface`).

    Returns
    -------
    ndarray (H, W, 4) uint8
        Alpha 255 where the quad is drawn, 0 elsewhere.
    """
    params = _params(mode, view, height_scale, size, self_shadow, layers, show, surface)
    picture = gl.call(_draw, params, "f1")
    view = params["quad_view"]
    draws.record("quad", picture, mode=mode, height_scale=params["height_scale"],
                 light=view.light, camera_yaw=view.camera_yaw, camera_pitch=view.camera_pitch,
                 camera_distance=view.camera_distance, rotation=view.rotation,
                 size=params["size"], self_shadow=params["self_shadow"],
                 layers=params["max_layers"], show=show,
                 surface=params["surface"])  # what a view's browser preview draws
    return picture


def read_varying(name: str, **kwargs) -> np.ndarray:
    """The value of one varying of Q3 at every pixel, as floats (not false colour).

    Parameters
    ----------
    name : str
        One of :data:`SHOW`.
    **kwargs
        The ``view``, ``size`` and ``surface`` arguments of :func:`render`.

    Returns
    -------
    ndarray (H, W, 3) float32
        NaN where the quad does not cover the pixel.
    """
    choice("varying", name, SHOW)
    kwargs = dict(kwargs, show=name)
    params = _params(**{**_defaults(), **kwargs})
    return _read_floats(dict(params, raw=True), 3)


def shifted_text_coords(mode: str = "parallax", **kwargs) -> np.ndarray:
    """The texture coordinates each pixel reads in ``mode``: ``text_coords`` after the offset.

    In ``"flat"`` and ``"normal"`` they are the interpolated ``text_coords``; in the parallax
    modes, where :func:`render` reads the colour and normal maps.

    Parameters
    ----------
    mode : str
        One of :data:`MODES`.
    **kwargs
        The other arguments of :func:`render` (but ``show``).

    Returns
    -------
    ndarray (H, W, 2) float32
        (u, v); NaN where the quad does not cover the pixel or the mode discards it.
    """
    if kwargs.get("show") is not None:
        raise ValueError("shifted_text_coords paints the coordinates itself: leave show out")
    params = _params(**{**_defaults(), **kwargs, "mode": mode})
    return _read_floats(dict(params, shifted_uv=True), 2)


def texels_shown(**kwargs) -> tuple[np.ndarray, np.ndarray]:
    """Row and column of the texel each pixel shows, before any parallax offset.

    Made from the ``text_coords`` varying (:func:`read_varying`), with the maps' convention:
    row 0 is the top of the texture (v = 1).

    Parameters
    ----------
    **kwargs
        The ``view``, ``size`` and ``surface`` arguments of :func:`render`.

    Returns
    -------
    rows, cols : ndarray (H, W) int64
        Indices into the surface's maps; −1 where the quad does not cover the pixel.
    """
    uv = read_varying("text_coords", **kwargs)
    surface = kwargs.get("surface") or default_surface()
    width, height = surface.size
    covered = ~np.isnan(uv[..., 0])
    rows = np.full(uv.shape[:2], -1, dtype=np.int64)
    cols = np.full(uv.shape[:2], -1, dtype=np.int64)
    rows[covered] = np.clip(np.floor((1.0 - uv[..., 1][covered]) * height), 0, height - 1)
    cols[covered] = np.clip(np.floor(uv[..., 0][covered] * width), 0, width - 1)
    return rows, cols


def shader_frame(rotation: float = 0.0) -> dict[str, np.ndarray]:
    """T, B and N of each of the six vertices as the vertex shader computed them.

    Captured by transform feedback from ``vf_T``, ``vf_B``, ``vf_N`` of ``quad.vert`` (after
    the model matrix and normalisation), to check the numpy formula against the shader.

    Returns
    -------
    dict of ndarray (6, 3) float32: ``"tangent"``, ``"bitangent"``, ``"normal"``
    """
    rotation = finite("rotation", rotation)
    records = gl.call(_capture_frame, rotation_z(rotation))
    return {name: records[field] for name, field in
            (("tangent", "vf_T"), ("bitangent", "vf_B"), ("normal", "vf_N"))}


def matrices(camera_yaw=0.0, camera_pitch=0.0, camera_distance=2.8, rotation=0.0,
             aspect=1.0) -> dict[str, np.ndarray]:
    """The matrices :func:`render` gives the vertex shader, and the eye position.

    Parameters
    ----------
    camera_yaw, camera_pitch, camera_distance, rotation : float
        As in :class:`QuadView` (pitch −85 to 85 degrees, distance 0.5 to 50).
    aspect : float
        Image width / height, a positive number.

    Returns
    -------
    dict
        ``"model"``, ``"view"``, ``"projection"``: (4, 4) float64, row-major (a point is
        transformed as ``M @ [x, y, z, 1]``); ``"eye"``: the camera position (3,), world space.
    """
    yaw = finite("camera_yaw", camera_yaw)
    pitch = in_range("camera_pitch", camera_pitch, -85.0, 85.0, " degrees")
    distance = in_range("camera_distance", camera_distance, 0.5, 50.0)
    rotation = finite("rotation", rotation)
    aspect = finite("aspect", aspect)
    if aspect <= 0:
        raise ValueError(f"aspect must be a positive number (width / height), got {aspect!r}")
    eye = orbit_eye(yaw, pitch, distance)
    return {"model": rotation_z(rotation), "view": look_at(eye),
            "projection": perspective(FOV_DEGREES, aspect, NEAR, FAR), "eye": eye}


def _read_floats(params, channels):
    """The first ``channels`` of a float render, NaN where nothing was drawn."""
    image = gl.call(_draw, params, "f4")
    values = image[..., :channels].copy()
    values[image[..., 3] < 0.5] = np.nan
    return values


# --- validation ---------------------------------------------------------------------------

def _defaults():
    import inspect

    sig = inspect.signature(render)
    return {k: p.default for k, p in sig.parameters.items()}


def _params(mode, view, height_scale, size, self_shadow, layers, show, surface):
    choice("mode", mode, MODES)
    if show is not None:
        choice("show", show, SHOW)
    if view is None:
        view = QuadView()
    if not isinstance(view, QuadView):
        raise TypeError(f"view must be a QuadView, e.g. QuadView(camera_pitch=30.0), got "
                        f"{type(view).__name__} {view!r}")
    width, height = picture_size(size)
    if not isinstance(self_shadow, (bool, np.bool_)):
        raise ValueError(f"self_shadow must be True or False, got {self_shadow!r}")
    if not is_integer(layers) or not 4 <= layers <= 256:
        raise ValueError(f"layers must be an integer from 4 to 256, got {layers!r}")
    if surface is None:
        surface = default_surface()
    if not isinstance(surface, Surface):
        raise ValueError(f"surface must be a tplib.parallax.Surface (see tiles() and "
                         f"Surface.from_files()), got {type(surface).__name__}")
    m = matrices(view.camera_yaw, view.camera_pitch, view.camera_distance, view.rotation,
                 width / height)
    return {
        "mode": MODES.index(mode),
        "height_scale": in_range("height_scale", height_scale, 0.0, 1.0),
        "light_pos": view.light,
        "view_pos": tuple(m["eye"]),
        "model": m["model"], "view": m["view"], "projection": m["projection"],
        "size": (int(width), int(height)),
        "self_shadow": bool(self_shadow),
        "max_layers": int(layers), "min_layers": max(int(layers) // 4, 1),
        "show": 0 if show is None else SHOW.index(show) + 1,
        "raw": False, "shifted_uv": False,
        "surface": surface,
        "quad_view": view,
    }


# --- matrices (numpy, row-major; transposed when uploaded) --------------------------------

def _mat(m):
    return np.ascontiguousarray(m.T, dtype="f4").tobytes()  # GLSL reads column-major


# --- the GL thread --------------------------------------------------------------------------

_TEXTURE_CACHE = 4
_textures = gl.ContextCache("parallax surface textures", maxsize=_TEXTURE_CACHE)  # surface digest -> (colour, normal, height)
_vbo = gl.ContextCache("parallax quad vertex buffer")


def _surface_textures(ctx, surface: Surface):
    return _textures.get_or_make(ctx, surface.digest, lambda: _upload_surface(ctx, surface))


def _upload_surface(ctx, surface: Surface):
    made = []
    for array, mipmaps in ((surface.colour, True), (surface.normal, True), (surface.depth, False)):
        rows = np.ascontiguousarray(array[::-1])  # GL's row 0 is v = 0, the bottom
        components = 1 if rows.ndim == 2 else rows.shape[2]
        tex = ctx.texture((rows.shape[1], rows.shape[0]), components, rows.tobytes(), alignment=1)
        if mipmaps:
            tex.build_mipmaps()
            tex.filter = (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)
        else:
            tex.filter = (moderngl.LINEAR, moderngl.LINEAR)
        made.append(tex)
    return tuple(made)


def _quad_buffer(ctx):
    return _vbo.get_or_make(ctx, "quad", lambda: ctx.buffer(vertices().tobytes()))


def _vertex_array(ctx, prog):
    names = [name for name in VERTEX_DTYPE.names if prog.get(name, None) is not None]
    layout = " ".join(f"{VERTEX_DTYPE[name].shape[0]}f" if name in names
                      else f"{VERTEX_DTYPE[name].shape[0] * 4}x" for name in VERTEX_DTYPE.names)
    return ctx.vertex_array(prog, [(_quad_buffer(ctx), layout, *names)])


def _draw(ctx, params, dtype, exercise=None):
    # exercise: a student's code for the fragment shader's normal_lighting block (Q1)
    prog = gl.program(ctx, vertex=VERTEX, fragment=FRAGMENT, snippets=exercise)
    for name in ("model", "view", "projection"):
        prog[name].write(_mat(params[name]))
    for name in ("light_pos", "view_pos", "mode", "height_scale", "self_shadow", "min_layers",
                 "max_layers", "show", "raw", "shifted_uv"):
        if name == "height_scale" and prog.get(name, None) is None:
            continue  # read by Q4's lines only: the quad drawn before them has none
        prog[name].value = params[name]
    for texture, (sampler, unit) in zip(_surface_textures(ctx, params["surface"]),
                                        TEXTURE_UNITS.items()):
        texture.use(location=unit)  # glActiveTexture(GL_TEXTURE0 + unit); glBindTexture(...)
        prog[sampler].value = unit  # glUniform1i(location of sampler, unit)
    vao = _vertex_array(ctx, prog)
    try:
        # the quad's two triangles, GIL released (llvmpipe makes the fragment shader's machine
        # code at the first draw of a program)
        return gl.render_pass(ctx, lambda: gl.rawgl.draw(vao, moderngl.TRIANGLES, QUAD_VERTICES),
                              params["size"], dtype=dtype)
    finally:
        vao.release()


_FRAME_DTYPE = np.dtype([("vf_T", "f4", 3), ("vf_B", "f4", 3), ("vf_N", "f4", 3)])


def _capture_frame(ctx, model):
    prog = gl.program(ctx, vertex=VERTEX, varyings=_FRAME_DTYPE.names)
    prog["model"].write(_mat(model))
    with gl.Scope() as scope:
        vao = scope.track(_vertex_array(ctx, prog))
        buffer, count = gl.transform_feedback(ctx, vao, mode=moderngl.POINTS, vertices=6,
                                              record_dtype=_FRAME_DTYPE, capacity=6)
        scope.track(buffer)
        return gl.read_records(buffer, count, _FRAME_DTYPE)
