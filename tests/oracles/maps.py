"""Test oracle: POV-Ray's map lookup (the entries around a pattern value, and the blend) in numpy.

This was tracer/patterns/maps.py's numpy reading before the kernels' lookup
(tracer/compiled/kernels/maps.py) became the only one the tracer runs;
tests/test_patterns.py checks the kernels against it to the bit.
"""
import numpy as np


def blend_entries(v, value):
    """(prev, cur, frac) of each pattern value in the map with entries at ``v`` (sorted)."""
    # the first entry at or above the value ("Cur") and the one before it ("Prev")
    cur = np.searchsorted(v, value, side="left")
    cur = np.clip(cur, 0, len(v) - 1)
    exact = v[cur] == value
    prev = np.where(exact | (cur == 0), cur, cur - 1)
    above = value >= v[-1]
    cur = np.where(above, len(v) - 1, cur)
    prev = np.where(above, len(v) - 1, prev)
    span = v[cur] - v[prev]
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = np.where(span > 0, (value - v[prev]) / span, 0.0)
    return prev, cur, frac


def color_map(v, colors, value):
    """The colours (N, 5) of pattern values through a colour map."""
    prev, cur, frac = blend_entries(v, value)
    return colors[prev] + frac[:, None] * (colors[cur] - colors[prev])
