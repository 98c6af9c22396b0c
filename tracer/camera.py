"""The perspective camera: one primary ray through the centre of every pixel.

POV-Ray's camera is four vectors: ``location``, ``direction`` (to the centre
of the image plane), and ``right`` and ``up`` (the full width and height of
the image plane).  The ray through image coordinates (u, v) in [-1/2, 1/2]
is ``direction + u * right + v * up``, not normalised.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


def _v(x):
    return np.asarray(x, dtype=np.float64)


@dataclass
class Camera:
    location: np.ndarray = field(default_factory=lambda: _v((0, 0, 0)))
    direction: np.ndarray = field(default_factory=lambda: _v((0, 0, 1)))
    up: np.ndarray = field(default_factory=lambda: _v((0, 1, 0)))
    right: np.ndarray = field(default_factory=lambda: _v((1.33, 0, 0)))
    # orthographic: parallel rays along direction, from points spread over right x up
    orthographic: bool = False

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

    def rays_through(self, width: int, height: int, px, py):
        """Rays through image points given in pixel units (pixel (i, j) spans [i, i+1) x [j, j+1))."""
        u = (np.asarray(px, float) + 0.5) / width - 0.5
        v = 0.5 - (np.asarray(py, float) + 0.5) / height
        offset = u.reshape(-1, 1) * self.right + v.reshape(-1, 1) * self.up
        if self.orthographic:
            return self.location + offset, np.broadcast_to(self.direction, offset.shape).copy()
        d = self.direction + offset
        return np.broadcast_to(self.location, d.shape).copy(), d

    def primary_rays(self, width: int, height: int, rows=None, cols=None):
        """Origins and directions (N, 3) through the centres of pixels ``rows`` x ``cols``, row-major."""
        rows = np.arange(height) if rows is None else np.asarray(rows)
        cols = np.arange(width) if cols is None else np.asarray(cols)
        px, py = np.meshgrid(cols.astype(float), rows.astype(float))
        return self.rays_through(width, height, px.ravel(), py.ravel())
