"""The scenes of the live preview (:mod:`tplib.display.preview`): what the browser needs to draw the
lab's quad (Part 1) or pass 4 of an extracted surface (Part 2) itself, and :class:`Link`, a
view's side of it (the scene sent, the blobs the browser asks for, whether it drew)."""
from __future__ import annotations

import numpy as np

from tplib.display.preview import digest, es300


_KNOWN: dict = {}  # id(array) -> (array, its digest): the arrays a view sends again and again


def _blob(blobs: dict, array: np.ndarray, as_bytes: bool = False) -> str:
    """Put ``array`` (contiguous; ``as_bytes``: viewed as uint8, vertex records) in ``blobs``
    under its digest; the digest (computed once per array: a read-only array, the passes'
    cached surfaces, is not digested again)."""
    known = _KNOWN.get(id(array))
    if known is None or known[0] is not array or array.flags.writeable:
        if len(_KNOWN) > 16:
            _KNOWN.clear()
        known = _KNOWN[id(array)] = (array, digest(np.ascontiguousarray(array)))
    blobs[known[1]] = np.ascontiguousarray(array).view(np.uint8) if as_bytes else (
        np.ascontiguousarray(array))
    return known[1]


_FLIPPED: dict = {}  # id(image) -> (image, its rows bottom to top)


def _texture(blobs: dict, image: np.ndarray, mipmaps: bool, flip: bool = True) -> dict:
    """A texture as the pass uploads it: ``flip``, rows bottom to top (GL's row 0 is v = 0)."""
    rows = image
    if flip:
        known = _FLIPPED.get(id(image))
        if known is None or known[0] is not image:
            if len(_FLIPPED) > 16:
                _FLIPPED.clear()
            known = _FLIPPED[id(image)] = (image, np.ascontiguousarray(image[::-1]))
            known[1].setflags(write=False)  # ours: its digest is kept (_blob)
        rows = known[1]
    components = 1 if rows.ndim == 2 else rows.shape[2]
    return {"key": _blob(blobs, rows), "width": int(rows.shape[1]),
            "height": int(rows.shape[0]), "components": int(components),
            "mipmaps": bool(mipmaps)}


_SOURCES: dict = {}  # the ES sources of a pass, by its files, snippets, defines and blocks


def _sources(vertex: str, fragment: str, snippets=None, defines=None) -> dict:
    # as the pass compiles them: the exercise blocks filled with the lab without that step, or with
    # the student's passed lines (gl.load_source hands out the blanks); expanded once per
    # generation of the blocks (a passed answer), not on every exact picture
    from tplib.gl.shaders import _compiled_source, block_generation

    key = (vertex, fragment, repr(sorted((snippets or {}).items())),
           repr(sorted((defines or {}).items())), block_generation())
    if key not in _SOURCES:
        if len(_SOURCES) > 32:
            _SOURCES.clear()
        _SOURCES[key] = {"vertex": es300(_compiled_source(vertex, snippets, defines).text),
                         "fragment": es300(_compiled_source(fragment, snippets, defines).text)}
    return dict(_SOURCES[key])


def quad_scene(params: dict) -> tuple[dict, dict]:
    """The scene of one :func:`tplib.parallax.render` call (its recorded parameters): JSON
    for ``preview.js`` and the binary blobs it names."""
    from tplib.parallax import renderer as px
    from tplib.parallax.quad import VERTEX_DTYPE, vertices

    surface, blobs = params["surface"], {}
    quad = vertices()
    offsets = {name: VERTEX_DTYPE.fields[name][1] for name in VERTEX_DTYPE.names}
    scene = {
        "pass": "quad",
        "sources": _sources(px.VERTEX, px.FRAGMENT, params.get("exercise")),
        "size": list(params["size"]),
        "vertices": {"key": _blob(blobs, quad.view(np.uint8)), "count": len(quad),
                     "stride": VERTEX_DTYPE.itemsize,
                     "attributes": {name: [VERTEX_DTYPE[name].shape[0], offsets[name]]
                                    for name in VERTEX_DTYPE.names}},
        "textures": dict(zip(px.TEXTURE_UNITS, (
            _texture(blobs, surface.colour, True), _texture(blobs, surface.normal, True),
            _texture(blobs, surface.depth, False)))),
        "modes": list(px.MODES), "shows": list(px.SHOW),
        "camera": {"fov": px.FOV_DEGREES, "near": px.NEAR, "far": px.FAR},
        "values": {k: _plain(params[k]) for k in (
            "mode", "height_scale", "light", "camera_yaw", "camera_pitch", "camera_distance",
            "rotation", "self_shadow", "layers", "show")},
    }
    return scene, blobs


