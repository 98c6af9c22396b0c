"""plane { normal, distance }: the half-space below the plane is inside."""
from __future__ import annotations

import numpy as np

from .base import Shape


class Plane(Shape):
    def __init__(self, normal=(0, 1, 0), distance=0.0, **kw):
        super().__init__(**kw)
        n = np.asarray(normal, dtype=np.float64)
        length = np.linalg.norm(n)
        if length == 0:
            raise ValueError("plane normal has zero length")
        self.normal = n / length
        # POV-Ray normalises the normal but keeps the distance as written
        self.distance = float(distance)

    def crossings(self, o, d):
        dn = d @ self.normal
        height = o @ self.normal - self.distance      # > 0: outside
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            t = np.where(dn != 0, -height / dn, np.inf)
        # inside at t = -inf: coming from below the plane, or running parallel inside it
        start = np.where(dn != 0, dn > 0, height <= 0)
        t = np.where(np.isfinite(t), t, np.inf)[:, None]
        return t, start, np.zeros(t.shape, np.int8)

    def local_normal(self, p, part):
        return np.broadcast_to(self.normal, p.shape).copy()
