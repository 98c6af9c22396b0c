"""The interface every primitive implements, and the queries built on it.

A primitive answers one question in its own space: where does each ray
cross my surface?  ``crossings`` returns the sorted crossing parameters
(+inf padding), whether the ray starts inside (at t = -inf), and a small
integer per crossing saying which part of the surface it is (a box face, a
cylinder cap).  ``local_normal`` turns a point and that part into a normal.
Both the CSG query (every crossing, with normals) and the closest-hit query
(only the first crossing's normal) rest on these two, so they cannot drift.
"""
from __future__ import annotations

import numpy as np

from ..hit import Hit
from ..intervals import Intervals, first_crossing
from ..node import Node


class Shape(Node):
    def crossings(self, o, d):
        """(t (N,B) sorted with +inf padding, inside_at_start (N,), part (N,B) int)."""
        raise NotImplementedError

    def local_normal(self, p, part):
        """Outward normals (N,3) at object-space points ``p`` on surface part ``part``."""
        raise NotImplementedError

    def solid_crossings(self, o, d):
        """The crossings that bound the solid, for CSG (the same as ``crossings`` for most shapes)."""
        return self.crossings(o, d)

    def local_intervals(self, o, d) -> Intervals:
        t, start, part = self.solid_crossings(o, d)
        n, b = t.shape
        finite = np.isfinite(t)
        p = o[:, None, :] + np.where(finite, t, 0.0)[..., None] * d[:, None, :]
        normal = self.local_normal(p.reshape(-1, 3), part.reshape(-1)).reshape(n, b, 3)
        return Intervals(t, start, normal, np.full((n, b), -1, np.int32),
                         np.zeros((n, b, 3)), np.full((n, b), self.leaf_id, np.int32))

    def hit(self, o, d, tmin, tmax) -> Hit:
        lo, ld = self.to_local(o, d)
        t, _, part = self.crossings(lo, ld)
        k, th = first_crossing(t, tmin, tmax)
        h = Hit.miss(len(th))
        found = np.isfinite(th)
        if not found.any():
            return h
        rows = np.nonzero(found)[0]
        tf = th[rows]
        p = lo[rows] + tf[:, None] * ld[rows]
        h.t[rows] = tf
        h.normal[rows] = self.normal_to_parent(self.local_normal(p, part[rows, k[rows]]))
        h.leaf[rows] = self.leaf_id
        self.resolve_texture(h.texture, h.ppoint, o, d, h.t)
        return h


def sort_pair(t0, t1, p0, p1):
    """Order two crossing columns (and their parts) so that t0 <= t1."""
    swap = t1 < t0
    return (np.where(swap, t1, t0), np.where(swap, t0, t1),
            np.where(swap, p1, p0), np.where(swap, p0, p1))


def stack(*cols):
    return np.stack(cols, axis=1)
