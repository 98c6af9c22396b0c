"""The function pattern: ``pigment { function { EXPR } color_map { ... } }``.

The pattern's value is a float function of the point (``pigment.function``,
any callable of x, y, z arrays: a compiled ``tracer.functions.Function``).
POV-Ray takes the value as it is, except that a value above 1 keeps only its
fraction (1 itself stays 1, 2.5 becomes 0.5); then, as for every pattern,
frequency and phase, negatives wrapped into [0, 1), the wave, the map.
"""
from __future__ import annotations

import numpy as np

from .registry import pattern


@pattern("function", params={"function": None})
def _function(p, pigment, gen):
    if pigment.function is None:
        raise ValueError("a function pattern needs its function")
    value = np.asarray(pigment.function(p[:, 0], p[:, 1], p[:, 2]), dtype=np.float64)
    value = np.broadcast_to(value, (len(p),))
    return np.where(value > 1.0, np.fmod(value, 1.0), value)
