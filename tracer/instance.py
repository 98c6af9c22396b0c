"""Instancing by ray transformation: one stored object, many placements.

An ``Instance`` holds a reference to a shared node and its own transform.
Rays are carried into the shared node's space by the inverse transform, the
shared node answers there, and normals come back by the inverse transpose.
Nothing is copied, so memory grows with unique geometry only.
"""
from __future__ import annotations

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

    def local_intervals(self, o, d):
        return self.target.intervals(o, d)

    def hit(self, o, d, tmin, tmax) -> Hit:
        lo, ld = self.to_local(o, d)
        h = self.target.hit(lo, ld, tmin, tmax)
        if h.found.any():
            h.normal = self.normal_to_parent(h.normal)
        self.resolve_texture(h.texture, h.ppoint, o, d, h.t)
        return h
