"""POV-Ray's camera semantics (3.5+ syntax), for every camera type.

The camera keywords only record vectors; POV-Ray then applies them in a
fixed order whatever order they were written in: right, direction, angle,
up, sky, location, look_at, and the transforms last.  ``angle`` rescales
``direction`` from the length of ``right`` (perspective and orthographic only; the other
types take it as their field of view, a spherical camera takes two);
``look_at`` rebuilds the basis from ``sky`` keeping the current lengths and
the handedness.  Focal blur (perspective cameras) takes its focal distance
from ``focal_point`` (measured from the location before the transforms), else
from the direction's length as ``angle`` or ``look_at`` left it (1 when
neither was given), on every camera type (with perpendicular camera vectors for
the bending types); on a mesh_camera, as in POV-Ray, it moves no ray: each pixel
takes the blur's rounds of samples at its sub-pixel points, sample k as the
mesh camera's ray k.  A camera ``normal`` tilts the rays of every type.
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field

import numpy as np

from tracer import IDENTITY, Camera, Transform
from tracer.focal_blur import FocalBlur
from tracer.mesh_camera import MeshCamera

EPSILON = 1e-10
M_PI_360 = 0.00872664625997164788      # POV-Ray's constant (configbase.h), as its camera multiplies by it


def _length(v) -> float:
    """POV-Ray's VLength: the components' squares summed left to right (the last bit matters: a ray
    grazing a plane's cell boundary lands on one side or the other)."""
    x, y, z = (float(c) for c in v)
    return math.sqrt(x * x + y * y + z * z)


def _normalized(v) -> np.ndarray:
    """POV-Ray's VNormalize: times the reciprocal of the length."""
    return v * (1.0 / _length(v))


def _v(x):
    return np.asarray(x, dtype=np.float64)


# the camera types whose rays' lengths before focal blur povc finds (tracer/camera_samples.pinhole_rays),
# those with perpendicular camera vectors only
PERPENDICULAR_TYPES = ("fisheye", "omnimax", "ultra_wide_angle", "panoramic", "cylinder 1", "cylinder 2",
                       "cylinder 3", "cylinder 4")
FOCAL_BLUR_TYPES = ("perspective", "orthographic", "spherical", "mesh_camera") + PERPENDICULAR_TYPES


def _perpendicular(*vectors) -> bool:
    units = [v / np.linalg.norm(v) for v in vectors]
    return all(abs(float(np.dot(a, b))) < 1e-9 for i, a in enumerate(units) for b in units[i + 1:])


def _a(word: str) -> str:
    return ("an " if word[0] in "aeiou" else "a ") + word


@dataclass
class CameraSpec:
    """A camera as written: the values given, and the transforms."""
    location: np.ndarray = field(default_factory=lambda: _v((0, 0, 0)))
    direction: np.ndarray = field(default_factory=lambda: _v((0, 0, 1)))
    up: np.ndarray = field(default_factory=lambda: _v((0, 1, 0)))
    right: np.ndarray = field(default_factory=lambda: _v((1.33, 0, 0)))
    sky: np.ndarray = field(default_factory=lambda: _v((0, 1, 0)))
    look_at: np.ndarray | None = None
    angle: float | None = None
    angles: tuple | None = None                 # a spherical camera's angle H, V
    transform: Transform = IDENTITY
    camera_type: str = "perspective"            # a key of tracer.camera.KINDS
    aperture: float = 0.0                       # focal blur, when both are given
    blur_samples: tuple = (0, 0)                # (least, most) samples a pixel
    focal_point: np.ndarray | None = None
    confidence: float = 0.9
    variance: float = 1e-4
    normal: object = None                       # a camera normal (tracer.normals.Normal)
    bokeh: object = None                        # focal blur's aperture pigment
    mesh_camera: tuple | None = None            # (rays per pixel, distribution, [tracer.mesh_camera.CameraMesh], max distance)
    given: set = field(default_factory=set)     # which vectors the scene wrote
    kind = "camera"

    def copy(self) -> "CameraSpec":
        return copy.deepcopy(self)

    def build(self) -> Camera:
        """The final camera vectors; ValueError for an impossible camera."""
        location, direction = self.location.copy(), self.direction.copy()
        up, right, sky = self.up.copy(), self.right.copy(), self.sky.copy()
        blurred = self.aperture != 0 and self.blur_samples[1] > 0
        if blurred and self.camera_type not in FOCAL_BLUR_TYPES:
            raise ValueError(f"focal blur on {_a(self.camera_type)} camera is not supported yet")
        direction_length = 1.0          # POV-Ray's default focal distance, as angle and look_at leave it
        planar = self.camera_type in ("perspective", "orthographic")
        if self.angle is not None and self.angle < 0:
            raise ValueError("Negative viewing angle.")
        if self.angles is not None and self.camera_type != "spherical":
            raise ValueError(f"only a spherical camera's angle takes two values, not a {self.camera_type} camera's")
        if self.angles is not None and min(self.angles) < 0:
            raise ValueError("Negative horizontal or vertical angle not allowed.")
        if self.angle is not None and planar:
            if not 0 <= self.angle < 180:
                raise ValueError("camera angle must be between 0 and 180 degrees")
            if self.angle > 0:
                direction = _normalized(direction)
                direction = direction * (_length(right) / math.tan(self.angle * M_PI_360) / 2.0)
                direction_length = _length(direction)
        if self.look_at is not None:
            d_len, u_len, r_len = (_length(v) for v in (direction, up, right))
            direction_length = float(d_len)
            handedness = np.dot(np.cross(up, direction), right)
            d = self.look_at - location
            if np.dot(d, d) < EPSILON:
                raise ValueError("camera location and look_at point must be different")
            d = _normalized(d)
            r = np.cross(sky, d)
            if np.all(np.abs(r) < EPSILON):
                r = right                       # sky along the view: keep the given right
            r = _normalized(r)
            up = np.cross(d, r) * u_len
            direction = d * d_len
            right = r * (r_len if handedness > 0 else -r_len)
        if self.camera_type == "orthographic" and (not ({"up", "right"} & self.given) or self.angle is not None):
            # the same image area as the perspective camera would show at the look_at distance
            target = self.look_at if self.look_at is not None else _v((0, 0, 1))
            k1, k2 = np.linalg.norm(target - location), np.linalg.norm(direction)
            if k1 > EPSILON and k2 > EPSILON:
                right, up = right * (k1 / k2), up * (k1 / k2)
        focal_distance = direction_length
        if self.focal_point is not None:
            focal_distance = float(np.linalg.norm(self.focal_point - location))
        blur = None
        if blurred:
            least, most = self.blur_samples
            blur = FocalBlur(float(self.aperture), int(most), focal_distance if focal_distance != 0 else 1.0,
                             min_samples=least, confidence=self.confidence, variance=self.variance,
                             bokeh=self.bokeh)
        if blurred and self.mesh_camera is not None and self.mesh_camera[1] == 0 \
                and self.blur_samples[1] > len(self.mesh_camera[2]):
            raise ValueError(f"focal blur on a mesh_camera of distribution 0 takes a mesh for each of its "
                             f"{self.blur_samples[1]} blur samples (POV-Ray reads past its "
                             f"{len(self.mesh_camera[2])} meshes and crashes)")
        if blurred and self.camera_type in PERPENDICULAR_TYPES and not _perpendicular(direction, up, right):
            raise ValueError(f"focal blur on {_a(self.camera_type)} camera whose vectors are not perpendicular is "
                             "not supported yet")
        t = self.transform
        angle = 90.0 if self.angle is None or planar else self.angle
        h_angle, v_angle = (360.0, 180.0) if self.angles is None else self.angles
        if self.camera_type == "spherical" and self.angle is not None and self.angles is None:
            h_angle, v_angle = self.angle, self.angle / 2      # 'angle H' alone: V is half of it
        location, direction = t.point(location), t.vector(direction)
        mesh = None
        if self.mesh_camera is not None:     # POV-Ray reads the final location's z and direction's z
            rays, method, meshes, max_distance = self.mesh_camera
            mesh = MeshCamera(rays, method, meshes, offset=float(location[2]), reverse=bool(direction[2] < -EPSILON),
                              max_distance=float(max_distance))
        return Camera(location, direction, t.vector(up), t.vector(right), kind=self.camera_type,
                      angle=angle, h_angle=h_angle, v_angle=v_angle, focal_blur=blur, normal=self.normal, mesh=mesh)
