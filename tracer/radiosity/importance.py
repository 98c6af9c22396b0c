"""Radiosity importance: how many of a new sample's rays may end on an object (POV-Ray 3.7's
radiosity.cpp and trace.cpp).

An object's ``radiosity { importance F }`` (0 < F <= 1; its parent's when it sets none, 1 by
default) lets ray i of a sample's ``count`` rays count only where F >= i / (count - 1): a ray
ending on an object of lower importance is dropped where it lands (not shaded: it takes no
samples of its own), only its distance kept for the sample's reach.  The rays that count are
weighted by count / (floor(F (count - 1)) + 1) where F < 1, as if they stood for the dropped ones;
a ray that meets nothing counts as of importance 1.  The sample's light is their weighted mean.

Hits carry texture ids, so each shape under an importance gets a texture id of its own (its own
texture, else a copy of the one it inherits: ``tracer/inherited_textures.py``) and
``importance_table`` gives each id its importance.
"""
from __future__ import annotations

import numpy as np

from ..csg import CSG
from ..inherited_textures import resolve_inherited
from ..instance import Instance
from ..node import walk

DEFAULT_IMPORTANCE = 1.0        # POV-Ray's, for objects and for rays that meet nothing


def _marked(node) -> bool:
    return getattr(node, "radiosity_importance", None) is not None


def _shape(node) -> bool:
    return not isinstance(node, (CSG, Instance)) and not node.children()


def give_own_textures(objects, default_texture) -> None:
    """Give every shape under an importance a texture of its own (so a texture id of its own)."""
    if not any(_marked(n) for n in walk(objects)):
        return

    def resolve(node, base):
        node.texture = base

    resolve_inherited(objects, default_texture, lambda node, flagged: flagged and _shape(node), resolve,
                      flag=_marked)


def importance_table(objects, count, composites, inside) -> np.ndarray | None:
    """The importance (float32, as POV-Ray keeps it) of each of ``count`` texture ids, their layers'
    and interior textures' (``inside``: outer id -> inner id) their owners'; None when no object sets one."""
    if not any(_marked(n) for n in walk(objects)):
        return None
    table = np.full(count, DEFAULT_IMPORTANCE, np.float32)
    stack = [(obj, DEFAULT_IMPORTANCE) for obj in objects]
    while stack:
        node, inherited = stack.pop()
        own = node.radiosity_importance if _marked(node) else inherited
        if node.texture_id >= 0:
            table[node.texture_id] = own
        stack.extend((child, own) for child in node.children())
    for outer, inner in inside.items():
        table[inner] = table[outer]
    for layer, owner in composites.owners.items():
        table[layer] = table[owner]
    return table


def counted(found, count):
    """For a sample's rays (in order) ending on objects of importance ``found`` (K,), of ``count``
    rays asked for: (which count, their weights)."""
    found = np.asarray(found, np.float32)
    queried = np.arange(len(found), dtype=np.float32) / np.float32(max(count - 1, 1))
    keep = found >= queried
    last = np.floor(found * np.float32(count - 1)).astype(np.float64)
    weight = np.where(found < 1.0, (np.float32(count) / (last + 1.0).astype(np.float32)).astype(np.float64), 1.0)
    return keep, weight
