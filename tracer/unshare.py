"""Own copies for the placements of a shared object whose textures tilt normals.

An ``Instance`` places a shared node without copying it, and a texture's
point is resolved in the shared node's own space, the same for every
placement.  A normal pattern also needs the frame from that space to the
world (``normals.normal_frames``), which differs per placement: so the
second and later placements under another frame get a copy of the shared
subtree (POV-Ray copies a declared object at every use anyway).  Subtrees
without normal patterns stay shared.
"""
from __future__ import annotations

import copy

import numpy as np

from .csg import CSG
from .instance import Instance
from .transform import IDENTITY


def _has_normal(node, known) -> bool:
    """Whether the node's subtree has a texture with a normal pattern (``known``: id -> the answer,
    so a shared subtree is looked at once)."""
    if id(node) not in known:
        textures = (getattr(node, "texture", None), getattr(node, "interior_texture", None))
        known[id(node)] = any(t is not None and getattr(t, "normal", None) is not None for t in textures) or any(
            _has_normal(child, known) for child in node.children())
    return known[id(node)]


def unshare_normal_placements(objects) -> None:
    """Give each placement of a shared subtree with normal patterns its own copy, where their frames
    differ (the frame of a node: its parent's space -> world, as ``normals.normal_frames`` walks them)."""
    frames = {}             # id(node) -> the frame it was first met in
    tilted = {}             # id(node) -> whether its subtree has a normal pattern

    def needs_copy(node, frame) -> bool:
        first = frames.setdefault(id(node), frame)
        return _has_normal(node, tilted) and first is not frame and not np.allclose(first.matrix, frame.matrix)

    def walk(node, frame):
        if not _has_normal(node, tilted):
            return              # nothing below tilts normals: no copy to make (and placements stay cheap)
        inner = frame if node.transform is IDENTITY else node.transform.then(frame)
        if isinstance(node, Instance) and needs_copy(node.target, inner):
            node.target = copy.deepcopy(node.target)
        elif isinstance(node, CSG):
            for k, item in enumerate(node.items):
                if needs_copy(item, inner):
                    node.items[k] = copy.deepcopy(item)
        for child in node.children():
            walk(child, inner)

    for obj in objects:
        walk(obj, IDENTITY)
