"""POV-Ray 3.7's ``tiling N`` pattern: the plane x-z tiled with regular tiles, the value rising from
the tiles' edges (0) to their middles (1).  POV-Ray's 27 tilings:

1. squares; 2. hexagons; 3. triangles (each triangle's value in one half of
[0, 1]: the pointing-up ones below 0.5, the others above); 4. lozenges;
5. rhombuses (three orientations, each a third of [0, 1]); 6. rectangles
(lying ones in [0, 0.5], standing ones in [0.5, 1]); 7. octagons and squares;
8. squares and triangles; 9. hexagons and triangles (each kind of tile its
own third of [0, 1]); 10. squares in rows offset by half a square;
11. squares and rectangles; 12. rectangles and squares (mirrored blocks);
13. squares within squares; 14. the same in five kinds (each its fifth of [0, 1]);
15. squares of two sizes; 16. hexagons, squares and triangles; 17. the same in six kinds;
18. pairs of rectangles; 19. and 20. hexagons among triangles, turning right and left;
21. squares and triangles in six kinds; 22. dodecagons and triangles;
23. dodecagons, hexagons and squares; 24. the same in five kinds;
25. Penrose's pentagons (with stars, boats and diamonds: six kinds, each its sixth of [0, 1]);
26. Penrose's kites and darts; 27. Penrose's rhombs (each of two kinds in its half of [0, 1]);
the Penrose tiles found by subdividing them, from a size that holds the point, down to the unit.

Each folds the point into one fundamental piece of its tiling by the
tiling's mirror symmetries and measures there, as POV-Ray does.
"""
from __future__ import annotations

import numpy as np

from .registry import pattern

SQRT3 = 1.7320508075688772935274463415059     # POV-Ray's constants, as written there
SQRT3_2 = 0.86602540378443864676372317075294
SQRT2 = 1.4142135623730950488016887242097
SQRT2_2 = 0.70710678118654752440084436210485
# the Penrose tilings' constants, as POV-Ray writes them
SIN18, SIN36, SIN54, SIN72 = (0.30901699437494742410229341718282, 0.58778525229247312916870595463907,
                              0.80901699437494742410229341718282, 0.95105651629515357211643933337938)
SIN108, SIN144, COS18, COS36, COS72 = SIN72, SIN36, SIN72, SIN54, SIN18
COS108, COS144 = -COS72, -COS36
TAN18, TAN36 = 0.32491969623290632615587141221513, 0.72654252800536088589546675748062
TAN54, TAN72 = 1.3763819204711735382072095819109, 3.0776835371752534025702905760369
TAN108, TAN126, TAN144, TAN162 = -TAN72, -TAN54, -TAN36, -TAN18
SIN162, COS162 = SIN18, -COS18
PHI, INVPHI = 1.6180339887498948482045868343656, 0.61803398874989484820458683436564
SQRPHI, INVSQRPHI = 2.6180339887498948482045868343656, 0.38196601125010515179541316563436
TILING_EPSILON = 1e-6
EPSILON = 1e-10
TILINGS = {1: "squares", 2: "hexagons", 3: "triangles", 4: "lozenges", 5: "rhombuses", 6: "rectangles",
           7: "octagons and squares", 8: "squares and triangles", 9: "hexagons and triangles",
           10: "offset squares", 11: "squares and rectangles", 12: "rectangles and squares",
           13: "squares within squares", 14: "squares within squares, five kinds", 15: "squares of two sizes",
           16: "hexagons, squares and triangles", 17: "hexagons, squares and triangles, six kinds",
           18: "pairs of rectangles", 19: "hexagons and triangles, right-handed",
           20: "hexagons and triangles, left-handed", 21: "squares and triangles, six kinds",
           22: "dodecagons and triangles", 23: "dodecagons, hexagons and squares",
           24: "dodecagons, hexagons and squares, five kinds", 25: "Penrose pentagons", 26: "Penrose kites and darts",
           27: "Penrose rhombs"}

# tiling 6: the 4 x 4 block of unit cells, by cell index x + 4 z (x, z truncated; 16..20 can occur
# at the block's far edge by rounding): the shift to the rectangle's own cell and whether it lies
# along x (1) or along z (0) -- POV-Ray's table
RECTANGLE_CELLS = np.array([
    (0, 1, 1), (2, 0, 0), (2, 0, 0), (3, 0, 1), (0, 1, 1), (1, 2, 1), (3, 1, 0), (3, 1, 0),
    (0, 2, 0), (1, 2, 1), (2, 3, 1), (4, 2, 0), (1, 3, 0), (1, 3, 0), (2, 3, 1), (3, 4, 1),
    (0, 0, 1), (0, 0, 1), (0, 0, 1), (0, 0, 1), (0, 0, 1)], dtype=np.float64)

# tiling 15: a 5 x 5 block, by cell x + 5 z (25..30 at the far edge): the shift and whether the
# cell is a small square (0) or part of a big one (POV-Ray's 0.50000001) -- POV-Ray's table
_BIG = 0.50000001
SQUARE_DOUBLE_CELLS = np.array([
    (0, 0, 0), (2, 0, _BIG), (2, 0, _BIG), (4, 1, _BIG), (4, 1, _BIG),
    (1, 2, _BIG), (1, 2, _BIG), (2, 1, 0), (4, 1, _BIG), (4, 1, _BIG),
    (1, 2, _BIG), (1, 2, _BIG), (3, 3, _BIG), (3, 3, _BIG), (4, 2, 0),
    (0, 4, _BIG), (1, 3, 0), (3, 3, _BIG), (3, 3, _BIG), (5, 4, _BIG),
    (0, 4, _BIG), (2, 5, _BIG), (2, 5, _BIG), (3, 4, 0), (5, 4, _BIG)]
    + [(0, 0, _BIG)] * 6, dtype=np.float64)

