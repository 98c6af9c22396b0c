"""Where each ray of a batch stands in POV-Ray's depth-first order of a pixel's ray tree.

POV-Ray traces one pixel's tree at a time: a surface is shaded (layer by layer), then the ray
through it is traced with all its subtree, then each layer's mirrored ray.  What it draws from
its sequences of numbers as it shades (subsurface light's, ``tracer/subsurface``) follows that
order, which the batched integrator does not.  An order is (keys (N,), unit): a ray's key is its
camera ray's index times ``ROOT_UNIT`` plus one base-``BASE`` digit per step down its tree (1
the ray through the surface, 2 + k layer k's mirrored ray), ``unit`` the weight of its
digit (its own last digit's weight; its children's is unit / BASE): sorting shadings by (key, layer) gives
POV-Ray's order.  None: not known (too deep).
"""
from __future__ import annotations

import numpy as np

BASE = 16
# digits for twelve steps down a tree below at most 2^14 camera rays
DEPTH = 12
ROOT_UNIT = BASE ** DEPTH
MOST_CAMERA_RAYS = 2 ** 14
THROUGH = 1                 # the digit of the ray through a surface (refracted, straight on, totally reflected)
MIRROR = 2                  # + the layer's index: a layer's mirrored ray


def camera(count: int):
    """The order of ``count`` camera rays traced in this order, or None when too many."""
    if count > MOST_CAMERA_RAYS:
        return None
    return np.arange(count, dtype=np.int64) * ROOT_UNIT, ROOT_UNIT


def rows(order, r):
    """The order of the rays ``r`` of a batch (the same rays, fewer)."""
    return None if order is None else (order[0][r], order[1])


def child(order, r, digit: int):
    """The order of the rays the rays ``r`` of a batch send on with ``digit``; None below the last digit."""
    if order is None or order[1] < BASE:
        return None
    unit = order[1] // BASE
    return order[0][r] + min(int(digit), BASE - 1) * unit, unit
