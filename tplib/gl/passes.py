"""The passes both parts of the lab are made of, so no GL boilerplate is written twice.

* :func:`render_pass`        draw into an offscreen framebuffer, read it back as numpy.
* :func:`fullscreen_pass`    one full-screen triangle through ``render_pass``.
* :func:`layered_pass`       draw one quad per slice into a 3D texture (``gl_Layer``).
* :func:`transform_feedback` capture what a geometry shader emits, never truncated.

Every function here runs on the GL thread (call it through :func:`tplib.gl.call`) and
releases what it creates, through a :class:`Scope`, unless it hands the object back.
"""
from __future__ import annotations

import numpy as np
import moderngl

from tplib.gl import rawgl
from tplib.gl.cache import ContextCache


class Scope:
    """Collects GL objects and releases them all, newest first, when the block ends.

    >>> with Scope() as scope:                            # doctest: +SKIP
    ...     buf = scope.track(ctx.buffer(reserve=1024))
    """

    def __init__(self) -> None:
        self._objects: list = []

    def track(self, obj):
        """Release ``obj`` (anything with ``.release()``) when the scope ends; returns it."""
        self._objects.append(obj)
        return obj

    def keep(self, obj):
        """Stop tracking ``obj``: the caller becomes responsible for releasing it."""
        self._objects.remove(obj)
        return obj

    def release(self) -> None:
        """Release every tracked object, newest first (what ``with`` does at the end)."""
        while self._objects:
            self._objects.pop().release()

    def __enter__(self) -> "Scope":
        return self

    def __exit__(self, *exc) -> None:
        self.release()


# moderngl dtypes: "f1" is 8-bit normalised (an image), "f4" float, "i4"/"u1" integer texels
_DTYPES = {"f1": np.uint8, "u1": np.uint8, "f4": np.float32, "i4": np.int32}


def read_texture(texture, dtype: str = "f4") -> np.ndarray:
    """A texture's level 0 as numpy, rows bottom-to-top as GL stores them.

    Parameters
    ----------
    texture : moderngl.Texture or moderngl.Texture3D
    dtype : {"f1", "u1", "f4", "i4"}
        The texture's moderngl dtype.

    Returns
    -------
    ndarray
        2D textures: shape (height, width, components); 3D textures: (depth, height, width)
        for one component, else (depth, height, width, components).
    """
    return _texture_view(texture, dtype).copy()


def _texture_view(texture, dtype: str) -> np.ndarray:
    """:func:`read_texture` as a read-only view of the bytes read (no copy yet)."""
    if dtype not in _DTYPES:
        raise ValueError(f"dtype must be one of {sorted(_DTYPES)}, got {dtype!r}")
    rawgl.finish()  # the wait for the draws, without the GIL (moderngl's read keeps it)
    data = np.frombuffer(texture.read(), _DTYPES[dtype])
    shape = tuple(reversed(texture.size))
    if texture.components > 1 or isinstance(texture, moderngl.Texture):
        shape = shape + (texture.components,)
    return data.reshape(shape)


def render_pass(ctx: moderngl.Context, draw, size: tuple[int, int], *, dtype: str = "f1",
                components: int = 4, depth: bool = True,
                clear: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0),
                flip: bool = True) -> np.ndarray:
    """Run ``draw()`` into a fresh offscreen framebuffer and return the picture.

    Parameters
    ----------
    draw : callable
        Issues the draw calls (``vao.render(...)``) with the framebuffer bound.
    size : (width, height)
    dtype : {"f1", "f4"}
        ``f1`` gives an image (uint8, 0..255 for 0..1); ``f4`` float values, for numeric checks.
    components : int
        Channels of the colour attachment, 1 to 4.
    depth : bool
        Attach a depth buffer (cleared to 1.0); the draw enables the depth test if it wants it.
    clear : (r, g, b, a)
        The colour the picture starts from.
    flip : bool
        Return rows top-to-bottom (an image as people read it); ``False`` keeps GL's order.

    Returns
    -------
    ndarray of shape (height, width, components)
    """
    width, height = int(size[0]), int(size[1])
    with Scope() as scope:
        color = scope.track(ctx.texture((width, height), components, dtype=dtype))
        attachments = {"color_attachments": [color]}
        if depth:
            attachments["depth_attachment"] = scope.track(ctx.depth_renderbuffer((width, height)))
        fbo = scope.track(ctx.framebuffer(**attachments))
        fbo.use()
        fbo.clear(*clear, depth=1.0)
        draw()
        image = _texture_view(color, dtype)
    return (image[::-1] if flip else image).copy()  # one copy per picture


