"""box { corner1, corner2 }: an axis-aligned box, crossed by the slab test."""
from __future__ import annotations

import numpy as np

from .base import Shape, stack


class Box(Shape):
    def __init__(self, corner1=(-1, -1, -1), corner2=(1, 1, 1), **kw):
        super().__init__(**kw)
        c1, c2 = np.asarray(corner1, float), np.asarray(corner2, float)
        self.lo, self.hi = np.minimum(c1, c2), np.maximum(c1, c2)

    def local_bounds(self):
        return self.lo, self.hi

    def crossings(self, o, d):
        n = len(o)
        t0 = np.full(n, -np.inf)
        t1 = np.full(n, np.inf)
        p0 = np.zeros(n, np.int8)
        p1 = np.zeros(n, np.int8)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            for k in range(3):
                dk, ok = d[:, k], o[:, k]
                ta = (self.lo[k] - ok) / dk
                tb = (self.hi[k] - ok) / dk
                # a zero direction component: inside the slab means (-inf, inf), outside empty
                parallel = dk == 0
                inside = (ok >= self.lo[k]) & (ok <= self.hi[k])
                ta = np.where(parallel, np.where(inside, -np.inf, np.inf), ta)
                tb = np.where(parallel, np.inf, tb)
                near, far = np.minimum(ta, tb), np.maximum(ta, tb)
                # part: axis * 2, plus 1 for the face on the 'hi' side
                later = near > t0
                t0 = np.where(later, near, t0)
                p0 = np.where(later, 2 * k + (ta > tb), p0).astype(np.int8)
                sooner = far < t1
                t1 = np.where(sooner, far, t1)
                p1 = np.where(sooner, 2 * k + (ta < tb), p1).astype(np.int8)
        hit = t0 <= t1          # a ray exactly along an edge touches the box, as in POV-Ray
        t0 = np.where(hit, t0, np.inf)
        t1 = np.where(hit, t1, np.inf)
        return stack(t0, t1), np.zeros(n, bool), stack(p0, p1)

    def local_normal(self, p, part):
        n = np.zeros((len(part), 3))
        axis = part // 2
        n[np.arange(len(part)), axis] = np.where(part % 2 == 1, 1.0, -1.0)
        return n
