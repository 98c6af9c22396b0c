"""Constructive solid geometry on interval lists.

Each child reports its intervals along the rays; the node combines them by
its set operation and passes the result up.  A plain ``Union`` needs none of
that to find the closest hit (the nearest child hit is the answer), so its
``hit`` is a bounded search over its children; ``Merge``, ``Intersection``
and ``Difference`` find hits on their combined intervals.
"""
from __future__ import annotations

import numpy as np

from .bvh import BVH
from .hit import Hit
from .intervals import combine_all
from .node import Node

# Intervals and gaps shorter than this (relative to the node's size) are
# numerical slivers, e.g. from coincident faces.
SLIVER = 1e-9


class CSG(Node):
    operation = "union"

    def __init__(self, children, **kw):
        super().__init__(**kw)
        self.items = list(children)
        self._bvh = None

    def children(self):
        return self.items

    def local_bounds(self):
        # children are fixed once the node is built, so the box is computed once
        if not hasattr(self, "_local_bounds"):
            self._local_bounds = self._combined_bounds()
        return self._local_bounds

    def _combined_bounds(self):
        boxes = [c.bounds() for c in self.items]
        if self.operation == "intersection":
            finite = [b for b in boxes if b is not None]
            if not finite:
                return None
            return np.max([b[0] for b in finite], axis=0), np.min([b[1] for b in finite], axis=0)
        if self.operation == "difference":
            return boxes[0] if boxes else None
        if any(b is None for b in boxes) or not boxes:
            return None
        return np.min([b[0] for b in boxes], axis=0), np.max([b[1] for b in boxes], axis=0)

    def tolerance(self):
        b = self.local_bounds()
        size = 1.0 if b is None else float(np.max(b[1] - b[0]))
        return SLIVER * max(size, 1e-300)

    def local_intervals(self, o, d):
        parts = [c.intervals(o, d) for c in self.items]
        return combine_all(self.operation, parts, self.tolerance())


class Union(CSG):
    """A union keeps every child's surface; its nearest hit is the nearest child's."""
    operation = "union"

    @property
    def bvh(self) -> BVH:
        if self._bvh is None:
            self._bvh = BVH(self.items)
        return self._bvh

    def hit(self, o, d, tmin, tmax) -> Hit:
        lo, ld = self.to_local(o, d)
        h = self.bvh.closest(lo, ld, tmin, tmax)
        if h.found.any():
            h.normal = self.normal_to_parent(h.normal)
        self.resolve_texture(h.texture, h.ppoint, o, d, h.t)
        return h


class Merge(CSG):
    """A union without the inner surfaces."""
    operation = "union"


class Intersection(CSG):
    operation = "intersection"


class Difference(CSG):
    """The first child minus all the others."""
    operation = "difference"
