"""Patterns of random cells: cells (a random value per unit cube) and crackle (a Voronoi diagram).

Both draw their randomness per integer cell from ``cell_random.py``.

crackle puts one random point (a "nucleus") in every unit cube and measures,
at each point of space, the distances d1 <= d2 <= d3 to the three nearest
nuclei.  The value is ``form . (d1, d2, d3)``: the default form <-1, 1, 0>
gives d2 - d1, zero on the faces of the Voronoi cells and growing towards
their centres.  Its modifiers, as in POV-Ray:

* ``metric m``: distances are (|dx|^m + |dy|^m + |dz|^m)^(1/m) (2: Euclidean);
* ``offset o``: o^m is added to each distance's m-th power before the root;
* ``solid``: the value is the noise at the nearest nucleus instead, so each
  cell is one flat colour.

The value is clamped to [0, 1].  The nearest nuclei are searched among 81
cubes around the point's own: those up to 2 cubes away on each axis, but at
most one axis 2 away (a nearer nucleus cannot lie farther out).
"""
from __future__ import annotations

import numpy as np

from .. import noise
from .cell_random import cell_hash, random_at
from .registry import pattern

EPSILON = 1e-10     # POV-Ray's: the cell of a point exactly on an integer plane is decided by it

# the 81 cubes searched around a point's cube, as offsets in POV-Ray's order (x slowest)
CRACKLE_NEIGHBOURS = np.array([(dx, dy, dz) for dx in range(-2, 3) for dy in range(-2, 3) for dz in range(-2, 3)
                               if (abs(dx) == 2) + (abs(dy) == 2) + (abs(dz) == 2) <= 1], dtype=np.int64)

# points evaluated at once by crackle (its work arrays are CHUNK x 81 x 3)
CHUNK = 8192


@pattern("cells")
def _cells(p, pigment, gen):
    """One random value in [0, 1) for each unit cube."""
    cell = np.floor(p + EPSILON).astype(np.int64)
    return random_at(cell_hash(cell[:, 0], cell[:, 1], cell[:, 2]))


def nuclei(cells) -> np.ndarray:
    """The random point of each integer cube (..., 3) (POV-Ray's IntPickInCube): corner + 3 randoms."""
    seed = cell_hash(cells[..., 0], cells[..., 1], cells[..., 2])
    return cells + random_at(seed[..., None] + np.arange(3))


def _distance_powers(offsets, metric):
    """|offset|_m to the m-th power (the root is taken later), for offsets (..., 3)."""
    if metric == 2.0:
        return np.einsum("...i,...i->...", offsets, offsets)
    if metric == 1.0:
        return np.abs(offsets).sum(axis=-1)
    return (np.abs(offsets) ** metric).sum(axis=-1)


def _crackle_chunk(p, pig, gen):
    metric, offset = float(pig.metric), float(pig.offset)
    cells = np.floor(p - EPSILON).astype(np.int64)[:, None, :] + CRACKLE_NEIGHBOURS   # (N, 81, 3)
    points = nuclei(cells)
    powers = _distance_powers(points - p[:, None, :], metric)                          # (N, 81)
    nearest3 = np.sort(np.partition(powers, 2, axis=1)[:, :3], axis=1)                 # d1^m <= d2^m <= d3^m
    if pig.solid:
        rows = np.arange(len(p))
        n = points[rows, np.argmin(powers, axis=1)]
        value = noise.noise(n[:, 0], n[:, 1], n[:, 2], gen)
    else:
        if offset != 0.0:
            nearest3 = nearest3 + (offset * offset if metric == 2.0 else offset if metric == 1.0
                                   else offset ** metric)
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            if metric == 2.0:
                distances = np.sqrt(nearest3)
            elif metric == 1.0:
                distances = nearest3
            else:
                distances = nearest3 ** (1.0 / metric)
        value = distances @ np.asarray(pig.form, dtype=np.float64)
    return np.clip(value, 0.0, 1.0)


@pattern("crackle", params={"form": (-1.0, 1.0, 0.0), "metric": 2.0, "offset": 0.0, "solid": False})
def _crackle(p, pig, gen):
    """The Voronoi pattern of one random point per unit cube (see the module's notes)."""
    out = np.empty(len(p))
    for start in range(0, len(p), CHUNK):
        out[start:start + CHUNK] = _crackle_chunk(p[start:start + CHUNK], pig, gen)
    return out
