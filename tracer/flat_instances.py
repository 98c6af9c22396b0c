"""Two-level instancing for the flat table: a declared object placed many times is stored once.

``tracer/flat.py`` flattens what it reaches into rows, each with the inverse
of its whole transform.  A declared object placed many times (an ``Instance``
of one shared node) would so cost a row per placed primitive.  Here such an
object becomes one bottom-level table instead: its rows, in the object's own
space, with a bounding hierarchy of their own, built once; each placement is
one INSTANCE row of the top level, holding the placement's inverse transform
and the bottom table's root node.  The kernel carries a ray into the
object's space by that transform (the direction not renormalised, so t is
the world ray's) and its normals back by the inverse transpose
(``kernels/closest.py``).

A hit inside an instance reports a shading row (``layout.SHADE_SHIFT``): one
per placement and per class of the object's rows, rows of a class sharing
their texture, the frame their texture point is taken in, and (where uv
mapping or vertex textures need it) their leaf.  So textures per placement,
and texture frames through the placement, come out as the flattened rows'.

What the kernel cannot answer from an object's space stays flattened as
before: objects with unbounded rows (planes), isosurfaces or height fields,
objects under CSG, clips or bounds (their programs hold their rows), and
objects too small or too rarely placed to be worth a table of their own.
"""
from __future__ import annotations

import numpy as np

from .compiled.layout import CASTS_SHADOW
from .csg import EmptySolid, Union
from .instance import Instance
from .transform import IDENTITY

# An object is instanced when it is placed at least twice and has at least this many rows.
# Measured (1000 placements of an n-sphere union, 320x240, preparing and tracing, one worker, JIT
# kernels): n = 1 instanced 0.13 s, flattened 0.12 s; n = 2 0.13 / 0.14; n = 4 0.13 / 0.19;
# n = 8 0.19 / 0.26; n = 16 0.16 / 0.64; n = 64 0.24 / 1.92.
MIN_ROWS = 4
MIN_PLACEMENTS = 2


class BottomTable:
    """One object's rows in its own space (``rows``, flat.py's ``_Row``) and the classes they shade in.

    ``row_class[k]``: the class of row k; ``classes``: (texture id or -1 for the placement's,
    the frame of its texture point in the object's space, leaf id) per class.
    """

    def __init__(self, target, rows, keep_leaves):
        self.target, self.rows = target, rows
        keys, self.classes, self.row_class = {}, [], []
        for r in rows:
            frame = r.frame if r.texture >= 0 else None
            key = (r.texture, None if frame is None else frame.matrix.tobytes(),
                   r.shape.leaf_id if keep_leaves else None)
            if key not in keys:
                keys[key] = len(self.classes)
                self.classes.append((r.texture, frame, r.shape.leaf_id))
            self.row_class.append(keys[key])
        self.box = None         # the object's box in the space it is placed from (its placements')
        self.start = 0          # where its rows land in the whole table (FlatPrimitives)
        self.root = 0           # its hierarchy's root node


class Instancing:
    """Which objects are instanced while ``flat.split_flat`` collects the rows, and their tables."""

    def __init__(self, objects, collect, flat_kinds, keep_leaves=False):
        self.collect = collect              # flat.py's _collect (rows of a node in a given space)
        self.flat_kinds = flat_kinds        # the row kinds a bottom table may hold
        self.keep_leaves = keep_leaves
        self.placements = placement_counts(objects)
        self.tables = {}                    # id(target) -> BottomTable, or None: flattened

    def table(self, instance, budget):
        """The bottom table ``instance``'s target is placed by, or None to flatten it."""
        target = instance.target
        key = id(target)
        if key not in self.tables:
            self.tables[key] = None
            if self.placements.get(key, 0) >= MIN_PLACEMENTS:
                self.tables[key] = self._build(target, budget)
        return self.tables[key]

    def _build(self, target, budget):
        rows = []
        if not self.collect(target, IDENTITY, -1, IDENTITY, CASTS_SHADOW, rows, budget):
            return None
        if len(rows) < MIN_ROWS or not all(self.flat_kinds(r) for r in rows):
            return None
        box = target.bounds()           # the placement's row is found by its box in the top level's tree
        if box is None or not np.isfinite(np.asarray(box, dtype=np.float64)).all():
            return None
        table = BottomTable(target, rows, self.keep_leaves)
        table.box = box
        return table


