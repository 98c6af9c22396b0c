"""sphere { center, radius }: the unit sphere, placed by a transform.

|o + t d|^2 = 1 is a quadratic in t, solved in the numerically stable form
(the larger root from -(b + sign(b) sqrt(disc)), the other from their product).
"""
from __future__ import annotations

import math

import numpy as np

from ..compiled.jit import kernel
from ..transform import Transform
from .base import INF, Primitive, first_of_two, insert_sorted


@kernel(inline=True)
def roots(ox, oy, oz, dx, dy, dz, r2):
    """Both crossings (lo, hi) of the sphere |p|^2 = r2; inf, inf if none."""
    a = dx * dx + dy * dy + dz * dz
    b = ox * dx + oy * dy + oz * dz
    c = ox * ox + oy * oy + oz * oz - r2
    disc = b * b - a * c
    if not disc > 0:
        return INF, INF
    root = math.sqrt(disc)
    q = -(b + math.copysign(root, b))
    t0 = q / a
    t1 = c / q if q != 0 else 0.0
    return min(t0, t1), max(t0, t1)


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    lo, hi = roots(ox, oy, oz, dx, dy, dz, 1.0)
    return first_of_two(lo, 0, hi, 0, tmin, tmax)


@kernel(inline=True)
def first_round(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax):
    """The first crossing of a sphere left round by its transform, in world space:
    centre ``par[i, :3]``, radius ``par[i, 3]`` (the flat table's ROUND_SPHERE rows)."""
    lo, hi = roots(ox - par[i, 0], oy - par[i, 1], oz - par[i, 2], dx, dy, dz, par[i, 3] * par[i, 3])
    return first_of_two(lo, 0, hi, 0, tmin, tmax)


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    lo, hi = roots(ox, oy, oz, dx, dy, dz, 1.0)
    n = 0
    for t in (lo, hi):
        if t < INF:
            n = insert_sorted(ts, parts, n, t, 0)
    return n, False


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    return px, py, pz


# the unit sphere's box, shared by every sphere (read-only)
UNIT_LO, UNIT_HI = -np.ones(3), np.ones(3)
UNIT_LO.flags.writeable = UNIT_HI.flags.writeable = False


class Sphere(Primitive):
    keyword = "sphere"
    most_crossings = 2

    def __init__(self, center=(0, 0, 0), radius=1.0, **kw):
        super().__init__(**kw)
        self.center = np.asarray(center, dtype=np.float64)
        self.radius = float(radius)
        placement = Transform.scale(self.radius).then(Transform.translate(self.center))
        self.transform = placement.then(self.transform)

    def local_bounds(self):
        return UNIT_LO, UNIT_HI
