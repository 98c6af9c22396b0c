"""What every object in the scene tree is: a shape, a CSG node or an instance.

A node maps its own space to its parent's by ``transform``.  Callers hand it
rays in the parent's space; the node carries them into its own space by the
inverse transform (the direction is not renormalised, so t is unchanged),
answers there, and brings normals back by the inverse transpose.

Two questions are asked of a node, and both rest on the same crossings:
``intervals`` (every crossing, for CSG) and ``hit`` (the first crossing in
(tmin, tmax), for rendering).
"""
from __future__ import annotations

import copy
import itertools

import numpy as np

from .hit import Hit
from .intervals import Intervals, first_crossing
from .transform import IDENTITY, Transform

def walk(objects):
    """Every node of the object trees (each once: a declared object placed twice is one node),
    instances' targets included."""
    seen, stack = set(), list(objects)
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        yield node
        stack.extend(node.children())


def carried_lights(root: "Node", known_dark: set) -> list:
    """The lights placed inside ``root``'s tree (POV-Ray's light_source in a union), each moved
    by every transform above it, in ``root``'s parent's space; once per placement of a declared
    object.  ``known_dark`` holds the ids of subtrees found without lights (kept by the caller
    across calls, so a declared object placed many times is searched once)."""
    carrying = _subtrees_with_lights(root, known_dark)
    lights, stack = [], [(root, IDENTITY)] if id(root) in carrying else []
    while stack:
        node, outer = stack.pop()
        here = node.transform.then(outer)
        lights.extend(light.transformed(here) for light in node.carried_lights)
        stack.extend((child, here) for child in node.children() if id(child) in carrying)
    return lights


def _subtrees_with_lights(root, known_dark) -> set:
    """The ids of the nodes under ``root`` whose subtree carries a light (children decided first)."""
    carrying, stack = set(), [(root, False)]
    while stack:
        node, children_done = stack.pop()
        key = id(node)
        if key in known_dark or (key in carrying and not children_done):
            continue
        if not children_done:
            stack.append((node, True))
            stack.extend((child, False) for child in node.children())
        elif node.carried_lights or any(id(child) in carrying for child in node.children()):
            carrying.add(key)
        else:
            known_dark.add(key)
    return carrying


_leaf_ids = itertools.count()


class Node:
    carried_lights = ()               # lights placed with this object, in its own space (carried_lights())
    steps = ()                        # the transforms applied to it one by one (tracer/parser_boxes.py)
    # False for a surface without volume: POV-Ray's inside test of it is false, inverse or not
    has_inside = True

    def __init__(self, *, transform: Transform = IDENTITY, texture=None,
                 no_shadow: bool = False, inverse: bool = False, origin: str = ""):
        self.transform = transform
        self.texture = texture        # tracer.scene.Texture or None (inherited)
        self.texture_id = -1          # assigned when the scene is prepared
        # the texture of the surface's inside (POV-Ray's interior_texture), seen where the
        # surface faces away from the ray; None: the parent's, else the texture
        self.interior_texture = None
        self.no_shadow = no_shadow
        self.no_image = self.no_reflection = False    # which rays see it (tracer/visibility.py)
        self.inverse = inverse
        self.origin = origin          # where it was made, e.g. "scene.pov:12:3"
        self.leaf_id = next(_leaf_ids)

    # -- building ------------------------------------------------------------
    def transformed(self, t: Transform) -> "Node":
        """Apply ``t`` after the current transform (and to the texture, as POV-Ray does)."""
        self.transform = self.transform.then(t)
        self.steps = self.steps + (t,)
        if self.texture is not None:
            self.texture = self.texture.transformed(t)
        if self.interior_texture is not None:
            self.interior_texture = self.interior_texture.transformed(t)
        return self

    def clone(self) -> "Node":
        """A shallow copy that is a separate object of the scene (its own id, same geometry)."""
        out = copy.copy(self)
        out.leaf_id = next(_leaf_ids)
        out.texture_id = -1
        return out

    def children(self) -> list["Node"]:
        return []

    @property
    def name(self) -> str:
        return type(self).__name__.lower()

    # -- bounds ----------------------------------------------------------------
    def local_bounds(self):
        """(lo, hi) in object space, or None when unbounded."""
        return None

    def bounds(self):
        """(lo, hi) in the parent's space, or None when unbounded (an inverse solid is)."""
        return None if self.inverse else self.outline_bounds()

    def outline_bounds(self):
        """(lo, hi) of the surface in the parent's space, inverse or not; None when unbounded."""
        b = self.local_bounds()
        if b is None:
            return None
        lo, hi = placed_boxes(np.asarray(b, dtype=np.float64).reshape(1, 2, 3), self.transform.matrix[None])
        return lo[0], hi[0]

    # -- ray queries ------------------------------------------------------------
    def to_local(self, o, d):
        if self.transform is IDENTITY:
            return o, d
        return self.transform.inverse_point(o), self.transform.inverse_vector(d)

    def normal_to_parent(self, n):
        return n if self.transform is IDENTITY else self.transform.normal(n)

    def local_intervals(self, o, d) -> Intervals:
        raise NotImplementedError

    def local_intervals_as(self, o, d, inverted: bool) -> Intervals:
        """``local_intervals``, of the solid inverted when ``inverted``: its complement (a surface
        without volume stays as it is: POV-Ray's is never inside, inverted or not)."""
        iv = self.local_intervals(o, d)
        return iv.inverted() if inverted and self.has_inside else iv

    def intervals(self, o, d, inverted: bool = False) -> Intervals:
        """Every crossing of the rays (parent space) with this solid; ``inverted``: with the solid
        inverted once more (what a difference asks of the members it subtracts)."""
        lo, ld = self.to_local(o, d)
        iv = self.local_intervals_as(lo, ld, self.inverse != inverted)
        if self.transform is not IDENTITY:
            iv.normal = self.normal_to_parent(iv.normal)
        self.resolve_texture(iv.texture, iv.ppoint, o, d, iv.t)
        return iv

    def hit(self, o, d, tmin, tmax) -> Hit:
        """The first crossing in (tmin, tmax) of each ray (parent space)."""
        iv = self.intervals(o, d)
        k, t = first_crossing(iv.visible_t(), tmin, tmax)
        rows = np.arange(len(t))
        if iv.count == 0:
            return Hit.miss(len(t))
        return Hit(t, iv.normal[rows, k], np.where(np.isfinite(t), iv.texture[rows, k], -1),
                   iv.ppoint[rows, k], np.where(np.isfinite(t), iv.leaf[rows, k], -1))

    def resolve_texture(self, texture, ppoint, o, d, t):
        """Give this node's texture to crossings that have none yet (in place)."""
        if self.texture_id < 0:
            return
        free = (texture == -1) & np.isfinite(t)
        if not free.any():
            return
        texture[free] = self.texture_id
        if t.ndim == 1:
            ppoint[free] = o[free] + t[free, None] * d[free]
        else:
            rows = np.nonzero(free)[0]
            ppoint[free] = o[rows] + t[free][:, None] * d[rows]


