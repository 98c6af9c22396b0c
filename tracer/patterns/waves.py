"""Wave types: how a pattern's value in [0, 1] is shaped before the map (``ramp_wave`` ...)."""
from __future__ import annotations

import numpy as np


def cycloidal(v):
    """sin(2 pi v) on the fraction of v, as POV-Ray computes it (odd in v).

    POV-Ray writes the fraction times 50000 through a cast to double and back: no rounding."""
    frac = lambda a: a - np.floor(a)
    return np.where(v >= 0, np.sin(frac(v) * 2 * np.pi), -np.sin(frac(-v) * 2 * np.pi))


def triangle_wave(v):
    offset = np.where(v >= 0, v - np.floor(v), v + 1.0 + np.floor(np.abs(v)))
    return np.where(offset >= 0.5, 2.0 * (1.0 - offset), 2.0 * offset)


# wave name (the SDL keyword without "_wave") -> f(value, exponent); the exponent is poly_wave's
WAVES = {
    "ramp": lambda v, e: v,
    "triangle": lambda v, e: triangle_wave(v),
    "sine": lambda v, e: (1.0 + cycloidal(v)) * 0.5,
    "scallop": lambda v, e: np.abs(cycloidal(v * 0.5)),
    "cubic": lambda v, e: v * v * (-2.0 * v + 3.0),
    "poly": lambda v, e: np.power(v, e),
}
