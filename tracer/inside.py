"""Whether points lie inside an object, as POV-Ray's Inside_Object decides it.

A CSG's inside is its members' insides combined (any for a union or merge, all for an
intersection, the first and none of the rest for a difference); a clipped object's is its own
and every clipping solid's (so a cut object's inside is not read off its interval list, which
keeps the target's crossings inside the clips only); a shape's is read off its crossings along
any ray from the point.  Camera rays start in the interiors of the objects holding the camera
(``tracer/interior_list.py``) and fog stays out of the solid ones (``tracer/solids.py``).
"""
from __future__ import annotations

import numpy as np

from .clip import Bounded, Clipped
from .csg import CSG
from .instance import Instance
from .node import Node


def inside(node: Node, o, d, own=None, inverted: bool = False) -> np.ndarray:
    """Whether each point ``o`` (N, 3; parent space of ``node``) is inside it; ``d`` (N, 3): the rays
    whose crossings decide it for plain shapes.  ``own(shape, points)``, when given, answers for the
    shapes it knows (points and the rays' directions in their space; None for the rest): ``tracer/shape_inside.py``.
    ``inverted``: inside the node inverted once more, as POV-Ray inverts a CSG, member by member
    (tracer/csg.py: a union inverted is the intersection of its members inverted)."""
    if not len(o) or not getattr(node, "has_inside", True):
        return np.zeros(len(o), bool)      # a surface without volume: never inside, inverse or not
    flip = bool(node.inverse) != inverted
    lo, ld = node.to_local(o, d)
    if isinstance(node, CSG) and node.items:
        parts = [inside(item, lo, ld, own, f) for item, f in zip(node.items, node.members_inverted(flip))]
        joined = np.logical_or if node.joined_by(flip) == "union" else np.logical_and
        return joined.reduce(parts)
    if isinstance(node, Clipped):
        held = inside(node.target, lo, ld, own)
        for clip in node.clips:
            held &= inside(clip, lo, ld, own)
    elif isinstance(node, Bounded):
        held = inside(node.target, lo, ld, own)
    elif isinstance(node, Instance):
        return inside(node.target, lo, ld, own, flip)
    else:
        held = None if own is None else own(node, lo, ld)
        held = _by_crossings(node, o, d) if held is None else held
        return ~held if inverted else held
    return ~held if flip else held


def _by_crossings(node: Node, o, d) -> np.ndarray:
    """Inside where the shape's interval list holds the ray's origin (the list as in parent space)."""
    iv = node.intervals(o, d)
    # inside at t = -inf, toggled by each crossing before the origin
    return iv.inside_at_start ^ (np.sum(iv.t < 0, axis=1) % 2 == 1)
