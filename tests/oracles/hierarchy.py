"""Test oracle: the bounding hierarchy built in numpy, as ``kernels.build_hierarchy`` builds it.

Once tracer/flat.py's own build; kept here, out of the product, so the kernel's build
(the only one the tracer uses) is checked node for node against a plain reading of the
surface area heuristic.
"""
import numpy as np


def _surface_area(lo, hi):
    e = np.maximum(hi - lo, 0.0)
    return e[:, 0] * e[:, 1] + e[:, 1] * e[:, 2] + e[:, 2] * e[:, 0]


def _split(idx, lo, hi, leaf_size, sah_limit):
    """(axis, below, above): where to split boxes ``idx`` into two children.

    The surface area heuristic: a ray that hits a box hits a child with
    probability area(child) / area(box), so the split minimising
    area(left) * count(left) + area(right) * count(right) (tried at every
    position of the boxes sorted by centre, on each axis) costs the fewest
    primitive tests.  Above sah_limit boxes, and for a few boxes, the median
    of the widest axis (cheaper to find, and there it matters least).
    """
    centers = (lo[idx] + hi[idx]) * 0.5
    if len(idx) > sah_limit or len(idx) <= 4 * leaf_size:
        ax = int(np.argmax(centers.max(axis=0) - centers.min(axis=0)))
        order = idx[np.argsort(centers[:, ax], kind="stable")]
        half = len(idx) // 2
        return ax, order[:half], order[half:]
    best = (np.inf, 0, None, 0)
    n = len(idx)
    for ax in range(3):
        order = np.argsort(centers[:, ax], kind="stable")
        l, h = lo[idx][order], hi[idx][order]
        left = _surface_area(np.minimum.accumulate(l, axis=0), np.maximum.accumulate(h, axis=0))[:-1]
        right = _surface_area(np.minimum.accumulate(l[::-1], axis=0),
                              np.maximum.accumulate(h[::-1], axis=0))[::-1][1:]
        k = np.arange(1, n)
        cost = left * k + right * (n - k)
        j = int(np.argmin(cost))
        if cost[j] < best[0]:
            best = (cost[j], ax, order, j + 1)
    _, ax, order, cut = best
    return ax, idx[order[:cut]], idx[order[cut:]]



def build_hierarchy(prims, lo, hi, alone, leaf_size, sah_limit) -> dict:
    """The hierarchy's arrays (node_lo, node_hi, node_left, node_right, node_first, node_count,
    node_axis, order) over boxes lo, hi of rows ``prims``."""
    node_lo, node_hi, left, right, first, count, axis, order = [], [], [], [], [], [], [], []

    def build(idx):
        j = len(node_lo)
        node_lo.append(lo[idx].min(axis=0)); node_hi.append(hi[idx].max(axis=0))
        left.append(-1); right.append(-1); first.append(0); count.append(0); axis.append(0)
        if len(idx) <= leaf_size and (len(idx) == 1 or not alone[idx].any()):
            first[j], count[j] = len(order), len(idx)
            order.extend(prims[idx])
            return j
        ax, below, above = _split(idx, lo, hi, leaf_size, sah_limit)
        axis[j] = ax
        left[j] = build(below)
        right[j] = build(above)
        return j

    if len(prims):
        build(np.arange(len(prims)))
    i8 = lambda v: np.array(v, dtype=np.int64)
    return {"node_lo": np.array(node_lo).reshape(-1, 3), "node_hi": np.array(node_hi).reshape(-1, 3),
            "node_left": i8(left), "node_right": i8(right), "node_first": i8(first), "node_count": i8(count),
            "node_axis": i8(axis), "order": i8(order)}
