"""CSG and clipping with height fields, julia fractals, parametrics and clipped members: POV-Ray's
point-inside tests.

povc's CSG reads a solid's inside off its crossings along the ray (an odd
number before t: inside).  A height field and a julia fractal report only
their first crossings, as POV-Ray's do (a height field the crossings in the
first cell holding one, a julia fractal where its march first changes
state), so their inside cannot be read that way.  POV-Ray never reads it
that way: its intersection keeps a member's crossing where the point is
inside every other member (``Inside``), a difference where it is inside the
first and in none of the rest, a merge where it is in no other member, and
clipped_by keeps the crossings inside every clipping solid.  The nodes here
do the same, asking the members that hold a height field or a julia fractal
by a point test (``inside``: the height field's triangle under the point,
the fractal's iteration) and the others by their crossings along the ray, as
before.
"""
from __future__ import annotations

import numpy as np

from .clip import Bounded, Clipped, inside_at, kept_crossings
from .csg import CSG, Difference, Intersection, Merge, Union, member_intervals as csg_member_intervals
from .instance import Instance
from .intervals import Intervals
from .patterns.object_pattern import inside as inside_by_crossings
from .shapes.height_field import HeightField
from .shapes.julia import JuliaFractal
from .shapes.parametric import Parametric
from .shapes.plane import Plane
from .transform import IDENTITY

# a parametric surface is never inside, inverted or not (POV-Ray's Inside of it is always false)
POINT_TESTED = (HeightField, JuliaFractal, Parametric)
PLANE_EPSILON = 1e-10     # POV-Ray's EPSILON in Plane::Inside


def needs_point_tests(node) -> bool:
    """Whether ``node``'s subtree holds a shape whose inside only a point test tells, or a clipped
    object: its crossings outside the clips are dropped while whether a ray starts inside stays the
    unclipped object's, so its inside cannot be read off them (POV-Ray's Inside of it is the
    object's and every clip's)."""
    return _holds(node, POINT_TESTED + (Clipped,))


def _holds(node, kinds) -> bool:
    stack = [node]
    while stack:
        n = stack.pop()
        if isinstance(n, kinds):
            return True
        stack.extend(n.children())
    return False


def height_field_inside(hf: HeightField, q: np.ndarray) -> np.ndarray:
    """POV-Ray's HField::Inside at object-space points ``q`` (N, 3): below the triangle of the cell
    under the point (heights raised to the water level), or below the water; outside beyond the grid."""
    g = q * hf.scale                                   # grid units: x, raw height, z
    x, y, z = g[:, 0], g[:, 1], g[:, 2]
    water = hf.ymin
    within = (x >= 0.0) & (x < hf.nx - 1.0) & (z >= 0.0) & (z < hf.nz - 1.0) & (y < hf.ymax)
    px = np.clip(np.floor(np.where(within, x, 0.0)), 0, hf.nx - 2).astype(np.int64)
    pz = np.clip(np.floor(np.where(within, z, 0.0)), 0, hf.nz - 2).astype(np.int64)
    lower = (x - px) + (z - pz) < 1.0
    # the lower triangle from corner (px, pz), the upper one from (px + 1, pz + 1), as POV-Ray's ceil
    cx = np.where(lower, px, np.clip(np.ceil(x), 0, hf.nx - 1).astype(np.int64))
    cz = np.where(lower, pz, np.clip(np.ceil(z), 0, hf.nz - 1).astype(np.int64))
    step = np.where(lower, 1, -1)
    height = lambda xi, zi: np.maximum(hf.h[np.clip(zi, 0, hf.nz - 1), np.clip(xi, 0, hf.nx - 1)], water)
    y1, y2, y3 = height(cx, cz), height(cx + step, cz), height(cx, cz + step)
    nx, nz = (y1 - y2) * step, (y1 - y3) * step
    below = x * nx + y + z * nz < cx * nx + y1 + cz * nz
    return np.where(within, (y < water) | below, False)


def plane_inside(plane: Plane, p: np.ndarray, inverted=False) -> np.ndarray:
    """POV-Ray's Plane::Inside at points ``p`` of the plane's parent space (of the plane ``inverted``
    once more, as a difference asks): below it, or within EPSILON above it; inverting negates the
    normal and distance, so a point on the plane is inside both (where counting crossings along a
    line through it is left to the rounding)."""
    q = p if plane.transform.is_identity else plane.transform.inverse_point(p)
    side = q @ plane.normal - plane.distance
    return (-side if plane.inverse != inverted else side) < PLANE_EPSILON


