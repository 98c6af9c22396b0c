"""The object pattern: ``object { OBJ colour0, colour1 }``, 1 inside the object and 0 outside.

Whether a point is inside is read off the object's crossings along a ray
from the point (``Node.intervals``): inside where the ray starts inside and
an even number of crossings lie behind the point, or the other way round.
The ray leaves in a fixed direction off the axes, so that it does not run
along the faces of boxes and planes.  As in POV-Ray, the pattern has no
frequency and its default colours are the checker's (blue outside, green
inside).
"""
from __future__ import annotations

import numpy as np

from .registry import pattern

CHECKER_MAP = ((0, (0, 0, 1)), (1, (0, 1, 0)))
# the probe ray's direction: no component zero, none equal (unit length)
PROBE = np.array([0.3826834323650898, 0.5224985647159488, 0.7619279023693055])
PROBE = PROBE / np.linalg.norm(PROBE)


def inside(obj, p) -> np.ndarray:
    """Whether each point (N, 3), in the object's parent space, is inside the solid ``obj``."""
    p = np.ascontiguousarray(p, dtype=np.float64)
    d = np.broadcast_to(PROBE, p.shape).copy()
    iv = obj.intervals(p, d)
    behind = np.sum(iv.t < 0.0, axis=1)
    return iv.inside_at_start ^ (behind % 2 == 1)


@pattern("object", default_map=CHECKER_MAP, params={"object": None}, frequency=0.0)
def _object(p, pig, gen):
    if pig.object is None:
        raise ValueError("an object pattern needs its object")
    return inside(pig.object, p).astype(np.float64)
