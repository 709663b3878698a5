"""The one camera of both parts, in numpy: orbit eye, look-at, perspective, rotations.

Matrices are (4, 4) float64, row-major: a point is transformed as ``M @ [x, y, z, 1]``
(transpose them when uploading to GLSL, which reads column-major).  Part 1 orbits the quad
(:func:`tplib.parallax.matrices`), Part 2 frames a box (:class:`OrbitCamera`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tplib.validate import choice, finite, in_range

UPS = ("y", "z")
"""The world axes a picture may show upward."""

# world → the camera's frame, whose up axis is y: "z" shows the z axis upward (the composite's
# pillars stand along z), "y" leaves the world as it is (a permutation of the axes)
_TURN = {"y": np.eye(3), "z": np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])}


def up_turn(up: str) -> np.ndarray:
    """The rotation (3, 3) from world axes to a frame whose y axis is the world's ``up``."""
    return _TURN[up]


def orbit_eye(yaw: float, pitch: float, distance: float, target=None) -> np.ndarray:
    """The eye at ``distance`` from ``target`` (default the origin): yaw about y, pitch above
    the xz plane, both in degrees; yaw 0 and pitch 0 look along -z."""
    y, p = math.radians(yaw), math.radians(pitch)
    offset = distance * np.array([math.cos(p) * math.sin(y), math.sin(p), math.cos(p) * math.cos(y)])
    return offset if target is None else target + offset


def look_at(eye, target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0)) -> np.ndarray:
    """The view matrix of an eye looking at ``target`` with ``up`` drawn upward."""
    f = np.asarray(target) - eye
    f = f / np.linalg.norm(f)
    s = np.cross(f, up)
    s = s / np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def perspective(fov_degrees: float, aspect: float, near: float, far: float) -> np.ndarray:
    """The OpenGL perspective projection (vertical field of view in degrees, width / height)."""
    f = 1.0 / math.tan(math.radians(fov_degrees) / 2)
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = f / aspect, f
    m[2, 2], m[2, 3] = (far + near) / (near - far), 2 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def rotation_z(degrees: float) -> np.ndarray:
    """The (4, 4) rotation by ``degrees`` about the z axis (the quad's in-plane rotation)."""
    a = math.radians(degrees)
    m = np.eye(4)
    m[:2, :2] = [[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]]
    return m


def axis_rotation(axis, angle: float) -> np.ndarray:
    """The (3, 3) rotation by ``angle`` radians about the unit vector ``axis`` (Rodrigues)."""
    x, y, z = np.asarray(axis, float)
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * (k @ k)


@dataclass(frozen=True)
class OrbitCamera:
    """An orbit camera around ``target``, validated when made: where Part 2's pictures
    (:func:`tplib.marching_cubes.render`, :func:`tplib.marching_cubes.picture`) look from.

    Parameters
    ----------
    yaw, pitch : float
        Degrees around the target: yaw about the up axis, pitch above it, from -89 to 89.
    distance : float, optional
        From the target, in world units, positive (default: the box fills the picture).
    target : 3 floats, optional
        The point looked at (default: the centre of the box drawn).
    fov : float
        Vertical field of view in degrees, more than 0 and less than 180.
    up : {"y", "z"}
        The world axis drawn upward (the composite's pillars stand along z).

    Raises
    ------
    ValueError
        A value that is not a finite number, or outside its range (the message gives it); an
        unknown up axis.
    """

    yaw: float = 30.0
    pitch: float = 25.0
    distance: float | None = None
    target: tuple[float, float, float] | None = None
    fov: float = 40.0
    up: str = "y"

    def __post_init__(self):
        choice("up", self.up, UPS)
        set_ = object.__setattr__  # frozen: the validated values replace the given ones
        set_(self, "yaw", finite("yaw", self.yaw))
        set_(self, "pitch", in_range("pitch", self.pitch, -89.0, 89.0, " degrees"))
        if self.distance is not None:
            distance = finite("distance", self.distance)
            if distance <= 0:
                raise ValueError(f"distance must be positive (world units), got {distance!r}")
            set_(self, "distance", distance)
        if self.target is not None:
            try:
                target = tuple(finite("target", x) for x in self.target)
            except TypeError:
                target = ()
            if len(target) != 3:
                raise ValueError(f"target must be three finite numbers, got {self.target!r}")
            set_(self, "target", target)
        fov = finite("fov", self.fov)
        if not 0 < fov < 180:
            raise ValueError(f"fov must be more than 0 and less than 180 degrees, got {fov!r}")
        set_(self, "fov", fov)

    def matrices(self, lo, hi, aspect):
        """(model-view-projection matrix, eye position in world coordinates) for a picture of
        the box ``lo``..``hi`` (world coordinates) with width / height = ``aspect``."""
        turn = _TURN[self.up]
        lo, hi = turn @ np.asarray(lo, float), turn @ np.asarray(hi, float)
        lo, hi = np.minimum(lo, hi), np.maximum(lo, hi)
        target = (lo + hi) / 2 if self.target is None else turn @ np.asarray(self.target, float)
        radius = max(np.linalg.norm(hi - lo) / 2, 1e-6)
        distance = self.distance or radius / math.sin(math.radians(self.fov) / 2) * 0.9
        eye = orbit_eye(self.yaw, self.pitch, distance, target)
        forward = target - eye
        up = (0.0, 1.0, 0.0) if abs(forward[1] / np.linalg.norm(forward)) < 0.999 else (0.0, 0.0, -1.0)
        view = look_at(eye, target, up)
        near, far = max(distance - 2 * radius, distance * 0.01), distance + 2 * radius
        proj = perspective(self.fov, aspect, near, far)
        to_camera = np.eye(4)
        to_camera[:3, :3] = turn
        return proj @ view @ to_camera, turn.T @ eye
