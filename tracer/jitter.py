"""POV-Ray's deterministic jitter: offsets in [-1/2, 1/2] hashed from a sample point.

POV-Ray jitters antialiasing samples and focal blur's aperture points by
looking a point's coordinates up, through the noise hash table, in a table of
256 offsets (``data/jitter_table.txt``, POV-Ray's numbers), so the same point
always gets the same offset and a render does not depend on the thread count.
"""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np

from . import noise

TABLE_FILE = Path(__file__).with_name("data") / "jitter_table.txt"


@lru_cache(maxsize=None)
def jitter_table() -> np.ndarray:
    lines = TABLE_FILE.read_text().splitlines()
    return np.array([float(v) for v in lines if v.strip() and not v.startswith("#")])


def jitter2d(x, y):
    """POV-Ray's jitter offsets (jx, jy) for sample points (x, y), arrays of any shape."""
    _, h = noise.tables()
    table = jitter_table()
    hashed = lambda v, k: np.trunc(np.asarray(v, float) * k).astype(np.int64)
    jx = table[h[(h[hashed(x, 1021.0) & 0xFFF] ^ hashed(y, 1019.0)) & 0xFFF] & 0xFF]
    jy = table[h[(h[hashed(x, 1019.0) & 0xFFF] ^ hashed(y, 1021.0)) & 0xFFF] & 0xFF]
    return jx, jy


def pseudo_random(v):
    """POV-Ray's PseudoRandom: the noise hash of the integers ``v`` (0 to 4095)."""
    _, h = noise.tables()
    return h[np.asarray(v, np.int64) & 0xFFF]
