"""clipped_by and bounded_by: an object limited by other solids.

**clipped_by** cuts an object by other solids, keeping only the surface inside them all.

Unlike an intersection, clipping adds no surfaces: the crossings of the
clipped object that lie outside any clipping solid are simply dropped, so
the object is left open where it was cut (POV-Ray's ``clipped_by``).
Membership in a clipping solid at a crossing is read off the solid's own
interval list: inside where an odd number of its crossings come first
(flipped when the ray starts inside).

**bounded_by** only culls rays: an object bounded by solids is seen by a ray
only if the ray meets every bounding solid in front of its origin (crosses it
at t > 0 or starts inside it), as POV-Ray tests its bounds; where it is seen,
all of it is.  A bound that encloses its object changes no pixel; it narrows
the object's box, which is what a polynomial surface needs to be bounded at all.
"""
from __future__ import annotations

import numpy as np

from .csg import Union
from .hit import Hit
from .instance import Instance
from .intervals import Intervals, first_crossing
from .node import Node, transformed_boxes
from .shapes import Box, Sphere


def inside_at(clip: Intervals, t: np.ndarray) -> np.ndarray:
    """Whether parameters ``t`` (N, B) of each ray lie inside the solid ``clip``."""
    before = (clip.t[:, None, :] < t[:, :, None]).sum(axis=2)
    return clip.inside_at_start[:, None] ^ (before % 2 == 1)


def overlap(boxes, start=None):
    """The overlap of ``start`` and the ``boxes`` (None: unbounded, left out); None if all are."""
    for box in boxes:
        if box is not None:
            start = box if start is None else (np.maximum(start[0], box[0]), np.minimum(start[1], box[1]))
    return start


def narrowed(bounds, solids):
    """The box ``bounds`` (None: unbounded) cut down to the boxes of the (not inverted) ``solids``."""
    return overlap((None if solid.inverse else solid.bounds() for solid in solids), bounds)


def meets_in_front(solid: Intervals) -> np.ndarray:
    """Whether each ray meets the solid at t > 0: starts inside it or crosses it ahead."""
    starts_inside = inside_at(solid, np.zeros((len(solid.t), 1)))[:, 0]
    return starts_inside | (np.isfinite(solid.t) & (solid.t > 0)).any(axis=1)


def clipped(target: Node, clips, **kw) -> Node:
    """``target`` clipped by ``clips``.  A union is clipped member by member, so that it keeps
    its members' inner surfaces as POV-Ray's clipped unions do (the clips carried into the
    union's space).  Clipping a bounded object clips what it bounds (culling rays and
    dropping crossings commute)."""
    if type(target) is Bounded:
        into_bounded = target.transform.inverted()
        target.__dict__.setdefault("unclipped", target.target)
        target.target = clipped(target.target, [c.clone().transformed(into_bounded) for c in clips], **kw)
        return target
    if type(target) is Union and target.items and not target.inverse:
        # (an inverted union keeps no inner surfaces, POV-Ray's being an intersection: clipped whole)
        into_union = target.transform.inverted()
        target.__dict__.setdefault("unclipped", list(target.items))
        target.items = [clipped(item, [c.clone().transformed(into_union) for c in clips], **kw)
                        for item in target.items]
        target.forget_layout()
        # the clips of the whole, in its space: its box is POV-Ray's (tracer/parser_boxes.py)
        whole = [c.clone().transformed(into_union) for c in clips]
        target.whole_clips = getattr(target, "whole_clips", []) + whole
        return target
    return Clipped(target, clips, **kw)


def _unclipped(node: Node) -> Node:
    """``node`` as it was before ``clipped`` clipped it member by member (a union's members, a bounded
    object's target, restored)."""
    before = node.__dict__.pop("unclipped", None)
    if before is None:
        return node
    if type(node) is Bounded:
        node.target = _unclipped(before)
    else:
        node.items = [_unclipped(item) for item in before]
        node.forget_layout()
        node.__dict__.pop("whole_clips", None)
    return node


def inverted(node: Node) -> Node:
    """``node`` with ``inverse`` applied as POV-Ray applies it: to the object, never to its clipped_by,
    so a clipped object's target is inverted (inside: inside every clip and outside the target); a
    union clipped member by member is clipped whole again, inverted (POV-Ray's inverted union is an
    intersection of its inverted members, without inner surfaces).  ``object { Declared inverse }``
    is POV-Ray's copy of the declared object inverted, so its clips stay as they are too: the
    placement's own copy of the declared object is inverted (the declared one may be placed again)."""
    if isinstance(node, Instance) and _holds_clips(node.target):
        node.target = inverted(_own_copy(node.target))
        return node
    if isinstance(node, Clipped):
        node.target = inverted(node.target)
        return node
    whole = getattr(node, "whole_clips", None)
    if type(node) is Union and whole:
        clips = [c.clone().transformed(node.transform) for c in whole]
        node = _unclipped(node)
        node.inverse = not node.inverse
        return Clipped(node, clips, origin=node.origin)
    node.inverse = not node.inverse
    return node


def _holds_clips(node: Node) -> bool:
    """Whether ``node`` (through placements of declared objects) is clipped: inverting it inverts
    what it clips, not the whole."""
    while isinstance(node, Instance):
        node = node.target
    return isinstance(node, Clipped) or (type(node) is Union and bool(getattr(node, "whole_clips", None)))


def _own_copy(node: Node) -> Node:
    """A copy of ``node`` that ``inverted`` may change without changing ``node``: the chain of
    placements and clips copied down to the object they clip."""
    out = node.clone()
    if isinstance(node, Clipped) or isinstance(node, Instance) and _holds_clips(node):
        out.target = _own_copy(node.target)
    return out


