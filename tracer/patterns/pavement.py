"""POV-Ray 3.7's ``pavement`` pattern: the plane x-z paved with polyominoes or polyiamonds, each
drawn with its joints (0 on a tile's outline rising to 1 inside a joint's width).  povc has the
square pavements (``number_of_sides 4``) and the triangle ones (``3``), with all their
``number_of_tiles`` (1 to 6 cells a piece), ``pattern`` (the ways to join them: 1, 1, 2, 5, 12, 35
of them for squares, 1, 1, 1, 3, 4, 12 for triangles), ``form`` (how a piece's inner turns are
drawn), ``interior`` and ``exterior`` (0 to 2: its inner and outer corners); and the hexagon
ones (``6``: 1 to 5 hexagons a piece, 1, 1, 3, 7, 22 patterns), on the triangles' lattice.

Each cell of the plane belongs to a piece; which of its sides and corners are the piece's
outline is a bit mask looked up in POV-Ray's tables (below), by the cell's place in the
pavement's period.  Squares: 1 the side at z + 1, 2 the side at x + 1, 4 the side at z, 8 the
side at x; 0x10 .. 0x80 the corners (x, z + 1), (x + 1, z + 1), (x + 1, z), (x, z) where the
outline turns inwards.  Triangles: 1, 2, 4 their three sides, the higher bits their corners.
"""
from __future__ import annotations

import numpy as np

from .pavement_hexagons import HEXAGON_PATTERNS, hexagon_cell_index
from .registry import pattern

# the masks of the cells of each pavement period: POV-Ray's tables, by number of squares a piece
# (one row per ``pattern``)
DOMINO = (
    (0x0E, 0x0B),
)

TROMINOES = (
    (0x0D, 0x05, 0x07, 0x0D, 0x05, 0x07),
    (0x0E, 0x0D, 0x16, 0x49, 0x07, 0x0B),
)

TETROMINOES = (
    (0x0D, 0x05, 0x05, 0x07, 0x0D, 0x05, 0x05, 0x07, 0x0D, 0x05, 0x05, 0x07, 0x0D, 0x05, 0x05, 0x07),
    (0x0E, 0x0D, 0x05, 0x16, 0x49, 0x05, 0x07, 0x0B, 0x0E, 0x0D, 0x05, 0x16, 0x49, 0x05, 0x07, 0x0B),
    (0x0D, 0x34, 0x07, 0x0B, 0x07, 0x0B, 0x0D, 0x34, 0x0D, 0x34, 0x07, 0x0B, 0x07, 0x0B, 0x0D, 0x34),
    (0x0C, 0x06, 0x0C, 0x06, 0x09, 0x03, 0x09, 0x03, 0x0C, 0x06, 0x0C, 0x06, 0x09, 0x03, 0x09, 0x03),
    (0x07, 0x2C, 0x07, 0x2C, 0x0D, 0x83, 0x0D, 0x83, 0x2C, 0x07, 0x2C, 0x07, 0x83, 0x0D, 0x83, 0x0D),
)

PENTOMINOES = (
    (0x0D, 0x05, 0x05, 0x05, 0x07, 0x0D, 0x05, 0x05, 0x05, 0x07),
    (0x0E, 0x0D, 0x05, 0x05, 0x16, 0x49, 0x05, 0x05, 0x07, 0x0B),
    (0x07, 0x0C, 0x06, 0x0C, 0x24, 0x0D, 0x81, 0x03, 0x09, 0x03),
    (0x0D, 0x05, 0x34, 0x07, 0x0B, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F),
    (0x0D, 0xF0, 0x07, 0x0B, 0x0E, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F),
    (0x0E, 0x0A, 0x49, 0x05, 0x07, 0x0D, 0x05, 0x16, 0x0A, 0x0B),
    (0x0B, 0x0E, 0x49, 0x16, 0x49, 0x07, 0x0D, 0x16, 0x49, 0x16),
    (0x2C, 0x05, 0x16, 0x0B, 0x0E, 0x0B, 0x0E, 0x49, 0x05, 0x83),
    (0x0E, 0x49, 0x05, 0x16, 0x0B, 0x0E, 0x49, 0x05, 0x16, 0x0B),
    (0x0E, 0x0D, 0xC1, 0x16, 0x0B, 0x49, 0x34, 0x07, 0x0B, 0x0E),
    (0x07, 0x2C, 0x05, 0x07, 0x2C, 0x0D, 0x83, 0x0D, 0x05, 0x83),
    (0x0D, 0x34, 0x07, 0x0D, 0xC1, 0x07, 0x0A, 0x0B, 0x0E, 0x0A),
)

