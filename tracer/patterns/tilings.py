"""Tilings of space with a few colours: brick, hexagon, square, triangular.

Each returns a whole number, the index of the tile's colour: 0 (mortar) or 1
(brick); 0..2 for hexagon; 0..3 for square; 0..5 for triangular.  The SDL
gives the colours as a list (``hexagon color A, color B, color C``), which
becomes a colour map with entry i at value i (``sdl/materials.py``), and, as
in POV-Ray, these patterns have no frequency unless one is given.  hexagon,
square and triangular tile the x-z plane (they are the same along y).
"""
from __future__ import annotations

import numpy as np

from .pigments import single
from .registry import pattern

EPSILON = 1e-10     # POV-Ray's

# the default colours, as POV-Ray's
BRICK_MAP = ((0, (0.5, 0.5, 0.5)), (1, (0.6, 0.15, 0.15)))
HEXAGON_MAP = ((0, (0, 0, 1)), (1, (0, 1, 0)), (2, (1, 0, 0)))
SQUARE_MAP = ((0, (1, 0, 0)), (1, (0, 1, 0)), (2, (0, 0, 1)), (3, (1, 1, 0)))
TRIANGULAR_MAP = SQUARE_MAP + ((4, (0, 1, 1)), (5, (1, 0, 1)))

SQRT3 = float(np.sqrt(3.0))
SQRT3_2 = SQRT3 / 2


def _fraction(v):
    """v minus its integer part (towards zero), moved into [0, 1): the brick's position in its course."""
    f = v - np.trunc(v)
    return np.where(f < 0.0, f + 1.0, f)


@pattern("brick", default_map=BRICK_MAP, frequency=0.0,
         params={"brick_size": (8.0, 3.0, 4.5), "mortar": 0.5 - 2 * EPSILON})
def _brick(p, pig, gen):
    """Courses of bricks (brick_size) along x and z, each course shifted by half a brick, in mortar.

    The mortar (its thickness ``mortar``) lies on the bottom, left and front
    side of each brick: 0 there, 1 in the brick.
    """
    mortar = single(pig.mortar)
    width, height, depth = (float(v) for v in pig.brick_size)
    x, y, z = (p[:, i] + (EPSILON + mortar) for i in range(3))
    in_mortar = _fraction(y / height) <= mortar / height             # between the courses
    odd_course = _fraction(y / height * 0.5) <= 0.5                  # courses alternate
    end_odd = _fraction(x / width) <= mortar / width
    end_even = _fraction(x / width + 0.5) <= mortar / width
    face_odd = _fraction(z / depth) <= mortar / depth
    face_even = _fraction(z / depth + 0.5) <= mortar / depth
    in_mortar |= np.where(odd_course, end_odd | face_even, end_even | face_odd)
    return np.where(in_mortar, 0.0, 1.0)


# hexagon: the plane is cut into a 6 x 6 grid of blocks half a hexagon wide and sqrt(3)/2 high;
# the colour of a block is given by its column and row, except in columns 1 and 4, whose blocks
# a hexagon's slanted edge cuts in two (the colours below and above that edge)
_HEX_ZONE = 0.866025404          # POV-Ray's sqrt(3)/2
_HEX_BY_ROW_OUTER = np.array([0, 1, 1, 2, 2, 0])       # columns 0 and 5
_HEX_BY_ROW_INNER = np.array([2, 2, 0, 0, 1, 1])       # columns 2 and 3
_HEX_BELOW_EDGE = np.array([0, 2, 1, 0, 2, 1])         # columns 1 and 4, below the slanted edge
_HEX_ABOVE_EDGE = np.array([2, 1, 0, 2, 1, 0])


@pattern("hexagon", default_map=HEXAGON_MAP, frequency=0.0)
def _hexagon(p, pig, gen):
    """Hexagons of side 1 in the x-z plane, in three colours, one centred on the origin."""
    x = np.abs(p[:, 0])                                            # mirrored about x = 0
    z = p[:, 2]
    z = np.where(z < 0.0, 5.196152424 - np.abs(z), z)             # shifted, not mirrored, below z = 0
    xs, zs = x / 0.5, z / _HEX_ZONE
    xs = xs - np.floor(xs / 6.0) * 6.0
    zs = zs - np.floor(zs / 6.0) * 6.0
    column = np.floor(xs).astype(np.int64) % 6
    row = np.floor(zs).astype(np.int64) % 6
    xl, zl = xs - column, zs - row
    xl = np.where((column + row) % 2 == 1, 1.0 - xl, xl)           # the edges of falling slope, flipped
    xl = np.where(xl == 0.0, 0.0001, xl)
    below = zl / xl < 1.0
    value = np.where(below, _HEX_BELOW_EDGE[row], _HEX_ABOVE_EDGE[row])
    value = np.where((column == 0) | (column == 5), _HEX_BY_ROW_OUTER[row], value)
    value = np.where((column == 2) | (column == 3), _HEX_BY_ROW_INNER[row], value)
    return value.astype(np.float64)


@pattern("square", default_map=SQUARE_MAP, frequency=0.0)
def _square(p, pig, gen):
    """Unit squares in the x-z plane in four colours: 0 at (even x, even z), 1 odd z, 3 odd x, 2 both."""
    odd_x = np.floor(p[:, 0]).astype(np.int64) & 1
    odd_z = np.floor(p[:, 2]).astype(np.int64) & 1
    return np.where(odd_x == 1, np.where(odd_z == 1, 2.0, 3.0), np.where(odd_z == 1, 1.0, 0.0))


@pattern("triangular", default_map=TRIANGULAR_MAP, frequency=0.0)
def _triangular(p, pig, gen):
    """Equilateral triangles of side 1 in the x-z plane, in six colours around each vertex.

    Space is folded into a 3 x sqrt(3) rectangle, its upper half mirrored onto
    the lower; in each unit column the point is in the middle triangle (0),
    the left (1) or the right one (3), the colour then turned by the column.
    """
    x, z = p[:, 0], p[:, 2]
    xs = x - 3.0 * np.floor(x / 3.0)
    zs = z - SQRT3 * np.floor(z / SQRT3)
    column = np.floor(xs)
    xs = xs - column
    upper = zs >= SQRT3_2
    zs = np.where(upper, SQRT3 - zs, zs)
    rest = 1.0 - xs
    inside = (xs != 0.0) & (rest != 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        left_ok = np.where(inside, zs / xs, 0.0) < SQRT3
        right_ok = np.where(inside, zs / rest, 0.0) < SQRT3
    answer = np.select([left_ok & right_ok, right_ok, left_ok], [0.0, 1.0, 3.0], 0.0)
    answer = np.where(inside, answer, 1.0)
    odd = answer.astype(np.int64) & 1
    answer = np.where(odd == 1, np.fmod(answer + 2.0 * column, 6.0), np.fmod(6.0 + answer - 2.0 * column, 6.0))
    return np.where(upper, 5.0 - answer, answer)