# tiling 18: a 4 x 4 block, by cell x + 4 z (16..20 at the far edge): the shift and whether the
# rectangle lies along x (1) or z (0) -- POV-Ray's table
RECTANGLE_PAIR_CELLS = np.array([
    (0, 1, 1), (1, 1, 1), (3, 0, 0), (3, 0, 0), (0, 1, 1), (1, 1, 1), (3, 1, 0), (3, 1, 0),
    (1, 2, 0), (1, 2, 0), (2, 3, 1), (3, 3, 1), (1, 3, 0), (1, 3, 0), (2, 3, 1), (3, 3, 1)]
    + [(0, 0, 1)] * 5, dtype=np.float64)

# tilings 11 and 12: a 3 x 3 block, by cell x + 3 z (9..12 at the far edge): the shift and the
# kind of tile: 0 a square, 1 a rectangle along z, 2 one along x -- POV-Ray's table
SQUARE_RECTANGLE_CELLS = np.array([
    (0, 1, 2), (2, 0, 1), (2, 0, 1), (0, 1, 2), (1, 1, 0), (2, 2, 2), (1, 2, 1), (1, 2, 1), (2, 2, 2),
    (0, 0, 2), (0, 0, 2), (0, 0, 2), (0, 0, 2)], dtype=np.float64)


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


def _rectangle(x, z):
    x = x - 4.0 * np.floor(x / 4.0)
    z = z - 4.0 * np.floor(z / 4.0)
    cell = RECTANGLE_CELLS[np.trunc(x).astype(np.int64) + 4 * np.trunc(z).astype(np.int64)]
    x, z, along_x = x - cell[:, 0], z - cell[:, 1], cell[:, 2] == 1.0
    across = np.where(along_x, 2 * np.abs(x - 0.5), 2 * (np.maximum(np.abs(x), 0.5) - 0.5))
    lengthwise = np.where(along_x, 2 * (np.maximum(np.abs(z), 0.5) - 0.5), 2 * np.abs(z - 0.5))
    return np.abs(np.maximum(across, lengthwise) / 2.0 + cell[:, 2] / 2)


def _octa_square(x, z):
    def folded(v):
        v = v - (SQRT2 + 1.0) * np.floor(v / (SQRT2 + 1.0))
        return np.abs(v - (SQRT2_2 + 0.5))
    x, z = folded(x), folded(z)
    x, z = np.maximum(x, z), np.minimum(x, z)
    in_square = (x + z) < SQRT2_2
    dist1 = 1.0 - z
    dist2 = (SQRT2 + SQRT2_2 - (x + z)) / SQRT2
    return np.where(in_square, (x + z) / SQRT2, np.maximum(0.500000000001, np.maximum(dist1, dist2)))


def _square_triangle(x, z):
    x = x - np.floor(x)
    z = z - (2.0 + SQRT3) * np.floor(z / (SQRT3 + 2.0))
    upper = z > SQRT3_2 + 1.0
    z, x = np.where(upper, z - (SQRT3_2 + 1.0), z), np.where(upper, x + np.where(x > 0.5, -0.5, 0.5), x)
    x = np.where(x > 0.5, 1.0 - x, x)
    z = z - 1.0
    # a triangle above z = 0 (the flipped ones, beyond the slanted edge or on the axis, count 1)
    flip = _steep(x, z) | (x == 0.0)
    tz, tx = np.where(flip, SQRT3_2 - z, z), np.where(flip, np.where(x == 0.0, 0.5, 0.5 - x), x)
    triangle = (flip + np.maximum(1.0 - (2 * tz * SQRT3), 1.0 - ((SQRT3 * tx - tz) * SQRT3))) / 3.0
    # a square below
    sz = np.where(z < -0.5, -1.0 - z, z)
    dist1 = np.minimum(2 + 2 * SQRT3 * np.abs(x), 3.0)
    dist2 = np.minimum(2 + 2 * SQRT3 * np.abs(sz), 3.0)
    square = (5.0000001 - np.minimum(dist1, dist2)) / 3.0
    return np.where(z > 0.0, triangle, square)


def _hexa_triangle(x, z):
    x = x + 0.5
    x = x - 2.0 * np.floor(x / 2.0)
    z = z - 2.0 * SQRT3 * np.floor(z / (SQRT3 * 2.0))
    upper = z > SQRT3
    z, x = np.where(upper, z - SQRT3, z), np.where(upper, x + np.where(x < 1.0, 1.0, -1.0), x)
    high = z > SQRT3_2
    z, delta = np.where(high, SQRT3 - z, z), high.astype(np.float64)
    x = np.where(x > 1.0, 2.0 - x, x)
    in_triangle = (SQRT3 * x + z) < SQRT3_2
    triangle = (delta + np.maximum(1.0 - (z * 2 * SQRT3), 1.0 + ((SQRT3 * x + z) - SQRT3_2) * SQRT3)) / 3.0
    dist1 = 2 + 2 * (z * SQRT3)
    dist2 = 2 + 2 * (SQRT3 * x + z - SQRT3_2) * SQRT3_2
    hexagon = np.maximum(5.0 - np.minimum(dist1, dist2), 2.0000001) / 3.0
    return np.where(in_triangle, triangle, hexagon)


