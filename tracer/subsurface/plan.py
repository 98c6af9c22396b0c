"""A tile's subsurface shadings in POV-Ray's order (``tracer/ray_order.py``), learnt by tracing the
tile once: where each shading's diffuse directions and random depths start in their tables.

POV-Ray hands its numbers out as it shades, one pixel's ray tree after another; the batched
integrator shades a tile's camera hits first, then their mirrored rays' hits, and so on.  Each
shading takes ``samples_diffuse`` directions, and ``3 * samples_single`` random depths where the
eye's ray refracts into the surface: so the first trace records each shading's place in the order
and whether it refracts, and the second, shading in the same sequence of calls, takes the numbers
POV-Ray's shading at that place took.
"""
from __future__ import annotations

import numpy as np


class ShadingPlan:
    """The depth-0 shadings of one tile: recorded while ``counting``, then replayed."""

    def __init__(self):
        self.counting = True
        self.keys, self.layers, self.refracts = [], [], []
        self.direction_starts = self.double_starts = None
        self.taken = 0

    def record(self, keys, layer: int, refracts) -> None:
        """A call shading hits at places ``keys`` (layer ``layer``), which refract the eye's ray where ``refracts``."""
        self.keys.append(np.asarray(keys, np.int64))
        self.layers.append(np.full(len(keys), layer, np.int64))
        self.refracts.append(np.asarray(refracts, bool))

    def settle(self, direction_next: int, double_next: int, per_direction: int, per_double: int, size: int):
        """Fix each recorded shading's starts, the tables' next numbers being ``direction_next`` and
        ``double_next``; returns the counts of each kind the tile takes."""
        self.counting = False
        if not self.keys:
            self.direction_starts = self.double_starts = np.zeros(0, np.int64)
            return 0, 0
        keys, layers, refracts = (np.concatenate(x) for x in (self.keys, self.layers, self.refracts))
        calls = np.arange(len(keys))
        # POV-Ray's order: by place in the trees, then layer, then (several entries of one ray) as called
        order = np.lexsort((calls, layers, keys))
        rank = np.empty(len(keys), np.int64)
        rank[order] = np.arange(len(keys))
        before = np.concatenate([[0], np.cumsum(refracts[order])])[:-1]       # refracting shadings before each
        self.direction_starts = (direction_next + per_direction * rank) % size
        self.double_starts = (double_next + per_double * before[rank]) % size
        return per_direction * len(keys), per_double * int(refracts.sum())

    def take(self, count: int):
        """The starts (directions, depths) of the next ``count`` shadings, in the sequence they were recorded."""
        k = slice(self.taken, self.taken + count)
        self.taken += count
        return self.direction_starts[k], self.double_starts[k]
