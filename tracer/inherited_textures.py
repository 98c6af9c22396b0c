"""The texture a node inherits, resolved before the render for the nodes that need it in hand.

POV-Ray copies a parent's texture into each child that has none when it
parses a scene (``Post_Process``); povc resolves it at each hit instead, from
the nearest textured ancestor.  A few features need a node's effective
texture when the scene is prepared (a blob blending its components'
textures with its own, a double-illuminated shape needing a texture id of its
own): ``resolve_inherited`` walks the object trees and hands each such node
the texture it inherits, carried into the node's parent space (the space its
own texture lives in), or the scene's default.  A shared subtree (a declared
object placed twice) met again under another inheritance is copied, so that
each placement is resolved for its own.
"""
from __future__ import annotations

import copy

from .csg import CSG
from .instance import Instance
from .node import walk as walk_nodes
from .transform import IDENTITY


def own_texture(node):
    """The texture the scene gave ``node`` itself (before any resolving), or None."""
    if not hasattr(node, "given_texture"):
        node.given_texture = node.texture
    return node.given_texture


def _pristine_copy(node, unresolve):
    """A deep copy of ``node`` with what resolving did to its subtree undone (its own textures back)."""
    out = copy.deepcopy(node)
    stack = [out]
    while stack:
        n = stack.pop()
        if hasattr(n, "given_texture"):
            n.texture = n.given_texture
            unresolve(n)
        stack.extend(n.children())
    return out


def resolve_inherited(objects, default_texture, wants, resolve, flag=lambda node: False,
                      unresolve=lambda node: None) -> None:
    """Call ``resolve(node, base)`` for every node under ``objects`` with ``wants(node, flagged)``: ``base``
    is its own texture, else the one it inherits, in its parent's space.  ``flag(node)``: a property
    handed down to a node's whole subtree (``flagged``), which decides copies as the inheritance does;
    ``unresolve(node)`` undoes the rest of what ``resolve`` did, in a copy."""
    first_seen = {}         # id(node) -> the inheritance it was first met under
    wanted_below = {}       # id(node) -> whether its subtree holds a wanted, flagged or flag-reached node
    under_flag = set()      # the ids of the nodes below a flagged one (wherever it is placed)
    for node in walk_nodes(objects):
        if flag(node):
            under_flag.update(id(n) for n in walk_nodes(node.children()))

    def below(node) -> bool:
        if id(node) not in wanted_below:
            wanted_below[id(node)] = (wants(node, False) or flag(node) or id(node) in under_flag
                                      or any(below(c) for c in node.children()))
        return wanted_below[id(node)]

    def placed(node, inherited, up, flagged):
        """``node`` itself, or its copy when met again under another inheritance."""
        if flagged or below(node):
            key = (id(inherited), up.matrix.tobytes(), flagged)
            if first_seen.setdefault(id(node), key) != key:
                node = _pristine_copy(node, unresolve)
                first_seen[id(node)] = key
        return node

    def walk(node, inherited, up, flagged):
        """``up``: ``node``'s parent space -> the space of ``inherited`` (its owner's parent space)."""
        if not (flagged or below(node)):
            return
        flagged = flagged or flag(node)
        given = own_texture(node)
        if wants(node, flagged):
            base = given
            if base is None:
                base = (default_texture if inherited is None else inherited).transformed(up.inverted())
            resolve(node, base)
        if given is not None:
            inherited, inner = given, node.transform
        else:
            inner = node.transform.then(up)
        if isinstance(node, Instance):
            node.target = placed(node.target, inherited, inner, flagged)
        elif isinstance(node, CSG):
            items = [placed(item, inherited, inner, flagged) for item in node.items]
            if any(a is not b for a, b in zip(items, node.items)):
                node.items, node._bvh = items, None      # (its hierarchy was built over the old items)
        for child in node.children():
            walk(child, inherited, inner, flagged)

    for k, obj in enumerate(objects):
        objects[k] = placed(obj, None, IDENTITY, False)
        walk(objects[k], None, IDENTITY, False)
