"""POV-Ray's random number per integer cell: the cellular patterns' source of randomness.

cells, crackle (and POV-Ray's other cell-based patterns) give each unit cube
of space, named by its integer corner (ix, iy, iz), numbers that look random
but are the same at every run:

* the cell is hashed to an index in 0..4095 with the noise's hash table
  (``tracer.noise.tables``, POV-Ray's ``Hash3d``: each coordinate's low 12
  bits are folded in turn through the table);
* the index picks numbers from a fixed sequence of 32768 doubles in [0, 1)
  (POV-Ray's ``PatternRands``), made by boost's ``mt19937`` Mersenne Twister
  with its default seed 5489 through ``uniform_real(0, 1)``: each 32-bit
  output divided by 2^32.

A cell that needs several numbers (crackle's point in the cube) reads
consecutive entries from its index.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from .. import noise

SEQUENCE_LENGTH = 32768      # POV-Ray's PatternRands holds this many numbers
MT_DEFAULT_SEED = 5489       # the seed of a default-constructed mt19937


def mt19937(seed: int, count: int) -> np.ndarray:
    """The first ``count`` 32-bit outputs of the Mersenne Twister MT19937 seeded with ``seed``.

    The standard generator (Matsumoto and Nishimura 1998) as C++'s and boost's
    ``mt19937`` define it; its 10000th output from seed 5489 is 4123659995.
    """
    n, m = 624, 397
    state = [seed & 0xFFFFFFFF]
    for i in range(1, n):
        prev = state[-1]
        state.append((1812433253 * (prev ^ (prev >> 30)) + i) & 0xFFFFFFFF)
    out = []
    while len(out) < count:
        for i in range(n):                      # the twist: a new block of 624 words
            y = (state[i] & 0x80000000) | (state[(i + 1) % n] & 0x7FFFFFFF)
            state[i] = state[(i + m) % n] ^ (y >> 1) ^ (0x9908B0DF if y & 1 else 0)
        for y in state:                         # the tempering of each word
            y ^= y >> 11
            y ^= (y << 7) & 0x9D2C5680
            y ^= (y << 15) & 0xEFC60000
            y ^= y >> 18
            out.append(y)
    return np.array(out[:count], dtype=np.uint64)


@lru_cache(maxsize=None)
def sequence() -> np.ndarray:
    """POV-Ray's 32768 pattern random numbers in [0, 1) (float64, read-only)."""
    values = mt19937(MT_DEFAULT_SEED, SEQUENCE_LENGTH).astype(np.float64) / 2.0 ** 32
    values.setflags(write=False)
    return values


def cell_hash(ix, iy, iz) -> np.ndarray:
    """POV-Ray's Hash3d of integer cells (arrays broadcast together): an index in 0..4095."""
    _, h = noise.tables()
    ix, iy, iz = (np.asarray(c, dtype=np.int64) & 0xFFF for c in (ix, iy, iz))
    return h[h[h[ix] ^ iy] ^ iz]


def random_at(index) -> np.ndarray:
    """Entries of the random sequence at integer indices (taken modulo its length, as POV-Ray does)."""
    return sequence()[np.asarray(index, dtype=np.int64) % SEQUENCE_LENGTH]
