"""sphere { center, radius }: the unit sphere, placed by a transform."""
from __future__ import annotations

import numpy as np

from ..transform import Transform
from .base import Shape, stack


# the unit sphere's box, shared by every sphere (read-only)
UNIT_LO, UNIT_HI = -np.ones(3), np.ones(3)
UNIT_LO.flags.writeable = UNIT_HI.flags.writeable = False


class Sphere(Shape):
    def __init__(self, center=(0, 0, 0), radius=1.0, **kw):
        super().__init__(**kw)
        self.center = np.asarray(center, dtype=np.float64)
        self.radius = float(radius)
        placement = Transform.scale(self.radius).then(Transform.translate(self.center))
        self.transform = placement.then(self.transform)

    def local_bounds(self):
        return UNIT_LO, UNIT_HI

    def crossings(self, o, d):
        # |o + t d|^2 = 1, solved in the numerically stable form
        a = np.einsum("ij,ij->i", d, d)
        b = np.einsum("ij,ij->i", o, d)
        c = np.einsum("ij,ij->i", o, o) - 1.0
        disc = b * b - a * c
        hit = disc > 0
        root = np.sqrt(np.where(hit, disc, 0.0))
        q = -(b + np.copysign(root, b))
        with np.errstate(divide="ignore", invalid="ignore"):
            t0 = np.where(hit, q / a, np.inf)
            t1 = np.where(hit, c / np.where(q == 0, np.inf, q), np.inf)
        lo, hi = np.minimum(t0, t1), np.maximum(t0, t1)
        lo = np.where(hit, lo, np.inf)
        hi = np.where(hit, hi, np.inf)
        n = len(a)
        return stack(lo, hi), np.zeros(n, bool), np.zeros((n, 2), np.int8)

    def local_normal(self, p, part):
        return p
