"""The tables POV-Ray's noise reads, built as POV-Ray builds them at start-up.

Generators 1 and 2 read :func:`tables` (a value and gradient per lattice corner, from
``data/noise_rtable.txt``, POV-Ray's numbers, and a 4096-entry hash shuffled by POV-Ray's
linear congruential generator); generator 3 (Perlin's) reads :func:`perlin_tables` (random
unit gradients on a 2048 lattice and their permutation, from the same generator).  The
kernels' noise (``kernels/noise.py``) is the one reader of both.
"""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np

TABLE_FILE = Path(__file__).resolve().parent.parent / "data" / "noise_rtable.txt"
PERLIN_SIZE = 2048          # generator 3's lattice


def _lcg(s: int) -> int:
    """POV-Ray's random number generator's next state."""
    return (s * 1812433253 + 12345) & 0xFFFFFFFF


@lru_cache(maxsize=None)
def tables():
    """(values E[267], hash H[8192]) of generators 1 and 2."""
    rows = [line.split() for line in TABLE_FILE.read_text().splitlines() if line and not line.startswith("#")]
    values = np.array([float(v) for _, v in rows])
    h = list(range(4096))
    s = 0
    for i in range(4095, -1, -1):
        s = _lcg(s)
        j = ((s >> 16) & 0x7FFF) % 4096
        h[i], h[j] = h[j], h[i]
    return values, np.array(h + h, dtype=np.int64)


@lru_cache(maxsize=None)
def perlin_tables():
    """(gradients G[4098, 3], permutation P[4098]) of generator 3."""
    n = PERLIN_SIZE
    s = 1
    grads = []
    for _ in range(n):
        while True:
            v = []
            for _ in range(3):
                s = _lcg(s)
                v.append((((s >> 16) & 0x7FFF) % (n << 1) - n) / n)
            ss = v[0] ** 2 + v[1] ** 2 + v[2] ** 2
            if 1e-5 <= ss <= 1.0:
                break
        r = 1.0 / np.sqrt(ss)
        grads.append([c * r for c in v])
    perm = list(range(n)) + [0] * (n + 2)
    i = n
    while i > 0:
        k = perm[i]
        s = _lcg(s)
        j = ((s >> 16) & 0x7FFF) % n
        perm[i] = perm[j]
        perm[j] = k
        i -= 2
    grads = grads + [None] * (n + 2)
    for i in range(n + 2):
        perm[n + i] = perm[i]
        grads[n + i] = grads[i]
    return np.array(grads, dtype=np.float64), np.array(perm, dtype=np.int64)
