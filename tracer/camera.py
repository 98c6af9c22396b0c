"""The camera: one primary ray through every image point, for each of POV-Ray's camera types.

POV-Ray's camera is four vectors: ``location``, ``direction`` (to the centre
of the image plane), and ``right`` and ``up`` (the full width and height of
the image plane), and a type.  The perspective ray through image coordinates
(u, v) in [-1/2, 1/2] is ``direction + u * right + v * up``; the other types
(fisheye, ultra_wide_angle, omnimax, panoramic, cylinder 1-4, spherical) bend
that grid into angles.  The rays are made by the compiled kernels
(``tracer/compiled/kernels/cameras.py``), for both paths; focal blur, a
camera normal and mesh cameras change or replace them in numpy
(``tracer/camera_samples.py``).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import compiled
from .compiled import layout
from .compiled.layout import CAMERA, table_row

# POV-Ray's camera type keywords (``cylinder N`` spelled so) and the kernels' codes for them
KINDS = {"perspective": layout.PERSPECTIVE, "orthographic": layout.ORTHOGRAPHIC, "fisheye": layout.FISHEYE,
         "ultra_wide_angle": layout.ULTRA_WIDE_ANGLE, "omnimax": layout.OMNIMAX, "panoramic": layout.PANORAMIC,
         "cylinder 1": layout.CYLINDER_1, "cylinder 2": layout.CYLINDER_2, "cylinder 3": layout.CYLINDER_3,
         "cylinder 4": layout.CYLINDER_4, "spherical": layout.SPHERICAL}


def _v(x):
    return np.asarray(x, dtype=np.float64)


@dataclass
class Camera:
    location: np.ndarray = field(default_factory=lambda: _v((0, 0, 0)))
    direction: np.ndarray = field(default_factory=lambda: _v((0, 0, 1)))
    up: np.ndarray = field(default_factory=lambda: _v((0, 1, 0)))
    right: np.ndarray = field(default_factory=lambda: _v((1.33, 0, 0)))
    # orthographic: parallel rays along direction, from points spread over right x up (kind "orthographic")
    orthographic: bool = False
    kind: str = "perspective"           # a key of KINDS
    angle: float = 90.0                 # degrees: the field of view of the bending types
    h_angle: float = 360.0              # degrees: a spherical camera's width and height
    v_angle: float = 180.0
    # what makes the rays numpy's (tracer/camera_samples.py): focal blur (tracer.focal_blur.FocalBlur),
    # a normal pattern tilting the rays (tracer.normals.Normal), a mesh camera (tracer.mesh_camera.MeshCamera)
    focal_blur: object = None
    normal: object = None
    mesh: object = None

    @classmethod
    def look_at(cls, location, look_at, *, angle=None, sky=(0, 1, 0), aspect=4 / 3):
        """A camera at ``location`` aimed at ``look_at`` (POV-Ray's conventions)."""
        loc = _v(location)
        right_len = aspect
        dir_len = 1.0 if angle is None else 0.5 * right_len / np.tan(np.radians(angle) / 2)
        d = _v(look_at) - loc
        d = d / np.linalg.norm(d)
        r = np.cross(_v(sky), d)
        r = r / np.linalg.norm(r)
        u = np.cross(d, r)
        return cls(loc, d * dir_len, u, r * right_len)

    def row(self) -> np.ndarray:
        """The camera as the kernels' table row (``layout.CAMERA``)."""
        kind = "orthographic" if self.orthographic else self.kind
        # a mesh camera's rays are made in numpy (tracer/mesh_camera.py), never from this row
        return table_row(CAMERA, KIND=KINDS.get(kind, layout.PERSPECTIVE), LOCATION=self.location,
                         DIRECTION=self.direction, RIGHT=self.right, UP=self.up, ANGLE=self.angle,
                         H_ANGLE=self.h_angle, V_ANGLE=self.v_angle)

    @property
    def samples_in_numpy(self) -> bool:
        """Whether POV-Ray's rays for this camera are made by ``tracer/camera_samples.py`` (focal blur,
        a camera normal, a mesh camera), not by the kernels alone."""
        return self.focal_blur is not None or self.normal is not None or self.mesh is not None

    def rays_through(self, width: int, height: int, px, py):
        """Origins, unit directions (N, 3) and whether POV-Ray traces each (N,) of the rays through
        image points given in pixel units (pixel (i, j) spans [i, i+1) x [j, j+1))."""
        px = np.ascontiguousarray(np.ravel(px), dtype=np.float64)
        py = np.ascontiguousarray(np.ravel(py), dtype=np.float64)
        o, d, traced = np.empty((len(px), 3)), np.empty((len(px), 3)), np.empty(len(px), np.int64)
        compiled.get().camera_rays_at(self.row(), int(width), int(height), px, py, o, d, traced)
        return o, d, traced.astype(bool)

    def normal_points(self, width: int, height: int, px, py) -> np.ndarray:
        """The points (N, 3) at which a camera ``normal`` is evaluated for the rays through image points
        (px, py) in pixel units: the type's coordinates of each image point (``kernels/cameras.normal_point``)."""
        px = np.ascontiguousarray(np.ravel(px), dtype=np.float64)
        py = np.ascontiguousarray(np.ravel(py), dtype=np.float64)
        points = np.empty((len(px), 3))
        compiled.get().camera_normal_points(self.row(), int(width), int(height), px, py, points)
        return points

    def primary_rays(self, width: int, height: int, rows=None, cols=None):
        """Origins, unit directions (N, 3) and whether each is traced (N,) through the centres of
        pixels ``rows`` x ``cols``, row-major."""
        rows = np.arange(height) if rows is None else np.asarray(rows)
        cols = np.arange(width) if cols is None else np.asarray(cols)
        px, py = np.meshgrid(cols.astype(float), rows.astype(float))
        return self.rays_through(width, height, px.ravel(), py.ravel())