def inside(node, p: np.ndarray) -> np.ndarray:
    """Whether points ``p`` (N, 3) of ``node``'s parent space are inside it, as POV-Ray's Inside."""
    if isinstance(node, Plane):
        return plane_inside(node, p)
    if not needs_point_tests(node):
        return inside_by_crossings(node, p)
    if isinstance(node, Parametric):
        return np.zeros(len(p), bool)
    q = p if node.transform.is_identity else node.transform.inverse_point(p)
    if isinstance(node, HeightField):
        result = height_field_inside(node, q)
    elif isinstance(node, JuliaFractal):
        result = node.inside_points(q)
    elif isinstance(node, Instance):
        result = inside(node.target, q)
    elif isinstance(node, Clipped):
        result = inside(node.target, q)
        for clip in node.clips:
            result &= inside(clip, q)
    elif isinstance(node, CSG) and node.items:
        each = [inside(item, q) for item in node.items]
        if isinstance(node, (Union, Merge)):
            result = np.logical_or.reduce(each)
        elif isinstance(node, Difference):
            result = np.logical_and.reduce([each[0]] + [outside(item, q) for item in node.items[1:]])
        else:
            result = np.logical_and.reduce(each)
    else:
        raise ValueError(f"povc cannot test whether a point is inside a {node.name} holding a height field "
                         "or julia fractal")
    return result ^ bool(node.inverse)


def outside(node, p: np.ndarray) -> np.ndarray:
    """Whether points ``p`` of ``node``'s parent space are inside ``node`` inverted, as POV-Ray's Inside
    of the inverted object (what a difference asks of the members it subtracts): not inside, but
    never for a parametric, whose inverse is no more solid than itself; a clipped object inverted is
    its object turned over inside its clips as they are (Inside_Object asks the clips, which
    inverting leaves alone: a subtracted clipped object takes away everything beyond its clips); a
    union inverted is the intersection of its members inverted, an intersection the union, a
    difference the union of its first member inverted and the others as they are."""
    if isinstance(node, Plane):
        return plane_inside(node, p, inverted=True)
    if not _holds(node, (Parametric, Clipped)):
        return ~inside(node, p)
    q = p if node.transform.is_identity else node.transform.inverse_point(p)
    if isinstance(node, Parametric):
        result = np.zeros(len(p), bool)
    elif isinstance(node, Instance):
        result = outside(node.target, q)
    elif isinstance(node, Clipped):
        result = outside(node.target, q)
        for clip in node.clips:
            result &= inside(clip, q)
    elif isinstance(node, (Union, Merge)) and node.items:
        result = np.logical_and.reduce([outside(item, q) for item in node.items])
    elif isinstance(node, Difference) and node.items:
        result = np.logical_or.reduce([outside(node.items[0], q)] + [inside(item, q) for item in node.items[1:]])
    elif isinstance(node, Intersection) and node.items:
        result = np.logical_or.reduce([outside(item, q) for item in node.items])
    else:
        raise ValueError(f"povc cannot subtract a {node.name} holding a parametric or clipped object yet")
    return result if not node.inverse else ~result


def _membership(node, iv: Intervals, o, d, t) -> np.ndarray:
    """Whether the points at ``t`` (N, B) along the rays are inside ``node`` (``iv``: its crossings)."""
    if not needs_point_tests(node) and not isinstance(node, Plane):
        return inside_at(iv, t)
    finite = np.isfinite(t)
    p = o[:, None, :] + np.where(finite, t, 0.0)[..., None] * d[:, None, :]
    return inside(node, p.reshape(-1, 3)).reshape(t.shape) & finite


def _outside_at(node, iv: Intervals, o, d, t) -> np.ndarray:
    """Whether the points at ``t`` along the rays are inside ``node`` inverted (``outside``)."""
    if not _holds(node, (Parametric, Clipped)) and not isinstance(node, Plane):
        return ~_membership(node, iv, o, d, t)
    finite = np.isfinite(t)
    p = o[:, None, :] + np.where(finite, t, 0.0)[..., None] * d[:, None, :]
    return outside(node, p.reshape(-1, 3)).reshape(t.shape) & finite


def _starts_inside(node, iv: Intervals, o) -> np.ndarray:
    return inside(node, o) if needs_point_tests(node) else iv.inside_at_start


def _starts_outside(node, iv: Intervals, o) -> np.ndarray:
    """Whether the rays start inside ``node`` inverted (a difference's subtracted member)."""
    return outside(node, o) if needs_point_tests(node) else ~iv.inside_at_start


RESTARTS = 48             # how many times a search is taken up again past its last crossing
MOST_CROSSINGS = 32      # the crossings kept of a julia fractal in CSG


