"""plane { normal, distance }: the half-space below the plane is inside."""
from __future__ import annotations

import math

import numpy as np

from ..compiled.jit import kernel
from .base import INF, Primitive, first_of_two, insert_sorted


@kernel(inline=True)
def crossing(par, i, ox, oy, oz, dx, dy, dz):
    """(t or inf, inside at t = -inf): coming from below the plane, or running parallel inside it."""
    dn = dx * par[i, 0] + dy * par[i, 1] + dz * par[i, 2]
    height = ox * par[i, 0] + oy * par[i, 1] + oz * par[i, 2] - par[i, 3]      # > 0: outside
    if dn == 0:
        return INF, height <= 0
    t = -height / dn
    return (t if math.isfinite(t) else INF), dn > 0


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    t, _ = crossing(par, i, ox, oy, oz, dx, dy, dz)
    return first_of_two(t, 0, INF, 0, tmin, tmax)


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    t, start = crossing(par, i, ox, oy, oz, dx, dy, dz)
    n = 0
    if t < INF:
        n = insert_sorted(ts, parts, n, t, 0)
    return n, start


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    return par[i, 0], par[i, 1], par[i, 2]


class Plane(Primitive):
    keyword = "plane"
    most_crossings = 1

    def __init__(self, normal=(0, 1, 0), distance=0.0, **kw):
        super().__init__(**kw)
        n = np.asarray(normal, dtype=np.float64)
        length = np.linalg.norm(n)
        if length == 0:
            raise ValueError("plane normal has zero length")
        self.normal = n / length
        # POV-Ray normalises the normal but keeps the distance as written
        self.distance = float(distance)

    def parameters(self):
        return [*self.normal, self.distance]