HEXOMINOES = (
    (0x0D, 0x05, 0x05, 0x05, 0x05, 0x07, 0x0D, 0x05, 0x05, 0x05, 0x05, 0x07),
    (0x2C, 0x05, 0x05, 0x05, 0x07, 0x0E, 0x0B, 0x0D, 0x05, 0x05, 0x05, 0x83),
    (0x0D, 0x34, 0x05, 0x05, 0x07, 0x0E, 0x07, 0x0B, 0x0D, 0x05, 0x05, 0xC1),
    (0x0D, 0x05, 0x34, 0x05, 0x07, 0x0E, 0x05, 0x07, 0x0B, 0x0D, 0x05, 0xC1),
    (0x0D, 0x83, 0x2C, 0x05, 0x05, 0x07, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F),
    (0x0C, 0x24, 0x05, 0x07, 0x0C, 0x06, 0x09, 0x03, 0x0D, 0x05, 0x81, 0x03),
    (0x07, 0x0C, 0x06, 0x0D, 0x14, 0x24, 0x0D, 0x81, 0x41, 0x07, 0x09, 0x03),
    (0x0D, 0x05, 0x83, 0x2C, 0x05, 0x07, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F),
    (0x07, 0x0C, 0x24, 0x07, 0x0C, 0x24, 0x0D, 0x81, 0x03, 0x0D, 0x81, 0x03),
    (0x0C, 0x04, 0x06, 0x0C, 0x04, 0x06, 0x09, 0x01, 0x03, 0x09, 0x01, 0x03),
    (0x0E, 0x0D, 0x14, 0x06, 0x48, 0x06, 0x09, 0x12, 0x09, 0x41, 0x07, 0x0B),
    (0x0D, 0x05, 0x16, 0x49, 0x16, 0x0B, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F),
    (0x0D, 0x34, 0x05, 0x16, 0x0E, 0x0B, 0x0E, 0x0B, 0x49, 0x05, 0xC1, 0x07),
    (0x0D, 0x34, 0x07, 0x16, 0x0A, 0x0D, 0x0A, 0x49, 0x07, 0xC1, 0x07, 0x0D),
    (0x0D, 0x14, 0x82, 0x0E, 0x09, 0x03, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F),
    (0x0E, 0x0D, 0xD0, 0x06, 0x09, 0x03, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F),
    (0x0D, 0xF0, 0x05, 0x07, 0x0E, 0x0B, 0x0E, 0x0B, 0x0D, 0x05, 0xF0, 0x07),
    (0x0E, 0x0B, 0x0D, 0x05, 0x05, 0x92, 0x68, 0x05, 0x05, 0x07, 0x0E, 0x0B),
    (0x0E, 0x49, 0x05, 0x16, 0x0A, 0x0B, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F),
    (0x0B, 0x2C, 0x05, 0x05, 0x83, 0x0E, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F),
    (0x0B, 0x0A, 0x2C, 0x05, 0x05, 0x07, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F),
    (0x2C, 0x05, 0x05, 0x16, 0x0B, 0x0E, 0x0E, 0x0B, 0x05, 0x83, 0x49, 0x05),
    (0x0A, 0x0D, 0xC1, 0x16, 0x49, 0x34, 0x07, 0x0A, 0x0E, 0x0B, 0x0E, 0x0B),
    (0x0D, 0x16, 0x0D, 0x05, 0x92, 0x0B, 0x0E, 0x68, 0x05, 0x07, 0x49, 0x07),
    (0x0D, 0x16, 0x0D, 0x16, 0x16, 0x49, 0x16, 0x49, 0x49, 0x07, 0x49, 0x07),
    (0x0C, 0x06, 0x0C, 0x06, 0x09, 0x12, 0x09, 0x12, 0x07, 0x49, 0x07, 0x49),
    (0x2C, 0x07, 0x2C, 0x07, 0x92, 0x0D, 0x92, 0x0D, 0x49, 0x07, 0x49, 0x07),
    (0x0E, 0x49, 0x05, 0x16, 0x49, 0x07, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F),
    (0x0D, 0x16, 0x0B, 0x0E, 0x49, 0x07, 0x16, 0x49, 0x05, 0x83, 0x2C, 0x05),
    (0x07, 0x0E, 0x49, 0x34, 0x07, 0x49, 0x0D, 0xC1, 0x16, 0x0B, 0x0D, 0x16),
    (0x2C, 0x05, 0xC1, 0x07, 0x0E, 0x0B, 0x0B, 0x0D, 0x34, 0x05, 0x83, 0x0E),
    (0x0E, 0x0B, 0x0D, 0x34, 0xC1, 0x07, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F, 0x0F),
    (0x0D, 0x05, 0x16, 0x2C, 0x07, 0x0A, 0x0A, 0x0D, 0x83, 0x49, 0x05, 0x07),
    (0x2C, 0xC1, 0x05, 0x07, 0x0E, 0x0B, 0x0E, 0x0B, 0x0D, 0x05, 0x34, 0x83),
    (0x0A, 0x0D, 0x05, 0x92, 0x68, 0x05, 0x07, 0x0A, 0x0B, 0x0E, 0x0E, 0x0B),
)