def _square_offset(x, z):
    z = z - 2.0 * np.floor(z / 2.0)
    odd = z > 1.0
    x, z = np.where(odd, x + 0.5, x), np.where(odd, z - 1.0, z)
    x = 2 * np.abs(x - np.floor(x) - 0.5)
    z = 2 * np.abs(z - 0.5)
    return np.maximum(x, z)


def _square_rectangle_block(x, z):
    """The value in a 3 x 3 block of one square and four rectangles (x, z in [0, 3])."""
    cell = SQUARE_RECTANGLE_CELLS[np.trunc(x).astype(np.int64) + 3 * np.trunc(z).astype(np.int64)]
    x, z, kind = x - cell[:, 0], z - cell[:, 1], cell[:, 2]
    x = np.where(kind == 1.0, 2.0 * (np.maximum(np.abs(x), 0.5) - 0.5), 2.0 * np.abs(x - 0.5))
    z = np.where(kind == 2.0, 2.0 * (np.maximum(np.abs(z), 0.5) - 0.5), 2.0 * np.abs(z - 0.5))
    return (np.maximum(x, z) + kind) / 3.0


def _square_rectangle(x, z):
    return _square_rectangle_block(x - 3.0 * np.floor(x / 3.0), z - 3.0 * np.floor(z / 3.0))


def _rectangle_square(x, z):
    x = np.abs(x - 6.0 * np.floor(x / 6.0) - 3.0)
    z = np.abs(z - 6.0 * np.floor(z / 6.0) - 3.0)
    return _square_rectangle_block(x, z)


def _internal_fold(v):
    """A coordinate folded onto [0, 2] around the middle of its 4-wide cell (scaled by sqrt(2)),
    and whether it lay below that middle."""
    v = v * SQRT2
    v = v - 4.0 * np.floor(v / 4.0) - 2.0
    return np.abs(v), v < 0


def _square_internal(x, z):
    x, _ = _internal_fold(x)
    z, _ = _internal_fold(z)
    cell = np.trunc(x).astype(np.int64) + 2 * np.trunc(z).astype(np.int64)
    middle = np.maximum(np.maximum(x - 0.5, 0.0) * 2.0, np.maximum(z - 0.5, 0.0) * 2.0) / 3.0
    side_x = (2.0 + np.abs(1.5 - x) * 2.0) / 3.0
    side_z = (1.0 + np.abs(1.5 - z) * 2.0) / 3.0
    diagonal_x = (3.0 - SQRT2 * np.abs(x - z)) / 3.0
    diagonal_z = (2.0 - SQRT2 * np.abs(x - z)) / 3.0
    return np.select([cell == 0, cell == 1, cell == 2, (cell == 3) & (x > z), cell == 3],
                     [middle, np.where(z > 0.5, np.maximum(side_x, diagonal_x), side_x),
                      np.where(x > 0.5, np.maximum(side_z, diagonal_z), side_z),
                      np.maximum(side_x, diagonal_x), np.maximum(side_z, diagonal_z)], 0.0)


def _square_internal_5(x, z):
    x, below_x = _internal_fold(x)
    z, below_z = _internal_fold(z)
    kind_x, kind_z = np.where(below_x, 1.0, 0.0), np.where(below_z, 2.0, 3.0)
    cell = np.trunc(x).astype(np.int64) + 2 * np.trunc(z).astype(np.int64)
    middle = (4.000001 + np.maximum(np.maximum(x - 0.5, 0.0) * 2.0, np.maximum(z - 0.5, 0.0) * 2.0)) / 5.0
    side_x, side_z = np.abs(1.5 - x) * 2.0, np.abs(1.5 - z) * 2.0
    diagonal = 1.0 - SQRT2 * np.abs(x - z)
    return np.select([cell == 0, cell == 1, cell == 2, (cell == 3) & (x > z), cell == 3],
                     [middle, (np.where(z > 0.5, np.maximum(side_x, diagonal), side_x) + kind_x) / 5.0,
                      (np.where(x > 0.5, np.maximum(side_z, diagonal), side_z) + kind_z) / 5.0,
                      (np.maximum(side_x, diagonal) + kind_x) / 5.0, (np.maximum(side_z, diagonal) + kind_z) / 5.0],
                     0.0)


def _square_double(x, z):
    x = x - 5.0 * np.floor(x / 5.0)
    z = z - 5.0 * np.floor(z / 5.0)
    cell = SQUARE_DOUBLE_CELLS[np.trunc(x).astype(np.int64) + 5 * np.trunc(z).astype(np.int64)]
    x, z, big = x - cell[:, 0], z - cell[:, 1], cell[:, 2]
    x = np.where(big != 0, 2 * (np.maximum(np.abs(x), 0.5) - 0.5), 2 * np.abs(x - 0.5))
    z = np.where(big != 0, 2 * (np.maximum(np.abs(z), 0.5) - 0.5), 2 * np.abs(z - 0.5))
    return np.abs(np.maximum(x, z) / 2.0 + big)


