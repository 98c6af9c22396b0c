"""Which rays see an object: POV-Ray's ``no_image`` and ``no_reflection``.

An image ray is a camera ray, or one refracted from it with no reflection on the way; a
reflected ray has been mirrored somewhere on the way, refracted since or not (a total
internal reflection counts as a mirror).  ``no_image`` hides an object from image rays,
``no_reflection`` from reflected rays; shadow rays see both, so such an object still casts
its shadow.  A flag on an object holds for everything in it.  The flags are bits of each
row's ``casts`` in the compiled table (``layout.NO_IMAGE``, ``layout.NO_REFLECTION``).

``no_shadow`` is the other way round: shadow rays do not see the object, every other ray
does.  The compiled rows clear ``layout.CASTS_SHADOW``; the numpy nodes get a pruned copy
of each union for shadow rays (``shadow_casters``).
"""
from __future__ import annotations

import copy

from .compiled.layout import NO_IMAGE, NO_REFLECTION
from .csg import Union
from .instance import Instance
from .node import walk
from .refusals import Unsupported


def hidden_bits(node) -> int:
    """The node's own flags as bits (an ``object { }`` copy has its target's too)."""
    bits = (NO_IMAGE if getattr(node, "no_image", False) else 0) | (
        NO_REFLECTION if getattr(node, "no_reflection", False) else 0)
    return bits | hidden_bits(node.target) if isinstance(node, Instance) else bits


def subtree_hidden_bits(node) -> int:
    """The flags of the node and of everything in it."""
    bits = 0
    for n in walk([node]):
        bits |= hidden_bits(n)
    return bits


def any_hidden(objects) -> bool:
    """Whether any node of the object trees has a flag (each shared node looked at once)."""
    return any(hidden_bits(n) for n in walk(objects))


def visible_to(objects, reflected: bool) -> list:
    """The top-level objects that image rays (``reflected`` False) or reflected rays see;
    a ValueError for one that hides only part of itself (numpy nodes take flags whole)."""
    hide = NO_REFLECTION if reflected else NO_IMAGE
    seen = []
    for obj in objects:
        bits = subtree_hidden_bits(obj)
        if bits & ~hidden_bits(obj):
            raise Unsupported("no_image or no_reflection on part of this object is not supported "
                              "yet (only on the whole object)", obj.origin)
        if not bits & hide:
            seen.append(obj)
    return seen


def shadow_casters(objects) -> list:
    """The objects as shadow rays see them: those made ``no_shadow`` left out, and so are a
    union's members made ``no_shadow`` (the union is copied without them; it and its members
    keep their ids, so a blocker's texture is the same)."""
    casts = lambda node: not node.no_shadow
    return [c for c in (pruned(o, casts) for o in objects if casts(o)) if c is not None]


def pruned(node, keep):
    """``node`` without the union members (in it, or in the union an ``object { }`` copy places)
    that ``keep`` turns down, at any depth (itself when there are none); None when nothing is left."""
    if type(node) is Instance and type(node.target) is Union:
        target = pruned(node.target, keep)
        if target is node.target:
            return node
        if target is None:
            return None
        out = copy.copy(node)
        out.target = target
        return out
    if type(node) is not Union:
        return node
    kept = [c for c in (pruned(m, keep) for m in node.items if keep(m)) if c is not None]
    if len(kept) == len(node.items) and all(k is m for k, m in zip(kept, node.items)):
        return node
    if not kept:
        return None
    out = copy.copy(node)
    out.items = kept
    out.forget_layout()
    return out
