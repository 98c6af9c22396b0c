"""quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }: the solid A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J < 0.

``shapes.inc`` builds its ellipsoids, infinite cylinders, cones, paraboloids
and hyperboloids from it.  Along a ray the polynomial is a quadratic in t;
the ray is inside where it is negative, so an unbounded quadric (a
paraboloid) can start inside, or be entered and never left.
"""
from __future__ import annotations

import math

import numpy as np

from ..compiled.jit import kernel
from .base import INF, Primitive, first_of_two, insert_sorted


@kernel(inline=True)
def form(par, i, ax, ay, az, bx, by, bz):
    """a^T M b for the symmetric 3x3 part M = (xx yy zz xy xz yz) of a quadric."""
    return (ax * (par[i, 0] * bx + par[i, 3] * by + par[i, 4] * bz)
            + ay * (par[i, 3] * bx + par[i, 1] * by + par[i, 5] * bz)
            + az * (par[i, 4] * bx + par[i, 5] * by + par[i, 2] * bz))


@kernel(inline=True)
def roots(par, i, ox, oy, oz, dx, dy, dz):
    """(t0, t1, inside at t = -inf): sorted crossings, inf padded.

    par: M (6), the linear half-coefficients (3), the constant.
    """
    a = form(par, i, dx, dy, dz, dx, dy, dz)
    b = form(par, i, ox, oy, oz, dx, dy, dz) + (dx * par[i, 6] + dy * par[i, 7] + dz * par[i, 8])
    c = (form(par, i, ox, oy, oz, ox, oy, oz)
         + 2 * (ox * par[i, 6] + oy * par[i, 7] + oz * par[i, 8]) + par[i, 9])
    if abs(a) > 1e-12 * (abs(b) + abs(c) + 1e-300):
        disc = b * b - a * c
        if not disc > 0:
            return INF, INF, a < 0
        root = math.sqrt(disc)
        qq = -(b + math.copysign(root, b))
        r0 = qq / a if a != 0 else qq
        r1 = c / qq if qq != 0 else INF
        lo, hi = min(r0, r1), max(r0, r1)
        return (lo if math.isfinite(lo) else INF), (hi if math.isfinite(hi) else INF), a < 0
    if b != 0:
        t = -c / (2 * b)
        return (t if math.isfinite(t) else INF), INF, b > 0
    return INF, INF, c < 0


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    t0, t1, _ = roots(par, i, ox, oy, oz, dx, dy, dz)
    return first_of_two(t0, 0, t1, 0, tmin, tmax)


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    t0, t1, start = roots(par, i, ox, oy, oz, dx, dy, dz)
    n = 0
    for t in (t0, t1):
        if t < INF:
            n = insert_sorted(ts, parts, n, t, 0)
    return n, start


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    return (2 * (px * par[i, 0] + py * par[i, 3] + pz * par[i, 4] + par[i, 6]),
            2 * (px * par[i, 3] + py * par[i, 1] + pz * par[i, 5] + par[i, 7]),
            2 * (px * par[i, 4] + py * par[i, 5] + pz * par[i, 2] + par[i, 8]))


class Quadric(Primitive):
    keyword = "quadric"
    most_crossings = 2

    def __init__(self, squares=(1, 1, 1), mixed=(0, 0, 0), linear=(0, 0, 0), constant=-1.0, **kw):
        super().__init__(**kw)
        a, b, c = np.asarray(squares, float)
        d, e, f = np.asarray(mixed, float)
        g, h, i = np.asarray(linear, float)
        j = float(constant)
        # the symmetric 4x4 form: [x y z 1] Q [x y z 1]^T
        self.q = np.array([[a, d / 2, e / 2, g / 2],
                           [d / 2, b, f / 2, h / 2],
                           [e / 2, f / 2, c, i / 2],
                           [g / 2, h / 2, i / 2, j]])

    def parameters(self):
        q = self.q
        return [q[0, 0], q[1, 1], q[2, 2], q[0, 1], q[0, 2], q[1, 2], q[0, 3], q[1, 3], q[2, 3], q[3, 3]]