def _hexa_square_triangle(x, z, six=False):
    """Tilings 16 and (``six``) 17: the point folded into one twelfth of the pattern's cell, by
    mirrors and one turn, then measured in the hexagon, a square or a triangle there."""
    x = x + 0.5
    x = x - (3.0 + SQRT3) * np.floor(x / (3.0 + SQRT3))
    z = z - 2.0 * (1.0 + SQRT3) * np.floor(z / ((SQRT3 + 1.0) * 2.0))
    shift = x > (SQRT3_2 + 1.5)
    x = np.where(shift, x - (SQRT3_2 + 1.5), x)
    z = np.where(shift, z + np.where(z < SQRT3 + 1.0, SQRT3_2 + 0.5, -1 * (SQRT3_2 + 0.5)), z)
    z = np.where(z > (SQRT3 + 1.0), z - (SQRT3 + 1.0), z)
    mirror_z = z > (0.5 + SQRT3_2)
    z = np.where(mirror_z, SQRT3 + 1.0 - z, z)
    mirror_x = x > (1.0 + SQRT3_2)
    x = np.where(mirror_x, SQRT3 + 2.0 - x, x)
    turn = ((SQRT3 * x + z) < (SQRT3_2 + 2.0)) & (x < 0.5 + SQRT3_2)
    tz, tx = z - (0.5 + SQRT3_2), x - (1.0 + SQRT3_2)
    tx, tz = (tx / 2.0) - (tz * SQRT3_2), (tz / 2.0) + (tx * SQRT3_2)
    tz, tx = tz + (0.5 + SQRT3_2), tx + (1.0 + SQRT3_2)
    tz = np.where(tz < 0, tz * -1, tz)
    again = tx > (1.0 + SQRT3_2)
    tx = np.where(again, SQRT3 + 2.0 - tx, tx)
    x, z = np.where(turn, tx, x), np.where(turn, tz, z)
    mirror_x = mirror_x ^ (turn & again)
    mirror_z = mirror_z ^ (turn & again)
    # the hexagon
    hexagon = ~((SQRT3 * x + z) < (SQRT3_2 + 2.0)) & ~(z < 0.5)
    hz, hx = np.abs(z - 0.5), np.abs(x - SQRT3_2)
    near = np.minimum(2 * hz * SQRT3, ((SQRT3 * hx + hz)) * SQRT3 - 1.5)
    hexagon_value = (np.maximum(6.0 - near, 5.000001) / 6.0 if six else np.maximum(3.0 - near, 2.0000001) / 3.0)
    # below z = 0.5: a square beyond x = sqrt(3)/2 + 1/2, a triangle before it
    in_square = x > SQRT3_2 + 0.5
    sx, sz = x - (SQRT3_2 + 0.5), z - 0.5
    square = np.maximum(np.maximum(1.0 + sz * 2 * SQRT3, 0.0), np.maximum(1.0 - sx * 2 * SQRT3, 0.0))
    ax = np.abs(x - (SQRT3_2 + 0.5))
    triangle = np.maximum(2.0 - (ax * 2.0 * SQRT3), ((SQRT3 * z + ax)) * SQRT3 + 0.5)
    if six:
        odd = (mirror_x.astype(np.int64) + mirror_z.astype(np.int64)) % 2
        square = (square + turn * (1.000001 + odd)) / 6.0
        triangle = (np.where((turn.astype(np.int64) + mirror_x.astype(np.int64)) % 2 == 1, 2.0, 3.0) + triangle) / 6.0
    else:
        square, triangle = square / 3.0, triangle / 3.0
    low = np.where(in_square, square, triangle)
    return np.where(hexagon, hexagon_value, np.where(z < 0.5, low, 0.0))


def _rectangle_pair(x, z):
    x = x - 4.0 * np.floor(x / 4.0)
    z = z - 4.0 * np.floor(z / 4.0)
    cell = RECTANGLE_PAIR_CELLS[np.trunc(x).astype(np.int64) + 4 * np.trunc(z).astype(np.int64)]
    x, z, along_x = x - cell[:, 0], z - cell[:, 1], cell[:, 2] == 1.0
    across = np.where(along_x, 2 * np.abs(x - 0.5), 2 * (np.maximum(np.abs(x), 0.5) - 0.5))
    lengthwise = np.where(along_x, 2 * (np.maximum(np.abs(z), 0.5) - 0.5), 2 * np.abs(z - 0.5))
    return np.abs((np.maximum(across, lengthwise) + cell[:, 2]) / 2.0)


def _triangle_thirds(x, z, delta):
    """The triangles' measure of tilings 19 and 20: in [0, 1/3] or [1/3, 2/3] by orientation."""
    x = x - 1.0 * np.floor(x / 1.0)
    z = z - SQRT3 * np.floor(z / SQRT3)
    upper = z > SQRT3_2
    z, delta = np.where(upper, SQRT3 - z, z), np.where(upper, 1 - delta, delta)
    x = np.where(x > 0.5, 1.0 - x, x)
    flip = _steep(x, z) | (x == 0.0)
    z, x = np.where(flip, SQRT3_2 - z, z), np.where(flip, np.where(x == 0.0, 0.5, 0.5 - x), x)
    delta = np.where(flip, 1 - delta, delta)
    return (delta + np.maximum(1.0 - (z * 2 * SQRT3), 1.0 - ((SQRT3 * x - z) * SQRT3))) / 3.0


