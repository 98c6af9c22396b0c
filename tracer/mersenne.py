"""POV-Ray's random doubles in [0, 1): boost's mt19937 with its default seed (5489), each 32-bit
word over 2^32, the first one dropped (POV-Ray's "legacy fix").  Focal blur draws them one by one;
subsurface light transport cycles through a table of the first 32767 (``tracer/subsurface``)."""
from __future__ import annotations

import functools

import numpy as np


def uniform_doubles():
    """The doubles, one after another, without end."""
    words = np.random.MT19937()
    words._legacy_seeding(5489)
    words.random_raw(1)
    while True:
        yield from (words.random_raw(256) / 4294967296.0).tolist()


@functools.lru_cache(maxsize=None)
def table(count: int) -> np.ndarray:
    """POV-Ray's precomputed table of ``count`` doubles (``GetRandomDoubleGenerator(0, 1, count)``),
    in the order its generator hands them out: the table's entry 0 (its legacy fix drops it) comes
    last, after entries 1 .. count-1."""
    words = np.random.MT19937()
    words._legacy_seeding(5489)
    values = words.random_raw(count) / 4294967296.0
    return np.roll(values, -1)
