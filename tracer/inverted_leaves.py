"""The shapes whose normal POV-Ray turns over, for choosing a hit's interior_texture.

POV-Ray inverts a shape for ``inverse`` and for each difference that subtracts it (inverting
a CSG inverts every member).  At a hit it turns the shape's normal over where the shape is
inverted, then shows the interior_texture where that normal faces away from the ray
(trace.cpp): the cut face a subtracted shape leaves shows the outside texture.  Some shapes'
inversions leave the normal as it was: a triangle's, a polygon's, a bicubic patch's, a
parametric's and a julia fractal's do nothing to it, and a quadric's negates its coefficients
besides setting the flag, so its normal turns twice.
"""
from __future__ import annotations

import numpy as np

from .clip import Bounded, Clipped
from .csg import CSG, Difference
from .instance import Instance
from .shapes.bicubic_patch import BicubicPatch
from .shapes.julia import JuliaFractal
from .shapes.mesh import Mesh
from .shapes.parametric import Parametric
from .shapes.polygon import Polygon
from .shapes.quadric import Quadric

# shapes whose normal an inversion leaves alone (a lone triangle is a Mesh of its own class; a
# mesh { } is a subclass, and turns)
_KEPT_NORMAL = (BicubicPatch, JuliaFractal, Parametric, Polygon, Quadric)


def _normal_turns(node) -> bool:
    return type(node) is not Mesh and not isinstance(node, _KEPT_NORMAL)


def turned_leaves(objects, texture_count: int) -> tuple[np.ndarray, set]:
    """The keys (``hit_keys``) of the shapes whose normal POV-Ray turns over, sorted, each a shape's
    leaf id with the texture id its hits carry (its own or the nearest ancestor's, so that one
    declared shape placed twice is told apart by its placements' textures), and the keys reached
    both turned and not (a shape placed twice with one texture, inverted once)."""
    turned, kept = set(), set()
    stack = [(node, False, 0) for node in objects]
    seen = set()
    while stack:
        node, parity, tid = stack.pop()
        parity ^= bool(getattr(node, "inverse", False))
        tid = node.texture_id if node.texture_id >= 0 else tid
        if (id(node), parity, tid) in seen:
            continue
        seen.add((id(node), parity, tid))
        children = node.children()
        if not children:
            if _normal_turns(node):
                (turned if parity else kept).add(node.leaf_id * (texture_count + 1) + tid)
            continue
        subtracts = isinstance(node, Difference)
        stack.extend((child, parity ^ (subtracts and k > 0), tid) for k, child in enumerate(children))
    return np.array(sorted(turned), dtype=np.int64), turned & kept


def unshare_turned(objects) -> None:
    """Copy (in place) every node reached both turned and not (a declared shape placed once
    subtracted or inverse and once plain), so that each placement is a shape of its own: its hits
    carry its own leaf id, and ``turned_leaves`` tells its placements apart (each copy a shallow
    one, its geometry shared)."""
    first = {}          # id(node) -> the parity it was first reached with

    def place(node, parity):
        parity ^= bool(getattr(node, "inverse", False))
        if first.setdefault(id(node), parity) != parity:
            node = node.clone()
            first[id(node)] = parity
        if isinstance(node, CSG):
            subtracts = isinstance(node, Difference)
            items = [place(child, parity ^ (subtracts and k > 0)) for k, child in enumerate(node.items)]
            if any(a is not b for a, b in zip(items, node.items)):
                node.items = items
                node.forget_layout()
        elif isinstance(node, (Instance, Clipped, Bounded)):
            node.target = place(node.target, parity)
        return node

    for k, obj in enumerate(objects):
        objects[k] = place(obj, False)


def hit_keys(leaf, tex, texture_count: int) -> np.ndarray:
    """The keys ``turned_leaves`` gives hits on shapes ``leaf`` carrying texture ids ``tex``."""
    return np.asarray(leaf, np.int64) * (texture_count + 1) + np.asarray(tex, np.int64)


def facing_away(normal, d, keys, turned) -> np.ndarray:
    """Whether each hit's surface faces away from its ray as POV-Ray sees it: the raw ``normal``
    (outward for the shape) along the ray ``d``, turned over for the hits whose ``keys``
    (``hit_keys``) are in ``turned``."""
    along = np.einsum("ij,ij->i", normal, d) > 0
    if len(turned) == 0:
        return along
    return along ^ np.isin(keys, turned)
