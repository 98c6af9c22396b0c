"""quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }: the solid A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J < 0.

``shapes.inc`` builds its ellipsoids, infinite cylinders, cones, paraboloids
and hyperboloids from it.  Along a ray the polynomial is a quadratic in t;
the ray is inside where it is negative, so an unbounded quadric (a
paraboloid) can start inside, or be entered and never left.
"""
from __future__ import annotations

import numpy as np

from .base import Shape


class Quadric(Shape):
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

    def _value(self, p):
        q = self.q
        return (np.einsum("ij,jk,ik->i", p, q[:3, :3], p) + 2 * p @ q[:3, 3] + q[3, 3])

    def crossings(self, o, d):
        q = self.q
        m = q[:3, :3]
        a = np.einsum("ij,jk,ik->i", d, m, d)
        b = np.einsum("ij,jk,ik->i", o, m, d) + d @ q[:3, 3]
        c = self._value(o)
        n = len(o)
        t = np.full((n, 2), np.inf)
        quadratic = np.abs(a) > 1e-12 * (np.abs(b) + np.abs(c) + 1e-300)
        disc = b * b - a * c
        two = quadratic & (disc > 0)
        root = np.sqrt(np.where(two, disc, 0.0))
        with np.errstate(divide="ignore", invalid="ignore"):
            qq = -(b + np.copysign(root, b))
            r0 = np.where(two, qq / np.where(a != 0, a, 1.0), np.inf)
            r1 = np.where(two, c / np.where(qq != 0, qq, np.nan), np.inf)
            r1 = np.where(np.isnan(r1), np.inf, r1)
            t[:, 0], t[:, 1] = np.minimum(r0, r1), np.maximum(r0, r1)
            # degenerate to linear: 2 b t + c = 0
            lin = ~quadratic & (b != 0)
            t[lin, 0] = -c[lin] / (2 * b[lin])
        t.sort(axis=1)
        # inside at t = -inf: the leading coefficient's sign (or the linear / constant term's)
        start = np.where(quadratic, a < 0, np.where(b != 0, b > 0, c < 0))
        return t, start, np.zeros((n, 2), np.int8)

    def local_normal(self, p, part):
        q = self.q
        return 2 * (p @ q[:3, :3] + q[:3, 3])