def surface_scene(params: dict) -> tuple[dict, dict]:
    """The scene of one :func:`tplib.marching_cubes.render` call (pass 4 of an extracted
    surface): JSON for ``preview.js`` and the blobs it names (the vertex records, the tile)."""
    from tplib.marching_cubes.passes.render import TEXTURINGS, bounding_box
    from tplib.marching_cubes.passes.gen_vertices import VERTEX
    from tplib.marching_cubes.textures import default_texture

    data, style, camera, blobs = params["vertices"], params["style"], params["camera"], {}
    texture = None
    if style.texturing in ("naive", "triplanar"):
        tile = default_texture() if style.texture is None else style.texture
        texture = _texture(blobs, tile if tile.shape[2] == 3 else tile[..., :3], True, flip=False)
    lo, hi = bounding_box(data)
    scene = {
        "pass": "surface",
        "sources": _sources("marching_cubes/render.vert", "marching_cubes/render.frag",
                            params.get("exercise"),
                            {"TEXTURING": TEXTURINGS.index(style.texturing)}),
        "size": list(params["size"]),
        "vertices": {"key": _blob(blobs, data, as_bytes=True),
                     "count": len(data), "stride": VERTEX.itemsize,
                     "attributes": {"in_vert": [3, 0], "in_norm": [3, 12], "in_occ": [1, 24]}},
        "textures": {} if texture is None else {"surface_texture": texture},
        "box": [lo.tolist(), hi.tolist()],
        "camera": {"fov": camera.fov, "up": camera.up,
                   "target": None if camera.target is None else list(camera.target)},
        "values": {"yaw": camera.yaw, "pitch": camera.pitch, "distance": camera.distance,
                   "occlusion": style.occlusion, "wireframe": style.wireframe,
                   "texture_scale": style.texture_scale, "sharpness": style.sharpness,
                   "colour": list(style.colour), "background": list(style.background)},
    }
    return scene, blobs


SCENES = {"quad": quad_scene, "surface": surface_scene}


def _plain(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (np.floating, np.integer, np.bool_)):
        return value.item()
    return value


def scene_of(calls, values: dict, picture=None):
    """The scene a render call drew, and the names of ``values`` (the controls) the browser can
    follow, or None when the call drew no previewed pass or more than one.

    A control is followed when its name is a value of the scene and its value the one drawn
    (a switch for a switch: the density builder's ``occlusion`` rays are not the pass's
    ``occlusion`` on/off); an orbit's ``zoom`` (the inverse of the distance,
    :mod:`tplib.display.orbit`) is followed too.

    Parameters
    ----------
    calls : list
        What :func:`recording` collected during the call.
    values : dict
        ``{control name: value}`` the call drew.
    picture : ndarray, optional
        What the call returned: no scene unless it is the pass's own picture (a figure that
        draws the quad among other things is not the quad).

    Returns
    -------
    (dict, dict, list) or None
        The scene (JSON), its blobs ``{key: array}``, the followed control names.
    """
    if len(calls) != 1 or (picture is not None and calls[0][1] is not picture):
        return None
    kind, _, params = calls[0]
    scene, blobs = SCENES[kind](params)
    drawn, names = scene["values"], []
    if kind == "surface" and "zoom" in values and drawn["distance"] is not None:
        drawn["zoom"] = float(values["zoom"])
        scene["orbit_base"] = drawn["distance"] * drawn["zoom"]
    for name, value in values.items():
        if (isinstance(value, (bool, int, float, np.number)) and name in drawn
                and isinstance(drawn[name], bool) == isinstance(value, (bool, np.bool_))
                and np.isclose(float(drawn[name]), float(value), rtol=1e-9, atol=1e-9)):
            names.append(name)
    scene["follows"] = names
    return scene, blobs, names


def _program(scene: dict) -> str:
    """The digest of what the browser compiles and uploads once for a scene (pass, shaders,
    textures, size, vertex layout, camera rules, controls): scenes that differ only by their
    vertex records (and box) share it, and the browser swaps the records alone."""
    fixed = {k: v for k, v in scene.items() if k not in ("vertices", "box", "values", "id",
                                                          "frame", "program")}
    layout = {k: v for k, v in scene["vertices"].items() if k not in ("key", "count")}
    return digest(np.frombuffer(repr((sorted(fixed.items()), sorted(layout.items()))).encode(),
                                np.uint8))


