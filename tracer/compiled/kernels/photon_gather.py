"""POV-Ray's gather of photons through its own kd-tree (PhotonGatherer::gatherPhotons), one point
after another, as POV-Ray walks it (``tracer/photons/kd_search.py`` says what it keeps and why).

POV-Ray's recursion is walked with an explicit stack: an entry is the range POV-Ray enters after
the one it enters first, with the test it makes then (which side of its parent's split, against
the radius as it is by that time); the range on the point's own side always passes that test,
so it is entered at once.  ``tests/oracles/photon_gather.py`` is the recursion itself.
"""
import math

import numpy as np

from ..jit import kernel

STACK = 96                               # deeper than any tree of 2^64 photons needs


@kernel(inline=True)
def _into_heap(q, photon, d, k, kept_so_far, chosen, kept):
    """Photon ``photon`` at distance ``d`` into gather q's heap: added while it has room (sorted from
    the farthest, a max-heap, once it fills), else in place of its farthest whatever d is (POV-Ray's
    PQInsert and FullPQInsert).  The heap's size after."""
    if kept_so_far < k:
        chosen[q, kept_so_far] = photon
        kept[q, kept_so_far] = d
        kept_so_far += 1
        if kept_so_far == k:
            for a in range(1, k):               # a stable sort, the farthest first
                value, which, b = kept[q, a], chosen[q, a], a
                while b > 0 and kept[q, b - 1] < value:
                    kept[q, b], chosen[q, b] = kept[q, b - 1], chosen[q, b - 1]
                    b -= 1
                kept[q, b], chosen[q, b] = value, which
        return kept_so_far
    pos = 0
    while True:                             # d sinks from the top past every child farther than it
        c = 2 * pos + 1
        if c >= k:
            break
        if c + 1 < k and kept[q, c + 1] > kept[q, c]:
            c += 1
        if not kept[q, c] > d:
            break
        kept[q, pos], chosen[q, pos] = kept[q, c], chosen[q, c]
        pos = c
    kept[q, pos], chosen[q, pos] = d, photon
    return kept_so_far


@kernel
def photon_gather(loc, info, points, size, k, normals, flat, chosen, kept, count, radius):
    """Each point's gather (points (N, 3), within size (N,)) in the tree of photons ``loc`` (M, 3)
    with split axes ``info``: the photons kept into chosen/kept (N, k: index, squared distance,
    flattened onto the surface of ``normals`` where ``flat``), their count, the gather's radius."""
    m = info.shape[0]
    first = np.empty(STACK, np.int64)
    last = np.empty(STACK, np.int64)
    axis_of = np.empty(STACK, np.int64)
    plane = np.empty(STACK)
    right_of = np.empty(STACK, np.int64)
    for q in range(points.shape[0]):
        dmax, r, n_kept = size[q] * size[q], size[q], 0
        s, e, entering, depth = 0, m - 1, m > 0 and k > 0, 0
        while True:
            if not entering:
                if depth == 0:
                    break
                depth -= 1
                at = points[q, axis_of[depth]]
                if right_of[depth] != 0:
                    go = at + r > plane[depth]
                else:
                    go = at - r < plane[depth]
                if not go:
                    continue
                s, e = first[depth], last[depth]
            mid = (s + e) >> 1
            split = info[mid]
            here = loc[mid, split]
            delta = points[q, split] - here
            if delta * delta < dmax:
                ox, oy, oz = loc[mid, 0] - points[q, 0], loc[mid, 1] - points[q, 1], loc[mid, 2] - points[q, 2]
                d = ox * ox + oy * oy + oz * oz
                if flat != 0:
                    d = d + abs(normals[q, 0] * ox + normals[q, 1] * oy + normals[q, 2] * oz) * d * 16.0
                if d < dmax:
                    full = n_kept == k
                    n_kept = _into_heap(q, mid, d, k, n_kept, chosen, kept)
                    if full:
                        dmax = kept[q, 0]
                        r = math.sqrt(dmax)
            left_ok, right_ok = mid - 1 >= s, e >= mid + 1
            right_first = not delta < 0.0
            if (left_ok if right_first else right_ok):
                first[depth] = s if right_first else mid + 1
                last[depth] = mid - 1 if right_first else e
                axis_of[depth], plane[depth] = split, here
                right_of[depth] = 0 if right_first else 1
                depth += 1
            if right_first:
                s, entering = mid + 1, right_ok
            else:
                e, entering = mid - 1, left_ok
        count[q], radius[q] = n_kept, r
