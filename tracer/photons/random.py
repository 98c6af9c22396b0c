"""POV-Ray's random numbers where photons use them, so that povc shoots and samples the same photons.

The shooting task draws from a table of 32768 doubles in [0, 1) made by a Mersenne twister with
its default seed (boost's ``uniform_real``: one 32-bit draw over 2**32 each), starting at the
table's second entry; the gather radius estimate samples photons with the C library's ``rand()``
(glibc's additive feedback generator, seed 1).
"""
from __future__ import annotations

import functools

import numpy as np

TABLE_SIZE = 32768
MT_DEFAULT_SEED = 5489


@functools.cache
def shooting_table() -> np.ndarray:
    """The shooting task's table of doubles in [0, 1)."""
    words = np.random.RandomState(MT_DEFAULT_SEED).randint(0, 2 ** 32, size=TABLE_SIZE, dtype=np.uint64)
    return words.astype(np.float64) / 2.0 ** 32


class ShootingRandom:
    """The shooting task's generator: each draw is the table's next entry (it wraps around)."""

    def __init__(self):
        self.table = shooting_table()
        self.index = 0

    def next(self) -> float:
        self.index = (self.index + 1) % TABLE_SIZE
        return float(self.table[self.index])

    def take(self, count: int) -> np.ndarray:
        """The next ``count`` draws at once."""
        k = (self.index + 1 + np.arange(count)) % TABLE_SIZE
        self.index = (self.index + count) % TABLE_SIZE
        return self.table[k]


class CRandom:
    """glibc's ``rand()`` (TYPE_3: r[i] = r[i-3] + r[i-31], the first 310 outputs dropped), seeded."""

    def __init__(self, seed: int = 1):
        r = [seed & 0xFFFFFFFF]
        for i in range(1, 31):
            hi, lo = divmod(r[i - 1] if r[i - 1] < 2 ** 31 else r[i - 1] - 2 ** 32, 127773)
            word = 16807 * lo - 2836 * hi
            if word < 0:
                word += 2147483647
            r.append(word)
        r += [r[i - 31] for i in range(31, 34)]
        self.state = r
        for _ in range(310):
            self._step()

    def _step(self) -> int:
        r = self.state
        word = (r[-31] + r[-3]) & 0xFFFFFFFF
        r.append(word)
        if len(r) > 64:
            del r[:-34]
        return word >> 1

    def next(self) -> int:
        return self._step()
