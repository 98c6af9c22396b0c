"""Many spheres intersected at once: the leaves of a bounding hierarchy full of spheres.

A scene of a thousand spheres visited one sphere at a time costs a thousand
small calls per batch of rays; a packet solves the quadratic for every
(ray, sphere) pair of a leaf in one compiled loop (the sphere's own
``roots``, ``kernels/batch.py``) and keeps each ray's nearest root.  Only spheres whose transform is a similarity
(rotation, uniform scale, translation) join a packet: for them the world
centre and radius say everything.
"""
from __future__ import annotations

import numpy as np

from .. import compiled
from ..hit import Hit
from .sphere import Sphere


def packable(node) -> bool:
    """A plain sphere whose placement keeps it a sphere (decided once per node)."""
    known = getattr(node, "_packable", None)
    if known is None:
        known = node._packable = _is_similarity_sphere(node)
    return known


def _is_similarity_sphere(node) -> bool:
    if type(node) is not Sphere or node.inverse:
        return False
    m = node.transform.matrix[:3, :3]
    g = (m @ m.T).ravel().tolist()
    s2 = g[0]
    tol = 1e-12 * s2
    return s2 > 0 and all(abs(v - (s2 if i in (0, 4, 8) else 0.0)) <= tol for i, v in enumerate(g))


class SpherePacket:
    def __init__(self, spheres):
        self.spheres = list(spheres)
        self.centers = np.array([s.transform.point(np.zeros(3)) for s in spheres])
        self.radii = np.array([np.sqrt((s.transform.matrix[:3, 0] ** 2).sum()) for s in spheres])
        self.texture_ids = np.array([s.texture_id for s in spheres], dtype=np.int32)
        self.leaf_ids = np.array([s.leaf_id for s in spheres], dtype=np.int32)

    def bounds(self):
        return (self.centers - self.radii[:, None]).min(axis=0), (self.centers + self.radii[:, None]).max(axis=0)

    def hit(self, o, d, tmin, tmax) -> Hit:
        n = len(o)
        t, k = np.empty(n), np.empty(n, np.int64)
        bound = lambda v: np.ascontiguousarray(np.broadcast_to(np.asarray(v, np.float64), (n,)))
        compiled.get().round_sphere_hits(np.ascontiguousarray(self.centers, np.float64),
                                         np.ascontiguousarray(self.radii, np.float64),
                                         np.ascontiguousarray(o, np.float64), np.ascontiguousarray(d, np.float64),
                                         bound(tmin), bound(tmax), t, k)
        h = Hit.miss(n)
        found = np.isfinite(t)
        if not found.any():
            return h
        r, kk = np.nonzero(found)[0], k[found]
        h.t[r] = t[found]
        p = o[r] + t[found][:, None] * d[r]
        h.normal[r] = (p - self.centers[kk]) / self.radii[kk, None]
        h.leaf[r] = self.leaf_ids[kk]
        tex = self.texture_ids[kk]
        h.texture[r] = tex
        h.ppoint[r] = np.where((tex >= 0)[:, None], p, 0.0)
        return h
