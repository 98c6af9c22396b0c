"""Patterns made of POV-Ray's noise: bozo, spotted, bumps, dents, granite, wrinkles."""
from __future__ import annotations

import numpy as np

from .. import noise
from .registry import pattern

# bozo's default colour map (POV-Ray's): white, green, blue, red in sharp steps
BOZO_MAP = ((0.4, (1, 1, 1)), (0.4, (0, 1, 0)), (0.6, (0, 1, 0)), (0.6, (0, 0, 1)),
            (0.8, (0, 0, 1)), (0.8, (1, 0, 0)))


@pattern("bumps")
@pattern("spotted")
@pattern("bozo", default_map=BOZO_MAP)
def _noise(p, pigment, gen):
    return noise.noise(p[:, 0], p[:, 1], p[:, 2], gen)


@pattern("dents")
def _dents(p, pigment, gen):
    return noise.noise(p[:, 0], p[:, 1], p[:, 2], gen) ** 3


@pattern("granite")
def _granite(p, pigment, gen):
    total = np.zeros(len(p))
    freq = 1.0
    for _ in range(6):
        q = 4.0 * p * freq
        n = noise.noise(q[:, 0], q[:, 1], q[:, 2], gen)
        t = np.abs(0.5 - n) if gen == 1 else np.minimum(np.abs(1 - 2 * n), 0.5)
        total += t / freq
        freq *= 2.0
    return total


@pattern("wrinkles")
def _wrinkles(p, pigment, gen):
    f = lambda q: noise.noise(q[:, 0], q[:, 1], q[:, 2], gen)
    if gen == 1:
        total = f(p)
        for i in range(1, 10):
            total = total + 0.5 ** i * f(p * 2.0 ** i)
    else:
        g = lambda q: np.clip(2 * f(q) - 0.5, 0.0, 1.0)
        total = g(p)
        for i in range(1, 10):
            total = total + 0.5 ** i * g(p * 2.0 ** i)
    return total / 2.0
