"""Patterns of the point's position alone: gradient, onion, leopard."""
from __future__ import annotations

import numpy as np

from .registry import pattern


@pattern("gradient", vector=True)
def _gradient(p, pigment, gen):
    """The distance along the gradient's direction (POV-Ray normalises the vector when it parses it)."""
    direction = np.asarray(pigment.vector, dtype=np.float64)
    length = np.linalg.norm(direction)
    v = p @ (direction / length if length > 0 else direction)
    return np.where(v > 1.0, np.fmod(v, 1.0), v)


@pattern("onion")
def _onion(p, pigment, gen):
    return np.fmod(np.linalg.norm(p, axis=1), 1.0)


@pattern("leopard")
def _leopard(p, pigment, gen):
    """Spots on a cubic lattice of period 2 pi: the square of the mean of sin x, sin y and sin z."""
    return ((np.sin(p[:, 0]) + np.sin(p[:, 1]) + np.sin(p[:, 2])) / 3.0) ** 2
