"""A bounding volume hierarchy over the children of a group, traversed by ray subsets.

Each BVH node holds a box; a batch of rays visits a node, the slab test keeps
the rays whose box interval starts before their best hit so far, and only
those go on to the node's children.  The work per batch follows the rays
that can still hit something, so cost grows with depth (about log N), not N.
Unbounded children (planes) sit beside the tree and see every ray.  The tree is the one every
hierarchy of povc is built as (``box_hierarchy.build``); a subtree of plain spheres small enough
is then one leaf, its spheres intersected as one packet.
"""
from __future__ import annotations

import numpy as np

from . import box_hierarchy
from .compiled.layout import HIERARCHY_DEPTH
from .hit import Hit
from .shapes.sphere_packet import SpherePacket, packable

LEAF_SIZE = 4
# Leaves made only of spheres may hold this many, intersected as one packet.
PACKET_SIZE = 32


def slab_entry(o, inv_d, lo, hi):
    """(t_enter, t_exit) of rays against one box; t_enter > t_exit means a miss.

    ``o`` and ``inv_d`` are given by axis, (3, N), so each slab is one
    vector operation (reductions over a length-3 axis are slow in numpy).
    """
    enter, leave = None, None
    with np.errstate(invalid="ignore"):
        for k in range(3):
            ta = (lo[k] - o[k]) * inv_d[k]
            tb = (hi[k] - o[k]) * inv_d[k]
            near, far = np.fmin(ta, tb), np.fmax(ta, tb)
            # 0 * inf is nan (origin on a slab plane, zero direction): fmin/fmax skip it
            enter = near if enter is None else np.fmax(enter, near)
            leave = far if leave is None else np.fmin(leave, far)
    return np.nan_to_num(enter, nan=-np.inf), np.nan_to_num(leave, nan=np.inf)


def _leaf_items(nodes):
    """A leaf's nodes, with its plain spheres gathered into one packet."""
    spheres = [n for n in nodes if packable(n)]
    if len(spheres) < 2:
        return nodes
    return [n for n in nodes if not packable(n)] + [SpherePacket(spheres)]


class _Box:
    __slots__ = ("lo", "hi", "left", "right", "items", "axis", "item_boxes")

    def __init__(self, lo, hi, items=None, left=None, right=None, axis=0):
        self.lo, self.hi, self.items, self.left, self.right, self.axis = lo, hi, items, left, right, axis
        # a leaf of several items: each one's own box, which a ray must meet to be asked of it
        self.item_boxes = None if items is None or len(items) < 2 else [item.bounds() for item in items]


class BVH:
    def __init__(self, nodes):
        self.unbounded = []
        bounded, boxes = [], []
        for n in nodes:
            b = n.bounds()
            if b is None:
                self.unbounded.append(n)
            else:
                bounded.append(n)
                boxes.append(b)
        self.root = None
        if bounded:
            tree = box_hierarchy.build(np.array([b[0] for b in boxes]), np.array([b[1] for b in boxes]), None,
                                       LEAF_SIZE, box_hierarchy.SAH_LIMIT, HIERARCHY_DEPTH)
            self.root = _boxes(tree, 0, bounded, np.array([packable(n) for n in bounded])[tree.order])[0]

    def closest(self, o, d, tmin, tmax) -> Hit:
        """Closest hit of each ray among all nodes, in (tmin, tmax)."""
        n = len(o)
        best = Hit.miss(n)
        best.t[:] = np.inf
        limit = np.broadcast_to(np.asarray(tmax, dtype=np.float64), (n,)).copy()
        tmin = np.broadcast_to(np.asarray(tmin, dtype=np.float64), (n,))
        rows = np.arange(n)
        for node in self.unbounded:
            self._visit_leaf(node, o, d, tmin, limit, rows, best)
        if self.root is not None:
            with np.errstate(divide="ignore", over="ignore"):
                inv_d = np.ascontiguousarray((1.0 / d).T)
            self._traverse(self.root, o, d, np.ascontiguousarray(o.T), inv_d, tmin, limit, rows, best)
        return best

    def _visit_leaf(self, node, o, d, tmin, limit, rows, best):
        h = node.hit(o[rows], d[rows], tmin[rows], limit[rows])
        best.update(rows, h)
        limit[rows] = np.minimum(limit[rows], h.t)

    def _traverse(self, box, o, d, o_axes, inv_d, tmin, limit, rows, best):
        t0, t1 = slab_entry(o_axes[:, rows], inv_d[:, rows], box.lo, box.hi)
        keep = (t0 <= t1) & (t1 > tmin[rows]) & (t0 < limit[rows])
        if not keep.any():
            return
        rows = rows[keep]
        if box.items is not None:
            if box.item_boxes is None:
                self._visit_leaf(box.items[0], o, d, tmin, limit, rows, best)
                return
            # each object culled by its own box, as POV-Ray culls them (a CSG's box may be smaller
            # than its crossings reach: an intersection with a disc is bounded by the disc's box)
            for node, (lo, hi) in zip(box.items, box.item_boxes):
                with np.errstate(over="ignore"):            # (boxes as far as numbers go)
                    t0, t1 = slab_entry(o_axes[:, rows], inv_d[:, rows], lo, hi)
                meets = (t0 <= t1) & (t1 > tmin[rows]) & (t0 < limit[rows])
                if meets.any():
                    self._visit_leaf(node, o, d, tmin, limit, rows[meets], best)
            return
        # visit the nearer child first so the farther one is culled more often
        first, second = box.left, box.right
        if d[rows, box.axis].mean() < 0:
            first, second = second, first
        self._traverse(first, o, d, o_axes, inv_d, tmin, limit, rows, best)
        self._traverse(second, o, d, o_axes, inv_d, tmin, limit, rows, best)


def _boxes(tree, j, nodes, packable):
    """(the _Box of node j of ``tree``, its items' places in tree.order, whether all are packable
    spheres): a subtree of at most PACKET_SIZE such spheres becomes one leaf."""
    lo, hi = tree.node_lo[j], tree.node_hi[j]
    if tree.count[j] > 0:
        places = range(tree.first[j], tree.first[j] + tree.count[j])
        box = _Box(lo, hi, items=_leaf_items([nodes[tree.order[k]] for k in places]))
        return box, places, all(packable[k] for k in places)
    left, left_places, left_packable = _boxes(tree, tree.left[j], nodes, packable)
    right, right_places, right_packable = _boxes(tree, tree.right[j], nodes, packable)
    places = [*left_places, *right_places]
    if left_packable and right_packable and len(places) <= PACKET_SIZE:
        return _Box(lo, hi, items=_leaf_items([nodes[tree.order[k]] for k in places])), places, True
    return _Box(lo, hi, left=left, right=right, axis=int(tree.axis[j])), places, False