class Limited(Node):
    """An object limited by other solids: its first crossing read off its own interval list."""

    def hit(self, o, d, tmin, tmax) -> Hit:
        lo, ld = self.to_local(o, d)
        iv = self.local_intervals(lo, ld)
        k, t = first_crossing(iv.visible_t(), tmin, tmax)
        h = Hit.miss(len(t))
        found = np.isfinite(t)
        if found.any():
            rows = np.nonzero(found)[0]
            h.t[rows] = t[rows]
            h.normal[rows] = self.normal_to_parent(iv.normal[rows, k[rows]])
            h.texture[rows] = iv.texture[rows, k[rows]]
            h.ppoint[rows] = iv.ppoint[rows, k[rows]]
            h.leaf[rows] = iv.leaf[rows, k[rows]]
        self.resolve_texture(h.texture, h.ppoint, o, d, h.t)
        return h


class Clipped(Limited):
    def __init__(self, target: Node, clips, **kw):
        super().__init__(**kw)
        self.target = target
        self.clips = list(clips)

    def children(self):
        return [self.target] + self.clips

    @property
    def name(self):
        return f"clipped({self.target.name})"

    def local_bounds(self):
        return narrowed(self.target.bounds(), self.clips)

    def local_intervals(self, o, d) -> Intervals:
        iv = self.target.intervals(o, d)
        keep = np.isfinite(iv.t)
        for clip in self.clips:
            keep &= inside_at(clip.intervals(o, d), iv.t)
        return kept_crossings(iv, keep)


def kept_crossings(iv: Intervals, keep) -> Intervals:
    """``iv`` with only the crossings ``keep`` (N, K) marks, in order along each ray (the others
    moved to the end at infinity); whether the rays start inside stays the target's."""
    iv.t = np.where(keep, iv.t, np.inf)
    order = np.argsort(iv.t, axis=1, kind="stable")
    take = lambda a: np.take_along_axis(a, order if a.ndim == 2 else order[..., None], axis=1)
    return Intervals(take(iv.t), iv.inside_at_start, take(iv.normal), take(iv.texture),
                     take(iv.ppoint), take(iv.leaf))


class Bounded(Limited):
    """An object seen only by the rays that meet all its bounding solids and its box (``bounded_by``).

    The box is POV-Ray's: in the space the object is placed in, the overlap of the solids'
    boxes where that is smaller than the object's own box (an unbounded object's always).
    POV-Ray drops the solids of a top-level object that is cheap to intersect and keeps the
    box (:meth:`box_only`).  The box is settled when first needed, with the transforms
    the object has by then.
    """

    def __init__(self, target: Node, bounds, **kw):
        super().__init__(**kw)
        self.target = target
        self.solids = list(bounds)
        self._box = None            # (placed box or None, its solid in our own space)

    def _settle(self):
        if self._box is None:
            own = placed_box(self.target, self.transform)
            box = overlap(placed_box(solid, self.transform) for solid in self.solids)
            if box is not None and (own is None or _volume(box) < _volume(own)):
                self._box = (box, [Box(*box).transformed(self.transform.inverted())])
            else:
                self._box = (None, [])
        return self._box

    def box_only(self):
        """Cull by the box alone (POV-Ray's "unnecessary bounding object removed")."""
        self._settle()
        self.solids = []
        return self

    def culling_solids(self) -> list:
        """The solids a ray must meet: the bounds, and the box where it is the bounds'."""
        return self.solids + self._settle()[1]

    def children(self):
        return [self.target] + self.solids

    @property
    def name(self):
        return f"bounded({self.target.name})"

    def local_bounds(self):
        return self.target.bounds()

    def bounds(self):
        box = self._settle()[0]
        return box if box is not None else super().bounds()

    def seen_by(self, o, d) -> np.ndarray:
        """Which rays (in our own space) meet every culling solid in front of them."""
        seen = np.ones(len(o), dtype=bool)
        for solid in self.culling_solids():
            seen &= meets_in_front(solid.intervals(o, d))
        return seen

    def local_intervals(self, o, d) -> Intervals:
        iv = self.target.intervals(o, d)
        seen = self.seen_by(o, d)
        iv.t = np.where(seen[:, None], iv.t, np.inf)
        iv.inside_at_start = iv.inside_at_start & seen
        return iv

    def hit(self, o, d, tmin, tmax) -> Hit:
        """The target's own nearest hit (a union's inner surfaces kept), for the rays that see it."""
        lo, ld = self.to_local(o, d)
        h = self.target.hit(lo, ld, tmin, tmax)
        unseen = ~self.seen_by(lo, ld)
        h.t[unseen], h.leaf[unseen], h.texture[unseen], h.normal[unseen] = np.inf, -1, -1, 0.0
        if h.found.any():
            h.normal = self.normal_to_parent(h.normal)
        self.resolve_texture(h.texture, h.ppoint, o, d, h.t)
        return h


def placed_box(node: Node, placement) -> tuple | None:
    """The box of ``node`` placed by its own transform and then ``placement`` (POV-Ray's: a
    sphere left round gets its exact box); None when unbounded."""
    local = None if node.inverse else node.local_bounds()
    if local is None:
        return None
    m = node.transform.then(placement).matrix
    if isinstance(node, Sphere):
        lin = m[:3, :3]
        g = lin.T @ lin
        s2 = np.trace(g) / 3.0
        if np.abs(g - s2 * np.eye(3)).max() <= 1e-12 * s2:
            r = np.sqrt(s2)
            return m[:3, 3] - r, m[:3, 3] + r
    lo, hi = transformed_boxes(np.array([local]), m[None])
    return lo[0], hi[0]


def _volume(box) -> float:
    return float(np.prod(np.maximum(box[1] - box[0], 0.0)))
