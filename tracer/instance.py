"""Instancing by ray transformation: one stored object, many placements.

An ``Instance`` holds a reference to a shared node and its own transform.
Rays are carried into the shared node's space by the inverse transform, the
shared node answers there, and normals come back by the inverse transpose.
Nothing is copied, so memory grows with unique geometry only.
"""
from __future__ import annotations

from .csg import member_intervals
from .hit import Hit
from .node import Node


class Instance(Node):
    def __init__(self, target: Node, **kw):
        super().__init__(**kw)
        self.target = target

    def children(self):
        return [self.target]

    @property
    def name(self):
        return f"object({self.target.name})"

    def local_bounds(self):
        return self.target.bounds()

    @property
    def has_inside(self) -> bool:
        """The placed object's (a declared mesh without inside_vector has none)."""
        return self.target.has_inside

    def local_intervals(self, o, d):
        return self.target.intervals(o, d)

    def local_intervals_as(self, o, d, inverted: bool):
        # the placed object inverted as it is inverted (a union by its members), a mesh's crossings
        # those of its walk, as in CSG (tracer/csg.py)
        return member_intervals(self.target, o, d, inverted)

    def hit(self, o, d, tmin, tmax) -> Hit:
        lo, ld = self.to_local(o, d)
        h = self.target.hit(lo, ld, tmin, tmax)
        if h.found.any():
            h.normal = self.normal_to_parent(h.normal)
        self.resolve_texture(h.texture, h.ppoint, o, d, h.t)
        return h