def _hexa_tri(x, z, right):
    """Tilings 19 (``right``) and 20: rows of hexagons shifted by half a unit every three rows of
    triangles, to the right or to the left."""
    rows = np.trunc(np.trunc(z / SQRT3_2) / 3)              # C's int conversion and int division
    rows = np.where(z < 0, rows - 1, rows)
    x = x + rows / 2.0 if right else x - rows / 2.0
    z = z - 3 * SQRT3_2 * np.floor(z / (3 * SQRT3_2))
    x = x + 7.0
    x = x - 7.0 * np.floor(x / 7.0)
    moves = ([((4.5, ">"), (SQRT3, ">"), -SQRT3_2), ((5.0, ">"), (SQRT3_2, "<"), SQRT3), ((2.5, ">"), (SQRT3, "<"), SQRT3_2)]
             if right else
             [((2.0, ">"), (SQRT3_2, "<"), SQRT3), ((4.5, ">"), (SQRT3, "<"), SQRT3_2), ((2.5, ">"), (SQRT3, ">"), -SQRT3_2)])
    for (bx, _), (bz, side), dz in moves:
        move = (x > bx) & ((z > bz) if side == ">" else (z < bz))
        x, z = np.where(move, x - bx, x), np.where(move, z + dz, z)
    band = np.trunc(z / SQRT3_2)
    top = band == 2
    band, z, delta = np.where(top, 1, band), np.where(top, 2 * SQRT3 - z, z), top.astype(np.int64)
    in_triangles = (band == 0) | (x > 2.0) | ((z + SQRT3 * x < SQRT3) | (SQRT3 * x - z > SQRT3))
    triangles = _triangle_thirds(x, z, delta)
    hz = z - SQRT3_2
    hx = np.where(x > 1.0, 2.0 - x, x)
    near = np.minimum(2 + 2 * (hz * SQRT3), 2 + 2 * ((SQRT3 * hx + hz - SQRT3_2)) * SQRT3_2)
    hexagon = np.maximum(5.0 - near, 2.000001) / 3.0
    return np.where(in_triangles, triangles, hexagon)


def _square_tri(x, z):
    x = x - (1.0 + SQRT3) * np.floor(x / (1.0 + SQRT3))
    z = z - (1.0 + SQRT3) * np.floor(z / (1.0 + SQRT3))
    high_z = z > 0.5 + SQRT3_2
    z, delta = np.where(high_z, 1.0 + SQRT3 - z, z), high_z.astype(np.int64)
    beta = x > 0.5 + SQRT3_2
    x, delta = np.where(beta, 1.0 + SQRT3 - x, x), np.where(beta, 1 - delta, delta)
    xflop = (2.0 * x + (SQRT3 - 1.0) * 2.0 * z / (SQRT3 + 1.0)) > SQRT3
    zflop = (2.0 * z * SQRT3 + (SQRT3 - 3.0) * 2.0 * x / (SQRT3 + 1.0)) > SQRT3
    case = xflop.astype(np.int64) + 2 * zflop.astype(np.int64)
    gamma = np.select([case == 0, case == 1, case == 2],
                      [2 * beta, np.where(beta, 1 + 2 * delta, 3 - 2 * delta), np.where(beta, 3 - 2 * delta, 1 + 2 * delta)],
                      np.where(beta, 0, 2))
    turned_x = np.select([case == 1, case == 2, case == 3], [z, SQRT3_2 + 0.5 - z, SQRT3_2 + 0.5 - x], x)
    turned_z = np.select([case == 1, case == 2, case == 3], [SQRT3_2 + 0.5 - x, x, SQRT3_2 + 0.5 - z], z)
    x, z = turned_x, np.where(turned_x == 0.0, 0.0, turned_z)
    slope = (z * 2 * SQRT3) - SQRT3 + x * 2
    triangle = (gamma + 1.0 - np.minimum(-1.5 / SQRT3 * slope, 2.0 * x * SQRT3)) / 6.0
    edge = np.minimum(slope * (1.5 / SQRT3), 1.0)
    square = np.where(delta == 1, np.minimum(np.maximum((edge * -1 + 6.0) / 6.0, 5.000001 / 6.0), 1.0),
                      np.maximum(np.minimum((edge * -1 + 5.0) / 6.0, 5.0 / 6.0), 4.000001 / 6.0))
    return np.where(slope < 0, triangle, square)


def _dodeca_tri(x, z):
    x = x - (2.0 + SQRT3) * np.floor(x / (2.0 + SQRT3))
    z = z - (3.0 + 2.0 * SQRT3) * np.floor(z / (3.0 + 2.0 * SQRT3))
    shift = z > SQRT3 + 1.5
    z = np.where(shift, z - (SQRT3 + 1.5), z)
    x = np.where(shift, x + np.where(x < (1.0 + SQRT3_2), 1.0, -1.0) * (1.0 + SQRT3_2), x)
    x = np.where(x > 1.0 + SQRT3_2, 2.0 + SQRT3 - x, x)
    toggle = z > 1.0 + SQRT3_2
    z = np.where(toggle, 2.0 + SQRT3 - z, z)
    dist2 = x - SQRT3_2 - 0.5 + z * SQRT3
    turn = dist2 < 0.0
    tx = (1.0 + SQRT3) / 4.0 + 0.5 * x - SQRT3_2 * z
    tz = (3.0 + SQRT3) / 4.0 - SQRT3_2 * x - 0.5 * z
    x, z, dist2 = np.where(turn, tx, x), np.where(turn, tz, z), np.where(turn, dist2 * -1.0, dist2)
    dist1 = z * 3.0
    dist3 = (z - SQRT3_2 - 0.5 + x * SQRT3) * SQRT3
    dist4 = x * 3.0
    triangle = (np.maximum(dist3, -1.0) + (1 + toggle)) / 3.0
    nearest = np.minimum(np.minimum(np.minimum(np.minimum(dist1, dist2 * SQRT3), dist3), dist4), 1.0)
    return np.where(dist3 < 0.0, triangle, (3.0000001 - nearest) / 3.0)


