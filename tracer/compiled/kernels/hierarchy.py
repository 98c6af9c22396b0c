"""The bounding hierarchy's build: boxes split by the surface area heuristic."""

import numpy as np

from ..layout import INF
from ..jit import kernel


@kernel(inline=True)
def _area(lx, ly, lz, hx, hy, hz):
    """Half the surface area of a box (tracer/flat.py's ``_surface_area``)."""
    ex, ey, ez = max(hx - lx, 0.0), max(hy - ly, 0.0), max(hz - lz, 0.0)
    return ex * ey + ey * ez + ez * ex


@kernel
def _sorted_by(perm, start, end, centers, ax):
    """perm[start:end] sorted (stably) by the boxes' centres on axis ``ax``."""
    part = perm[start:end].copy()
    keys = np.empty(end - start)
    for k in range(end - start):
        keys[k] = centers[part[k], ax]
    return part[np.argsort(keys, kind="mergesort")]


@kernel
def _best_cut(part, lo, hi):
    """(cost, position) of the cheapest split of boxes ``part`` (in order) by the surface area heuristic."""
    n = part.shape[0]
    left = np.empty(n)
    lx, ly, lz, hx, hy, hz = INF, INF, INF, -INF, -INF, -INF
    for k in range(n - 1):
        b = part[k]
        lx, ly, lz = min(lx, lo[b, 0]), min(ly, lo[b, 1]), min(lz, lo[b, 2])
        hx, hy, hz = max(hx, hi[b, 0]), max(hy, hi[b, 1]), max(hz, hi[b, 2])
        left[k] = _area(lx, ly, lz, hx, hy, hz)
    best, cut = INF, 0
    lx, ly, lz, hx, hy, hz = INF, INF, INF, -INF, -INF, -INF
    costs = np.empty(n)
    for k in range(n - 1, 0, -1):
        b = part[k]
        lx, ly, lz = min(lx, lo[b, 0]), min(ly, lo[b, 1]), min(lz, lo[b, 2])
        hx, hy, hz = max(hx, hi[b, 0]), max(hy, hi[b, 1]), max(hz, hi[b, 2])
        costs[k] = left[k - 1] * k + _area(lx, ly, lz, hx, hy, hz) * (n - k)
    for k in range(1, n):
        if costs[k] < best:
            best, cut = costs[k], k
    return best, cut


def build_hierarchy(lo, hi, alone, leaf_size, sah_limit, node_lo, node_hi, left, right, first, count, axis,
                    order, sizes):
    """The bounding hierarchy over boxes lo, hi (n, 3), as tracer/flat.py's ``_build_hierarchy``
    builds it: nodes in depth-first order, split by the surface area heuristic (the median of the
    widest axis above ``sah_limit`` boxes and for a few), leaves of at most ``leaf_size`` boxes,
    a leaf of its own for each box marked ``alone``.
    ``order`` receives the boxes of the leaves in turn, ``sizes`` the number of nodes."""
    n = lo.shape[0]
    centers = (lo + hi) * 0.5
    perm = np.arange(n)
    # pending nodes: (start, end, parent, as its right child)
    stack = np.empty((2 * n + 2, 4), np.int64)
    stack[0, 0], stack[0, 1], stack[0, 2], stack[0, 3] = 0, n, -1, 0
    top, nodes, leaves = 1, 0, 0
    while top > 0:
        top -= 1
        start, end, parent, is_right = stack[top, 0], stack[top, 1], stack[top, 2], stack[top, 3]
        j = nodes
        nodes += 1
        if parent >= 0:
            if is_right:
                right[parent] = j
            else:
                left[parent] = j
        for a in range(3):
            node_lo[j, a], node_hi[j, a] = INF, -INF
        for k in range(start, end):
            b = perm[k]
            for a in range(3):
                node_lo[j, a] = min(node_lo[j, a], lo[b, a])
                node_hi[j, a] = max(node_hi[j, a], hi[b, a])
        left[j] = right[j] = -1
        first[j] = count[j] = axis[j] = 0
        m = end - start
        crowded = False
        for k in range(start, end):
            crowded = crowded or alone[perm[k]] != 0
        if m <= leaf_size and (m == 1 or not crowded):
            first[j], count[j] = leaves, m
            for k in range(start, end):
                order[leaves] = perm[k]
                leaves += 1
            continue
        if m > sah_limit or m <= 4 * leaf_size:
            ax, widest = 0, -INF
            for a in range(3):
                c_lo, c_hi = INF, -INF
                for k in range(start, end):
                    c_lo, c_hi = min(c_lo, centers[perm[k], a]), max(c_hi, centers[perm[k], a])
                if c_hi - c_lo > widest:
                    ax, widest = a, c_hi - c_lo
            perm[start:end] = _sorted_by(perm, start, end, centers, ax)
            cut = m // 2
        else:
            best, ax, cut = INF, 0, 0
            for a in range(3):
                part = _sorted_by(perm, start, end, centers, a)
                cost, k = _best_cut(part, lo, hi)
                if cost < best:
                    best, ax, cut = cost, a, k
            perm[start:end] = _sorted_by(perm, start, end, centers, ax)
        axis[j] = ax
        # the left child first: pushed last
        stack[top, 0], stack[top, 1], stack[top, 2], stack[top, 3] = start + cut, end, j, 1
        stack[top + 1, 0], stack[top + 1, 1], stack[top + 1, 2], stack[top + 1, 3] = start, start + cut, j, 0
        top += 2
    sizes[0] = nodes