class Link:
    """The kernel's side of one view's preview: the scene it sends, the blobs the browser
    asks for, and whether the browser drew the scene (``ready``).

    Parameters
    ----------
    picture : tplib.display.image_view.Picture
        The view's picture widget (traits ``scene`` and ``scene_values``).
    channel : tplib.display.messages.Channel
        The picture's messages: the link handles the browser's ``need`` and ``preview``.
    extra : dict, optional
        Merged into every scene (the orbit's drag rules).
    """

    def __init__(self, picture, channel, extra: dict | None = None):
        self.picture, self.channel, self.extra = picture, channel, dict(extra or {})
        channel.on("need", self._on_need)
        channel.on("preview", self._on_preview)
        self.ready = False
        self.controls: dict = {}  # {name: ipywidgets control}, set by the view
        self.surface_controls: tuple = ()  # names among them that make a new surface (swap)
        self.follows: list = []
        self.blobs: dict = {}
        self._static = self._scene = None

    def drawn(self, calls, values: dict | None, picture=None):
        """After an exact picture was drawn: its scene sent to the browser when it changed.

        Returns
        -------
        dict or None
            The scene's values (what the exact picture shows), or None with no scene.
        """
        made = scene_of(calls, values, picture) if values is not None else None
        if made is None:
            if self._static is not None:
                self.picture.scene, self._static, self.follows, self.ready = {}, None, [], False
            return None
        scene, blobs, _ = made
        scene.update(self.extra)
        scene["controls"], scene["surfaces"] = (
            {name: self.controls[name].model_id for name in names
             if hasattr(self.controls.get(name), "model_id")}
            for names in (scene["follows"], self.surface_controls))
        values = scene.pop("values")
        scene["program"] = _program(scene)
        static = digest(np.frombuffer(repr(sorted(scene.items())).encode(), np.uint8))
        self.blobs = blobs
        if static != self._static:
            # the browser keeps drawing (ready) when it only swaps the vertex records
            self.ready = self.ready and self._scene is not None and (
                self._scene["program"] == scene["program"])
            self._static, self.follows = static, scene["follows"]
            self._scene = self.picture.scene = {**scene, "id": static}
        return values

    def swap(self, params: dict, frame: int) -> bool:
        """While a control that changes the surface moves: the browser draws the new surface
        (``params``, a pass's recorded parameters) with the shaders, textures and camera it
        has, the vertex records sent once, now (one binary message); ``frame`` is the number
        the browser acknowledges ("shown") once it drew it.

        Returns
        -------
        bool
            False, with nothing sent, when the browser does not draw this view's scene or the
            new scene needs more than new records (another texturing: the kernel draws it).
        """
        if not self.ready or self._scene is None or self._scene["pass"] != "surface":
            return False
        scene, blobs = SCENES["surface"](params)
        scene.update(self.extra)
        scene.pop("values")
        for same in ("follows", "controls", "surfaces"):
            scene[same] = self._scene[same]
        scene["program"] = _program(scene)
        if scene["program"] != self._scene["program"]:
            return False
        key = scene["vertices"]["key"]
        self.channel.send("blob", key=key, buffers=[blobs[key].tobytes()])
        self.blobs = blobs
        self._static = digest(np.frombuffer(repr(sorted(scene.items())).encode(), np.uint8))
        self._scene = self.picture.scene = {**scene, "id": self._static, "frame": int(frame)}
        return True

    def previews(self, before: dict | None, after: dict, names=None) -> bool:
        """Whether the browser draws the change from ``before`` to ``after`` (control values)
        itself: it drew the scene and follows every control that changed (with ``names``:
        every control that changed is one of them, :attr:`surface_controls` for a swap)."""
        if not self.ready or before is None:
            return False
        changed = {name for name, value in after.items() if before.get(name, value) != value}
        return bool(changed) and changed <= set(self.follows if names is None else names)

    def _on_need(self, keys):
        """The browser lacks these blobs: send those the scene has."""
        for key in keys:
            if key in self.blobs:
                self.channel.send("blob", key=key, buffers=[self.blobs[key].tobytes()])

    def _on_preview(self, ok, id, error=None):
        """The browser drew the scene ``id`` (``ok``), or could not (``error``, why)."""
        if id == self._static or not ok:  # an older scene's answer does not undo this one's
            self.ready = ok and id == self._static
