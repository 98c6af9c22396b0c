"""POV-Ray 3.7's ``tiling N`` pattern: the plane x-z tiled with regular tiles, the value rising from
the tiles' edges (0) to their middles (1).  povc has the first five of POV-Ray's 27 tilings:

1. squares; 2. hexagons; 3. triangles (each triangle's value in one half of
[0, 1]: the pointing-up ones below 0.5, the others above); 4. lozenges;
5. rhombuses (three orientations, each a third of [0, 1]).

Each folds the point into one fundamental piece of its tiling by the
tiling's mirror symmetries and measures there, as POV-Ray does.
"""
from __future__ import annotations

import numpy as np

from .registry import pattern

SQRT3 = 1.7320508075688772935274463415059     # POV-Ray's constants, as written there
SQRT3_2 = 0.86602540378443864676372317075294
TILINGS = {1: "squares", 2: "hexagons", 3: "triangles", 4: "lozenges", 5: "rhombuses"}


def tiling_number(value: float) -> int:
    """The tiling a float names, as POV-Ray reads it: its integer part as a byte, 0 and above 27
    meaning squares."""
    n = int(value) & 0xFF
    return 1 if n == 0 or n > 27 else n


def _square(x, z):
    x = np.abs(x)
    x = 2 * np.abs(x - np.floor(x) - 0.5)
    z = np.abs(z)
    z = 2 * np.abs(z - np.floor(z) - 0.5)
    return np.maximum(x, z)


def _hexagon(x, z):
    x = x + 0.5
    x = x - 3.0 * np.floor(x / 3.0)
    z = z - SQRT3 * np.floor(z / SQRT3)
    z = np.where(z > SQRT3_2, SQRT3 - z, z)
    right = x > 1.5
    x, z = np.where(right, x - 1.5, x), np.where(right, SQRT3_2 - z, z)
    corner = (SQRT3 * x + z) < SQRT3_2
    x, z = np.where(corner, 0.5 - x, x), np.where(corner, SQRT3_2 - z, z)
    x = np.where(x > 1.0, 2.0 - x, x)
    dist1 = 1.0 - (z / SQRT3_2)
    dist2 = 1.0 - ((SQRT3 * x + z - SQRT3_2) / SQRT3)
    return np.clip(np.maximum(dist1, dist2), 0.0, 1.0)


def _steep(x, z):
    """Where z / x > sqrt(3) (x non-zero): the point lies beyond the slanted edge."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return (x != 0.0) & (np.where(x != 0.0, z / np.where(x != 0.0, x, 1.0), 0.0) > SQRT3)


def _triangle(x, z):
    x = x - np.floor(x)
    z = z - SQRT3 * np.floor(z / SQRT3)
    upper = z > SQRT3_2
    z = np.where(upper, SQRT3 - z, z)
    delta = upper.astype(np.float64)
    x = np.where(x > 0.5, 1.0 - x, x)
    steep = _steep(x, z)
    on_axis = x == 0.0
    flip = steep | on_axis
    z = np.where(flip, SQRT3_2 - z, z)
    x = np.where(steep, 0.5 - x, np.where(on_axis, 0.5, x))
    delta = np.where(steep, 1.0 - delta, delta)
    dist1 = 1.0 - (z * 2 * SQRT3)
    dist2 = 1.0 - ((SQRT3 * x - z) * SQRT3)
    return delta / 2.0 + 0.5 * np.maximum(dist1, dist2)


def _lozenge_distance(x, z):
    """The lozenges' measure, from the point folded into [0, 1.5] x [0, sqrt(3)/2] (shared by rhombus)."""
    high = (2.0 * z) > SQRT3_2
    z, x = np.where(high, SQRT3_2 - z, z), np.where(high, 1.5 - x, x)
    x = np.where(x > 0.75, x - 1.0, x)
    steep = _steep(x, z)
    z, x = np.where(steep, SQRT3_2 - z, z), np.where(steep, 0.5 - x, x)
    dist1 = 1.0 - (z * 4.0 * SQRT3 / 3.0)
    dist2 = 1.0 - (np.abs(SQRT3 * x - z) * SQRT3 * 2.0 / 3.0)
    return np.maximum(dist1, dist2)


def _lozenge(x, z):
    x = x - np.floor(x)
    z = z - SQRT3 * np.floor(z / SQRT3)
    upper = z > SQRT3_2
    z, x = np.where(upper, z - SQRT3_2, z), np.where(upper, x + 0.5, x)
    return _lozenge_distance(x, z)


def _rhombus(x, z):
    x = x + 0.5
    x = x - 3.0 * np.floor(x / 3.0)
    z = z - SQRT3 * np.floor(z / SQRT3)
    delta = np.zeros(len(x))
    upper = z > SQRT3_2
    z, delta = np.where(upper, SQRT3 - z, z), np.where(upper, 2.0 - delta, delta)
    right = x > 1.5
    x, z, delta = np.where(right, x - 1.5, x), np.where(right, SQRT3_2 - z, z), np.where(right, 2.0 - delta, delta)
    left = x < 0.5
    x, delta = np.where(left, 1.0 - x, x), np.where(left, 2.0 - delta, delta)
    x = x - 0.5
    # the vertical rhombus turned onto the horizontal one on its right
    turn = _steep(x, z) | (x == 0.0)
    turned_x, turned_z = (x / 2.0) + (z * SQRT3_2), (z / 2.0) - (x * SQRT3_2)
    x, z, delta = np.where(turn, turned_x, x), np.where(turn, turned_z, z), np.where(turn, 1.0, delta)
    answer = _lozenge_distance(x, z) / 3.0 + delta / 3.0
    return np.clip(answer, 0.0, 1.0)


_BY_NUMBER = {1: _square, 2: _hexagon, 3: _triangle, 4: _lozenge, 5: _rhombus}


@pattern("tiling", params={"tiling_type": 1})
def _tiling(p, pig, gen):
    tile = _BY_NUMBER.get(int(pig.tiling_type))
    if tile is None:
        raise ValueError(f"tiling {pig.tiling_type} is not supported yet (povc has tiling 1 to 5)")
    return tile(p[:, 0], p[:, 2])
