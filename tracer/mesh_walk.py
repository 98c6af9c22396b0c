"""The crossings a mesh without inside_vector lists for CSG, as POV-Ray's bounding-tree walk finds them.

POV-Ray's mesh (mesh.cpp, ``intersect_bbox_tree``) visits the boxes of its tree nearest entry first
and, without an inside_vector, stops at the first box entered beyond the last triangle hit so far;
with one it lists every crossing.  So in CSG a thin mesh's farther crossings are not there when a
nearer one comes first: a ray from below a tent cut by a sphere meets the tent's base outside the
sphere first, and its crossing inside the sphere is never listed (the ray passes).

Only the triangles hit matter: a box entered without a hit stops the walk only where the box of a
hit beyond it would (the best so far changes at hits alone), and a node's box holds its leaves'.
So the walk is the triangles hit taken in order of their boxes' entry along the ray: each is listed
until one's box is entered beyond the last hit listed.  (Triangles whose boxes are entered at the
same depth are taken nearest hit first; POV-Ray's queue takes them in an order of its own.)
"""
from __future__ import annotations

import numpy as np

from .intervals import Intervals
from .shapes.bicubic_patch import BicubicPatch
from .shapes.mesh import Mesh, P1, P3


def walks_to_nearest(node) -> bool:
    """Whether ``node`` is a mesh whose CSG crossings are its walk's (no inside_vector, more than one
    triangle: one triangle's walk lists its crossing)."""
    return isinstance(node, Mesh) and not isinstance(node, BicubicPatch) and not node.has_inside and (
        len(node._table) > 1)


def walked_intervals(mesh: Mesh, o, d) -> Intervals:
    """``mesh.intervals(o, d)`` (parent space) with only the crossings POV-Ray's walk lists."""
    iv = mesh.intervals(o, d)
    lo, ld = mesh.to_local(o, d)
    _, _, part = mesh.crossings(lo, ld)
    corners = mesh.vertices[mesh._table[:, P1:P3 + 1].astype(np.int64)]
    box_lo, box_hi = corners.min(axis=1), corners.max(axis=1)
    entry = _box_entry(lo, ld, box_lo[part], box_hi[part])
    # the slots in the walk's order: by box entry, then by the hit
    order = np.lexsort((iv.t, entry), axis=1)
    t_walk = np.take_along_axis(iv.t, order, axis=1)
    e_walk = np.take_along_axis(entry, order, axis=1)
    listed = np.zeros(iv.t.shape, bool)
    best = np.full(len(o), np.inf)
    going = np.ones(len(o), bool)
    for j in range(iv.t.shape[1]):          # over crossing slots, not rays
        hit = np.isfinite(t_walk[:, j]) & (t_walk[:, j] > 0.0)
        going &= ~(hit & (e_walk[:, j] > best))
        take = going & hit
        best = np.where(take, t_walk[:, j], best)
        listed[np.nonzero(take)[0], order[take, j]] = True
    return _only(iv, listed)


def _box_entry(o, d, lo, hi) -> np.ndarray:
    """Where rays ``o``, ``d`` (N, 3) enter the boxes ``lo``, ``hi`` (N, B, 3), as the ray's t."""
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / d[:, None, :]
        near = np.fmin((lo - o[:, None, :]) * inv, (hi - o[:, None, :]) * inv)
    return np.nan_to_num(near, nan=-np.inf).max(axis=2)


def _only(iv: Intervals, keep) -> Intervals:
    """``iv`` with the crossings ``keep`` (N, B) alone, in order (the rest moved to the end at infinity)."""
    t = np.where(keep, iv.t, np.inf)
    order = np.argsort(t, axis=1, kind="stable")
    take = lambda a: np.take_along_axis(a, order if a.ndim == 2 else order[..., None], axis=1)
    return Intervals(take(t), iv.inside_at_start, take(iv.normal), take(iv.texture), take(iv.ppoint), take(iv.leaf))
