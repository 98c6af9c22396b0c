"""disc { center, normal, radius [, hole_radius] }: a flat annulus, infinitely thin.

Its solid is POV-Ray's inside test's: the half-space behind it (z < 0 in its own space, the normal
being +z), whose boundary is the whole plane.  So for CSG the line crosses the plane once: on the
annulus a crossing with a surface, beyond it a GHOST one (in or out of the solid, nothing hit), as
POV-Ray's CSG keeps the disc's crossings inside the other members and theirs behind the disc.
"""
from __future__ import annotations

import math

import numpy as np

from ..compiled.jit import kernel
from .base import GHOST, INF, Primitive, first_of_two
from .cone import axis_frame


@kernel(inline=True)
def crossing(par, i, ox, oy, oz, dx, dy, dz):
    """Where the ray crosses the annulus (radius par[i, 0], hole par[i, 1]); inf if it does not."""
    if dz == 0:
        return INF
    t = -oz / dz
    x = ox + t * dx
    y = oy + t * dy
    r2 = x * x + y * y
    if math.isfinite(t) and r2 <= par[i, 0] * par[i, 0] and r2 >= par[i, 1] * par[i, 1]:
        return t
    return INF


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    return first_of_two(crossing(par, i, ox, oy, oz, dx, dy, dz), 0, INF, 0, tmin, tmax)


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    """The plane's crossing (GHOST off the annulus); inside at t = -inf when the ray comes from
    behind the disc (or runs behind it, parallel)."""
    if dz == 0:
        return 0, oz < 0.0
    t = -oz / dz
    if not math.isfinite(t):
        return 0, oz < 0.0
    ts[0] = t
    parts[0] = 0 if crossing(par, i, ox, oy, oz, dx, dy, dz) < INF else GHOST
    return 1, dz > 0.0


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    return 0.0, 0.0, 1.0


class Disc(Primitive):
    keyword = "disc"
    most_crossings = 2

    def __init__(self, center=(0, 0, 0), normal=(0, 1, 0), radius=1.0, hole_radius=0.0, **kw):
        super().__init__(**kw)
        center = np.asarray(center, float)
        frame, _ = axis_frame(center, center + np.asarray(normal, float))
        self.radius, self.hole = float(radius), float(hole_radius)
        self.transform = frame.then(self.transform)

    def local_bounds(self):
        r = self.radius
        return np.array([-r, -r, -1e-9]), np.array([r, r, 1e-9])

    def parameters(self):
        return [self.radius, self.hole]
