"""Constructive solid geometry on interval lists.

Each child reports its intervals along the rays; the node combines them by
its set operation and passes the result up.  A plain ``Union`` needs none of
that to find the closest hit (the nearest child hit is the answer), so its
``hit`` is a bounded search over its children; ``Merge``, ``Intersection``
and ``Difference`` find hits on their combined intervals.  As in POV-Ray
(csg.cpp), a union inside CSG keeps its members' crossings inside one another,
and a node is inverted member by member (a union inverted is the intersection
of its members inverted, an intersection the merge of them), which for a
surface without volume, never inside either way, is not the complement.
"""
from __future__ import annotations

import copy

import numpy as np

from .bvh import BVH
from .hit import Hit
from .intervals import Intervals, combine_all
from .mesh_walk import walked_intervals, walks_to_nearest
from .node import Node, parent_boxes, placed_boxes
from .shapes.julia import JuliaFractal
from .shapes.plane import Plane

# Intervals and gaps shorter than this (relative to the node's size) are
# numerical slivers, e.g. from coincident faces.
SLIVER = 1e-9

# A plane's normal is on an axis when its other components are below this (POV-Ray's EPSILON).
_AXIS_EPSILON = 1e-10


def half_space_box(plane: Plane, turned: bool = False):
    """The box of a plane's inside (parent space) where its normal lies on an axis, as POV-Ray
    bounds an intersection with it (Compute_Plane_Min_Max); None for a tilted plane.  An inverse
    plane's is the other side's: POV-Ray inverts a plane by turning its normal and distance over
    (``turned``: once more, as a difference turns the planes it subtracts)."""
    normal = plane.transform.normal(-plane.normal if plane.inverse != turned else plane.normal)
    normal = normal / np.linalg.norm(normal)
    axis = int(np.argmax(np.abs(normal)))
    if np.any(np.abs(np.delete(normal, axis)) >= _AXIS_EPSILON):
        return None
    flip = plane.inverse != turned
    if plane.transform.is_identity:
        # POV-Ray's own arithmetic, so a zero keeps its sign: it stores -distance, turning negates it
        offset = -((-plane.distance) * -1.0 if flip else -plane.distance)
    else:
        offset = float(normal @ plane.transform.point(plane.normal * plane.distance))
    lo, hi = np.full(3, -np.inf), np.full(3, np.inf)
    if normal[axis] > 0:
        hi[axis] = offset
    else:
        lo[axis] = -offset          # inside: -x < offset
    return lo, hi


def member_intervals(item, o, d, inverted: bool) -> Intervals:
    """A member's crossings as POV-Ray's CSG gets them: a mesh without inside_vector lists those of its
    walk (tracer/mesh_walk.py; inverting it changes nothing), anything else all of them."""
    if walks_to_nearest(item):
        return walked_intervals(item, o, d)
    return item.intervals(o, d, inverted)


def box_kept_inverted(node):
    """The box (lo, hi, parent space) POV-Ray 3.7 bounds ``node`` by even inverted or subtracted, for
    a julia fractal (placed, clipped or not), whose inversion is a field of its own, never the
    inverted flag that CSG's boxes read (csg.cpp, fractal.cpp); None for anything else."""
    if isinstance(node, JuliaFractal):
        return node.outline_bounds()
    if isinstance(node, CSG) or getattr(node, "target", None) is None:
        return None
    inner = box_kept_inverted(node.target)         # a placement, a clipped or bounded object
    if inner is None:
        return None
    lo, hi = placed_boxes(np.asarray(inner, dtype=np.float64).reshape(1, 2, 3), node.transform.matrix[None])
    return lo[0], hi[0]


