"""POV-Ray's balanced kd-tree of photons, as its PhotonMap::buildTree lays it out in place.

The photons of a range [start, end] are split at its middle index (start + end) // 2 on the axis
along which they spread widest (x, then y, then z on ties); POV-Ray's half quicksort moves the
median there (its pivot choice and swaps, so that the order, and with it the photons its radius
estimate picks by index, are POV-Ray's), records the axis in that photon's info byte, and goes on
with both halves.  A file saved in this order is a photon map POV-Ray can load (``photon_file.py``).
"""
from __future__ import annotations

import numpy as np


def kd_order(point) -> tuple[np.ndarray, np.ndarray]:
    """(the order (N,) POV-Ray's tree puts photons at ``point`` (N, 3) in, compared in single
    precision as it keeps them; the split axis (N,) of each place: 0 for leaves)."""
    loc = np.asarray(point, np.float32)
    coords = [loc[:, a].tolist() for a in range(3)]
    order = list(range(len(loc)))
    info = [0] * len(loc)

    def swap(i, j):
        for c in coords:
            c[i], c[j] = c[j], c[i]
        order[i], order[j] = order[j], order[i]

    def median_to(left, right, axis, mid):
        values = coords[axis]
        while left < right:
            swap((left + right) >> 1, left + 1)
            if values[left + 1] > values[right]:
                swap(left + 1, right)
            if values[left] > values[right]:
                swap(left, right)
            if values[left + 1] > values[left]:
                swap(left + 1, left)
            j, k = left + 1, right
            pivot = values[left]
            while j <= k:
                j += 1
                while j <= right and values[j] < pivot:
                    j += 1
                k -= 1
                while k >= left and values[k] > pivot:
                    k -= 1
                if j < k:
                    swap(j, k)
            swap(left, k)
            if k - left > 0 and left <= mid < k:
                right = k - 1
            elif right - k > 0 and k < mid <= right:
                left = k + 1
            else:
                return

    ranges = [(0, len(loc) - 1)]
    while ranges:
        start, end = ranges.pop()
        if end <= start:
            if end == start:
                info[start] = 0
            continue
        spread = [max(c[start:end + 1]) - min(c[start:end + 1]) for c in coords]
        axis = 0
        if spread[1] > spread[axis]:
            axis = 1
        if spread[2] > spread[axis]:
            axis = 2
        mid = (start + end) >> 1
        if end - start >= 2:
            median_to(start, end, axis, mid)
        info[mid] = axis
        ranges.append((mid + 1, end))
        ranges.append((start, mid - 1))
    return np.array(order, np.int64), np.array(info, np.uint8)
