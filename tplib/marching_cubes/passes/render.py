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

import moderngl
import numpy as np

from tplib import gl
from tplib.gl import draws
from tplib.camera import UPS, OrbitCamera, up_turn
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
    """How :func:`draw_gl` shades the triangles (the keywords of :func:`render`, validated;
    ``texture`` None: :func:`tplib.marching_cubes.textures.default_texture`)."""

    texturing: str = "none"
    occlusion: bool = True
    wireframe: bool = False
    texture: np.ndarray | None = None
    texture_scale: float = 1.0
    sharpness: float = 1.0
    colour: tuple[float, float, float] = COLOUR
    background: tuple[float, float, float] = BACKGROUND


def render(vertices, *, size=(512, 512), yaw: float = 30.0, pitch: float = 25.0,
           distance: float | None = None, target=None, up: str = "y", texturing: str = "none",
           occlusion: bool = True, wireframe: bool = False, texture: np.ndarray | None = None,
           texture_scale: float = 1.0, sharpness: float = 1.0, colour=COLOUR,
           background=BACKGROUND) -> np.ndarray:
    """Pass 4: draw the triangles offscreen with the report's shading (Q12).

    ``colour = occ² · (texture · 0.8 + 0.6 · diffuse + 0.3 · specular)``, the texture being
    the plain ``colour``, one projection of ``texture`` or three blended
    (``shaders/marching_cubes/render.frag``); a white light above and behind the eye.

    Parameters
    ----------
    vertices : ndarray of :data:`VERTEX` or pyvista.PolyData
        Triangles as :func:`gen_vertices` makes them (3 vertices each), or a mesh from
        :func:`tplib.marching_cubes.extract`.
    size : (width, height)
        8 to 4096 pixels each.
    yaw, pitch : float
        Camera angles in degrees around the target (yaw about the up axis, pitch above it,
        from -89 to 89).
    distance : float, optional
        Camera distance in world units (default: the mesh fills the picture).
    target : 3 floats, optional
        The point looked at (default: the centre of the mesh's bounding box).
    up : {"y", "z"}
        The world axis drawn upward (the composite's pillars stand along z).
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
        :func:`tplib.marching_cubes.textures.default_texture`, a procedural rock).
    texture_scale : float
        World units per texture tile (positive).
    sharpness : float
        An exponent k on the triplanar weights, 1 (the lab's weights) to 64; larger values
        narrow the blend zones.
    colour, background : 3 floats in 0..1
        The surface's colour without texture, and the background's.

    Returns
    -------
    ndarray (height, width, 4), uint8
        A picture saying "no surface" when there is no triangle.

    Raises
    ------
    ValueError, TypeError
        An unknown texturing or up axis, a size outside 8 to 4096, pitch outside -89 to 89, a
        number or colour outside its range, a texture that is not a uint8 image, vertices not
        from :func:`gen_vertices` or a mesh.
    """
    params = render_arguments(
        vertices, size=size, yaw=yaw, pitch=pitch, distance=distance, target=target, up=up,
        texturing=texturing, occlusion=occlusion, wireframe=wireframe, texture=texture,
        texture_scale=texture_scale, sharpness=sharpness, colour=colour, background=background)
    data, style, (width, height) = params["vertices"], params["style"], params["size"]
    if len(data) == 0:
        return no_surface_picture(width, height)
    lo, hi = bounding_box(data)
    mvp, eye = OrbitCamera(params["yaw"], params["pitch"], params["distance"], params["target"],
                           up=up).matrices(lo, hi, width / height)
    picture = gl.call(_render_gl, np.ascontiguousarray(data), mvp, eye, light_direction(eye, up),
                      (width, height), style)
    draws.record("surface", picture, **params)  # a view's live preview draws it too
    return picture


