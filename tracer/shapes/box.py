"""box { corner1, corner2 }: an axis-aligned box, crossed by the slab test.

Parts: 2 * axis, plus 1 for the face on the high side.
"""
from __future__ import annotations

import numpy as np

from ..compiled.jit import kernel
from .base import INF, Primitive, first_of_two, insert_sorted


@kernel(inline=True)
def span(par, i, ox, oy, oz, dx, dy, dz):
    """(t0, part0, t1, part1) where the ray enters and leaves the box; inf, 0, inf, 0 if it misses.

    A zero direction component inside its slab says (-inf, inf), outside it empty.  A ray
    exactly along an edge touches the box, as in POV-Ray.
    """
    t0, t1 = -INF, INF
    p0, p1 = 0, 0
    for k in range(3):
        ok = ox if k == 0 else (oy if k == 1 else oz)
        dk = dx if k == 0 else (dy if k == 1 else dz)
        lo, hi = par[i, k], par[i, 3 + k]
        if dk == 0:
            ta = -INF if (ok >= lo and ok <= hi) else INF
            tb = INF
        else:
            ta = (lo - ok) / dk
            tb = (hi - ok) / dk
        near, far = min(ta, tb), max(ta, tb)
        if near > t0:
            t0 = near
            p0 = 2 * k + (1 if ta > tb else 0)
        if far < t1:
            t1 = far
            p1 = 2 * k + (1 if ta < tb else 0)
    if not t0 <= t1:
        return INF, 0, INF, 0
    return t0, p0, t1, p1


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    t0, p0, t1, p1 = span(par, i, ox, oy, oz, dx, dy, dz)
    return first_of_two(t0, p0, t1, p1, tmin, tmax)


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    t0, p0, t1, p1 = span(par, i, ox, oy, oz, dx, dy, dz)
    n = 0
    if t0 > -INF and t0 < INF:
        n = insert_sorted(ts, parts, n, t0, p0)
    if t1 < INF:
        n = insert_sorted(ts, parts, n, t1, p1)
    return n, False


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    s = 1.0 if part % 2 == 1 else -1.0
    axis = part // 2
    return (s if axis == 0 else 0.0), (s if axis == 1 else 0.0), (s if axis == 2 else 0.0)


class Box(Primitive):
    keyword = "box"
    most_crossings = 2

    def __init__(self, corner1=(-1, -1, -1), corner2=(1, 1, 1), **kw):
        super().__init__(**kw)
        c1, c2 = np.asarray(corner1, float), np.asarray(corner2, float)
        self.lo, self.hi = np.minimum(c1, c2), np.maximum(c1, c2)

    def local_bounds(self):
        return self.lo, self.hi

    def parameters(self):
        return [*self.lo, *self.hi]
