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

The walk runs for a batch of gathers at once, one explicit stack per gather standing for
POV-Ray's recursion (``tests/oracles/photon_gather.py`` is the recursion itself, the oracle).  A
stack entry is a range of the tree and the test POV-Ray makes before descending into it (which
side of its parent's split, against the radius as it is when the entry is reached).
"""
from __future__ import annotations

import numpy as np

UNCONDITIONAL, LEFT, RIGHT = 0, 1, 2     # the test before entering a range: none (the root), its side
STACK = 96                               # deeper than any tree of 2^64 photons needs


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
        dmax = size * size                      # POV-Ray's dmax_s: the squared search radius
        radius = size.copy()                    # its sqrt_dmax_s
        m = len(self.info)
        if n == 0 or m == 0 or k <= 0:
            return chosen, count, radius
        flat = normals is not None
        norm = np.asarray(normals, np.float64).reshape(n, 3) if flat else None
        # each gather's stack of ranges still to enter: first, last, the parent's split (axis,
        # place) and the side of it the range lies on
        first = np.zeros((n, STACK), np.int64)
        last = np.zeros((n, STACK), np.int64)
        axis_of = np.zeros((n, STACK), np.int64)
        plane = np.zeros((n, STACK))
        side = np.zeros((n, STACK), np.int8)
        last[:, 0] = m - 1
        depth = np.ones(n, np.int64)
        live = np.arange(n)
        loc, info = self.loc, self.info
        while len(live):
            q = live
            depth[q] -= 1
            top = depth[q]
            s, e = first[q, top], last[q, top]
            ax, pl, sd = axis_of[q, top], plane[q, top], side[q, top]
            at = points[q, ax]
            r = radius[q]
            go = ((sd == UNCONDITIONAL) | ((sd == LEFT) & (at - r < pl)) | ((sd == RIGHT) & (at + r > pl)))
            q, s, e = q[go], s[go], e[go]
            mid = (s + e) >> 1
            split = info[mid]
            here = loc[mid, split]
            delta = points[q, split] - here
            near = delta * delta < dmax[q]
            qn, mn = q[near], mid[near]
            offset = loc[mn] - points[qn]
            d = np.einsum("ij,ij->i", offset, offset)
            if flat:
                d = d + np.abs(np.einsum("ij,ij->i", norm[qn], offset)) * d * 16.0
            inside = d < dmax[qn]
            self._keep(qn[inside], mn[inside], d[inside], k, chosen, kept, count, dmax, radius)
            # the children: the side the point lies on first (pushed last)
            left_ok, right_ok = mid - 1 >= s, e >= mid + 1
            right_first = ~(delta < 0)
            for second in (True, False):
                # the second child to enter is pushed first, then the first on top of it
                child_right = right_first ^ second
                ok = np.where(child_right, right_ok, left_ok)
                qq = q[ok]
                at_slot = depth[qq]
                cr = child_right[ok]
                first[qq, at_slot] = np.where(cr, mid[ok] + 1, s[ok])
                last[qq, at_slot] = np.where(cr, e[ok], mid[ok] - 1)
                axis_of[qq, at_slot] = split[ok]
                plane[qq, at_slot] = here[ok]
                side[qq, at_slot] = np.where(cr, RIGHT, LEFT)
                depth[qq] += 1
            live = live[depth[live] > 0]
        return chosen, count, radius

    @staticmethod
    def _keep(q, photon, d, k, chosen, kept, count, dmax, radius):
        """Photons ``photon`` at distances ``d`` into the heaps of gathers ``q`` (distinct): added
        while a heap has room, else each replaces its heap's farthest and the radius shrinks to
        the farthest kept then (POV-Ray's PQInsert and FullPQInsert)."""
        if not len(q):
            return
        room = count[q] < k
        qa = q[room]
        chosen[qa, count[qa]] = photon[room]
        kept[qa, count[qa]] = d[room]
        count[qa] += 1
        full = ~room
        if np.any(full):
            qf = q[full]
            j = np.argmax(kept[qf], axis=1)
            chosen[qf, j] = photon[full]
            kept[qf, j] = d[full]
            dmax[qf] = kept[qf].max(axis=1)
            radius[qf] = np.sqrt(dmax[qf])
