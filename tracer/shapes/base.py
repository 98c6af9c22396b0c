"""The interface every shape implements, and what plain primitives share.

A shape answers one question in its own space: where does each ray cross my
surface?  ``crossings`` returns the sorted crossing parameters (+inf
padding), whether the ray starts inside (at t = -inf), and a small integer
per crossing saying which part of the surface it is (a box face, a cylinder
cap).  ``local_normal`` turns a point and that part into a normal.  Both the
CSG query (every crossing, with normals) and the closest-hit query (only the
first crossing's normal) rest on these two, so they cannot drift.

A **primitive** (:class:`Primitive`) writes that math once, as kernel code
in its own module (``tracer/compiled/jit.py``), one ray at a time:

* ``first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, roots)``: (t, part) of the
  first crossing in (tmin, tmax), inf when none;
* ``crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts)``: every crossing, sorted
  into ``ts``/``parts``; returns (count, inside at t = -inf);
* ``normal(par, i, px, py, pz, part)``: the outward normal (any length);

where ``par[i]`` is the row of the primitive's own numbers (:meth:`Primitive.parameters`)
and the ray is in the primitive's space.  A primitive with more numbers than a row holds
(a polynomial's coefficients) keeps the rest in overflow rows of ``par``, below the
table's rows (:meth:`Primitive.more_parameters`, read with :func:`more`).  The compiled
kernels call these for the rows of the flat table; the batch path here calls the same
functions, compiled, for arrays of rays.  Nothing else names a primitive:
``tracer/shapes/__init__.py`` finds them, and the kinds, the kernel dispatch
and the flattening follow.
"""
from __future__ import annotations

import math
import sys

import numpy as np

from .. import compiled
from ..compiled.jit import kernel
from ..hit import Hit
from ..intervals import GHOST_LEAF, Intervals, first_crossing
from ..node import Node

INF = np.inf
PARAMETERS = 12         # the most numbers of a primitive's own (its row of the kernels' ``par``)
MORE = PARAMETERS - 1   # where a row with overflow rows keeps the index of the first
MAX_CROSSINGS = 32      # the most crossings of one interval list in the compiled CSG
# the part of a crossing where the solid's boundary has no surface (a disc's plane beyond its rim, an
# open lemon's cap): the ray goes in or out of the solid there (POV-Ray's inside test changes) but
# never hits it
GHOST = -1


class Shape(Node):
    def crossings(self, o, d):
        """(t (N,B) sorted with +inf padding, inside_at_start (N,), part (N,B) int)."""
        raise NotImplementedError

    def local_normal(self, p, part):
        """Outward normals (N,3) at object-space points ``p`` on surface part ``part``."""
        raise NotImplementedError

    def solid_crossings(self, o, d):
        """The crossings that bound the solid, for CSG (the same as ``crossings`` for most shapes)."""
        return self.crossings(o, d)

    def local_intervals(self, o, d) -> Intervals:
        t, start, part = self.solid_crossings(o, d)
        n, b = t.shape
        finite = np.isfinite(t)
        p = o[:, None, :] + np.where(finite, t, 0.0)[..., None] * d[:, None, :]
        normal = self.local_normal(p.reshape(-1, 3), part.reshape(-1)).reshape(n, b, 3)
        leaf = np.where(part == GHOST, GHOST_LEAF, self.leaf_id).astype(np.int32)
        return Intervals(t, start, normal, np.full((n, b), -1, np.int32), np.zeros((n, b, 3)), leaf)

    def hit(self, o, d, tmin, tmax) -> Hit:
        lo, ld = self.to_local(o, d)
        t, _, part = self.crossings(lo, ld)
        k, th = first_crossing(np.where(part == GHOST, INF, t), tmin, tmax)
        h = Hit.miss(len(th))
        found = np.isfinite(th)
        if not found.any():
            return h
        rows = np.nonzero(found)[0]
        tf = th[rows]
        p = lo[rows] + tf[:, None] * ld[rows]
        h.t[rows] = tf
        h.normal[rows] = self.normal_to_parent(self.local_normal(p, part[rows, k[rows]]))
        h.leaf[rows] = self.leaf_id
        self.resolve_texture(h.texture, h.ppoint, o, d, h.t)
        return h


