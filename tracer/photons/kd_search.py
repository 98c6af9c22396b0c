"""POV-Ray's gather of photons through its own kd-tree (PhotonGatherer::gatherPhotons), walked as
POV-Ray walks it: for the radius estimate and for every gather at shading time.

It is not an exact nearest-photons search, in two ways that change what it finds:
* the tree's two-photon ranges are never sorted (``kd_order.py``), so the photon after a split
  may lie on the wrong side of it and be pruned away;
* the heap of the ``max_gather`` nearest keeps the search radius until it is full, and the first
  photon within that radius found after it is full replaces the farthest unconditionally, even
  where it is farther still: the gather can end with a farther photon than the nearest ones, and
  so a larger radius.
A gather returns the photons it kept, how many, and its radius: the distance of the farthest kept
once the heap was full, else the search radius.  On a surface the distance is flattened onto it
(d^2 (1 + 16 |n.v|), v the offset to the photon, unnormalised), as POV-Ray's ``flatten``.

The walk is a compiled kernel (``tracer/compiled/kernels/photon_gather.py``); its oracle is
POV-Ray's recursion itself (``tests/oracles/photon_gather.py``).
"""
from __future__ import annotations

import numpy as np

from .. import compiled


class KdLayout:
    """Photons in POV-Ray's kd-tree order (``kd_order``): their single-precision places and each
    place's split axis, as its gather reads them."""

    def __init__(self, point, info):
        self.loc = np.asarray(point, np.float32).astype(np.float64)
        self.info = np.asarray(info, np.int64)

    def gather(self, points, size, k: int, normals=None):
        """(indices (N, k) of the photons POV-Ray's gather keeps around ``points`` (N, 3) within
        ``size`` (scalar or (N,)), -1 padding; their count (N,); the radius (N,)), keeping at most
        ``k``; flattened onto the surfaces of ``normals`` (N, 3) where given (a zero normal: a ball)."""
        points = np.asarray(points, np.float64).reshape(-1, 3)
        n = len(points)
        size = np.broadcast_to(np.asarray(size, np.float64), (n,)).copy()
        chosen = np.full((n, k), -1, np.int64)
        kept = np.full((n, k), -np.inf)         # the kept photons' distances (squared, flattened)
        count = np.zeros(n, np.int64)
        radius = size.copy()                    # its sqrt_dmax_s
        m = len(self.info)
        if n == 0 or m == 0 or k <= 0:
            return chosen, count, radius
        flat = normals is not None
        norm = np.ascontiguousarray(normals, np.float64).reshape(n, 3) if flat else np.zeros((1, 3))
        compiled.get().photon_gather(np.ascontiguousarray(self.loc), np.ascontiguousarray(self.info),
                                     np.ascontiguousarray(points), np.ascontiguousarray(size), int(k), norm,
                                     int(flat), chosen, kept, count, radius)
        return chosen, count, radius