def _dodeca_hex(x, z, five=False):
    """Tilings 23 and (``five``) 24: dodecagons with hexagons and squares between them."""
    x = x - (3.0 + SQRT3) * np.floor(x / (3.0 + SQRT3))
    z = z - (3.0 + 3.0 * SQRT3) * np.floor(z / (3.0 + 3.0 * SQRT3))
    shift = z > 1.5 * SQRT3 + 1.5
    z = np.where(shift, z - (1.5 * SQRT3 + 1.5), z)
    x = np.where(shift, x + np.where(x < (1.5 + SQRT3_2), 1.0, -1.0) * (1.5 + SQRT3_2), x)
    mirror_x = x > 1.5 + SQRT3_2
    x = np.where(mirror_x, 3.0 + SQRT3 - x, x)
    mirror_z = z > 1.0 + SQRT3
    z = np.where(mirror_z, 2.0 + 2.0 * SQRT3 - z, z)
    turn = (x - SQRT3_2 - 1.5 + z * SQRT3) < 0.0
    tx = (3.0 + SQRT3) / 4.0 + 0.5 * x - SQRT3_2 * z
    tz = (3.0 + 3.0 * SQRT3) / 4.0 - SQRT3_2 * x - 0.5 * z
    x, z = np.where(turn, tx, x), np.where(turn, tz, z)
    dist2 = x - SQRT3_2 - 2.5 + z * SQRT3
    dist1 = (z * 2.0) - SQRT3
    dist3 = z - 1.5 * SQRT3 - 0.5 + x * SQRT3
    dist4 = (x - 0.5) * 2.0
    in_dodecagon = (dist2 >= 0.0) & (dist1 >= 0.0) & (dist3 >= 0.0) & (dist4 >= 0.0)
    dodecagon = (5.000001 if five else 3.000001) - np.minimum(
        np.minimum(np.minimum(np.minimum(dist1, dist2), dist3), dist4), 1.0)
    dist5 = 2 * z - 2 * SQRT3 - 1.0
    upper_square = 2.0 - np.minimum(dist5, dist4 * -1.0)
    dist6 = SQRT3 * x - z - SQRT3_2 + 0.5
    dist7 = dist6 - 2.0
    case = np.where(dist6 >= 0, 0, 1) + np.where(dist7 >= 0.0, 2, 0)
    left_hexagon = 1.0 - np.minimum(np.minimum(np.minimum(dist6 * -1.0, dist3 * -1.0), dist5 * -1.0), 1.0)
    bottom_hexagon = 1.0 - np.minimum(np.minimum(dist7, dist1 * -1.0), 1.0)
    slanted = np.minimum(np.minimum(dist6, dist2 * -1.0), dist7 * -1.0)
    slanted_square = ((mirror_z.astype(np.int64) + mirror_x.astype(np.int64)) % 2 + 3.0 - slanted if five
                      else 2.0 - slanted)
    rest = np.where(dist5 >= 0, upper_square,
                    np.select([case == 1, case == 2], [left_hexagon, bottom_hexagon], slanted_square))
    return np.where(in_dodecagon, dodecagon, rest) / (5.0 if five else 3.0)


