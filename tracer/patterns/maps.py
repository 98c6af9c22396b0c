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
    two entries at the same value make a sharp step.  Entries written out of
    order are kept as POV-Ray searches them (``as_searched``).
    """

    def __init__(self, entries):
        entries = as_searched([(float(v), rgbft(c)) for v, c in entries])
        self.values = np.array([v for v, _ in entries])
        self.colors = np.array([c for _, c in entries])

    def __call__(self, value, points=None, surface=None):
        value = np.ascontiguousarray(value, dtype=np.float64).reshape(-1)
        out = np.empty((len(value), 5))
        compiled.get().color_map(value, self.values, np.ascontiguousarray(self.colors, dtype=np.float64), out)
        return out


def in_order(values) -> bool:
    """Whether map values are written in ascending order (equal ones allowed)."""
    return all(a <= b for a, b in zip(values, values[1:]))


def as_searched(entries):
    """Colour map entries (value, colour) in written order as sorted entries that give the colour
    POV-Ray's Search_Blend_Map finds in them: at or above the last entry's value the last colour;
    else the first entry whose value is at or above the pattern's, blended from the one written
    before it (the first entry's colour where it is the first).  Sorted entries stay as they are."""
    values = [v for v, _ in entries]
    if in_order(values):
        return entries
    colours = [np.asarray(c, np.float64) for _, c in entries]
    last = len(entries) - 1

    def line(x):
        """(colour at x, colour's slope) of the piece holding x (inside an interval of breakpoints)."""
        if x >= values[last]:
            return colours[last], colours[last] * 0.0
        i = next(k for k, v in enumerate(values) if v >= x)
        if i == 0:
            return colours[0], colours[0] * 0.0
        slope = (colours[i] - colours[i - 1]) / (values[i] - values[i - 1])
        return colours[i - 1] + (x - values[i - 1]) * slope, slope

    cuts = sorted(set(values))
    out = [(cuts[0], line(cuts[0] - 1.0)[0])]            # below every entry
    for a, b in zip(cuts, cuts[1:]):
        middle, slope = line(0.5 * (a + b))
        out += [(a, middle + (a - 0.5 * (a + b)) * slope), (b, middle + (b - 0.5 * (a + b)) * slope)]
    out.append((cuts[-1], colours[last]))               # at and above the last breakpoint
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
    the outer pattern saw, after its transforms and turbulence.  Entries stay in
    the order written: POV-Ray neither sorts nor warns, and its search
    (``blend_entries``) finds in entries out of order what it finds in them.
    """

    def __init__(self, entries):
        entries = [(float(v), p) for v, p in entries]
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
