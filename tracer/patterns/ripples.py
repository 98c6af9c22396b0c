"""ripples and waves: concentric sine waves around POV-Ray's fixed wave sources.

POV-Ray places ``number_of_waves`` sources (``global_settings``, 10 by
default) at start-up: source i is the unit vector along DNoise(<i, 0, 0>),
and each has a frequency drawn from the LCG that also shuffles the noise's
hash table, started at -560851967: (((s >> 16) & 0x7FFF) * 0.000030518509476)
+ 0.01.  ripples sums the sine of each source's distance (times the
pattern's frequency, plus its phase); waves weights each source by its own
frequency.  The same sources drive the ``ripples`` and ``waves`` normals
(``tracer/normal_patterns.py``).
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from .. import noise
from .pigments import single
from .registry import pattern
from .waves import cycloidal

DEFAULT_NUMBER_OF_WAVES = 10
FREQUENCY_SEED = -560851967


class _WaveSettings:
    """The scene-wide number of wave sources (``global_settings { number_of_waves N }``), set per render."""
    count = DEFAULT_NUMBER_OF_WAVES


settings = _WaveSettings()


@lru_cache(maxsize=None)
def wave_sources(count: int) -> tuple:
    """(unit source positions (count, 3), their frequencies (count,)) as POV-Ray makes them."""
    i = np.arange(count, dtype=np.float64)
    d = noise.dnoise(i, np.zeros(count), np.zeros(count))
    length = np.linalg.norm(d, axis=1)
    sources = d / np.where(length > 0, length, 1.0)[:, None]
    frequencies = np.empty(count)
    s = FREQUENCY_SEED & 0xFFFFFFFF
    for k in range(count):
        s = noise._lcg(s)
        frequencies[k] = ((s >> 16) & 0x7FFF) * 0.000030518509476 + 0.01
    sources.setflags(write=False)
    frequencies.setflags(write=False)
    return sources, frequencies


def source_offsets(p):
    """For each wave source: (offsets p - source (count, N, 3), distances (count, N), 1 where 0), and the frequencies."""
    sources, frequencies = wave_sources(int(settings.count))
    offsets = p[None, :, :] - sources[:, None, :]
    length = np.sqrt(np.einsum("knj,knj->kn", offsets, offsets))
    return offsets, np.where(length == 0.0, 1.0, length), frequencies


@pattern("ripples")
def _ripples(p, pig, gen):
    """0.5 (1 + the mean over sources of sin(2 pi (distance * frequency + phase)))."""
    _, length, _ = source_offsets(p)
    total = cycloidal(length * single(pig.frequency) + single(pig.phase)).sum(axis=0)
    return 0.5 * (1.0 + total / len(length))


@pattern("waves")
def _waves(p, pig, gen):
    """0.2 (2.5 + the mean over sources of sin(2 pi (distance * f * f_i + phase)) / f_i)."""
    _, length, freq = source_offsets(p)
    index = length * single(pig.frequency) * freq[:, None] + single(pig.phase)
    total = (cycloidal(index) / freq[:, None]).sum(axis=0)
    return 0.2 * (2.5 + total / len(length))