def transformed_boxes(local, matrices):
    """Boxes ``local`` (n, 2, 3) carried by ``matrices`` (n, 4, 4), all at once: the (lo, hi) (n, 3)
    of each box's eight corners; rows of nan stay nan (unbounded)."""
    corners = np.stack([local[:, [x, y, z], [0, 1, 2]] for x in (0, 1) for y in (0, 1) for z in (0, 1)], axis=1)
    placed = np.einsum("nij,nkj->nki", matrices[:, :3, :3], corners) + matrices[:, None, :3, 3]
    return placed.min(axis=1), placed.max(axis=1)


def placed_boxes(local, matrices):
    """Boxes ``local`` (n, 2, 3) carried by ``matrices`` (n, 4, 4): the (lo, hi) (n, 3) of each box's eight
    corners, each box's corners carried by one matrix product (``Node.outline_bounds``'s numbers exactly)."""
    corners = local[:, _CORNER_SIDES, _AXES]
    placed = np.matmul(corners, matrices[:, :3, :3].transpose(0, 2, 1)) + matrices[:, None, :3, 3]
    return placed.min(axis=1), placed.max(axis=1)


# a box's eight corners: for each, whether it takes the box's hi (1) or lo (0) on each axis
_CORNER_SIDES = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)])
_AXES = np.arange(3)


def bounds_of(nodes) -> list:
    """``node.bounds()`` of each node ((lo, hi), or None where unbounded); the nodes whose class keeps
    ``Node``'s own bounds are boxed all at once (``placed_boxes``), the others ask their own."""
    out, plain, local = [None] * len(nodes), [], []
    for i, node in enumerate(nodes):
        t = type(node)
        if t.bounds is not Node.bounds or t.outline_bounds is not Node.outline_bounds:
            out[i] = node.bounds()
        elif not node.inverse:
            b = node.local_bounds()
            if b is not None:
                plain.append(i)
                local.append(b)
    if plain:
        matrices = np.array([nodes[i].transform.matrix for i in plain], dtype=np.float64)
        lo, hi = placed_boxes(np.asarray(local, dtype=np.float64).reshape(-1, 2, 3), matrices)
        for k, i in enumerate(plain):
            out[i] = lo[k], hi[k]
    return out


def parent_boxes(nodes):
    """``Node.bounds`` of many nodes at once: (lo, hi) (n, 3), nan rows for the unbounded."""
    n = len(nodes)
    local = np.full((n, 2, 3), np.nan)
    for i, node in enumerate(nodes):
        b = None if node.inverse else node.local_bounds()
        if b is not None:
            local[i] = b
    return transformed_boxes(local, np.array([node.transform.matrix for node in nodes]).reshape(n, 4, 4))
