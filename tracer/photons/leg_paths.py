"""Where a photon's leg lies in the tree of legs it branches into, so that legs traced in
batches (breadth first) can be put back in the order POV-Ray traces them (depth first): the
order its random draws for photons in media follow (``media_deposit.py``).

A leg's path is one base-32 digit per bounce, the first bounce the most significant, so that
sorting paths puts a photon's legs in POV-Ray's depth-first order: 1 + b for a leg going straight
on (through, refracted or totally reflected) carrying band b of a photon split by dispersion (0
for one not split: POV-Ray traces the bands of a split photon one after another), then 1 + BANDS
+ k for the reflection by layer k (POV-Ray reflects after it refracts)."""
from __future__ import annotations

import numpy as np

PATH_BASE, PATH_DIGITS = 32, 12         # 32 ** 12 = 2 ** 60: int64 keys
BANDS = 16                              # digits for the bands of a split photon (more share the last)


def refracted_branch(band):
    """The branch (an array) of legs going straight on, refracted or totally reflected, carrying
    ``band`` (WHITE, -1: not split)."""
    return np.clip(band, 0, BANDS - 1)


def reflected_branch(layer: int) -> int:
    """The branch of legs reflected by texture layer ``layer``."""
    return BANDS + layer


def child_path(path, branch):
    """The paths of the legs going on from legs ``path`` by ``branch`` (``refracted_branch``,
    ``reflected_branch``), in the digit below the parent's own (past PATH_DIGITS bounces the
    parent's: those legs keep the batch's order)."""
    room = path < PATH_BASE ** (PATH_DIGITS - 1)
    return np.where(room, path * PATH_BASE + (1 + np.minimum(branch, PATH_BASE - 2)), path)


def path_order(path, level):
    """A key ordering legs of one photon as POV-Ray traces them (each leg before those going on
    from it, refraction before reflection): ``path`` padded to PATH_DIGITS digits (``level``: the
    legs' trace level, one more than their digits)."""
    digits = np.minimum(level - 1, PATH_DIGITS)
    return path * np.power(PATH_BASE, PATH_DIGITS - digits, dtype=np.int64)