def successive(node, o, d, keep, all_of_them=False):
    """``node``'s crossings along the rays, its search taken up again past the last crossing found:
    until ``keep(rows, t)`` accepts one of a round (POV-Ray's clipped height field or julia fractal:
    the first crossing inside the clip), or, ``all_of_them``, until no more are found (a julia
    fractal in CSG reports every crossing; at most MOST_CROSSINGS).  As Intervals, the inside at
    the start the first search's."""
    first = node.intervals(o, d)
    n = len(o)
    rounds = []             # (t, normal, texture, ppoint, leaf) of each round, (n, B) with inf where not kept
    rows = np.arange(n)
    shift = np.zeros(n)
    count = np.zeros(n, np.int64)
    iv = first
    for _ in range(RESTARTS):
        t = iv.t + shift[:, None]
        finite = np.isfinite(iv.t) & (iv.t > 1e-9 * np.maximum(1.0, np.abs(shift))[:, None])
        accepted = finite & keep(rows, t)
        width = t.shape[1]
        full_t = np.full((n, width), np.inf)
        full_t[rows] = np.where(accepted, t, np.inf)
        parts = [np.zeros((n, width, 3)), np.full((n, width), -1, np.int32), np.zeros((n, width, 3)),
                 np.full((n, width), -1, np.int32)]
        for part, got in zip(parts, (iv.normal, iv.texture, iv.ppoint, iv.leaf)):
            part[rows] = got
        rounds.append((full_t, *parts))
        count[rows] += accepted.sum(axis=1)
        more = finite.any(axis=1) & (count[rows] < MOST_CROSSINGS if all_of_them else ~accepted.any(axis=1))
        if not more.any():
            break
        last = np.max(np.where(finite, t, -np.inf), axis=1)
        rows, shift = rows[more], last[more]
        iv = node.intervals(o[rows] + shift[:, None] * d[rows], d[rows])
    t = np.concatenate([r[0] for r in rounds], axis=1)
    order = np.argsort(t, axis=1, kind="stable")
    keep_width = max(1, int(np.isfinite(t).sum(axis=1).max()))
    order = order[:, :keep_width]
    pick = lambda k: np.take_along_axis(np.concatenate([r[k] for r in rounds], axis=1),
                                        order if k in (0, 2, 4) else order[..., None], axis=1)
    return Intervals(pick(0), first.inside_at_start, pick(1), pick(2), pick(3), pick(4))


def member_intervals(item, o, d, inverted: bool = False) -> Intervals:
    """A CSG member's crossings as POV-Ray's CSG gets them (of the member ``inverted``: a point-tested
    CSG member's are its members' turned over, not its own crossings): a julia fractal's every
    crossing (it marches on in CSG), also in a plain union or a placement (POV-Ray's union lists
    every member's crossings), anything else's own (a height field's: its first cell's)."""
    if isinstance(item, JuliaFractal):
        iv = successive(item, o, d, lambda rows, t: np.ones(t.shape, bool), all_of_them=True)
        return iv.inverted() if inverted else iv
    if (type(item) is Instance or (type(item) is Union and not item.inverse)) and _holds(item, (JuliaFractal,)):
        iv = _every_members(item, o, d)       # (a placement inverted crosses where it crosses)
        return iv.inverted() if inverted else iv
    if type(item) is Union and item.items and item.inverse != inverted and needs_point_tests(item):
        return _turned_union(item, o, d)
    return csg_member_intervals(item, o, d, inverted)


def _turned_union(union, o, d) -> Intervals:
    """A union holding a clipped member (or a shape only point tests tell the inside of), turned over:
    POV-Ray's intersection of its members turned over, each crossing kept by point tests (parent space)."""
    lo, ld = union.to_local(o, d)
    iv = PointTested.local_intervals_as(union, lo, ld, True)
    if union.transform is not IDENTITY:
        iv.normal = union.normal_to_parent(iv.normal)
    union.resolve_texture(iv.texture, iv.ppoint, o, d, iv.t)
    return iv


def _every_members(node, o, d) -> Intervals:
    """Every crossing of a plain union's members (or a placement's object), each as ``member_intervals``
    gets it, in order along the rays (parent space); whether the rays start inside: any member's (the
    point-tested nodes ask the point itself)."""
    lo, ld = node.to_local(o, d)
    parts = [member_intervals(item, lo, ld) for item in node.children()]
    t = np.concatenate([iv.t for iv in parts], axis=1)
    order = np.argsort(t, axis=1, kind="stable")
    pick = lambda name: np.take_along_axis(np.concatenate([getattr(iv, name) for iv in parts], axis=1),
                                           order if name in ("t", "texture", "leaf") else order[..., None], axis=1)
    starts = np.logical_or.reduce([part.inside_at_start for part in parts]) ^ bool(node.inverse)
    iv = Intervals(pick("t"), starts, pick("normal"),
                   pick("texture"), pick("ppoint"), pick("leaf"))
    if node.transform is not IDENTITY:
        iv.normal = node.normal_to_parent(iv.normal)
    node.resolve_texture(iv.texture, iv.ppoint, o, d, iv.t)
    return iv


