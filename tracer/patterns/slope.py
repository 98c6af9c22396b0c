"""Patterns of the surface hit rather than the point alone: slope and aoi (tracer/patterns/surface.py).

**slope**: how steeply the surface rises towards a direction.  With s the
unit slope vector and n the hit's normal (world space, facing the ray), the
value is (asin(n . s) / (pi / 2) + 1) / 2: 0 where the surface faces away
from s, 0.5 where it is parallel to s, 1 where it faces s.  ``point_at``
measures towards a point P instead: s = (P - hit) normalised.  A range
``lo, hi`` stretches [lo, hi] to [0, 1].  With an ``altitude`` vector a the
value mixes in the point's height p . a (pattern space, its own range), the
two weighted by the lengths of the vectors as given.  The result keeps its
fraction (exactly 1 stays just below 1), as POV-Ray's.

**aoi**: the angle of incidence, acos(n . d) / pi for the ray's direction d:
1 where the ray meets the surface head on (the normal faces the ray), 0.5
grazing it.

Without a surface (a sky sphere, a pattern function) both are 0, as in POV-Ray.
"""
from __future__ import annotations

import numpy as np

from .registry import pattern

EPSILON = 1e-10     # POV-Ray's


def _unit_rows(v):
    length = np.linalg.norm(v, axis=1)
    return v / np.where(length == 0.0, 1.0, length)[:, None]


def _ranged(value, mod):
    """(value - lo) / (hi - lo) for a range (lo, hi - lo) with a non-zero width, else value."""
    lo, width = mod
    return (value - lo) / width if width != 0.0 else value


def _fraction(value):
    return np.where(value < 0.0, 1.0 + np.fmod(value, 1.0), np.fmod(value, 1.0))


SLOPE_PARAMS = {"slope_vector": (0.0, 1.0, 0.0), "slope_len": 1.0, "slope_mod": (0.0, 0.0),
                "altitude_vector": (0.0, 0.0, 0.0), "altitude_len": 0.0, "altitude_mod": (0.0, 0.0),
                "point_at": False}


@pattern("slope", params=SLOPE_PARAMS, surface=True)
def _slope(p, pig, gen, surface):
    if surface is None:
        return np.zeros(len(p))
    if pig.point_at:
        towards = _unit_rows(np.asarray(pig.slope_vector, np.float64) - surface.point)
        value = np.einsum("ij,ij->i", surface.normal, towards)
    else:
        value = surface.normal @ np.asarray(pig.slope_vector, np.float64)
    value = np.clip(value, -1.0, 1.0)
    value = (np.arcsin(value) / np.pi * 2 + 1.0) * 0.5
    value = _ranged(value, pig.slope_mod)
    if not pig.altitude_len:
        return np.where(value == 1.0, value - EPSILON, _fraction(value))
    height = _ranged(p @ np.asarray(pig.altitude_vector, np.float64), pig.altitude_mod)
    value = pig.slope_len * value + pig.altitude_len * height
    return np.where((value - 1.0 < EPSILON) & (value >= 1.0), value - EPSILON, _fraction(value))


@pattern("aoi", surface=True)
def _aoi(p, pig, gen, surface):
    if surface is None:
        return np.zeros(len(p))
    cosine = np.einsum("ij,ij->i", _unit_rows(surface.normal), _unit_rows(surface.direction))
    return np.arccos(np.clip(cosine, -1.0, 1.0)) / np.pi
