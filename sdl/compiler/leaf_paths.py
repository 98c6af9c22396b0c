"""The nodes from a traced object down to one of its shapes, for trace()'s POV-Ray readings.

A kernel hit names the shape it met by leaf id; POV-Ray's own reading of that shape (a cone's
frame, a sphere's centre or ellipsoid transform) is built from the transform statements of the
shape and of everything that holds it, so trace() needs the way down.
"""
from __future__ import annotations

import weakref

# per traced object: leaf id -> the lists of nodes from the object down to that shape (found once)
_PATHS: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def paths_to(root, leaf_id) -> list:
    """Every list of nodes from ``root`` down to the node with this leaf id (copies of one
    declared object placed more than once share it: the hit does not say which)."""
    paths = _PATHS.setdefault(root, {})
    if leaf_id not in paths:
        found, stack = [], [(root, (root,))]
        while stack:
            node, path = stack.pop()
            if node.leaf_id == leaf_id:
                found.append(list(path))
            stack.extend((child, path + (child,)) for child in node.children())
        paths[leaf_id] = found
    return paths[leaf_id]