def _penrose(x, z, rhombs):
    """Tilings 26 and (``rhombs``) 27: the point turned into one tenth of the plane, scaled down by
    the golden ratio squared until a half kite of the unit size holds it, then followed down the
    subdivision, half kite into half kites and half darts and so on, as POV-Ray recurses."""
    r = np.sqrt(x * x + z * z)
    z = np.abs(z)
    turn = x < r * COS36
    far = x < r * COS108
    rot_sin, rot_cos = np.where(far, SIN144, SIN72), np.where(far, COS144, COS72)
    x, z = np.where(turn, x * rot_cos + z * rot_sin, x), np.where(turn, np.abs(z * rot_cos - x * rot_sin), z)
    if rhombs:
        x, z = x * INVPHI, z * INVPHI
    dist = np.abs(SIN108 * x - COS108 * z) / COS18
    with np.errstate(divide="ignore", invalid="ignore"):
        levels = np.ceil(np.log(dist) / np.log(SQRPHI))
    depth = np.where(np.isfinite(levels), np.maximum(0, levels), 0).astype(np.int64)
    x, z = x * np.power(INVSQRPHI, depth), z * np.power(INVSQRPHI, depth)
    odd = depth % 2 == 1
    x, z = np.where(odd, x * COS36 + z * SIN36, x), np.where(odd, np.abs(z * COS36 - x * SIN36), z)
    depth = depth * 2
    dart = np.zeros(len(x), bool)                       # the tile each point is followed in: kite or dart
    while (depth > 0).any():
        going = depth > 0
        z = np.where(going, np.abs(z), z)
        kite_to_dart = ~dart & (z < (x - INVPHI) * TAN144)
        kx, kz = x - COS36, z - SIN36
        kite_x, kite_z = kx * COS108 - kz * SIN108, kz * COS108 + kx * SIN108
        dart_to_kite = dart & (z < (x - INVPHI) * TAN108)
        dx = x - 1
        dart_x, dart_z = dx * COS144 + z * SIN144, z * COS144 - dx * SIN144
        new_x = np.select([~dart & kite_to_dart, ~dart, dart_to_kite], [x, kite_x, x * COS36 + z * SIN36], dart_x)
        new_z = np.select([~dart & kite_to_dart, ~dart, dart_to_kite], [z, kite_z, z * COS36 - x * SIN36], dart_z)
        x, z = np.where(going, new_x * PHI, x), np.where(going, new_z * PHI, z)
        dart = np.where(going, np.where(dart, ~dart_to_kite, kite_to_dart), dart)
        depth = depth - going
    z = np.abs(z)
    low = lambda d1, d2: np.minimum(np.maximum(0.5 - d1 / 2, np.maximum(0.5 - d2 / 2, 0.0)), 0.5 - TILING_EPSILON)
    high = lambda d1, d2: np.maximum(1.0 - d1 / 2, np.maximum(1.0 - d2 / 2, 0.5 + TILING_EPSILON))
    if rhombs:
        wide = z < (x - INVPHI) * TAN72
        kite = np.where(wide, high(np.abs(SIN72 * (x - INVPHI) - COS72 * z) * 5.55,
                                   np.abs(SIN108 * (x - 1) - COS108 * z) * 5.55),
                        low(np.abs(z) * 5.55, np.abs(SIN72 * (x - INVPHI) - COS72 * z) * 5.55))
        dart_value = low(np.abs(SIN36 * x - COS36 * z) * 5.55, np.abs(SIN144 * (x - 1) - COS144 * z) * 5.55)
    else:
        kite = low(np.abs(SIN36 * x - COS36 * z) * 4.46, np.abs(SIN108 * (x - 1) - COS108 * z) * 4.46)
        dart_value = high(np.abs(z) * 4.46, np.abs(SIN144 * (x - 1) - COS144 * z) * 4.46)
    return np.where(r <= EPSILON, 1.0, np.where(dart, dart_value, kite))


def _five_fold(x, z, r=None):
    """The point turned (and mirrored) into the tenth of the plane about +x (POV-Ray's pentagon symmetry)."""
    r = np.sqrt(x * x + z * z) if r is None else r
    z = np.abs(z)
    turn = x < r * COS36
    far = x < r * COS108
    rot_sin, rot_cos = np.where(far, SIN144, SIN72), np.where(far, COS144, COS72)
    return np.where(turn, x * rot_cos + z * rot_sin, x), np.where(turn, np.abs(z * rot_cos - x * rot_sin), z)


# the tiles of tiling 25 as it subdivides them (a pentagon of three kinds, some with a flag of their
# own -- POV-Ray's insideQuad, insideWedge, sideA -- a star, a boat, a diamond)
P1, P2, P2_QUAD, P3, P3_WEDGE, STAR, BOAT, BOAT_WEDGE, DIAMOND, DIAMOND_A = range(10)


