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
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = 1.0 / d
            ta = (self.lo - o) * inv
            tb = (self.hi - o) * inv
        # a zero direction component: inside the slab means (-inf, inf), outside means empty
        zero = d == 0
        inside = (o >= self.lo) & (o <= self.hi)
        ta = np.where(zero, np.where(inside, -np.inf, np.inf), ta)
        tb = np.where(zero, np.where(inside, np.inf, np.inf), tb)
        near = np.minimum(ta, tb)
        far = np.maximum(ta, tb)
        near_axis = np.argmax(near, axis=1)
        far_axis = np.argmin(far, axis=1)
        rows = np.arange(len(o))
        t0 = near[rows, near_axis]
        t1 = far[rows, far_axis]
        hit = t0 <= t1          # a ray exactly along an edge touches the box, as in POV-Ray
        t0 = np.where(hit, t0, np.inf)
        t1 = np.where(hit, t1, np.inf)
        # part: axis*2 + (1 if the face is the 'hi' side)
        side0 = ((ta[rows, near_axis] > tb[rows, near_axis])).astype(np.int8)
        side1 = ((ta[rows, far_axis] < tb[rows, far_axis])).astype(np.int8)
        p0 = (near_axis * 2 + side0).astype(np.int8)
        p1 = (far_axis * 2 + side1).astype(np.int8)
        return stack(t0, t1), np.zeros(len(o), bool), stack(p0, p1)

    def local_normal(self, p, part):
        n = np.zeros((len(part), 3))
        axis = part // 2
        n[np.arange(len(part)), axis] = np.where(part % 2 == 1, 1.0, -1.0)
        return n
