"""cutaway_textures: the faces untextured members cut show the textures around them (POV-Ray 3.7).

``difference { object { Textured } box { ... } cutaway_textures }``: POV-Ray gives no texture to a
member of an intersection or difference with the flag (or below one) that has none of its own or
from a parent (parse.cpp Post_Process: every other untextured object gets the default), and where a
ray hits such a member it asks the outermost CSG object the hit belongs to (after the scene's plain
unions are split into their members) which textures hold the point (csg.cpp Determine_Textures):

* a difference: its first member's texture, where the point is inside that member (a compound
  first member asked the same question in turn; a member's own clipped_by is left out of the test,
  as POV-Ray's Inside leaves it, its members' clips not);
* any other CSG: the textures of all its members holding the point (compound members asked in
  turn), each of equal weight, the weights of every texture found below counted anew at each level.

No texture found: the hit is black.  POV-Ray's inversion turns a subtracted union into an
intersection and an intersection into a merge, which decides which members count as members of an
intersection.  ``bake`` gives each such untextured member a ``CutawayTextures`` composite (in the
member's parent space, as any texture), the entries blended by ``tracer/layers.py`` as a blob's are.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass, field

import numpy as np

from .clip import Bounded, Clipped
from .composite_texture import MadeOfTextures
from .csg import CSG, Difference, Intersection, Union
from .instance import Instance
from .light_group import LightGroup
from .point_csg import inside as point_inside
from .transform import IDENTITY, Transform

_WRAPPERS = (Instance, Clipped, Bounded)


@dataclass
class _Member:
    """A member as Determine_Textures sees it: the node placed (wrappers included; its inside test in
    its parent's space), and the entry its texture is (a plain member) or its own plan (a compound)."""
    node: object
    entry: int | None = None
    plan: "_Plan | None" = None


@dataclass
class _Plan:
    """A compound object: the transform from its local space to its parent's (wrappers included),
    whether it is a difference, and its members."""
    to_parent: Transform
    difference: bool
    members: list = field(default_factory=list)


def _own_inside(node, p: np.ndarray) -> np.ndarray:
    """POV-Ray's Inside of a member (not Inside_Object): its own clipping solids left out (a compound
    member's members keep theirs), at points ``p`` of its parent space."""
    flip = False
    while isinstance(node, _WRAPPERS):
        if not node.transform.is_identity:
            p = node.transform.inverse_point(p)
        flip ^= bool(node.inverse)
        node = node.target
    return point_inside(node, p) ^ flip


def _found(plan: _Plan, p: np.ndarray, count: int):
    """(whether each of the ``count`` entries was found (N, E), their weights (N, E)) at points ``p``
    of the plan's parent space, as Determine_Textures finds them."""
    q = p if plan.to_parent.is_identity else plan.to_parent.inverse_point(p)
    present, weight = np.zeros((len(p), count), bool), np.zeros((len(p), count))
    for m in plan.members[:1] if plan.difference else plan.members:
        if m.entry is None and m.plan is None:
            continue                    # an untextured plain member adds nothing
        held = _own_inside(m.node, q)
        if m.plan is not None:
            inner, w = _found(m.plan, q, count)
            present |= inner & held[:, None]
            weight += w * held[:, None]
        else:
            present[:, m.entry] |= held
            weight[:, m.entry] += held
    if not plan.difference:
        weight = present / np.maximum(present.sum(axis=1, keepdims=True), 1)
    return present, weight


class CutawayTextures(MadeOfTextures):
    """The composite an untextured member of a cutaway CSG shows: the ``entries`` (the textured
    members' textures, in the outermost CSG's parent space) weighted by ``plan`` at each point.
    ``frame_from_here``: the composite's space (the member's parent's) -> that space."""

    def __init__(self, plan: _Plan, entries: list, frame_from_here: Transform, interior=None):
        self.plan, self.entries, self.frame_from_here, self.interior = plan, entries, frame_from_here, interior

    def transformed(self, t: Transform) -> "CutawayTextures":
        out = copy.copy(self)
        out.frame_from_here = t.inverted().then(self.frame_from_here)
        return out

    def linear_transform(self) -> Transform:
        """The entries' space (the outermost CSG's parent's) -> the composite's."""
        return self.frame_from_here.inverted()

    def point_for_entries(self, p, surface=None):
        q = p if self.frame_from_here.is_identity else self.frame_from_here.point(p)
        return _found(self.plan, q, len(self.entries))[1], q


def _core(node):
    """The object under ``object { }``, clipped_by and bounded_by (with the wrappers down to it)."""
    chain = [node]
    while isinstance(chain[-1], _WRAPPERS):
        chain.append(chain[-1].target)
    return chain


def _with_core(chain, core):
    """The wrappers of ``chain`` rebuilt around ``core`` (shallow copies where it changed)."""
    node = core
    for wrapper in reversed(chain[:-1]):
        if wrapper.target is not node:
            wrapper = copy.copy(wrapper)
            wrapper.target = node
        node = wrapper
    return node


def _given(node):
    """The texture the scene gave ``node``, or None (one made only to carry an interior is none)."""
    texture = node.texture
    return None if texture is None or getattr(texture, "interior_only", False) else texture


def has_cutaway(node) -> bool:
    return bool(getattr(node, "cutaway_textures", False))


class _Frame:
    """One outermost CSG object being baked: its entries and its untextured members' places."""

    def __init__(self, world_from_parent: Transform, inherited, default_texture):
        self.world_from_parent, self.inherited = world_from_parent, inherited
        self.parent_from_world = world_from_parent.inverted()
        self.default_texture = default_texture
        self.entries, self.bare = [], []        # bare: (member node, world from its parent space)
        self.textured = {}                      # id(node) -> textured_below(node)

    def textured_below(self, node) -> bool:
        """POV-Ray's TEXTURED_OBJECT: a texture given to the node or anything in it."""
        key = id(node)
        if key not in self.textured:
            self.textured[key] = _given(node) is not None or node.interior_texture is not None or any(
                self.textured_below(c) for c in node.children())
        return self.textured[key]

    def visit(self, node, world_from_parent, inherited, interior, bare_allowed, cut, parity):
        """(the member ``node`` as baked, its ``_Member``); ``inherited``: (texture, world from its
        space) or None; ``interior``: the one it inherits; ``bare_allowed``: whether its parent is a
        cutaway intersection."""
        chain = _core(node)
        world = world_from_parent
        for n in chain:
            interior = getattr(n.texture, "interior", None) or interior
            if _given(n) is not None:
                inherited = (n.texture, world)
            cut = cut or has_cutaway(n)
            parity ^= bool(n.inverse)
            world = n.transform.then(world)
        core = chain[-1]
        if inherited is None and not self.textured_below(node) and not bare_allowed:
            inherited = (self.default_texture, IDENTITY)        # (POV-Ray's default is in world space)
        to_parent = world.then(world_from_parent.inverted())
        if isinstance(core, CSG) and core.items:
            # an inverted union is an intersection, an inverted intersection a merge
            intersection = isinstance(core, (Intersection, Difference)) != parity
            subtracts = isinstance(core, Difference)
            plan = _Plan(to_parent, subtracts, [])
            items = []
            for k, child in enumerate(core.items):
                placed, member = self.visit(child, world, inherited, interior, cut and intersection, cut,
                                            parity ^ (subtracts and k > 0))
                items.append(placed)
                plan.members.append(member)
            return _with_core(chain, core.with_members(items)), _Member(node, None, plan)
        if inherited is None:
            placed = node.clone()           # its own copy: a declared shape may be placed elsewhere too
            self.bare.append((placed, world_from_parent, interior))
            return placed, _Member(placed)
        texture, space = inherited
        self.entries.append(texture.transformed(space.then(self.parent_from_world)))
        return node, _Member(node, len(self.entries) - 1)

    def bake(self, node):
        """``node`` (an outermost object) with its untextured cutaway members given their composite."""
        placed, member = self.visit(node, self.world_from_parent, self.inherited, None, False, False, False)
        for bare, world_from_parent, interior in self.bare:
            here = world_from_parent.then(self.parent_from_world)
            bare.texture = CutawayTextures(member.plan, self.entries, here, interior)
        return placed


def _holds_cutaway(node, memo) -> bool:
    key = id(node)
    if key not in memo:
        memo[key] = has_cutaway(node) or any(_holds_cutaway(c, memo) for c in node.children())
    return memo[key]


def bake(objects, default_texture) -> None:
    """Give the untextured members of every cutaway_textures object under ``objects`` (in place) their
    ``CutawayTextures``; the outermost objects are POV-Ray's after its split of plain unions."""
    memo = {}

    def outermost(node, world_from_parent, inherited):
        if not _holds_cutaway(node, memo):
            return node
        split = type(node) in (Union, LightGroup) and getattr(getattr(node, "photons", None), "split_union", True)
        if split:
            if _given(node) is not None:
                inherited = (node.texture, world_from_parent)
            world = node.transform.then(world_from_parent)
            return node.with_members([outermost(c, world, inherited) for c in node.items])
        return _Frame(world_from_parent, inherited, default_texture).bake(node)

    for k, obj in enumerate(objects):
        objects[k] = outermost(obj, IDENTITY, None)