def _penrose_pentagons(x, z):
    """Tiling 25: each point followed down the subdivision of the pentagon tiles, one level a step."""
    r = np.sqrt(x * x + z * z)
    x, z = _five_fold(x, z, r)
    with np.errstate(divide="ignore", invalid="ignore"):
        levels = np.ceil(np.log(x * 2 * TAN36) / np.log(SQRPHI * SQRPHI))
    depth = np.where(np.isfinite(levels), np.maximum(0, levels), 0).astype(np.int64)
    x, z = x * np.power(INVSQRPHI * INVSQRPHI, depth), z * np.power(INVSQRPHI * INVSQRPHI, depth)
    depth = depth * 4
    kind = np.full(len(x), P1)
    while (depth > 0).any():
        going = depth > 0
        z = np.where(going, np.abs(z), z)
        fx, fz = _five_fold(x, z)
        x, z = np.where(going & (kind == P1), fx, x), np.where(going & (kind == P1), fz, z)
        k = kind
        q = INVSQRPHI * 0.5 / SIN36
        w = INVSQRPHI * 0.5 * COS72 / SIN36
        rules = [   # (where, the tile it becomes, its x, its z), tried in order
            ((k == P1) & (z < (x - 0.5 / TAN36) * TAN54 + 0.5), P2, x - 0.5 / TAN36 - INVPHI * 0.5 * COS72 / SIN36, z),
            (k == P1, STAR, x * COS36 + z * SIN36, z * COS36 - x * SIN36),
            ((k == P2) & (z < (x + 0.5 / SIN36) * TAN18), DIAMOND, x + 0.5 / SIN36 - INVSQRPHI * 0.5 / SIN36, z),
            (k == P2, P3, -(x * COS36 + z * SIN36) - COS72 * 0.5 / SIN36, (z * COS36 - x * SIN36) - SIN72 * 0.5 / SIN36),
            ((k == P2_QUAD) & (z < (x - q) * TAN54), P1, x - 0.5 / SIN36, z),
            ((k == P2_QUAD) & (z < (x - q) * TAN162), DIAMOND_A, -x, z),
            (k == P2_QUAD, P2_QUAD, x * COS108 - z * SIN108 + INVPHI * 0.5 / SIN36, z * COS108 + x * SIN108),
            ((k == P3_WEDGE) & (x > w), P2_QUAD, -(x - w - INVPHI * 0.5 / TAN36), z),
            ((k == P3) & (x < 0.5 * COS108 / SIN36), P2, x * COS144 + z * SIN144 - 0.5 / SIN36, z * COS144 - x * SIN144),
            ((k == P3) & (z > (x - q) * TAN126), P3, -(x * COS36 - z * SIN36) - COS72 * 0.5 / SIN36,
             (z * COS36 + x * SIN36) - SIN72 * 0.5 / SIN36),
            (k == P3, BOAT, x, z),
            (k == P3_WEDGE, BOAT_WEDGE, x, z),
            ((k == STAR) & (x < INVPHI * 0.5 / TAN36), P1, x, z),
            (k == STAR, P3_WEDGE, -(x - INVPHI / TAN36), z),
            (k == BOAT, P3_WEDGE, x * COS72 - z * SIN72 + 0.5 / SIN36, z * COS72 + x * SIN72),
            ((k == BOAT_WEDGE) & (x > PHI * 0.5 * COS108 / SIN36), P1, -x, z),
            (k == BOAT_WEDGE, P3_WEDGE, x + 0.5 / SIN36, z),
            (k == DIAMOND, P3_WEDGE, x, z),
            (k == DIAMOND_A, P1, x, z),
        ]
        where = [rule[0] for rule in rules]
        new_kind = np.select(where, [np.full(len(x), rule[1]) for rule in rules], kind)
        new_x = np.select(where, [rule[2] for rule in rules], x)
        new_z = np.select(where, [rule[3] for rule in rules], z)
        kind = np.where(going, new_kind, kind)
        x, z = np.where(going, new_x * PHI, x), np.where(going, new_z * PHI, z)
        depth = depth - going
    z = np.abs(z)
    sx, sz = _five_fold(x, z)
    pentagon_dist = np.abs(sx - 0.5 / TAN36) * 5.55 * INVPHI
    star_dist = lambda x, z: np.abs(SIN162 * (x - PHI * 0.5 / SIN36) - COS162 * z) * 5.55 * INVPHI
    bx, bz = _five_fold(-x, z)
    boat = np.minimum(np.maximum(5.0 / 6 - (np.abs(x - INVPHI * 0.5 * COS72 / SIN36) * 5.55 * INVPHI) / 6,
                                 np.maximum(5.0 / 6 - star_dist(bx, bz) / 6, 4.0 / 6 + TILING_EPSILON)),
                      5.0 / 6 - TILING_EPSILON)
    diamond_dist = np.abs(SIN18 * (x + INVPHI * 0.5 / SIN36) - COS18 * z) * 5.55 * INVPHI
    value = np.select(
        [kind == P1, (kind == P2) | (kind == P2_QUAD), (kind == P3) | (kind == P3_WEDGE), kind == STAR,
         (kind == BOAT) | (kind == BOAT_WEDGE)],
        [np.minimum(np.maximum(1.0 / 6 - pentagon_dist / 6, 0.0), 1.0 / 6 - TILING_EPSILON),
         np.minimum(np.maximum(2.0 / 6 - pentagon_dist / 6, 1.0 / 6 + TILING_EPSILON), 2.0 / 6 - TILING_EPSILON),
         np.minimum(np.maximum(3.0 / 6 - pentagon_dist / 6, 2.0 / 6 + TILING_EPSILON), 3.0 / 6 - TILING_EPSILON),
         np.minimum(np.maximum(4.0 / 6 - star_dist(x, z) / 6, 3.0 / 6 + TILING_EPSILON), 4.0 / 6 - TILING_EPSILON),
         boat],
        np.minimum(np.maximum(6.0 / 6 - diamond_dist / 6, 5.0 / 6 + TILING_EPSILON), 6.0 / 6 - TILING_EPSILON))
    return np.where(r <= EPSILON, 1.0, value)


_BY_NUMBER = {1: _square, 2: _hexagon, 3: _triangle, 4: _lozenge, 5: _rhombus, 6: _rectangle, 7: _octa_square,
              8: _square_triangle, 9: _hexa_triangle, 10: _square_offset, 11: _square_rectangle,
              12: _rectangle_square, 13: _square_internal, 14: _square_internal_5, 15: _square_double,
              16: _hexa_square_triangle, 17: lambda x, z: _hexa_square_triangle(x, z, six=True),
              18: _rectangle_pair, 19: lambda x, z: _hexa_tri(x, z, right=True),
              20: lambda x, z: _hexa_tri(x, z, right=False), 21: _square_tri, 22: _dodeca_tri,
              23: _dodeca_hex, 24: lambda x, z: _dodeca_hex(x, z, five=True),
              25: _penrose_pentagons, 26: lambda x, z: _penrose(x, z, rhombs=False), 27: lambda x, z: _penrose(x, z, rhombs=True)}


@pattern("tiling", params={"tiling_type": 1})
def _tiling(p, pig, gen):
    tile = _BY_NUMBER.get(int(pig.tiling_type))
    if tile is None:
        raise ValueError(f"tiling {pig.tiling_type}: POV-Ray's tilings are 1 to {max(TILINGS)}")
    return tile(p[:, 0], p[:, 2])