class PointTested:
    """The crossings of a CSG node kept by POV-Ray's rule for its operation (see the module's text)."""

    def local_intervals(self, o, d) -> Intervals:
        return self.local_intervals_as(o, d, False)

    def local_intervals_as(self, o, d, inverted: bool) -> Intervals:
        """The crossings POV-Ray's rule keeps, the node ``inverted`` as POV-Ray inverts CSG: member by
        member (an intersection or difference turned over is the merge of its members turned over, a
        merge the intersection), so that a clipped member turns over inside its clips as they are."""
        items = self.items
        if not items:
            empty = Intervals.empty(len(o))
            return empty.inverted() if inverted else empty
        parts = [member_intervals(item, o, d) for item in items]
        flips = self.members_inverted(inverted)     # (a difference's subtracted members the other way)
        every = isinstance(self, (Intersection, Difference)) != inverted    # kept inside every other member, or in none

        def held(j, t):
            """Whether the points at ``t`` are inside member ``j`` as the node has it (turned or not)."""
            return (_outside_at if flips[j] else _membership)(items[j], parts[j], o, d, t)

        # the crossings of the members turned over (their insides stay asked of ``parts``, as they are)
        crossings = [member_intervals(item, o, d, True) if flip else iv for item, iv, flip in zip(items, parts, flips)]
        kept = []
        for i, iv in enumerate(crossings):
            keep = np.isfinite(iv.t)
            for j in range(len(items)):
                if j != i and keep.any():
                    keep &= held(j, iv.t) if every else ~held(j, iv.t)
            kept.append((iv, keep))
        t = np.concatenate([np.where(keep, iv.t, np.inf) for iv, keep in kept], axis=1)
        order = np.argsort(t, axis=1, kind="stable")
        pick = lambda a: np.take_along_axis(a, order if a.ndim == 2 else order[..., None], axis=1)
        joined = lambda name: np.concatenate([getattr(iv, name) for iv, _ in kept], axis=1)
        starts = [(_starts_outside if flip else _starts_inside)(item, iv, o)
                  for item, iv, flip in zip(items, parts, flips)]
        start = np.logical_and.reduce(starts) if every else np.logical_or.reduce(starts)
        return Intervals(pick(t), start, pick(joined("normal")), pick(joined("texture")),
                         pick(joined("ppoint")), pick(joined("leaf")))


class PointTestedIntersection(PointTested, Intersection):
    pass


class PointTestedDifference(PointTested, Difference):
    pass


class PointTestedMerge(PointTested, Merge):
    pass


POINT_TESTED_CSG = {"intersection": PointTestedIntersection, "difference": PointTestedDifference,
                    "merge": PointTestedMerge}


class PointTestedClipped(Clipped):
    """``clipped_by`` of a height field or julia fractal (its search goes on until it finds a crossing
    inside every clip, as POV-Ray's do), or by solids holding one (their inside by point tests)."""

    def local_intervals(self, o, d) -> Intervals:
        clips = [(clip, None if needs_point_tests(clip) else clip.intervals(o, d)) for clip in self.clips]

        def inside_clips(rows, t):
            keep = np.ones(t.shape, bool)
            for clip, iv in clips:
                keep &= _membership(clip, None if iv is None else iv.take(rows), o[rows], d[rows], t)
            return keep

        # (a parametric's one crossing is kept or not: POV-Ray does not search on past it)
        if _holds(self.target, (HeightField, JuliaFractal)):
            return successive(self.target, o, d, inside_clips)
        iv = self.target.intervals(o, d)
        return kept_crossings(iv, np.isfinite(iv.t) & inside_clips(np.arange(len(o)), iv.t))


def with_point_clips(node):
    """``node`` (what ``clip.clipped`` made: a Clipped, or a bounded object or union of them) with each
    Clipped whose clips need point tests made a PointTestedClipped (its transform, textures, flags kept)."""
    if type(node) is Clipped and any(needs_point_tests(c) for c in [node.target] + node.clips):
        upgraded = PointTestedClipped.__new__(PointTestedClipped)
        upgraded.__dict__.update(node.__dict__)
        return upgraded
    if type(node) is Bounded:
        node.target = with_point_clips(node.target)
    elif type(node) is Union:
        items = [with_point_clips(item) for item in node.items]
        if any(a is not b for a, b in zip(items, node.items)):
            node.items = items
            node.forget_layout()
    return node
