"""Which cached samples POV-Ray 3.7's octree lets a lookup see.

POV-Ray files each radiosity sample in a node of an octree of power-of-two cells, chosen from the
sample's point and a radius (its harmonic mean distance x the error bound x 2^depth, divided by 8
below the first bounce), and a lookup walks only the nodes whose cells, widened by half a cell on
every side, hold the point looked up (the root's samples are seen always). At the first bounce the
cells are wide enough that every sample the reuse test would take is seen; deeper, some are not.
Coordinates carry POV-Ray's bias of 1e7 (so that cell numbers are positive), and the cell size is
at least the power of two that keeps them below 1e9.
"""
from __future__ import annotations

import math

import numpy as np

BIAS = 10000000.0                # POV-Ray's OT_BIAS
MAX_CELLS = 1000000000.0         # cell numbers stay below this (POV-Ray's SAFE_METHOD)
EXPONENT_ZERO = 127              # a node's size s is a cell of 2^(s - 127), as float exponents go
DEEP_OVERFILL = 8.0              # the factor below the first bounce (POV-Ray's octreeOverfillFactor)


def overfill(depth: int) -> float:
    """How much smaller than the reuse radius a sample's node may be, at bounce ``depth``."""
    return 1.0 if depth == 0 else DEEP_OVERFILL


def _floor_power_of_two(value: float) -> float:
    """The largest power of two not above ``value`` as a single-precision float (0 for 0)."""
    v = float(np.float32(value))
    if v <= 0.0:
        return 0.0
    mantissa, exponent = math.frexp(v)
    return math.ldexp(0.5, exponent)


def _holds(point, size: int, cell) -> bool:
    side = math.ldexp(1.0, size - EXPONENT_ZERO)
    return all(abs(point[k] + BIAS - (cell[k] + 0.5) * side) < side for k in range(3))


def parent(node):
    """The node one size up holding ``node`` (size, x, y, z)."""
    size, x, y, z = node
    return (size + 1, x >> 1, y >> 1, z >> 1)


def node_of(point, radius: float):
    """The node (size, x, y, z) POV-Ray files a sample at ``point`` of ``radius`` under."""
    low = [float(point[k]) - radius for k in range(3)]
    high = [float(point[k]) + radius for k in range(3)]
    side = _floor_power_of_two(max(high[k] - low[k] for k in range(3)))
    if side == 0.0:
        side = 1.0
    far = max(abs(v) for v in low) + BIAS
    while far / side > MAX_CELLS:
        side *= 2.0
    centre = [(low[k] + high[k]) / 2.0 for k in range(3)]
    node = (math.frexp(side)[1] - 1 + EXPONENT_ZERO,) + tuple(int(math.floor((centre[k] + BIAS) / side)) for k in range(3))
    while not (_holds(low, node[0], node[1:]) and _holds(high, node[0], node[1:])):
        node = parent(node)
    return node


class Root:
    """The octree's root node, grown as POV-Ray grows it when samples are filed (one per render)."""

    def __init__(self):
        self.node = None

    def grow(self, node):
        """Makes the root hold ``node``."""
        if self.node is None:
            self.node = node
            return
        while self.node[0] < node[0]:
            self.node = parent(self.node)
        cursor = node
        while cursor[0] < self.node[0]:
            cursor = parent(cursor)
        while cursor[1:] != self.node[1:]:
            self.node = parent(self.node)
            cursor = parent(cursor)


def cells(nodes: np.ndarray):
    """Centres (N, 3) and half widths (N,) of nodes (N, 4), in biased coordinates."""
    side = np.ldexp(1.0, nodes[:, 0] - EXPONENT_ZERO)
    return (nodes[:, 1:] + 0.5) * side[:, None], side


def seen(points: np.ndarray, centres: np.ndarray, sides: np.ndarray, at_root: np.ndarray) -> np.ndarray:
    """Whether lookups at ``points`` (N, 3) walk down to the nodes of pairs' samples (centres, sides)."""
    inside = np.all(np.abs(points + BIAS - centres) < sides[:, None], axis=1)
    return inside | at_root