# the triangle pavements' masks (POV-Ray's tables, by number of triangles a piece, one row per pattern)
TRIANGLE_TRIAMONDS = (
    (0x215, 0x344, 0x126, 0x126, 0x344, 0x215),
)

TRIANGLE_TETRIAMONDS = (
    (0x126, 0x126, 0x144, 0x144, 0x126, 0x126, 0x144, 0x144),
    (0x611, 0x344, 0x126, 0x423, 0x611, 0x344, 0x126, 0x423),
    (0x005, 0x000, 0x006, 0x003, 0x000, 0x005, 0x003, 0x006),
)

TRIANGLE_PENTIAMONDS = (
    (0x215, 0x244, 0x004, 0x144, 0x126, 0x126, 0x144, 0x004, 0x244, 0x215),
    (0x215, 0x244, 0x244, 0x611, 0x611, 0x244, 0x244, 0x215, 0x423, 0x423),
    (0x146, 0x126, 0x344, 0x611, 0x611, 0x344, 0x126, 0x146, 0x522, 0x522),
    (0x005, 0x000, 0x244, 0x215, 0x003, 0x003, 0x215, 0x244, 0x000, 0x005),
)

TRIANGLE_HEXIAMONDS = (
    (0x215, 0x244, 0x004, 0x004, 0x244, 0x215, 0x215, 0x244, 0x004, 0x004, 0x244, 0x215),
    (0x413, 0x522, 0x144, 0x004, 0x244, 0x215, 0x413, 0x522, 0x144, 0x004, 0x244, 0x215),
    (0x003, 0x126, 0x144, 0x000, 0x244, 0x215, 0x003, 0x126, 0x144, 0x000, 0x244, 0x215),
    (0x215, 0x244, 0x004, 0x000, 0x006, 0x003, 0x004, 0x244, 0x215, 0x003, 0x006, 0x000),
    (0x005, 0x000, 0x244, 0x215, 0x245, 0x211, 0x005, 0x211, 0x245, 0x215, 0x244, 0x000),
    (0x245, 0x211, 0x215, 0x244, 0x244, 0x211, 0x245, 0x211, 0x244, 0x244, 0x215, 0x211),
    (0x215, 0x244, 0x244, 0x611, 0x522, 0x146, 0x146, 0x522, 0x611, 0x244, 0x244, 0x215),
    (0x005, 0x000, 0x244, 0x215, 0x146, 0x122, 0x122, 0x146, 0x215, 0x244, 0x000, 0x005),
    (0x005, 0x000, 0x006, 0x126, 0x344, 0x211, 0x005, 0x211, 0x344, 0x126, 0x006, 0x000),
    (0x215, 0x344, 0x122, 0x122, 0x344, 0x215, 0x215, 0x344, 0x122, 0x122, 0x344, 0x215),
    (0x005, 0x000, 0x006, 0x006, 0x000, 0x005, 0x006, 0x000, 0x005, 0x005, 0x000, 0x006),
    (0x691, 0x3C4, 0x5A2, 0x5A2, 0x3C4, 0x691, 0x5A2, 0x3C4, 0x691, 0x691, 0x3C4, 0x5A2),
)

