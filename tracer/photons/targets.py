"""Which objects photons are shot at, and each texture id's photon flags.

POV-Ray promotes an object's photons { } flags to everything inside it (a CSG's members, an
instance's object), the outer object's settings winning; photons are shot at the outermost
targets, at the sphere around each one's bounding box, a plain union's members being objects of
their own (POV-Ray splits unions unless ``split_union off``, and light groups always, nested ones
too).  Hits carry texture ids, so the flags are gathered per texture id (every node's, and the
layers of its layered textures and maps).  Whether a hit is on the target being shot at is POV-Ray's
"is the object hit inside the target" (IsObjectInCSG): by texture id where that texture is on one
target's objects alone (a member without a texture of its own has its nearest textured parent's),
else by the shape hit (a split union's members sharing the union's texture).

Light groups (POV-Ray 3.7's photonstrategytask.cpp): only the scene's global lights shoot photons,
and none at a target that does not take global lights.  POV-Ray marks that on the group itself
and on the plain objects under it (through any unions, intersections and merges, the outermost
group's setting last), never on a CSG object: so a plain object under a group without
``global_lights``, or such a group itself, gets no photons; a CSG target under it does.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..csg import CSG, Union
from ..instance import Instance
from ..light_group import LightGroup
from .settings import NO_FLAGS, PhotonFlags


@dataclass
class Target:
    """An object photons are shot at: its bounding sphere (world space) and spacing multiplier."""
    index: int
    center: np.ndarray
    radius: float
    density: float
    flags: PhotonFlags
    global_lights: bool = True      # whether the scene's (global) lights shoot photons at it


@dataclass
class TextureFlags:
    """Photon flags per texture id (arrays of length T)."""
    target: np.ndarray          # the index of the outermost target the texture belongs to, -1 none
    pass_through: np.ndarray
    collect: np.ndarray
    refraction: np.ndarray      # 1 on, 0 off, -1 unset
    reflection: np.ndarray
    is_target: np.ndarray
    shared_by: dict = dataclasses.field(default_factory=dict)     # texture id on several targets -> their indices
    leaf_target: dict = dataclasses.field(default_factory=dict)   # leaf id -> its target (-1 none, SEVERAL)

    def on_target(self, tex: np.ndarray, leaf: np.ndarray, target: int) -> np.ndarray:
        """Whether hits with textures ``tex`` on shapes ``leaf`` are on target ``target`` (POV-Ray's
        IsObjectInCSG): by texture id, or, for a texture on several targets, by the shape hit (a
        shape placed in several of them: on any of them)."""
        ours = self.is_target[tex] & (self.target[tex] == target)
        for t in np.unique(tex[self.target[tex] == SEVERAL]):
            rows = np.nonzero(tex == t)[0]
            owner = np.array([self.leaf_target.get(int(k), SEVERAL) for k in leaf[rows]], dtype=np.int64)
            ours[rows] = (owner == target) | ((owner == SEVERAL) & (target in self.shared_by[int(t)]))
        return ours


SEVERAL = -2        # a texture id (or shape) on the objects of more than one target


def _promoted(parent: PhotonFlags | None, own: PhotonFlags | None) -> PhotonFlags | None:
    """A member's flags: its own, overridden by those its parent sets (POV-Ray's Post_Process)."""
    if parent is None:
        return own
    out = dataclasses.replace(own if own is not None else NO_FLAGS)
    if parent.target > 0:
        out.target = parent.target
    out.pass_through = out.pass_through or parent.pass_through
    if parent.reflection is not None:
        out.reflection = parent.reflection
    if parent.refraction is not None:
        out.refraction = parent.refraction
    if not parent.collect:
        out.collect = False
    return out


def _world_bounds(node, chain):
    """The node's bounding box (lo, hi) in world space (``chain``: its ancestors' transforms, inner first)."""
    b = node.bounds()
    if b is None:
        return None
    lo, hi = b
    for t in chain:
        corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
        p = t.point(corners)
        lo, hi = p.min(axis=0), p.max(axis=0)
    return lo, hi


def find_targets(ps):
    """(the targets (``Target``), ``TextureFlags``) of the prepared scene ``ps``."""
    count = len(ps.table.textures)
    flags = TextureFlags(np.full(count, -1, np.int64), np.zeros(count, bool), np.ones(count, bool),
                         np.full(count, -1, np.int64), np.full(count, -1, np.int64), np.zeros(count, bool))
    targets = []
    owners = ps.composites.owners
    tex_targets = {}        # texture id -> the targets (or -1) of the objects wearing it
    leaf_targets = {}       # leaf id -> the targets (or -1) it is found in

    def texture_ids(node):
        tid = node.texture_id
        return [tid] + [layer for layer, owner in owners.items() if owner == tid] if tid >= 0 else []

    def mark(node, ids, f: PhotonFlags | None, target: int):
        for t in ids:
            if f is not None and node.texture_id >= 0:
                flags.pass_through[t] = f.pass_through
                flags.collect[t] = f.collect
                flags.refraction[t] = -1 if f.refraction is None else int(f.refraction)
                flags.reflection[t] = -1 if f.reflection is None else int(f.reflection)
                flags.is_target[t] = f.target > 0
            tex_targets.setdefault(t, set()).add(target)
        leaf_targets.setdefault(node.leaf_id, set()).add(target)

    def visit(node, parent_flags, target, chain, top, outer_group, worn):
        own = getattr(node, "photons", None)
        f = _promoted(parent_flags, own)
        ids = texture_ids(node) or worn         # (a member without a texture wears its parent's)
        if top and isinstance(node, Union) and type(node) in (Union, LightGroup) and (
                own is None or own.split_union):
            # POV-Ray links a plain union's members (and a light group's) to the scene one by one:
            # each is an object
            mark(node, ids, f, -1)
            if outer_group is None and isinstance(node, LightGroup):
                outer_group = node
            for child in node.children():
                visit(child, f, -1, [node.transform] + chain, True, outer_group, ids)
            return
        if target < 0 and f is not None and f.target > 0:
            bounds = _world_bounds(node, chain)
            if bounds is not None:
                center, radius = bounding_sphere(*bounds)
                targets.append(Target(len(targets), center, radius, f.target, f,
                                      _takes_global_lights(node, outer_group)))
                target = len(targets) - 1
        mark(node, ids, f, target)
        inner = [node.transform] + chain
        if outer_group is None and isinstance(node, LightGroup):
            outer_group = node
        for child in node.children():
            visit(child, f, target, inner, False, outer_group, ids)

    for obj in ps.scene.objects:
        visit(obj, None, -1, [], True, None, [])
    for t, found in tex_targets.items():
        flags.target[t] = next(iter(found)) if len(found) == 1 else SEVERAL
        if len(found) > 1:
            flags.shared_by[t] = frozenset(found)
    flags.leaf_target = {k: (next(iter(v)) if len(v) == 1 else SEVERAL) for k, v in leaf_targets.items()}
    return targets, flags


def _takes_global_lights(node, outer_group) -> bool:
    """Whether POV-Ray lets the global lights shoot photons at target ``node`` (``outer_group``: the
    outermost light_group above it, or None): a group by its own ``global_lights``, a CSG object
    always, a plain object by its outermost group's (a placement is the object it copies)."""
    while isinstance(node, Instance):
        node = node.target
    if isinstance(node, LightGroup):
        return node.global_lights
    if isinstance(node, CSG) or outer_group is None:
        return True
    return outer_group.global_lights


def bounding_sphere(lo, hi) -> tuple[np.ndarray, float]:
    """(centre, radius) of the sphere POV-Ray shoots photons at around a box from ``lo`` to ``hi``:
    from its bounding box as POV-Ray keeps it, the lower corner and the size each rounded to single
    precision (the rounding turns every photon's direction by up to an ulp or so, enough to change
    the order of near photons in the kd-tree, and so the gathers, where the light is inside it)."""
    lower = np.asarray(lo, np.float64).astype(np.float32).astype(np.float64)
    half = (np.asarray(hi, np.float64) - np.asarray(lo, np.float64)).astype(np.float32).astype(np.float64) / 2.0
    return lower + half, float(np.linalg.norm(half))
