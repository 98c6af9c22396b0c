"""The numbers POV-Ray's subsurface light transport draws: directions of a Halton sequence over the
sphere (bases 2 and 3) for the diffuse samples, and random doubles (boost's mt19937) for the
single-scattering depths, each a table of 32767 that a render thread cycles through, one pair of
tables per recursion depth (``Trace::ComputeDiffuseSamplePoint``, ``ComputeSingleScatteringContribution``).
"""
from __future__ import annotations

import functools

import numpy as np

from .. import mersenne
from ..radiosity.directions import halton

# the length of each precomputed table
TABLE_SIZE = 32767


@functools.lru_cache(maxsize=None)
def directions() -> np.ndarray:
    """The uniform directions (TABLE_SIZE, 3): x from the base-2 sequence over [-1, 1], the angle
    round x from the base-3 sequence over [0, 2 pi)."""
    k = np.arange(TABLE_SIZE)
    x = -1.0 + halton(k, 2) * 2.0
    r = np.sqrt(1.0 - x * x)
    theta = halton(k, 3) * (2.0 * np.pi)
    return np.stack([x, r * np.cos(theta), r * np.sin(theta)], axis=1)


def doubles() -> np.ndarray:
    """The random doubles in [0, 1) (TABLE_SIZE,), in the order they are handed out."""
    return mersenne.table(TABLE_SIZE)


class Draws:
    """Where in each table the next number is taken: one counter per table and recursion depth,
    as POV-Ray keeps one generator of each kind per depth and thread."""

    def __init__(self):
        self.next = {}

    def take(self, kind: str, depth: int, count: int) -> np.ndarray:
        """The table indices (count,) of the next ``count`` numbers of ``kind`` at ``depth``."""
        start = self.next.get((kind, depth), 0)
        self.advance(kind, depth, count)
        return (start + np.arange(count)) % TABLE_SIZE

    def peek(self, kind: str, depth: int) -> int:
        """The table index of the next number of ``kind`` at ``depth``."""
        return self.next.get((kind, depth), 0)

    def advance(self, kind: str, depth: int, count: int) -> None:
        """Pass over ``count`` numbers of ``kind`` at ``depth``."""
        self.next[(kind, depth)] = (self.next.get((kind, depth), 0) + count) % TABLE_SIZE
