"""Test oracle: POV-Ray's photon gather (PhotonGatherer::gatherPhotonsRec) as the recursion it is,
one point at a time; tracer/photons/kd_search.py walks the same tree for a batch of points with a
stack per point, and tests/test_photon_gather.py checks that both keep the same photons."""
import heapq
import math

import numpy as np


def gather_one(loc, info, pt, size, k, normal=None):
    """(the indices kept, sorted; the radius) of POV-Ray's gather around ``pt`` within ``size`` in
    the tree of photons ``loc`` (M, 3, single precision) with split axes ``info``."""
    coords = [np.asarray(loc, np.float32).astype(np.float64)[:, a].tolist() for a in range(3)]
    info = np.asarray(info, np.int64).tolist()
    p = [float(v) for v in pt]
    nrm = None if normal is None else [float(v) for v in normal]
    heap = []                           # (negated distance, photon) of the kept photons
    state = [size * size, size]         # the squared search radius, the radius

    def walk(start, end):
        mid = (start + end) >> 1
        axis = info[mid]
        offset = [coords[0][mid] - p[0], coords[1][mid] - p[1], coords[2][mid] - p[2]]
        if offset[axis] * offset[axis] < state[0]:
            d = offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2]
            if nrm is not None:
                d += abs(nrm[0] * offset[0] + nrm[1] * offset[1] + nrm[2] * offset[2]) * d * 16.0
            if d < state[0]:
                if len(heap) + 1 > k:
                    heapq.heapreplace(heap, (-d, mid))      # the farthest goes, whatever d is
                    state[0] = -heap[0][0]
                    state[1] = math.sqrt(state[0])
                else:
                    heapq.heappush(heap, (-d, mid))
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
    return sorted(i for _, i in heap), state[1]