SQUARE_PATTERNS = (1, 1, 2, 5, 12, 35)      # the patterns of square pavements, by number of tiles
TRIANGLE_PATTERNS = (1, 1, 1, 3, 4, 12)     # and of triangle pavements
PATTERNS = {4: SQUARE_PATTERNS, 3: TRIANGLE_PATTERNS, 6: HEXAGON_PATTERNS}
SIDES = (3, 4, 6)
FORMS = {3: 3, 4: 4, 6: 3}                  # form is taken modulo these
SQRT3 = 1.7320508075688772935274463415059   # POV-Ray's, as written there
SQRT3_2 = 0.86602540378443864676372317075294

# How a cell (x, z) of a hexomino pavement finds its entry, by pattern (0-based): the period's
# shape and its shear -- POV-Ray's cases, as (kind, row length)
_HEXOMINO_CELL = {
    **{n: ("a", 6) for n in (0, 1, 2, 3, 5, 6, 8, 9)},
    **{n: ("shear5", 0) for n in (4, 7, 19, 20)}, **{n: ("shear1", 0) for n in (11, 18, 27)},
    **{n: ("d", 4) for n in (10, 12, 21, 22, 24, 25, 26)}, **{n: ("e", 3) for n in (13, 32)},
    14: ("f", 3), 15: ("g", 2), 16: ("h", 6), 17: ("h", 6), 23: ("i", 6), 28: ("i", 6),
    29: ("j", 6), 30: ("j", 6), 31: ("k", 0), 33: ("l", 0), 34: ("m", 4)}