def bounding_box(data: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The lowest and highest corner of the vertices' positions (float32 (3,) each).

    Reduced along rows of a contiguous (3, N) copy: numpy reduces the interleaved records'
    (N, 3) field about fifty times slower (16 against 0.2 ms for 06's rock, 92 000 vertices).
    """
    columns = np.ascontiguousarray(data["position"].T)
    return columns.min(axis=1), columns.max(axis=1)


def render_arguments(vertices, *, size=(512, 512), yaw: float = 30.0, pitch: float = 25.0,
                     distance: float | None = None, target=None, up: str = "y",
                     texturing: str = "none", occlusion: bool = True, wireframe: bool = False,
                     texture: np.ndarray | None = None, texture_scale: float = 1.0,
                     sharpness: float = 1.0, colour=COLOUR, background=BACKGROUND) -> dict:
    """The keywords of :func:`render`, validated, as pass 4 draws them (and as the browser's
    preview, :mod:`tplib.display.preview_scene`, takes them), without drawing.

    Returns
    -------
    dict
        ``vertices`` (:data:`VERTEX`), ``style`` (:class:`Style`), ``size`` (width, height),
        ``yaw``, ``pitch``, ``distance``, ``target``, ``up``.

    Raises
    ------
    ValueError, TypeError
        As :func:`render`.
    """
    choice("texturing", texturing, TEXTURINGS)
    choice("up", up, UPS)
    width, height = picture_size(size)
    data = _as_vertices(vertices)
    yaw, pitch, distance, texture_scale, sharpness = view_numbers(yaw, pitch, distance,
                                                                  texture_scale, sharpness)
    if target is not None:
        target = vector3("target", target)
    style = Style(texturing, bool(occlusion), bool(wireframe),
                  None if texture is None else _check_texture(texture), texture_scale, sharpness,
                  vector3("colour", colour, 0.0, 1.0), vector3("background", background, 0.0, 1.0))
    return dict(vertices=data, style=style, size=(width, height), yaw=yaw, pitch=pitch,
                distance=distance, target=target, up=up)


def view_numbers(yaw, pitch, distance, texture_scale, sharpness):
    """Validate the numbers of a view (the keywords of :func:`render`).

    Returns
    -------
    (yaw, pitch, distance or None, texture_scale, sharpness) as floats

    Raises
    ------
    ValueError
        A value that is not a finite number; pitch outside -89 to 89 degrees; distance or
        texture_scale not positive; sharpness outside 1 to 64.
    """
    yaw, pitch, distance = camera_numbers(yaw, pitch, distance)
    texture_scale = finite("texture_scale", texture_scale)
    if texture_scale <= 0:
        raise ValueError(f"texture_scale must be positive, got {texture_scale}")
    sharpness = in_range("sharpness", sharpness, 1.0, 64.0)
    return yaw, pitch, distance, texture_scale, sharpness


def camera_numbers(yaw, pitch, distance):
    """Validate the orbit camera's numbers, as :func:`render` and
    :func:`tplib.marching_cubes.picture` take them.

    Returns
    -------
    (yaw, pitch, distance or None) as floats

    Raises
    ------
    ValueError
        A value that is not a finite number; pitch outside -89 to 89 degrees; distance not
        positive.
    """
    yaw = finite("yaw", yaw)
    pitch = in_range("pitch", pitch, -89.0, 89.0, " degrees")
    if distance is not None:
        distance = finite("distance", distance)
        if distance <= 0:
            raise ValueError(f"distance must be positive (world units), got {distance!r}")
    return yaw, pitch, distance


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


def _render_gl(ctx, data, mvp, eye, light, size, style):
    with gl.Scope() as scope:
        vbo = scope.track(ctx.buffer(data.tobytes()))
        return draw_gl(ctx, scope, vbo, len(data), mvp, eye, light, size, style)


def draw_gl(ctx, scope, vbo, count, mvp, eye, light, size, style: Style = Style(),
            index_buffer=None, slabs=(), exercise: dict | None = None):
    """Draw ``count`` vertices of :data:`VERTEX` from ``vbo`` (GL thread) → picture.

    With ``index_buffer`` (uint32, three per triangle), ``count`` indices into ``vbo``; the
    wireframe needs a vertex per triangle corner, so it refuses an index buffer.  With
    ``slabs`` (``(z_low, z_high, first, count)`` ranges covering the ``count`` vertices,
    :class:`_compute.DrawBuffers`), the ranges nearest the eye along z are drawn first: the
    same picture, sooner.

    ``mvp`` and ``eye`` from :meth:`tplib.camera.OrbitCamera.matrices`, ``light`` from :func:`light_direction`;
    the GL objects made here are tracked by ``scope``; ``exercise`` as for
    :func:`render_program`.
    """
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