class CSG(Node):
    operation = "union"

    def __init__(self, children, **kw):
        super().__init__(**kw)
        self.items = list(children)
        self._bvh = None

    def children(self):
        return self.items

    def forget_layout(self):
        """Drop the box and hierarchy computed from the members (after the members changed)."""
        self._bvh = None
        self.__dict__.pop("_local_bounds", None)

    def with_members(self, kept):
        """This node with the members ``kept`` instead (itself when they are its own): a shallow copy,
        its transform and flags shared, its box and hierarchy made anew."""
        if len(kept) == len(self.items) and all(k is m for k, m in zip(kept, self.items)):
            return self
        out = copy.copy(self)
        out.items = list(kept)
        out.forget_layout()
        return out

    def widen_bounds(self, lo, hi):
        """Take the box (lo, hi) of the node's space into its own: a box POV-Ray keeps wider than its
        members' (a text's, from the font's glyph headers), reported by min_extent and max_extent."""
        own = self.local_bounds()
        self._local_bounds = (np.asarray(lo, float), np.asarray(hi, float)) if own is None else (
            np.minimum(own[0], lo), np.maximum(own[1], hi))

    def local_bounds(self):
        # children are fixed once the node is built, so the box is computed once
        if not hasattr(self, "_local_bounds"):
            self._local_bounds = self._combined_bounds()
        return self._local_bounds

    def _combined_bounds(self):
        """The box of the members' boxes as POV-Ray bounds CSG: all of them for a union, their
        overlap for an intersection (the unbounded ones left out, axis-aligned planes' half-spaces
        in), the first member's for a difference (cut by any subtracted inverse member's)."""
        if not self.items:
            return None
        lo, hi = parent_boxes(self.items)
        for k, m in enumerate(self.items):
            kept = box_kept_inverted(m)
            if kept is not None:
                lo[k], hi[k] = kept
        bounded = ~(np.isnan(lo).any(axis=1) | np.isnan(hi).any(axis=1))
        if self.operation == "intersection":
            halves = [h for h in (half_space_box(m) for m in self.items if isinstance(m, Plane)) if h is not None]
            if not bounded.any():
                return None
            lo, hi = lo[bounded].max(axis=0), hi[bounded].min(axis=0)
            for half_lo, half_hi in halves:
                lo, hi = np.maximum(lo, half_lo), np.minimum(hi, half_hi)
            return (lo, hi) if np.all(lo <= hi) else None      # an empty box: POV-Ray keeps none
        if self.operation == "difference":
            if not bounded[0]:
                return None
            # a subtracted inverse solid is intersected: its box bounds the result too, and so does a
            # julia fractal's (never flagged inverted in POV-Ray)
            lo, hi = lo[0], hi[0]
            for box in (box_kept_inverted(m) or (m.outline_bounds() if m.inverse else None) for m in self.items[1:]):
                if box is not None:
                    lo, hi = np.maximum(lo, box[0]), np.minimum(hi, box[1])
            return (lo, hi) if np.all(lo <= hi) else None
        if not bounded.all():
            return None
        return lo.min(axis=0), hi.max(axis=0)

    def tolerance(self):
        b = self.local_bounds()
        size = 1.0 if b is None else float(np.max(b[1] - b[0]))
        return SLIVER * max(size, 1e-300)

    def local_intervals(self, o, d):
        return self.local_intervals_as(o, d, False)

    def local_intervals_as(self, o, d, inverted: bool):
        """The members' crossings combined as POV-Ray's CSG combines them, the node ``inverted`` as
        POV-Ray inverts it: by its members (``members_inverted``, ``joined_by``), so that a surface
        without volume, which no inverting gives an inside, is taken as POV-Ray takes it (a union of
        triangles inverted is never inside and has no crossing).  A plain union keeps its members'
        crossings inside one another (``combine``'s ``keep_inner``)."""
        return self.combined(o, d, inverted, self.tolerance())

    def combined(self, o, d, inverted: bool, tolerance: float) -> Intervals:
        """``local_intervals_as`` with slivers shorter than ``tolerance`` removed (0: none, as
        ``povc ray`` shows what the node's own tolerance removed)."""
        if not self.items:          # an empty solid (a radius-0 sphere): no crossing, never inside
            empty = Intervals.empty(len(o))
            return empty.inverted() if inverted else empty
        parts = [member_intervals(c, o, d, flip) for c, flip in zip(self.items, self.members_inverted(inverted))]
        return combine_all(self.joined_by(inverted), parts, tolerance,
                           keep_inner=type(self) is Union and not inverted)

    def members_inverted(self, inverted: bool) -> list[bool]:
        """Whether each member is asked inverted (once more than it is) when the node is asked
        ``inverted``: all of them with the node; a difference's subtracted members the other way."""
        flips = [inverted] * len(self.items)
        if self.operation == "difference":
            flips[1:] = [not inverted] * (len(flips) - 1)
        return flips

    def joined_by(self, inverted: bool) -> str:
        """The operation that joins the members' crossings (``intervals.combine``) when the node is
        asked ``inverted``: POV-Ray's union and merge inverted are the intersection of their members
        inverted, its intersection (a difference is one, of the first and the rest inverted) the
        merge of them."""
        joins = "union" if self.operation == "union" else "intersection"
        if inverted:
            joins = "intersection" if joins == "union" else "union"
        return joins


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


class EmptySolid(Union):
    """No surface and no inside, its box the point it shrank to: POV-Ray's sphere of radius 0
    (culling by its box hides what it bounds, as POV-Ray's does)."""

    def __init__(self, point, **kw):
        super().__init__([], **kw)
        self.point = np.asarray(point, dtype=np.float64)

    def local_bounds(self):
        return self.point.copy(), self.point.copy()


class Merge(CSG):
    """A union without the inner surfaces."""
    operation = "union"


class Intersection(CSG):
    operation = "intersection"


class Difference(CSG):
    """The first child minus all the others."""
    operation = "difference"
