"""Pass 4 of the lab, ``render``: the triangles drawn offscreen with the report's lighting and
texturing (Q12) → uint8 picture (``shaders/marching_cubes/render.*``).

:func:`render` takes numpy and validates; :func:`draw_gl` is the same pass on GL objects, run on
the GL thread, for pictures drawn straight from a vertex buffer (:func:`tplib.marching_cubes.picture`).

References
----------
.. [1] R. Geiss, "Generating Complex Procedural Terrains Using the GPU", GPU Gems 3, ch. 1,
   Addison-Wesley, 2007 (triplanar texturing).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import moderngl
import numpy as np

from tplib import gl
from tplib.gl import draws
from tplib.camera import OrbitCamera, up_turn
from tplib.validate import choice, finite, in_range, picture_size
from tplib.marching_cubes.passes.gen_vertices import VERTEX
from tplib.marching_cubes.grid import vector3
from tplib.marching_cubes.mesh import mesh_vertices
from tplib.marching_cubes.textures import default_texture

TEXTURINGS = ("none", "naive", "triplanar", "weights")
COLOUR = (0.3, 0.27, 0.24)
BACKGROUND = (0.16, 0.17, 0.2)


def light_direction(eye, up: str = "y") -> np.ndarray:
    """The unit direction towards the light of :func:`render`: above (along ``up``) and behind
    the eye."""
    eye = np.asarray(eye, float)
    light = eye + up_turn(up).T @ np.array([0.3, 1.0, 0.2]) * np.linalg.norm(eye)
    return light / np.linalg.norm(light)


@dataclass(frozen=True)
class Style:
    """How pass 4 shades the triangles, validated when made: the report's shading (Q12).

    ``colour = occ² · (texture · 0.8 + 0.6 · diffuse + 0.3 · specular)``, the texture being
    the plain ``colour``, one projection of ``texture`` or three blended
    (``shaders/marching_cubes/render.frag``); a white light above and behind the eye.

    Parameters
    ----------
    texturing : {"none", "naive", "triplanar", "weights"}
        Plain ``colour``; the texture at ``(x, y)`` (the naive projection along z: it stretches
        on steep faces); the three planar projections blended by the triplanar weights (Q12's
        exercise: its PASS shows the lab's lines); or those weights shown as RGB (red: the
        weight of x, green: y, blue: z; unlit).
    occlusion : bool
        Multiply by occ² (the vertices' ambient occlusion; 1 where it was not computed).
    wireframe : bool
        Draw the triangle edges.
    texture : ndarray (h, w, 3 or 4) uint8, optional
        The picture tiled over the surface (default:
        :func:`tplib.marching_cubes.textures.default_texture`, a procedural rock); kept as
        its three colour channels.
    texture_scale : float
        World units per texture tile (positive).
    sharpness : float
        An exponent k on the triplanar weights, 1 (the lab's weights) to 64; larger values
        narrow the blend zones.
    colour, background : 3 floats in 0..1
        The surface's colour without texture, and the background's.

    Raises
    ------
    ValueError
        An unknown texturing, a number or colour outside its range, a texture that is not a
        uint8 image.
    """

    texturing: str = "none"
    occlusion: bool = True
    wireframe: bool = False
    texture: np.ndarray | None = None
    texture_scale: float = 1.0
    sharpness: float = 1.0
    colour: tuple[float, float, float] = COLOUR
    background: tuple[float, float, float] = BACKGROUND

    def __post_init__(self):
        choice("texturing", self.texturing, TEXTURINGS)
        texture_scale = finite("texture_scale", self.texture_scale)
        if texture_scale <= 0:
            raise ValueError(f"texture_scale must be positive, got {texture_scale}")
        set_ = object.__setattr__  # frozen: the validated values replace the given ones
        set_(self, "occlusion", bool(self.occlusion))
        set_(self, "wireframe", bool(self.wireframe))
        if self.texture is not None:
            set_(self, "texture", _check_texture(self.texture))
        set_(self, "texture_scale", texture_scale)
        set_(self, "sharpness", in_range("sharpness", self.sharpness, 1.0, 64.0))
        set_(self, "colour", vector3("colour", self.colour, 0.0, 1.0))
        set_(self, "background", vector3("background", self.background, 0.0, 1.0))


def render(vertices, *, size=(512, 512), camera: OrbitCamera | None = None,
           style: Style | None = None) -> np.ndarray:
    """Pass 4: draw the triangles offscreen with the report's shading (Q12).

    Parameters
    ----------
    vertices : ndarray of :data:`VERTEX` or pyvista.PolyData
        Triangles as :func:`gen_vertices` makes them (3 vertices each), or a mesh from
        :func:`tplib.marching_cubes.extract`.
    size : (width, height)
        8 to 4096 pixels each.
    camera : OrbitCamera, optional
        Where the picture looks from (:class:`tplib.camera.OrbitCamera`; default: yaw 30°,
        pitch 25°, y up, the mesh filling the picture around the centre of its bounding box).
    style : Style, optional
        How the triangles are shaded (:class:`Style`; default: plain colour, occlusion on).

    Returns
    -------
    ndarray (height, width, 4), uint8
        A picture saying "no surface" when there is no triangle.

    Raises
    ------
    ValueError, TypeError
        A size outside 8 to 4096, a camera or style not of their class, vertices not from
        :func:`gen_vertices` or a mesh.
    """
    params = render_arguments(vertices, size=size, camera=camera, style=style)
    data, camera, (width, height) = params["vertices"], params["camera"], params["size"]
    if len(data) == 0:
        return no_surface_picture(width, height)
    view = camera_view(camera, *bounding_box(data), (width, height))
    picture = gl.call(_render_gl, np.ascontiguousarray(data), view, (width, height),
                      params["style"])
    draws.record("surface", picture, **params)  # a view's live preview draws it too
    return picture


def bounding_box(data: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The lowest and highest corner of the vertices' positions (float32 (3,) each).

    Reduced along rows of a contiguous (3, N) copy: numpy reduces the interleaved records'
    (N, 3) field about fifty times slower (16 against 0.2 ms for 06's rock, 92 000 vertices).
    """
    columns = np.ascontiguousarray(data["position"].T)
    return columns.min(axis=1), columns.max(axis=1)


def render_arguments(vertices, *, size=(512, 512), camera: OrbitCamera | None = None,
                     style: Style | None = None) -> dict:
    """The keywords of :func:`render`, checked, as pass 4 draws them (and as the browser's
    preview, :mod:`tplib.display.preview_scene`, takes them), without drawing.

    Returns
    -------
    dict
        ``vertices`` (:data:`VERTEX`), ``size`` (width, height), ``camera``
        (:class:`tplib.camera.OrbitCamera`), ``style`` (:class:`Style`).

    Raises
    ------
    ValueError, TypeError
        As :func:`render`.
    """
    width, height = picture_size(size)
    data = _as_vertices(vertices)
    return dict(vertices=data, size=(width, height), camera=orbit_camera(camera),
                style=render_style(style))


def orbit_camera(camera) -> OrbitCamera:
    """``camera`` checked: an :class:`tplib.camera.OrbitCamera` as it is, None as the default.

    Raises
    ------
    TypeError
        Anything else.
    """
    if camera is None:
        return OrbitCamera()
    if not isinstance(camera, OrbitCamera):
        raise TypeError(f"camera must be an OrbitCamera, e.g. OrbitCamera(yaw=30, pitch=25), "
                        f"got {type(camera).__name__} {camera!r}")
    return camera


def render_style(style) -> Style:
    """``style`` checked: a :class:`Style` as it is, None as the default.

    Raises
    ------
    TypeError
        Anything else.
    """
    if style is None:
        return Style()
    if not isinstance(style, Style):
        raise TypeError(f"style must be a Style, e.g. Style(texturing='triplanar'), got "
                        f"{type(style).__name__} {style!r}")
    return style


def _as_vertices(vertices) -> np.ndarray:
    if isinstance(vertices, np.ndarray):
        if vertices.dtype != VERTEX:
            raise TypeError(f"vertices must be the array gen_vertices returns (dtype {VERTEX}), "
                            f"got {vertices.dtype}")
        if len(vertices) % 3:
            raise ValueError(f"vertices come in threes (one triangle each), got {len(vertices)}")
        return vertices
    if hasattr(vertices, "faces") and hasattr(vertices, "point_data"):  # a pyvista mesh
        return mesh_vertices(vertices)
    raise TypeError(f"render needs gen_vertices' array or an extracted pyvista mesh, "
                    f"got {type(vertices).__name__}")


def _check_texture(texture):
    texture = np.asarray(texture)
    if texture.dtype != np.uint8 or texture.ndim != 3 or texture.shape[2] not in (3, 4):
        raise ValueError(f"texture must be a uint8 image (h, w, 3 or 4), got {texture.dtype} "
                         f"{texture.shape}")
    return np.ascontiguousarray(texture[..., :3])


def no_surface_picture(width: int, height: int) -> np.ndarray:
    """The picture of an empty mesh: grey with the words "no surface"."""
    from PIL import Image, ImageDraw

    image = Image.new("RGBA", (width, height), (40, 40, 48, 255))
    draw = ImageDraw.Draw(image)
    text = "no surface"
    box = draw.textbbox((0, 0), text)
    draw.text(((width - box[2]) / 2, (height - box[3]) / 2), text, fill=(230, 230, 230, 255))
    return np.asarray(image)




def render_program(ctx, texturing: str, exercise: dict | None = None):
    """The program of pass 4; ``exercise`` is a student's code for its ``triplanar_blend``
    block (Q12)."""
    return gl.program(ctx, vertex="marching_cubes/render.vert", fragment="marching_cubes/render.frag",
                      defines={"TEXTURING": TEXTURINGS.index(texturing)}, snippets=exercise)


class View(NamedTuple):
    """Where pass 4 looks from, as its shader takes it (:func:`camera_view`)."""

    mvp: np.ndarray
    """The model-view-projection matrix, (4, 4) row-major."""
    eye: np.ndarray
    """The eye in world coordinates."""
    light: np.ndarray
    """The unit direction towards the light (:func:`light_direction`)."""


def camera_view(camera: OrbitCamera, lo, hi, size) -> View:
    """The :class:`View` of ``camera`` for a picture of ``size`` (width, height) framing the
    box ``lo``..``hi`` (:meth:`tplib.camera.OrbitCamera.matrices`)."""
    mvp, eye = camera.matrices(lo, hi, size[0] / size[1])
    return View(mvp, eye, light_direction(eye, camera.up))


class DrawBuffers(NamedTuple):
    """The GL buffers pass 4 draws (:func:`draw_gl`).

    Attributes
    ----------
    vertices : moderngl.Buffer or None
        :data:`VERTEX` records (None for no surface).
    indices : moderngl.Buffer or None
        Three uint32 vertex indices per triangle, or None: three vertex records per triangle.
    count : int
        Vertices (or indices) to draw, three per triangle.
    slabs : tuple of (z_low, z_high, first, count)
        Where the compute path made them (:func:`tplib.marching_cubes.compute_path.vertex_buffer_gl`):
        the triangles come in cell order, z slowest, and each slab is a range of them
        (``first`` and ``count`` in vertices, as ``count``) between two world z.  Drawing the
        slabs nearest the eye along z first lets the depth test reject hidden fragments
        before they are shaded (llvmpipe tests depth early): the same picture, sooner for the
        default camera, which looks mostly along z (for a camera looking along x or y the
        order gains nothing, and costs nothing; ``benchmarks/README.md``).
    """

    vertices: object
    indices: object = None
    count: int = 0
    slabs: tuple = ()


def _render_gl(ctx, data, view, size, style):
    with gl.Scope() as scope:
        vbo = scope.track(ctx.buffer(data.tobytes()))
        return draw_gl(ctx, scope, DrawBuffers(vbo, None, len(data)), view, size, style)


def draw_gl(ctx, scope, buffers: DrawBuffers, view: View, size, style: Style = Style(),
            exercise: dict | None = None):
    """Draw ``buffers`` (GL thread) → picture of ``size`` (width, height).

    With an index buffer (``buffers.indices``), ``buffers.count`` indices into the vertices;
    the wireframe needs a vertex per triangle corner, so it refuses an index buffer.  With
    slabs, the ranges nearest the eye along z are drawn first (:class:`DrawBuffers`): the
    same picture, sooner.

    ``view`` from :func:`camera_view`; the GL objects made here are tracked by ``scope``;
    ``exercise`` as for :func:`render_program`.
    """
    vbo, index_buffer, count, slabs = buffers
    mvp, eye, light = view
    if index_buffer is not None and style.wireframe:
        raise ValueError("the wireframe takes its barycentric coordinates from the vertex "
                         "order: draw three vertices per triangle, not an index buffer")
    program = render_program(ctx, style.texturing, exercise)
    if "surface_texture" in program:  # "none" and "weights" sample no texture
        tile = default_texture() if style.texture is None else style.texture
        texture = scope.track(ctx.texture((tile.shape[1], tile.shape[0]), 3,
                                          np.ascontiguousarray(tile).tobytes()))
        texture.build_mipmaps()  # trilinear filtering
        texture.use(0)
        program["surface_texture"].value = 0
    gl.set_uniforms(program, {
        "mvp": tuple(np.asarray(mvp, np.float32).T.ravel()), "eye": tuple(map(float, eye)),
        "light_dir": tuple(map(float, light)), "base_colour": style.colour,
        "texture_scale": style.texture_scale, "sharpness": style.sharpness,
        "use_occlusion": style.occlusion, "wireframe": style.wireframe})
    # an attribute a texturing does not read (the occlusion of "weights") is optimised away:
    # skip its bytes instead
    layout = (("in_vert", "3f", "12x"), ("in_norm", "3f", "12x"), ("in_occ", "1f", "4x"))
    used = [name for name, _, _ in layout if name in program]
    fmt = " ".join(kind if name in used else skip for name, kind, skip in layout)
    vao = scope.track(ctx.vertex_array(program, [(vbo, fmt, *used)], index_buffer=index_buffer,
                                       index_element_size=4))

    ranges = [(0, count)]
    if slabs:
        def distance(slab):  # from the eye to the slab, along z
            z_low, z_high = slab[0], slab[1]
            return max(z_low - eye[2], eye[2] - z_high, 0.0)
        ranges = [(first, n) for _, _, first, n in sorted(slabs, key=distance)]

    def draw():
        ctx.enable(moderngl.DEPTH_TEST)
        try:
            for first, n in ranges:
                vao.render(moderngl.TRIANGLES, vertices=n, first=first)
        finally:
            ctx.disable(moderngl.DEPTH_TEST)

    return gl.render_pass(ctx, draw, size, clear=tuple(style.background) + (1.0,))