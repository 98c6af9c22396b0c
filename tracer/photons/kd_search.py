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
stack entry is a range of the tree POV-Ray enters after the one it enters first, and the test it
makes then (which side of its parent's split, against the radius as it is by that time); the range
on the point's own side passes that test always, so it is entered at once.
"""
from __future__ import annotations

import numpy as np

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
        # the range each gather enters next (its first child is entered without a test: the point
        # lies on its side), and its stack of second children still to enter: first, last, the
        # parent's split (axis, place) and whether the range lies right of it
        cur_first, cur_last = np.zeros(n, np.int64), np.full(n, m - 1, np.int64)
        entering = np.ones(n, bool)
        first = np.zeros((n, STACK), np.int64)
        last = np.zeros((n, STACK), np.int64)
        axis_of = np.zeros((n, STACK), np.int64)
        plane = np.zeros((n, STACK))
        right_of = np.zeros((n, STACK), bool)
        depth = np.zeros(n, np.int64)
        live = np.arange(n)
        loc, info = self.loc, self.info
        while len(live):
            # gathers with no range to enter take their stack's top, if POV-Ray's test lets them in
            popping = live[~entering[live]]
            if len(popping):
                depth[popping] -= 1
                top = depth[popping]
                ax = axis_of[popping, top]
                at, pl, r = points[popping, ax], plane[popping, top], radius[popping]
                go = np.where(right_of[popping, top], at + r > pl, at - r < pl)
                g = popping[go]
                cur_first[g], cur_last[g] = first[g, top[go]], last[g, top[go]]
                entering[g] = True
            q = live[entering[live]]
            s, e = cur_first[q], cur_last[q]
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
            # the side the point lies on first (delta < 0: left), the other side pushed for later
            left_ok, right_ok = mid - 1 >= s, e >= mid + 1
            right_first = ~(delta < 0)
            second_ok = np.where(right_first, left_ok, right_ok)
            p2, sf = q[second_ok], right_first[second_ok]
            slot = depth[p2]
            first[p2, slot] = np.where(sf, s[second_ok], mid[second_ok] + 1)
            last[p2, slot] = np.where(sf, mid[second_ok] - 1, e[second_ok])
            axis_of[p2, slot] = split[second_ok]
            plane[p2, slot] = here[second_ok]
            right_of[p2, slot] = ~sf
            depth[p2] += 1
            first_ok = np.where(right_first, right_ok, left_ok)
            cur_first[q] = np.where(right_first, mid + 1, s)
            cur_last[q] = np.where(right_first, e, mid - 1)
            entering[q] = first_ok
            live = live[entering[live] | (depth[live] > 0)]
        return chosen, count, radius

    @staticmethod
    def _keep(q, photon, d, k, chosen, kept, count, dmax, radius):
        """Photons ``photon`` at distances ``d`` into the heaps of gathers ``q`` (distinct): added
        while a heap has room, else each replaces its heap's farthest and the radius shrinks to
        the farthest kept then (POV-Ray's PQInsert and FullPQInsert).  A heap is kept unordered
        until it fills, then as a binary max-heap (the farthest first)."""
        if not len(q):
            return
        room = count[q] < k
        qa = q[room]
        chosen[qa, count[qa]] = photon[room]
        kept[qa, count[qa]] = d[room]
        count[qa] += 1
        filled = qa[count[qa] == k]
        if len(filled):
            # sorted from the farthest: a max-heap
            order = np.argsort(-kept[filled], axis=1, kind="stable")
            kept[filled] = np.take_along_axis(kept[filled], order, axis=1)
            chosen[filled] = np.take_along_axis(chosen[filled], order, axis=1)
        full = ~room
        if not np.any(full):
            return
        qf, pf, df = q[full], photon[full], d[full]
        at = np.zeros(len(qf), np.int64)
        moving = np.arange(len(qf))
        while len(moving):
            # the farthest goes: d sinks from the top past every child farther than it
            rows, pos = qf[moving], at[moving]
            c = 2 * pos + 1
            has1 = c < k
            rows, pos, c, moving = rows[has1], pos[has1], c[has1], moving[has1]
            c2 = np.minimum(c + 1, k - 1)
            take2 = (c + 1 < k) & (kept[rows, c2] > kept[rows, c])
            c = np.where(take2, c2, c)
            sink = kept[rows, c] > df[moving]
            rows, pos, c, moving = rows[sink], pos[sink], c[sink], moving[sink]
            kept[rows, pos] = kept[rows, c]
            chosen[rows, pos] = chosen[rows, c]
            at[moving] = c
        kept[qf, at] = df
        chosen[qf, at] = pf
        dmax[qf] = kept[qf, 0]
        radius[qf] = np.sqrt(dmax[qf])
