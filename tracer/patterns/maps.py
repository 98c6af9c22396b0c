"""Colour and pigment maps: what a pattern's value in [0, 1] turns into.

The default map of every pattern is :data:`GRAY_MAP`; a pattern with its own
default (bozo, marble, ...) keeps it beside its function and names it when it
is registered (``tracer/patterns/registry.py``).
"""
from __future__ import annotations

import numpy as np

from .. import compiled
from .colors import rgbft
from .surface import rows_of

# black at 0 to white at 1: POV-Ray's map for a pattern without a default of its own
GRAY_MAP = ((0.0, (0, 0, 0)), (1.0, (1, 1, 1)))


class ColorMap:
    """Colours at pattern values, blended linearly in between (POV-Ray's colour_map).

    Below the first entry the first colour holds, above the last the last;
    two entries at the same value make a sharp step.
    """

    def __init__(self, entries):
        entries = sorted(((float(v), rgbft(c)) for v, c in entries), key=lambda e: e[0])
        self.values = np.array([v for v, _ in entries])
        self.colors = np.array([c for _, c in entries])

    def __call__(self, value, points=None, surface=None):
        value = np.ascontiguousarray(value, dtype=np.float64).reshape(-1)
        out = np.empty((len(value), 5))
        compiled.get().color_map(value, self.values, np.ascontiguousarray(self.colors, dtype=np.float64), out)
        return out


def blend_entries(v, value):
    """For each pattern value, the map entries around it (POV-Ray's Prev and Cur) and the blend
    (the kernels' lookup, ``kernels/maps.py``): (prev, cur, frac), each of the values' shape."""
    value = np.asarray(value, dtype=np.float64)
    flat = np.ascontiguousarray(value).reshape(-1)
    prev, cur, frac = np.empty(len(flat), np.int64), np.empty(len(flat), np.int64), np.empty(len(flat))
    compiled.get().map_entries(flat, np.ascontiguousarray(v, dtype=np.float64), prev, cur, frac)
    return prev.reshape(value.shape), cur.reshape(value.shape), frac.reshape(value.shape)


class PigmentMap:
    """Whole pigments at pattern values, blended in between (POV-Ray's pigment_map).

    Each entry's pigment is evaluated (with its own transforms) at the point
    the outer pattern saw, after its transforms and turbulence.
    """

    def __init__(self, entries):
        entries = sorted(((float(v), p) for v, p in entries), key=lambda e: e[0])
        self.values = np.array([v for v, _ in entries])
        self.pigments = [p for _, p in entries]

    @property
    def colors(self):
        return [c for p in self.pigments for c in p.colours()]

    def __call__(self, value, points, surface=None):
        prev, cur, frac = blend_entries(self.values, value)
        out = np.zeros((len(value), 5))
        for k, pigment in enumerate(self.pigments):
            rows = np.nonzero((prev == k) | (cur == k))[0]
            if not len(rows):
                continue
            # each point's share of this entry: 1 - frac as the entry below it, frac as the one above
            share = np.where(prev[rows] == k, 1.0 - frac[rows], 0.0) + np.where(cur[rows] == k, frac[rows], 0.0)
            out[rows] += pigment.colors(points[rows], rows_of(surface, rows)) * share[:, None]
        return out
