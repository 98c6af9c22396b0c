"""An independent reading of a sphere_sweep: the union of the spheres of its spline, sampled densely.

Each segment's centre C(u) and radius r(u) are evaluated from the spline's definition (the B-spline
and Catmull-Rom bases written out as functions of u, not POV-Ray's matrices) at many u in [0, 1]; a
point's signed distance to the union is the least |p - C(u)| - r(u).  Crossings along a line are
where that sign changes on a fine march, refined by bisection.
"""
from __future__ import annotations

import numpy as np


def _basis(spline, u):
    """The four control points' weights at u (rows) for one segment."""
    if spline == "b_spline":
        return np.stack([(1 - u) ** 3, 3 * u ** 3 - 6 * u ** 2 + 4, -3 * u ** 3 + 3 * u ** 2 + 3 * u + 1,
                         u ** 3], axis=1) / 6.0
    # Catmull-Rom: from point 1 to point 2, tangents (p2 - p0) / 2 and (p3 - p1) / 2
    return np.stack([-0.5 * u ** 3 + u ** 2 - 0.5 * u, 1.5 * u ** 3 - 2.5 * u ** 2 + 1,
                     -1.5 * u ** 3 + 2 * u ** 2 + 0.5 * u, 0.5 * u ** 3 - 0.5 * u ** 2], axis=1)


class SphereSweepOracle:
    def __init__(self, spline, spheres, samples=600):
        self.spline = spline
        centres = np.array([c for c, _ in spheres], float)
        radii = np.array([r for _, r in spheres], float)
        u = np.linspace(0.0, 1.0, samples)
        self.paths = []             # [(centres (samples, 3), radii (samples,))] per segment
        if spline == "linear_spline":
            for k in range(len(radii) - 1):
                w = np.stack([1 - u, u], axis=1)
                self.paths.append((w @ centres[k:k + 2], w @ radii[k:k + 2]))
        else:
            w = _basis(spline, u)
            for k in range(len(radii) - 3):
                self.paths.append((w @ centres[k:k + 4], w @ radii[k:k + 4]))

    def distance(self, p):
        """Signed distance (N,) of points p (N, 3) to the union of the swept spheres."""
        p = np.atleast_2d(p)
        best = np.full(len(p), np.inf)
        for c, r in self.paths:
            gap = np.linalg.norm(p[:, None, :] - c[None, :, :], axis=2) - r[None, :]
            best = np.minimum(best, gap.min(axis=1))
        return best

    def inside(self, p):
        return self.distance(p) < 0.0

    def outward(self, p, h=1e-5):
        """Unit normals at points p (the distance's gradient by central differences)."""
        g = np.stack([self.distance(p + h * e) - self.distance(p - h * e) for e in np.eye(3)], axis=1)
        return g / np.linalg.norm(g, axis=1)[:, None]

    def crossings(self, o, d, t0, t1, steps=2000):
        """Depths in (t0, t1) where the line o + t d crosses the union's boundary, sorted."""
        t = np.linspace(t0, t1, steps)
        held = self.inside(o[None, :] + t[:, None] * d[None, :])
        out = []
        for k in np.nonzero(held[1:] != held[:-1])[0]:
            a, b, start = t[k], t[k + 1], held[k]
            for _ in range(40):
                m = 0.5 * (a + b)
                if self.inside(o + m * d)[0] == start:
                    a = m
                else:
                    b = m
            out.append(0.5 * (a + b))
        return np.array(out)