class Primitive(Shape):
    """A shape whose math is kernel code in its own module (see the module docstring).

    Subclasses say ``keyword`` (its SDL name), ``most_crossings`` (the most crossings a
    ray can have with it) and :meth:`parameters`.  A subclass in a module without kernel
    functions (a cylinder is a cone) shares its parent's.
    """
    keyword = ""
    most_crossings = 2
    kernels = None          # the module holding first, crossings and normal
    row_kind = -1           # the row kind, given by the registry (tracer/shapes/__init__.py)

    def __init_subclass__(cls, **kw):
        super().__init_subclass__(**kw)
        module = sys.modules[cls.__module__]
        if all(callable(getattr(module, f, None)) for f in ("first", "crossings", "normal")):
            cls.kernels = module

    def parameters(self) -> list:
        """The primitive's own numbers, its row of the kernels' ``par`` table."""
        return []

    def more_parameters(self) -> list:
        """Numbers beyond the row's own, kept in overflow rows (column MORE of the row is then not
        the primitive's: it points at them)."""
        return []

    def overflow_rows(self) -> np.ndarray:
        """:meth:`more_parameters` as rows of ``par`` (PARAMETERS numbers each, zero padded)."""
        more = self.more_parameters()
        rows = np.zeros((-(-len(more) // PARAMETERS), PARAMETERS))
        rows.reshape(-1)[:len(more)] = more
        return rows

    def parameter_row(self) -> np.ndarray:
        """The primitive's row of ``par`` followed by its overflow rows (a table of one primitive)."""
        overflow = self.overflow_rows()
        row = np.zeros((1 + len(overflow), PARAMETERS))
        p = self.parameters()
        row[0, :len(p)] = p
        if len(overflow):
            row[0, MORE] = 1
            row[1:] = overflow
        return row

    def crossings(self, o, d):
        n = len(o)
        t = np.empty((n, self.most_crossings))
        part = np.empty((n, self.most_crossings), np.int64)
        start = np.empty(n, np.int64)
        compiled.get().primitive_crossings(self.row_kind, self.parameter_row(), np.ascontiguousarray(o, np.float64),
                                            np.ascontiguousarray(d, np.float64), t, part, start)
        return t, start.astype(bool), part

    def local_normal(self, p, part):
        out = np.empty((len(p), 3))
        compiled.get().primitive_normals(self.row_kind, self.parameter_row(), np.ascontiguousarray(p, np.float64),
                                          np.ascontiguousarray(part, np.int64), out)
        return out


# -- kernel helpers every primitive may use ------------------------------------------

@kernel(inline=True)
def more(par, i, k):
    """Number k of row i's overflow rows (:meth:`Primitive.more_parameters`)."""
    return par[np.int64(par[i, MORE]) + k // PARAMETERS, k % PARAMETERS]


@kernel(inline=True)
def size_factor(size):
    """What a shape's absolute tolerances (POV-Ray's, made for shapes of a unit or more) are
    multiplied by for a shape of ``size`` in its own space: 1 from a unit up (POV-Ray's numbers),
    the size below it, so a shape whose numbers are all 1000 times smaller keeps its tolerances
    in proportion."""
    if size >= 1.0 or not size > 0.0:
        return 1.0
    return size


@kernel(inline=True)
def first_of_two(t0, p0, t1, p1, tmin, tmax):
    """The first of two sorted crossings in (tmin, tmax): (t, part), inf if neither."""
    if t0 > tmin and t0 < tmax:
        return t0, p0
    if t1 > tmin and t1 < tmax:
        return t1, p1
    return INF, 0


@kernel(inline=True)
def insert_sorted(ts, parts, n, t, part):
    """Insert crossing (t, part) into the sorted list of ``n``; equal ones keep their order."""
    k = n
    while k > 0 and ts[k - 1] > t:
        ts[k] = ts[k - 1]
        parts[k] = parts[k - 1]
        k -= 1
    ts[k] = t
    parts[k] = part
    return n + 1


@kernel(inline=True)
def first_listed(ts, parts, n, tmin, tmax):
    """The first of ``n`` sorted crossings in (tmin, tmax) with a surface (not GHOST): (t, part),
    inf if none."""
    for k in range(n):
        if ts[k] > tmin and ts[k] < tmax and parts[k] != GHOST:
            return ts[k], parts[k]
    return INF, 0


@kernel(inline=True)
def first_root(ts, n, tmin, tmax):
    """The first of ``n`` sorted depths in (tmin, tmax), as (t, part 0); inf if none."""
    for k in range(n):
        if ts[k] > tmin and ts[k] < tmax:
            return ts[k], 0
    return INF, 0


@kernel(inline=True)
def kept_where_inside_changes(ts, parts, n, inside_after):
    """Keep of ``n`` sorted crossings those where the solid's inside test changes, given it after
    each (``inside_after[k]``, outside before the first): a list that alternates in and out,
    whatever near-doubles the tolerances let through; the count kept."""
    was, kept = False, 0
    for k in range(n):
        if inside_after[k] != was:
            ts[kept], parts[kept] = ts[k], parts[k]
            kept += 1
            was = inside_after[k]
    return kept


@kernel(inline=True)
def insert_nearest(ts, parts, n, t, part):
    """Insert crossing (t, part) into the sorted list of ``n``, keeping the nearest ``len(ts)``
    (a crossing beyond a full list is dropped, and a nearer one drops the farthest)."""
    if n == ts.shape[0]:
        if not t < ts[n - 1]:
            return n
        n -= 1
    return insert_sorted(ts, parts, n, t, part)


@kernel(inline=True)
def thin_crossing(ts, parts, n, t, part):
    """Add crossing (t, part) of a surface with no volume (a disc, a polygon, a mesh without an
    inside): entering and leaving at once, two equal crossings (the nearest len(ts) kept)."""
    n = insert_nearest(ts, parts, n, t, part)
    return insert_nearest(ts, parts, n, t, part)


@kernel(inline=True)
def inverse_direction(v):
    """1 / v, an infinity of v's sign for 0 (the slab test's inverse direction)."""
    return 1.0 / v if v != 0 else math.copysign(INF, v)


@kernel(inline=True)
def box_entry(ox, oy, oz, ix, iy, iz, lx, ly, lz, hx, hy, hz):
    """(entry, exit) of the line o + t d through the box lo, hi, given d's inverse (the slab test;
    a slab where 0 * inf makes nan says nothing)."""
    enter, leave = -INF, INF
    for k in range(3):
        if k == 0:
            o, inv_d, lo, hi = ox, ix, lx, hx
        elif k == 1:
            o, inv_d, lo, hi = oy, iy, ly, hy
        else:
            o, inv_d, lo, hi = oz, iz, lz, hz
        ta = (lo - o) * inv_d
        tb = (hi - o) * inv_d
        if ta != ta and tb != tb:
            continue
        if ta != ta:
            ta = tb
        if tb != tb:
            tb = ta
        near, far = min(ta, tb), max(ta, tb)
        if near > enter:
            enter = near
        if far < leave:
            leave = far
    return enter, leave