def fullscreen_pass(ctx: moderngl.Context, program, size: tuple[int, int], **options
                    ) -> np.ndarray:
    """One full-screen triangle drawn with ``program`` (its vertex stage
    ``common/fullscreen.vert``) by :func:`render_pass`, whose keywords ``options`` takes:
    every pixel runs the fragment shader once."""
    with Scope() as scope:
        vao = scope.track(ctx.vertex_array(program, []))
        return render_pass(ctx, lambda: rawgl.draw(vao, moderngl.TRIANGLES, 3), size, **options)


def layered_pass(ctx: moderngl.Context, program, size: tuple[int, int, int], *,
                 instanced: bool = True, components: int = 1, dtype: str = "f4"):
    """Draw one full-slice quad per layer into a new 3D texture and return the texture.

    The program's vertex shader builds a quad from ``gl_VertexID`` (4 vertices, triangle
    strip) and forwards its slice index; a geometry shader writes ``gl_Layer`` (see
    ``shaders/common/slice.*``).  With ``instanced=True`` all slices are one
    ``glDrawArraysInstanced`` call (slice = ``gl_InstanceID``); otherwise one draw per slice,
    the slice given by the ``slice_offset`` uniform — the lab's Q6 alternative.

    Why the raw GL call: moderngl refuses a 3D texture as a framebuffer attachment, so a
    framebuffer is made over a 2D texture of the slice size and the 3D texture is then attached
    layered with ``glNamedFramebufferTexture`` (:func:`tplib.gl.rawgl.attach_layered`).

    Parameters
    ----------
    program : moderngl.Program
        Built from ``common/slice.vert`` + ``common/slice.geom`` and a fragment shader.
    size : (nx, ny, nz)
    instanced : bool
        One instanced draw (default) or one draw per slice.
    components, dtype
        Of the 3D texture (``"f4"``: float texels).

    Returns
    -------
    moderngl.Texture3D
        Size ``(nx, ny, nz)``; the caller owns it and releases it.
    """
    nx, ny, nz = (int(n) for n in size)
    offset = program.get("slice_offset", None)
    if not instanced and offset is None:
        raise ValueError("the loop-of-draws variant (instanced=False) needs a 'slice_offset' "
                         "uniform in the program; use shaders/common/slice.vert")
    with Scope() as scope:
        volume = scope.track(ctx.texture3d((nx, ny, nz), components, dtype=dtype))
        volume.filter = (moderngl.NEAREST, moderngl.NEAREST)
        stand_in = scope.track(ctx.texture((nx, ny), components, dtype=dtype))
        fbo = scope.track(ctx.framebuffer([stand_in]))
        rawgl.attach_layered(fbo.glo, volume.glo)
        vao = scope.track(ctx.vertex_array(program, []))
        fbo.use()
        if instanced:
            if offset is not None:
                offset.value = 0
            rawgl.draw(vao, moderngl.TRIANGLE_STRIP, 4, instances=nz)  # GIL released
        else:
            for z in range(nz):
                offset.value = z
                rawgl.draw(vao, moderngl.TRIANGLE_STRIP, 4)
        return scope.keep(volume)  # released with the rest if anything above raised


