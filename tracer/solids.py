"""Solid (not hollow) objects, which fog does not enter.

Per texture and per top-level object: whether it is solid; per ray: how
many solid objects contain its origin.  Fog acts only on rays outside them
all, as in POV-Ray.
"""
from __future__ import annotations

import numpy as np

from .clip import Clipped
from .csg import Union
from .inside import inside as inside_object
from .instance import Instance
from .light_group import LightGroup
from .parser_boxes import parser_box


def solid_textures(objects, count, inside_texture=None):
    """Per texture id: whether its object is solid (not hollow), so fog stays outside it;
    and the same for each top-level object.

    An object's ``hollow`` (absent: not set) is handed down to the members of
    a CSG that do not set their own, as POV-Ray does.  The members share one
    interior, so, as in POV-Ray, the last member's setting holds for them all.
    """
    solid = np.ones(count, dtype=bool)

    def walk(node, inherited, seen, ids):
        """The effective hollow of the last node met, depth first (each node before its members)."""
        hollow = getattr(node, "hollow", None)
        last = inherited if hollow is None else bool(hollow)
        if node.texture_id >= 0:
            ids.append(node.texture_id)
            if inside_texture is not None and inside_texture[node.texture_id] != node.texture_id:
                ids.append(inside_texture[node.texture_id])
        if id(node) not in seen:
            seen.add(id(node))
            for child in node.children():
                last = walk(child, inherited if hollow is None else bool(hollow), seen, ids)
        return last

    top, object_ids = [], []
    for obj in objects:
        ids = []
        top.append(not walk(obj, False, set(), ids))
        solid[ids] = top[-1]
        object_ids.append(np.array(ids, dtype=np.int64))
    solid[0] = True                       # the default texture: objects are solid by default
    return solid, top, object_ids


def camera_solids(ps, o, d) -> np.ndarray:
    """How many solid (not hollow) top-level objects of the prepared scene ``ps`` contain each
    ray's origin."""
    count = np.zeros(len(o), dtype=np.int64)
    for obj, solid in zip(ps.scene.objects, ps.solid_objects):
        if solid:
            count += contains(obj, o, d)
    return count


def camera_media(ps, o, d, texture_ids) -> np.ndarray:
    """The media (bits, ``TextureTable.media_bits``) of the top-level objects that contain each
    ray's origin, ``texture_ids`` giving each object's texture ids."""
    held = np.zeros(len(o), dtype=np.int64)
    for obj, ids in zip(ps.scene.objects, texture_ids):
        bits = np.bitwise_or.reduce(ps.table.media_bits[ps.table.interior[ids]]) if len(ids) else 0
        if bits:
            held |= np.where(contains(obj, o, d), bits, 0)
    return held


def contains(obj, o, d) -> np.ndarray:
    """Whether the top-level object contains each ray's origin (N,) bool, as POV-Ray finds the
    objects a ray starts in (tracepixel.cpp InitRayContainerState): each object of the scene (a
    plain union's members one by one, as POV-Ray splits it) where the origin is inside its box as
    POV-Ray's parser keeps it (``parser_boxes``: an inverse object's is its shape's, a clipped
    one's its clips' where smaller) and inside the object itself, its own clipped_by left out."""
    out = np.zeros(len(o), dtype=bool)
    if not len(o):
        return out
    if type(obj) in (Union, LightGroup) and obj.items and not getattr(obj, "whole_clips", None) and getattr(
            getattr(obj, "photons", None), "split_union", True):
        lo, ld = obj.to_local(o, d)
        for item in obj.items:
            out |= contains(item, lo, ld)
        return out
    same = bool(np.all(o == o[0]))
    rows = np.arange(1) if same else np.arange(len(o))
    lo, hi = _povray_box(obj)
    rows = rows[np.all((o[rows] >= lo) & (o[rows] <= hi), axis=1)]
    if not len(rows):
        return out
    inside = _inside_unclipped(obj, o[rows], d[rows])
    if same:
        out[:] = inside[0]
    else:
        out[rows] = inside
    return out


def _povray_box(obj):
    """POV-Ray's box of a top-level object (mins, maxs), computed once per object."""
    box = obj.__dict__.get("_povray_box")
    if box is None:
        box = obj.__dict__["_povray_box"] = parser_box(obj).min_max()
    return box


def _inside_unclipped(obj, o, d) -> np.ndarray:
    """POV-Ray's Inside of an object (not Inside_Object): its own clipping solids left out (those of a
    declared object placed by ``object { }`` too: the copy is that object, clips and all)."""
    if isinstance(obj, (Clipped, Instance)):
        lo, ld = obj.to_local(o, d)
        held = _inside_unclipped(obj.target, lo, ld)
        return ~held if obj.inverse else held
    return inside_object(obj, o, d)
