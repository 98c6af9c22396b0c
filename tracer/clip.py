"""clipped_by: an object cut by other solids, keeping only the surface inside them all.

Unlike an intersection, clipping adds no surfaces: the crossings of the
clipped object that lie outside any clipping solid are simply dropped, so
the object is left open where it was cut (POV-Ray's ``clipped_by``).
Membership in a clipping solid at a crossing is read off the solid's own
interval list: inside where an odd number of its crossings come first
(flipped when the ray starts inside).
"""
from __future__ import annotations

import numpy as np

from .hit import Hit
from .intervals import Intervals, first_crossing
from .node import Node


def inside_at(clip: Intervals, t: np.ndarray) -> np.ndarray:
    """Whether parameters ``t`` (N, B) of each ray lie inside the solid ``clip``."""
    before = (clip.t[:, None, :] < t[:, :, None]).sum(axis=2)
    return clip.inside_at_start[:, None] ^ (before % 2 == 1)


class Clipped(Node):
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
        return self.target.bounds()

    def local_intervals(self, o, d) -> Intervals:
        iv = self.target.intervals(o, d)
        keep = np.isfinite(iv.t)
        for clip in self.clips:
            keep &= inside_at(clip.intervals(o, d), iv.t)
        iv.t = np.where(keep, iv.t, np.inf)
        order = np.argsort(iv.t, axis=1, kind="stable")
        take = lambda a: np.take_along_axis(a, order if a.ndim == 2 else order[..., None], axis=1)
        return Intervals(take(iv.t), iv.inside_at_start, take(iv.normal), take(iv.texture),
                         take(iv.ppoint), take(iv.leaf))

    def hit(self, o, d, tmin, tmax) -> Hit:
        lo, ld = self.to_local(o, d)
        iv = self.local_intervals(lo, ld)
        k, t = first_crossing(iv.t, tmin, tmax)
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
