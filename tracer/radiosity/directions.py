"""Cosine-weighted hemisphere directions around +y, as POV-Ray 3.7 draws radiosity's sample rays.

With a pool of fewer than 1600 directions (``count N, M``), POV-Ray cycles through its fixed table
(``data/rad_samples.txt``, from rad_data.cpp); with the default pool of 1600 it cycles through the
first 1600 points of a Halton sequence in bases 2 and 3 (r squared and the angle round y).
"""
from __future__ import annotations

import functools
from pathlib import Path

import numpy as np

TABLE_FILE = Path(__file__).resolve().parent.parent / "data" / "rad_samples.txt"
TABLE_SIZE = 1600


@functools.lru_cache(maxsize=None)
def table() -> np.ndarray:
    """POV-Ray's 1600 packed directions, unpacked to unit vectors (1600, 3)."""
    packed = np.loadtxt(TABLE_FILE, dtype=np.float64, comments="#")
    v = np.stack([packed[:, 0] / 255.0 * 2.0 - 1.0, packed[:, 1] / 255.0, packed[:, 2] / 255.0 * 2.0 - 1.0], axis=1)
    return v / np.linalg.norm(v, axis=1)[:, None]


def halton(index: np.ndarray, base: int) -> np.ndarray:
    """The Halton (van der Corput) sequence in ``base`` at ``index`` (from 0; POV-Ray's starts at 1)."""
    i = np.asarray(index, np.int64) + 1
    h = np.zeros(i.shape)
    q = 1.0 / base
    while np.any(i > 0):
        h += (i % base) * q
        i //= base
        q /= base
    return h


@functools.lru_cache(maxsize=None)
def pool(size: int) -> np.ndarray:
    """The directions (size, 3) POV-Ray's samples cycle through for a pool of ``size``."""
    if size < TABLE_SIZE:
        return table()[np.arange(size) % TABLE_SIZE]
    k = np.arange(size)
    r = np.sqrt(halton(k, 2))
    theta = halton(k, 3) * 2.0 * np.pi
    x, z = r * np.cos(theta), r * np.sin(theta)
    return np.stack([x, np.sqrt(np.maximum(0.0, 1.0 - x * x - z * z)), z], axis=1)


def frames(normal: np.ndarray):
    """(x, y, z) axes (N, 3) each of the frames the pool's +y is turned into ``normal`` by (POV-Ray's choice)."""
    off = np.where((np.abs(normal[:, 2]) > 0.9)[:, None], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0])
    fx = np.cross(normal, off)
    fx /= np.linalg.norm(fx, axis=1)[:, None]
    fz = np.cross(fx, normal)
    fz /= np.linalg.norm(fz, axis=1)[:, None]
    return fx, normal, fz


# within 2.56 degrees of +y or -y POV-Ray uses the pool's directions as they are, or reversed
NEAR_AXIS = 0.001


def oriented(local: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """Pool directions ``local`` (N, K, 3) turned round each point's unit ``normal`` (N, 3)."""
    fx, fy, fz = frames(normal)
    out = local[..., :1] * fx[:, None] + local[..., 1:2] * fy[:, None] + local[..., 2:] * fz[:, None]
    up, down = normal[:, 1] > 1.0 - NEAR_AXIS, normal[:, 1] < -1.0 + NEAR_AXIS
    out[up] = local[up]
    out[down] = -local[down]
    return out
