"""POV-Ray's gather of photons through its own kd-tree (PhotonGatherer::gatherPhotons), walked as
POV-Ray walks it, for the gathers whose result decides a setting: the radius estimate.

It is not an exact nearest-photons search, in two ways that change what it finds:
* the tree's two-photon ranges are never sorted (``kd_order.py``), so the photon after a split
  may lie on the wrong side of it and be pruned away;
* the heap of the ``max_gather`` nearest keeps the search radius until it is full, and the first
  photon within that radius found after it is full replaces the farthest unconditionally, even
  where it is farther still: the gather can end with a farther photon than the nearest ones, and
  so a larger radius.
A gather returns how many photons it kept and its radius: the distance of the farthest kept once
the heap was full, else the search radius.
"""
from __future__ import annotations

import heapq
import math

import numpy as np


class KdLayout:
    """Photons in POV-Ray's kd-tree order (``kd_order``): their single-precision places and each
    place's split axis, as its gather reads them."""

    def __init__(self, point, info):
        loc = np.asarray(point, np.float32).astype(np.float64)
        self.coords = [loc[:, a].tolist() for a in range(3)]
        self.info = np.asarray(info, np.int64).tolist()

    def gather(self, pt, size: float, k: int) -> tuple[int, float]:
        """(how many photons POV-Ray's plain gather (no flattening) keeps around ``pt`` within
        ``size``, keeping at most ``k``; its radius)."""
        coords, info = self.coords, self.info
        p = [float(v) for v in pt]
        heap = []                           # the kept photons' squared distances, negated
        state = [size * size, size]         # the squared search radius, the radius

        def walk(start, end):
            mid = (start + end) >> 1
            axis = info[mid]
            offset = [coords[0][mid] - p[0], coords[1][mid] - p[1], coords[2][mid] - p[2]]
            squares = [offset[0] * offset[0], offset[1] * offset[1], offset[2] * offset[2]]
            if not squares[axis] > state[0]:
                d = squares[0] + squares[1] + squares[2]
                if d < state[0]:
                    if len(heap) + 1 > k:
                        heapq.heapreplace(heap, -d)         # the farthest goes, whatever d is
                        state[0] = -heap[0]
                        state[1] = math.sqrt(state[0])
                    else:
                        heapq.heappush(heap, -d)
            here, at = coords[axis][mid], p[axis]
            if at - here < 0:
                if at - state[1] < here and mid - 1 >= start:
                    walk(start, mid - 1)
                if at + state[1] > here and end >= mid + 1:
                    walk(mid + 1, end)
            else:
                if at + state[1] > here and end >= mid + 1:
                    walk(mid + 1, end)
                if at - state[1] < here and mid - 1 >= start:
                    walk(start, mid - 1)

        if len(info):
            walk(0, len(info) - 1)
        return len(heap), state[1]
