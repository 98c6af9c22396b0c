"""disc { center, normal, radius [, hole_radius] }: a flat annulus, infinitely thin."""
from __future__ import annotations

import numpy as np

from .base import Shape, stack
from .cone import axis_frame


class Disc(Shape):
    def __init__(self, center=(0, 0, 0), normal=(0, 1, 0), radius=1.0, hole_radius=0.0, **kw):
        super().__init__(**kw)
        center = np.asarray(center, float)
        frame, _ = axis_frame(center, center + np.asarray(normal, float))
        self.radius, self.hole = float(radius), float(hole_radius)
        self.transform = frame.then(self.transform)

    def local_bounds(self):
        r = self.radius
        return np.array([-r, -r, -1e-9]), np.array([r, r, 1e-9])

    def crossings(self, o, d):
        with np.errstate(all="ignore"):        # rays parallel to the disc: t is inf or nan
            t = -o[:, 2] / d[:, 2]
            x = o[:, 0] + t * d[:, 0]
            y = o[:, 1] + t * d[:, 1]
            r2 = x * x + y * y
        good = np.isfinite(t) & (r2 <= self.radius ** 2) & (r2 >= self.hole ** 2)
        t = np.where(good, t, np.inf)
        n = len(o)
        # entering and leaving at the same t: a surface with no volume
        return stack(t, t), np.zeros(n, bool), np.zeros((n, 2), np.int8)

    def local_normal(self, p, part):
        n = np.zeros_like(p); n[:, 2] = 1.0
        return n
