"""Where a photon's leg lies in the tree of legs it branches into, so that legs traced in
batches (breadth first) can be put back in the order POV-Ray traces them (depth first): the
order its random draws for photons in media follow (``media_deposit.py``)."""
from __future__ import annotations

import numpy as np

# a leg's path: one base-8 digit per bounce (1: straight on, through or refracted, or totally
# reflected; 2 and on: reflected by the first, second, ... layer), the first bounce the most
# significant, so that sorting paths puts a photon's legs in POV-Ray's depth-first order
PATH_BASE, PATH_DIGITS = 8, 20


def child_path(path, branch):
    """The paths of the legs going on from legs ``path`` by ``branch`` (0: straight on or
    refracted, 1 + k: reflected by layer k), in the digit below the parent's own (past
    PATH_DIGITS bounces the parent's: those legs keep the batch's order)."""
    room = path < PATH_BASE ** (PATH_DIGITS - 1)
    return np.where(room, path * PATH_BASE + (1 + min(branch, PATH_BASE - 2)), path)


def path_order(path, level):
    """A key ordering legs of one photon as POV-Ray traces them (each leg before those going on
    from it, refraction before reflection): ``path`` padded to PATH_DIGITS digits (``level``: the
    legs' trace level, one more than their digits)."""
    digits = np.minimum(level - 1, PATH_DIGITS)
    return path * np.power(PATH_BASE, PATH_DIGITS - digits, dtype=np.int64)