def _hexomino_index(xv, zv, n):
    kind, row = _HEXOMINO_CELL[n]
    if kind == "a":
        return xv % 6 + (zv & 1) * row
    if kind in ("shear5", "shear1", "k"):
        zv = zv % (3 if kind == "k" else 6)
        return (xv + {"shear5": 5, "shear1": 1, "k": 4}[kind] * zv) % 6
    if kind == "d":
        return (xv & 3) + (zv % 3) * row
    if kind == "e":
        return xv % 3 + (zv & 3) * row
    if kind == "f":
        zv = zv % 6
        return (xv + 2 * (zv // 2)) % 3 + (zv & 1) * row
    if kind == "g":
        xv = xv % 6
        return (xv & 1) + ((zv + xv // 2) % 3) * row
    if kind in ("h", "i"):
        zv = zv % 12
        return (xv + (1 if kind == "h" else 4) * (zv // 2)) % 6 + (zv & 1) * row
    if kind == "j":
        zv = zv & 3
        return (xv + 3 * (zv // 2)) % 6 + (zv & 1) * row
    if kind == "l":
        return (xv + 7 * (zv % 12)) % 12
    zv = zv % 6                                        # "m"
    return ((xv + 2 * (zv // 3)) & 3) + (zv % 3) * row


def _pentomino_index(xv, zv, n):
    if n in (0, 1):
        return xv % 5 + (zv & 1) * 5
    if n in (2, 9, 10):
        zv = zv % 10
        return (xv + (4 if n == 10 else 3) * (zv // 2)) % 5 + (zv & 1) * 5
    if n in (3, 4):
        return (xv + 2 * (zv % 5)) % 5
    return (xv + {5: 1, 6: 1, 8: 1, 11: 8, 7: 3}[n] * (zv % 10)) % 10


def square_cell_masks(xv, zv, tiles: int, number: int) -> np.ndarray:
    """The outline mask of each integer cell (xv, zv) of a square pavement (``pattern`` number 1-based)."""
    n = number - 1
    if tiles == 6:
        return np.asarray(HEXOMINOES[n], np.int64)[_hexomino_index(xv, zv, n)]
    if tiles == 5:
        return np.asarray(PENTOMINOES[n], np.int64)[_pentomino_index(xv, zv, n)]
    if tiles == 4:
        return np.asarray(TETROMINOES[n], np.int64)[(xv & 3) + (zv & 3) * 4]
    if tiles == 3:
        return np.asarray(TROMINOES[n], np.int64)[xv % 3 + (zv & 1) * 3]
    if tiles == 2:
        return np.asarray(DOMINO[0], np.int64)[zv & 1]
    return np.full(len(xv), 0x0F, np.int64)


def _triangle_index(xv, zv, tiles, n):
    """The entry of triangle (xv, zv) in its pavement's table row, and the row."""
    if tiles == 6:
        if n in (0, 1, 9):
            return (xv + 5 * zv) % 6, TRIANGLE_HEXIAMONDS[n]
        if n in (2, 10, 11):
            return (xv + 3 * (zv & 1)) % 6, TRIANGLE_HEXIAMONDS[n]
        if n in (3, 4, 8):
            return (xv + (14 if n == 3 else 8) * ((zv % 6) // 2)) % 6 + (zv & 1) * 6, TRIANGLE_HEXIAMONDS[n]
        if n == 5:
            return xv % 6 + (zv & 1) * 6, TRIANGLE_HEXIAMONDS[n]
        return ((xv - (zv % 12) // 3) & 3) + (zv % 3) * 4, TRIANGLE_HEXIAMONDS[n]
    if tiles == 5:
        if n in (0, 1, 2):
            return (xv + 5 * (zv & 1)) % 10, TRIANGLE_PENTIAMONDS[n]
        return (xv + 3 * (zv % 10)) % 10, TRIANGLE_PENTIAMONDS[n]
    if tiles == 4:
        zv = zv & 3
        return ((xv + zv) & 3) + (zv & 1) * 4, TRIANGLE_TETRIAMONDS[n]
    return (xv + 3 * (zv & 1)) % 6, TRIANGLE_TRIAMONDS[n]


def triangle_cell_masks(xv, zv, tiles: int, number: int, hexagons=False) -> np.ndarray:
    """The outline mask of each triangle (xv, zv) of a triangle pavement, or of a hexagon one
    (``hexagons``), ``pattern`` 1-based."""
    if hexagons:
        index, row = hexagon_cell_index(xv, zv, tiles, number - 1)
        return np.asarray(row, np.int64)[index]
    if tiles == 2:
        return np.full(len(xv), 0x166, np.int64)
    if tiles == 1:
        return np.full(len(xv), 0x07, np.int64)
    index, row = _triangle_index(xv, zv, tiles, number - 1)
    return np.asarray(row, np.int64)[index]


def _triangle_pavement(x, z, how, form, interior, exterior, hexagons=False):
    """The value in triangles of outline masks ``how``, (x, z) folded into the unit triangle with
    corners (0, 0), (1, 0), (1/2, sqrt(3)/2).  The hexagon pavements (``hexagons``) also round
    the corners where three pieces meet, and have no exterior."""
    out = np.zeros(len(x))
    for bit, value in ((0x01, 1.0 - (np.abs(SQRT3 * x - z) * SQRT3)),
                       (0x02, 1.0 - (np.abs(SQRT3 * (1.0 - x) - z) * SQRT3)), (0x04, 1.0 - (z * 2.0 * SQRT3))):
        out = np.where((how & bit) != 0, np.maximum(out, value), out)
    dist1 = 1.0 - np.abs(SQRT3 * z + x)
    dist2 = 1.0 - np.abs(SQRT3 * z - x + 1.0)
    dist3 = 1.0 - (x * 2.0)
    meeting = {0x83: 0x4000, 0x85: 0x2000, 0x86: 0x1000}
    free = lambda bits: ((how & bits) == 0x00) | (((how & meeting[bits]) == meeting[bits]) if hexagons else False)
    if interior == 1:
        corners = ((free(0x83) & (dist1 < 0) & (dist2 < 0),
                    np.minimum(3.0 / 2.0 * np.abs(SQRT3 * z + x) - 2.0, 3.0 / 2.0 * np.abs(SQRT3 * z - x + 1.0) - 2.0)),
                   (free(0x85) & (dist1 > 0) & (dist3 > 0),
                    np.minimum(1.0 - 3.0 / 2.0 * np.abs(SQRT3 * z + x), 1.0 - (x * 3.0))),
                   (free(0x86) & (dist3 < 0) & (dist2 > 0),
                    np.minimum(1.0 - 3.0 / 2.0 * np.abs(SQRT3 * z - x + 1.0), (x * 3.0) - 2.0)))
    elif interior == 2:
        corners = ((free(0x83), 1.0 - (np.sqrt((x - 0.5) * (x - 0.5) + (z - SQRT3_2) * (z - SQRT3_2)) * 3.0)),
                   (free(0x85), 1.0 - (np.sqrt(x * x + z * z) * 3.0)),
                   (free(0x86), 1.0 - (np.sqrt((x - 1.0) * (x - 1.0) + z * z) * 3.0)))
    else:
        corners = ((free(0x83), 1.0 - ((SQRT3_2 - z) * 2.0 * SQRT3)),
                   (free(0x85), 1.0 - (np.abs(SQRT3 * x + z) * SQRT3)),
                   (free(0x86), 1.0 - (np.abs(SQRT3 * (x - 1.0) - z) * SQRT3)))
    for where, value in corners:
        out = np.where(where, np.maximum(out, value), out)
    # the outer corners replace the value
    if hexagons:
        pass
    elif exterior == 2:
        rounded = ((((how & 0x03) == 0x03) & (dist1 <= 0.0) & (dist2 <= 0.0))
                   | (((how & 0x06) == 0x06) & (dist2 >= 0.0) & (dist3 <= 0.0))
                   | (((how & 0x05) == 0x05) & (dist1 >= 0.0) & (dist3 >= 0.0)))
        u, v = x - 0.5, z - SQRT3_2 / 3.0
        out = np.where(rounded, np.minimum(1.0, 2 * SQRT3 * np.sqrt(u * u + v * v)), out)
    elif exterior == 1:
        side1 = 1.0 - (np.abs(SQRT3 * x - z) * SQRT3)
        side2 = 1.0 - (np.abs(SQRT3 * (1.0 - x) - z) * SQRT3)
        side3 = 1.0 - (z * 2.0 * SQRT3)
        u, v = x - 0.5, z - SQRT3_2 / 3.0
        for bits, a, b, value in ((0x03, side1, side2, np.abs(v * 2.0 * SQRT3)),
                                  (0x06, side2, side3, np.abs(SQRT3 * u - v) * SQRT3),
                                  (0x05, side1, side3, np.abs(SQRT3 * u + v) * SQRT3)):
            out = np.where(((how & bits) == bits) & (a >= 0.0) & (b >= 0.0), np.minimum(1.0, value), out)
    # the form of the inner turns replaces it, the first that applies
    turns = (((0x120, (dist1 < 0) & (dist2 < 0)), (0x140, (dist1 > 0) & (dist3 > 0)),
              (0x210, (dist1 < 0) & (dist2 < 0)), (0x240, (dist3 < 0) & (dist2 > 0)),
              (0x410, (dist1 > 0) & (dist3 > 0)), (0x420, (dist3 < 0) & (dist2 > 0))))
    if form in (1, 2):
        done = np.zeros(len(x), bool)
        centres = ((0.0, 0.0), (0.5, SQRT3_2), (1.0, 0.0), (0.5, SQRT3_2), (1.0, 0.0), (0.0, 0.0))
        bevels = (-dist1 * 2, dist1 * 2, -dist2 * 2, dist2 * 2, dist3 * 2, -dist3 * 2)
        for k, (bits, where) in enumerate(turns):
            hit = ~done & ((how & bits) == bits) & where
            if form == 2:
                u = x if centres[k][0] == 0.0 else x - centres[k][0]
                v = z if centres[k][1] == 0.0 else z - centres[k][1]
                value = np.minimum(np.maximum(2.0 * SQRT3 * (np.sqrt(u * u + v * v) - SQRT3 / 3.0), 0.0), 1.0)
            else:
                value = np.minimum(bevels[k], 1.0)
            out, done = np.where(hit, value, out), done | hit
    return out


def _triangles(x, z, tiles, number, form, interior, exterior, hexagons=False):
    """A triangle (or hexagon) pavement: the point's triangle (xv, zv) and its place in it, as
    POV-Ray folds it."""
    xv = np.floor(x).astype(np.int64)
    zv = np.floor(z / SQRT3).astype(np.int64)
    x, z = x - xv, z - SQRT3 * zv
    xv, zv = xv * 2, zv * 2
    upper = z > SQRT3_2
    right = x > 0.5
    z = np.where(upper, z - SQRT3_2, z)
    x = np.where(upper, np.where(right, x - 0.5, x + 0.5), x)
    xv = np.where(upper, np.where(right, xv + 1, xv - 1), xv)
    zv = np.where(upper, zv + 1, zv)
    with np.errstate(divide="ignore", invalid="ignore"):
        left = (x == 0.0) | (np.where(x == 0.0, 0.0, z / np.where(x == 0.0, 1.0, x)) > SQRT3)
    z, x, xv = np.where(left, SQRT3_2 - z, z), np.where(left, 0.5 - x, x), np.where(left, xv - 1, xv)
    with np.errstate(divide="ignore", invalid="ignore"):
        beyond = (x == 1.0) | (np.where(x == 1.0, 0.0, z / np.where(x == 1.0, 1.0, 1.0 - x)) > SQRT3)
    z, x, xv = np.where(beyond, SQRT3_2 - z, z), np.where(beyond, 1.5 - x, x), np.where(beyond, xv + 1, xv)
    how = triangle_cell_masks(xv, zv, tiles, number, hexagons)
    return _triangle_pavement(x, z, how, form, interior, exterior, hexagons)


def _has(how, bits):
    return (how & bits) == bits


def _square_pavement(x, y, how, form, interior, exterior):
    """The value in cells of outline masks ``how``, at (x, y) in [0, 1)^2 within them."""
    out = np.zeros(len(x))
    done = np.zeros(len(x), bool)
    # the form of a piece's inner turns: a quarter circle (2), a bevel (1), a square corner (0);
    # each corner's expressions as POV-Ray writes them
    def circle(u, v):
        return np.minimum(np.abs(np.sqrt(u * u + v * v) - 1.0), 1.0)

    forms = {
        2: ((0x16, lambda: circle(2 * x, 2 - 2 * y)), (0x2C, lambda: circle(2 - 2 * x, 2 - 2 * y)),
            (0x49, lambda: circle(2 - 2 * x, 2 * y)), (0x83, lambda: circle(2 * x, 2 * y))),
        1: ((0x16, lambda: np.minimum(np.abs(2 * x - 2 * y + 1.0), 1.0)),
            (0x2C, lambda: np.minimum(np.abs((2 - 2 * y) - 2 * x + 1.0), 1.0)),
            (0x49, lambda: np.minimum(np.abs(2 * y - 2 * x + 1.0), 1.0)),
            (0x83, lambda: np.minimum(np.abs(2 * x - (2 - 2 * y) + 1.0), 1.0))),
        0: ((0x16, lambda: np.maximum(np.maximum(2 * x - 1, 1 - 2 * y), np.minimum(1 - 2 * x, 2 * y - 1))),
            (0x2C, lambda: np.maximum(np.maximum(1 - 2 * x, 1 - 2 * y), np.minimum(2 * x - 1, 2 * y - 1))),
            (0x49, lambda: np.maximum(np.maximum(1 - 2 * x, 2 * y - 1), np.minimum(2 * x - 1, 1 - 2 * y))),
            (0x83, lambda: np.maximum(np.maximum(2 * x - 1, 2 * y - 1), np.minimum(1 - 2 * x, 1 - 2 * y)))),
    }
    for bits, value in forms.get(form, ()):
        hit = ~done & _has(how, bits)
        out, done = np.where(hit, value(), out), done | hit
    # the sides on the outline
    for bit, value in ((0x01, 2 * y - 1), (0x02, 2 * x - 1), (0x04, 1 - 2 * y), (0x08, 1 - 2 * x)):
        out = np.where(~done & ((how & bit) != 0), np.maximum(out, value), out)
    # the inner corners
    inner = ((0x40, 2 - 2 * x, 2 * y, 2 * x - 1, 1 - 2 * y), (0x80, 2 * x, 2 * y, 1 - 2 * x, 1 - 2 * y),
             (0x10, 2 * x, 2 - 2 * y, 1 - 2 * x, 2 * y - 1), (0x20, 2 - 2 * x, 2 - 2 * y, 2 * x - 1, 2 * y - 1))
    for bit, u, v, s, t in inner:
        if interior == 2:
            value = 1.0 - np.sqrt(u * u + v * v)
        elif interior == 1:
            value = 1.0 - (u + v)
        else:
            value = np.minimum(s, t)
        out = np.where(~done & ((how & bit) != 0), np.maximum(out, value), out)
    # the outer corners
    if exterior == 2:
        u, v = 2 * x - 1, 2 * y - 1
        round_corner = ((_has(how, 0x06) & (u >= 0.0) & (v <= 0.0)) | (_has(how, 0x0C) & (u <= 0.0) & (v <= 0.0))
                        | (_has(how, 0x09) & (u <= 0.0) & (v >= 0.0)) | (_has(how, 0x03) & (u >= 0.0) & (v >= 0.0)))
        value = np.minimum(np.sqrt(u * u + v * v), 1.0)
        out = np.where(~done & round_corner, np.maximum(out, value), out)
    elif exterior == 1:
        for bits, u, v in ((0x06, 2 - 2 * x, 2 * y), (0x0C, 2 * x, 2 * y), (0x09, 2 * x, 2 - 2 * y),
                           (0x03, 2 - 2 * x, 2 - 2 * y)):
            value = np.minimum(2.0 - (u + v), 1.0)
            out = np.where(~done & _has(how, bits), np.maximum(out, value), out)
    return out


@pattern("pavement", params={"number_of_sides": 3, "number_of_tiles": 1, "pavement_pattern": 1,
                             "form": (0.0, 0.0, 0.0), "exterior": 0, "interior": 0})
def _pavement(p, pig, gen):
    sides, tiles, number = int(pig.number_of_sides), int(pig.number_of_tiles), int(pig.pavement_pattern)
    if sides not in SIDES:
        raise ValueError("number_of_sides of pavement must be 3, 4 or 6.")
    if not 1 <= tiles <= len(PATTERNS[sides]):
        raise ValueError(f"number_of_tiles of pavement must be between 1 and {len(PATTERNS[sides])}.")
    if not 1 <= number <= PATTERNS[sides][tiles - 1]:
        raise ValueError(f"pattern value for pavement is out of range. max per tile:{PATTERNS[sides]}")
    form = int(pig.form[0] if isinstance(pig.form, tuple) else pig.form) % 256 % FORMS[sides]
    x, z = p[:, 0], p[:, 2]
    if sides in (3, 6):
        return _triangles(x, z, tiles, number, form, int(pig.interior), int(pig.exterior), hexagons=sides == 6)
    xv, zv = np.floor(x).astype(np.int64), np.floor(z).astype(np.int64)
    how = square_cell_masks(xv, zv, tiles, number)
    return _square_pavement(x - np.floor(x), z - np.floor(z), how, form, int(pig.interior), int(pig.exterior))
