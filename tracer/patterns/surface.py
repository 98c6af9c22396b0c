"""What a few patterns need besides the point: the surface hit and the ray that hit it.

POV-Ray evaluates ``slope`` and ``aoi`` with the intersection at hand: the
normal (world space, unit, turned to face the ray, and tilted by the layer's
normal pattern when it has one), the world point, the ray's direction.  A
:class:`Surface` carries those per row, beside the points a pigment is
evaluated at, and is cut down with them (``rows``); where there is no
surface (a sky sphere, a pattern function) it is None and those patterns
give 0, as in POV-Ray.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Surface:
    point: np.ndarray       # (N, 3) the hit, world space
    normal: np.ndarray      # (N, 3) unit normal facing the ray, world space
    direction: np.ndarray   # (N, 3) the ray's unit direction, world space
    uv: np.ndarray | None = None   # (N, 2) the shape's uv there, for uv_mapping (tracer/uv_coords.py)
    # (N, 4) the mesh face hit and its corners' weights, for interpolated vertex textures (tracer/vertex_textures.py)
    corners: np.ndarray | None = None

    def rows(self, index) -> "Surface":
        """The surface of the selected rows (a boolean mask or indices)."""
        return Surface(self.point[index], self.normal[index], self.direction[index],
                       None if self.uv is None else self.uv[index],
                       None if self.corners is None else self.corners[index])


def rows_of(surface: Surface | None, index) -> Surface | None:
    """``surface.rows(index)``, None staying None."""
    return None if surface is None else surface.rows(index)