def placement_counts(objects) -> dict:
    """id(target) -> how many times the top level's plain unions place it (each object counted
    through its first placement only: what lies inside an instanced object is not instanced)."""
    counts, stack = {}, list(objects)
    while stack:
        node = stack.pop()
        if node.inverse:
            continue
        if type(node) is Instance:
            key = id(node.target)
            counts[key] = counts.get(key, 0) + 1
            if counts[key] == 1:
                stack.append(node.target)
        elif type(node) is Union or type(node) is EmptySolid:
            stack.extend(node.items)
    return counts


def shading_rows(instance_rows):
    """(texture ids (m,), leaf ids (m,), world -> texture frame (m, 3, 4), whether that is the
    identity (m,)) of the shading rows of the INSTANCE rows ``instance_rows``, in order: each
    placement's classes in turn.  A class with a texture of its own takes its point in its frame
    carried through the placement; one without takes the placement's texture and frame."""
    counts = np.array([len(r.table.classes) for r in instance_rows], dtype=np.int64)
    base = np.concatenate(([0], np.cumsum(counts)[:-1])).astype(np.int64)
    m = int(counts.sum())
    texture, leaf = np.empty(m, np.int64), np.empty(m, np.int64)
    frame, plain = np.empty((m, 3, 4)), np.empty(m, bool)
    groups = {}
    for k, r in enumerate(instance_rows):
        groups.setdefault(id(r.table), []).append(k)
    for ks in groups.values():                      # the placements of one table, all at once
        table = instance_rows[ks[0]].table
        own = np.array([c[0] for c in table.classes], dtype=np.int64)
        own_inverse = np.array([np.eye(4) if f is None else f.inverse for _, f, _ in table.classes])
        world_inverse = np.array([instance_rows[k].world.inverse for k in ks])
        placed_frame = np.array([instance_rows[k].frame.inverse for k in ks])
        placed_plain = np.array([instance_rows[k].frame is IDENTITY or instance_rows[k].frame.is_identity for k in ks])
        rows = base[ks][:, None] + np.arange(len(own))[None, :]                    # (placements, classes)
        mine = own >= 0
        texture[rows] = np.where(mine[None, :], own[None, :], np.array([instance_rows[k].texture for k in ks])[:, None])
        leaf[rows] = np.array([c[2] for c in table.classes])[None, :]
        # (frame then world)^-1 = frame^-1 world^-1, its rows that the kernels read
        inverse = np.einsum("cij,pjk->pcik", own_inverse[:, :3], world_inverse)
        np.copyto(inverse, placed_frame[:, None, :3], where=~mine[None, :, None, None])
        frame[rows] = inverse
        plain[rows] = np.where(mine[None, :], (inverse == np.eye(4)[:3]).all(axis=(2, 3)), placed_plain[:, None])
    return texture, leaf, frame, plain


def joined_hierarchies(trees):
    """The hierarchies ``trees`` (each (node_lo, node_hi, left, right, first, count, axis, order),
    its root node 0) as one set of arrays, each tree's nodes after the one before; and the root of
    each.  The top level's tree comes first, so the walk starts at node 0."""
    parts = [[] for _ in range(8)]
    roots, nodes, leaves = [], 0, 0
    for tree in trees:
        lo, hi, left, right, first, count, axis, order = tree
        roots.append(nodes)
        for k, a in enumerate((lo, hi, np.where(left >= 0, left + nodes, -1), np.where(right >= 0, right + nodes, -1),
                               first + leaves, count, axis, order)):
            parts[k].append(a)
        nodes += len(lo)
        leaves += len(order)
    joined = tuple(np.ascontiguousarray(np.concatenate(p)) for p in parts)
    return joined, roots
