"""Patterns of the point's position alone: gradient, onion."""
from __future__ import annotations

import numpy as np

from .registry import pattern


@pattern("gradient", vector=True)
def _gradient(p, pigment, gen):
    v = p @ np.asarray(pigment.vector, dtype=np.float64)
    return np.where(v > 1.0, np.fmod(v, 1.0), v)


@pattern("onion")
def _onion(p, pigment, gen):
    return np.fmod(np.linalg.norm(p, axis=1), 1.0)
