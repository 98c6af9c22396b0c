"""Many spheres intersected at once: the leaves of a bounding hierarchy full of spheres.

A scene of a thousand spheres visited one sphere at a time costs a thousand
small numpy calls per batch of rays; a packet solves the quadratic for
every (ray, sphere) pair of a leaf in one (N, K) array operation and keeps
each ray's nearest root.  Only spheres whose transform is a similarity
(rotation, uniform scale, translation) join a packet: for them the world
centre and radius say everything.
"""
from __future__ import annotations

import numpy as np

from ..hit import Hit


def packable(node) -> bool:
    """A plain sphere whose placement keeps it a sphere (decided once per node)."""
    known = getattr(node, "_packable", None)
    if known is None:
        known = node._packable = _is_similarity_sphere(node)
    return known


def _is_similarity_sphere(node) -> bool:
    from .sphere import Sphere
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
        a = np.einsum("ij,ij->i", d, d)[:, None]                      # (N, 1)
        oc = o[:, None, :] - self.centers[None, :, :]                 # (N, K, 3)
        b = np.einsum("ijk,ik->ij", oc, d)                            # (N, K)
        c = np.einsum("ijk,ijk->ij", oc, oc) - self.radii[None, :] ** 2
        disc = b * b - a * c
        ok = disc > 0
        root = np.sqrt(np.where(ok, disc, 0.0))
        q = -(b + np.copysign(root, b))
        with np.errstate(divide="ignore", invalid="ignore"):
            t0 = q / a
            t1 = c / np.where(q == 0, np.nan, q)
        lo, hi = np.fmin(t0, t1), np.fmax(t0, t1)
        tmin_ = np.asarray(tmin)[:, None] if np.ndim(tmin) else tmin
        tmax_ = np.asarray(tmax)[:, None] if np.ndim(tmax) else tmax
        first = np.where(ok & (lo > tmin_) & (lo < tmax_), lo,
                         np.where(ok & (hi > tmin_) & (hi < tmax_), hi, np.inf))
        k = np.argmin(first, axis=1)
        rows = np.arange(n)
        t = first[rows, k]
        h = Hit.miss(n)
        found = np.isfinite(t)
        if not found.any():
            return h
        r, kk = rows[found], k[found]
        h.t[r] = t[found]
        p = o[r] + t[found][:, None] * d[r]
        h.normal[r] = (p - self.centers[kk]) / self.radii[kk, None]
        h.leaf[r] = self.leaf_ids[kk]
        tex = self.texture_ids[kk]
        h.texture[r] = tex
        h.ppoint[r] = np.where((tex >= 0)[:, None], p, 0.0)
        return h
