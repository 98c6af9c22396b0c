"""The bounding hierarchy over a list of boxes: one builder for every hierarchy povc makes.

The kernel ``build_hierarchy`` (tracer/compiled/kernels/hierarchy.py) splits the boxes by the
surface area heuristic (the median of the widest axis above ``SAH_LIMIT`` boxes and for a few)
into leaves of at most ``leaf_size``, boxes marked ``alone`` in leaves of their own.  Where the
heuristic peels overlapping boxes off one by one, the tree grows deeper than a walk's stack
allows; it is then built again by median splits alone.  The flat table's hierarchy and the numpy
nodes' (tracer/bvh.py) and each mesh's (tracer/shapes/mesh.py) are all built here.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import compiled

SAH_LIMIT = 4096


class BoxHierarchy(NamedTuple):
    """Nodes in depth-first order, the root node 0: each node's box, its children (-1 for none),
    a leaf's ``first`` place in ``order`` and its ``count`` of boxes (0 for an inner node), the
    axis it was split on; ``order``: the boxes' indices as the leaves hold them."""
    node_lo: np.ndarray
    node_hi: np.ndarray
    left: np.ndarray
    right: np.ndarray
    first: np.ndarray
    count: np.ndarray
    axis: np.ndarray
    order: np.ndarray


def levels(left, right, count) -> int:
    """The levels of the hierarchy of nodes 0..count-1 (node 0 the root, -1 no child)."""
    if count == 0:
        return 0
    depth, level = 0, np.zeros(1, np.int64)
    while len(level):                       # one level of nodes at a time
        depth += 1
        below = np.concatenate((left[level], right[level]))
        level = below[below >= 0]
    return depth


def build(lo, hi, alone, leaf_size: int, sah_limit: int, deepest: int) -> BoxHierarchy:
    """The hierarchy over boxes ``lo``, ``hi`` (n, 3), fewer than ``deepest`` levels deep where
    median splits can make it so (its walker's stack: ``layout.HIERARCHY_DEPTH`` for the kernels')."""
    n = len(lo)
    if n == 0:
        empty = np.zeros(0, np.int64)
        return BoxHierarchy(np.zeros((0, 3)), np.zeros((0, 3)), *(empty,) * 6)
    lo = np.ascontiguousarray(lo, dtype=np.float64)
    hi = np.ascontiguousarray(hi, dtype=np.float64)
    alone = np.zeros(n, np.int64) if alone is None else np.ascontiguousarray(alone, dtype=np.int64)
    most = 2 * n
    node_lo, node_hi = np.empty((most, 3)), np.empty((most, 3))
    links = [np.empty(most, np.int64) for _ in range(5)]
    order, sizes = np.empty(n, np.int64), np.zeros(1, np.int64)
    for limit in (sah_limit, 0):
        compiled.get().build_hierarchy(lo, hi, alone, leaf_size, limit, node_lo, node_hi, *links, order, sizes)
        if levels(links[0], links[1], int(sizes[0])) < deepest:
            break
    k = int(sizes[0])
    return BoxHierarchy(node_lo[:k].copy(), node_hi[:k].copy(), *(a[:k].copy() for a in links), order)
