"""The distances a trace works with, and the scene's scale that shrinks them.

POV-Ray's two tolerances are absolute; povc keeps them for scenes of a unit
or more (so images match) and shrinks them with scenes smaller than that,
which POV-Ray renders without shadows.
"""
from __future__ import annotations

import numpy as np

# Hits closer than this to a ray's origin are the surface the ray left.
MIN_HIT_DISTANCE = 1e-4
# Shadow rays ignore occluders this close to either end.
SHADOW_TOLERANCE = 1e-3
# POV-Ray does not see beyond this distance.
MAX_DISTANCE = 1e7


def scene_scale(boxes) -> float:
    """The size of the scene's bounded objects, capped at 1 (unbounded scenes count as 1).

    The size is the lower median of the objects' box diagonals, no more than the
    diagonal of the box holding them all: one huge object (a sky sphere, a floor)
    does not make a scene that is small everywhere else count as large.
    """
    boxes = [b for b in boxes if b is not None]
    if not boxes:
        return 1.0
    lo = np.array([b[0] for b in boxes], dtype=np.float64)
    hi = np.array([b[1] for b in boxes], dtype=np.float64)
    sizes = np.linalg.norm(hi - lo, axis=1)
    sizes = np.sort(sizes[np.isfinite(sizes) & (sizes > 0)])
    if not sizes.size:
        return 1.0
    whole = float(np.linalg.norm(hi.max(axis=0) - lo.min(axis=0)))
    size = min(float(sizes[(sizes.size - 1) // 2]), whole)
    return min(1.0, size) if size > 0 and np.isfinite(size) else 1.0