def transform_feedback(ctx: moderngl.Context, vao: moderngl.VertexArray, *, mode: int,
                       vertices: int, record_dtype: np.dtype, vertices_per_primitive: int = 1,
                       capacity: int = 1024, max_records: int | None = None):
    """Capture what the program of ``vao`` emits into a buffer, growing it on overflow.

    The primitives-generated query counts geometry-shader output even past the end of the
    buffer, so an output larger than the buffer is detected; the buffer is then grown to fit
    and the pass run again.  Nothing is truncated silently.

    Parameters
    ----------
    mode : int
        The primitive type the program's first stage consumes (``moderngl.POINTS``, ...).
    vertices : int
        How many input vertices to draw.
    record_dtype : numpy dtype
        One captured vertex (the varyings, interleaved).
    vertices_per_primitive : int
        Captured vertices per emitted primitive (1 for points, 3 for triangles); checked
        against the geometry shader's output layout when there is one.
    capacity : int
        First guess of the number of records.
    max_records : int, optional
        Refuse (``MemoryError``, its ``records`` attribute the count emitted) to grow beyond
        this; the first buffer is never larger either.

    Returns
    -------
    (moderngl.Buffer, int)
        The buffer (owned by the caller) and the number of records in it.
    """
    record_dtype = np.dtype(record_dtype)
    capacity = max(int(capacity), 1)
    if max_records is not None:
        capacity = min(capacity, max(int(max_records), 1))
    emitted = _GEOMETRY_OUTPUT_VERTICES.get(vao.program.geometry_output)
    if emitted is not None and emitted != vertices_per_primitive:
        # the query counts primitives: a wrong factor would read too few or too many records
        raise ValueError(
            f"vertices_per_primitive={vertices_per_primitive}, but the geometry shader emits "
            f"{('points', 'lines', 'triangles')[emitted - 1]}; pass vertices_per_primitive={emitted}"
        )
    query = _primitives_query(ctx)
    _feedback_framebuffer(ctx).use()  # a draw needs a complete framebuffer, even discarded
    while True:
        buffer = ctx.buffer(reserve=capacity * record_dtype.itemsize)
        try:
            with query:
                rawgl.transform(vao, buffer, mode, vertices)  # GIL released
            rawgl.finish()  # the pass runs here, GIL released, not inside query.primitives
        except BaseException:
            buffer.release()
            raise
        records = query.primitives * vertices_per_primitive
        if records <= capacity:
            return buffer, records
        buffer.release()
        if max_records is not None and records > max_records:
            error = MemoryError(
                f"the pass emits {records} records, more than the limit of {max_records}; "
                "use a coarser grid or a smaller block"
            )
            error.records = records  # for a caller that words its own refusal
            raise error
        capacity = records


# what a geometry shader's output layout captures per primitive (strips are captured as
# separate lines and triangles)
_GEOMETRY_OUTPUT_VERTICES = {moderngl.POINTS: 1, moderngl.LINE_STRIP: 2, moderngl.TRIANGLE_STRIP: 3}

_per_context = ContextCache("transform feedback: query and framebuffer")


def _primitives_query(ctx: moderngl.Context):
    """One primitives-generated query per context, reused: moderngl cannot release queries."""
    return _per_context.get_or_make(ctx, "query", lambda: ctx.query(primitives=True))


def _feedback_framebuffer(ctx: moderngl.Context):
    """A 1x1 framebuffer bound during transform feedback.

    A surfaceless EGL context has no complete default framebuffer, and a draw call fails with
    GL_INVALID_FRAMEBUFFER_OPERATION even with rasterisation discarded.
    """
    def make():
        texture = ctx.texture((1, 1), 1, dtype="f1")
        return ctx.framebuffer([texture]), texture  # both released with the entry

    return _per_context.get_or_make(ctx, "framebuffer", make)[0]


def read_records(buffer: moderngl.Buffer, count: int, record_dtype) -> np.ndarray:
    """The first ``count`` records of a buffer as a numpy structured array."""
    record_dtype = np.dtype(record_dtype)
    if count == 0:
        return np.zeros(0, record_dtype)
    rawgl.finish()  # the wait for the pass that wrote it, without the GIL
    return np.frombuffer(buffer.read(size=count * record_dtype.itemsize), record_dtype).copy()
