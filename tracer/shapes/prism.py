"""prism { [spline] [sweep] height1, height2, n, <x, z>... [open] }: a 2-d outline swept along y.

The outline is a closed spline in the xz plane (``tracer/shapes/splines.py``;
one prism may hold several closed loops, which cut holes by the even-odd
rule).  ``linear_sweep`` extrudes it from y = height1 to height2;
``conic_sweep`` scales it by y, towards the origin (a cone-like solid whose
slice at height y is the outline times y).  The solid is where the point
(x, z), divided by y for a conic sweep, lies inside the outline and y lies
between the heights; ``open`` removes the two caps (the surface only: the
solid is the same).

**Inside the outline** (``in_curve``): a point is inside when a half-line
from it towards +x crosses the outline an odd number of times.  Each
segment's crossings are the roots w in [0, 1] of its z(w) = v (a cubic,
POV-Ray's solver) whose x(w) is at least u.

**Along a ray** o + t d (d normalised first, as POV-Ray does) every segment
gives a polynomial in w of its spline's order:

* linear sweep: the wall point (x(w), z(w)) lies on the ray's projection,
  (x(w) - ox) dz - (z(w) - oz) dx = 0;
* conic sweep: the ray meets the cone line through the origin and
  (x(w), 1, z(w)), a condition linear in x(w) and z(w) with the ray's
  Pluecker-like constants k1, k2, k3.

Roots w in [0, 1] give the ray's t (from x, or from z where the ray is
nearly parallel to x); crossings with y outside the heights are dropped.
The caps are crossed where the ray meets y = height1, height2 inside the
outline (scaled by the height for a conic sweep).  This is POV-Ray's
algorithm and its constants (prism.cpp).  Unlike POV-Ray, every crossing of
the whole line is reported (povc's CSG reads inside from crossings, the
start outside); POV-Ray's bounding-rectangle tests only skip work and are
left out.  Its EPSILON compares lengths too (a linear wall's slope, a conic
cap's height, a closing point): for a prism smaller than a unit it shrinks with
the prism's size (``size_factor``), so one whose numbers are 1000 times smaller
is the same solid.

Parts: 0 the base (y = height1), 1 the cap, 2 + the wall segment and its w
packed into the integer (``splines.pack``), so the normal is POV-Ray's
(the spline's derivative at w).  Normals point out of the solid: each
segment's side is found once, when the prism is made.
"""
from __future__ import annotations

import math

import numpy as np

from ..compiled.jit import kernel
from ..polysolve import solve
from . import splines
from .base import INF, MAX_CROSSINGS, Primitive, insert_nearest, more, size_factor
from .splines import BEZIER, CUBIC, LINEAR, QUADRATIC, at, pack, slope, unpack

EPSILON = 1e-10             # a ray this nearly parallel to an axis is parallel to it (POV-Ray's)
LINEAR_SWEEP, CONIC_SWEEP = 0, 1
SWEEPS = {"linear_sweep": LINEAR_SWEEP, "conic_sweep": CONIC_SWEEP}
# the row: spline and sweep type, heights, number of segments, open, sturm, the outline's rectangle
SPLINE, SWEEP, HEIGHT1, HEIGHT2, COUNT, OPEN, STURM, U1, U2, V1, V2 = range(11)
# each segment in the overflow rows: its coefficients, the rectangle in_curve tests, its outward side
AX, AZ, BX, BZ, CX, CZ, DX, DZ, SEG_U2, SEG_V1, SEG_V2, SIDE = range(12)
SEGMENT = 12
BASE, CAP, WALL = 0, 1, 2


@kernel(inline=True)
def length_epsilon(par, i):
    """EPSILON as a length of this prism: times its size factor (its rectangle's or heights' span)."""
    return EPSILON * size_factor(max(par[i, U2] - par[i, U1], par[i, V2] - par[i, V1], par[i, HEIGHT2] - par[i, HEIGHT1]))


@kernel(inline=True)
def wall_part(j, w):
    """The part of a crossing of wall segment j at w (0 <= w <= 1)."""
    return WALL + pack(j, w)


@kernel(inline=True)
def seg(par, i, j, k):
    """Number k of segment j."""
    return more(par, i, j * SEGMENT + k)


@kernel
def in_curve(par, i, u, v, c, roots):
    """Whether (u, v) is inside the outline: crossings of the half-line towards +u, counted."""
    if not (u >= par[i, U1] and u <= par[i, U2] and v >= par[i, V1] and v <= par[i, V2]):
        return False
    sturm = par[i, STURM] != 0.0
    count = 0
    for j in range(np.int64(par[i, COUNT])):
        if v >= seg(par, i, j, SEG_V1) and v <= seg(par, i, j, SEG_V2) and u <= seg(par, i, j, SEG_U2):
            c[0], c[1], c[2] = seg(par, i, j, AZ), seg(par, i, j, BZ), seg(par, i, j, CZ)
            c[3] = seg(par, i, j, DZ) - v
            n = solve(c, 3, sturm, 0.0, roots)
            for r in range(n):
                w = roots[r]
                if w >= 0.0 and w <= 1.0:
                    if at(seg(par, i, j, AX), seg(par, i, j, BX), seg(par, i, j, CX), seg(par, i, j, DX), w) - u >= 0.0:
                        count += 1
    return count % 2 == 1


@kernel(inline=True)
def wall_equation(par, i, j, px, py, pz, ux, uy, uz, c):
    """c := the polynomial in w whose roots are the ray's crossings of segment j's wall (order 3,
    leading zeros for lower splines)."""
    ax, az, bx, bz = seg(par, i, j, AX), seg(par, i, j, AZ), seg(par, i, j, BX), seg(par, i, j, BZ)
    cx, cz, dx, dz = seg(par, i, j, CX), seg(par, i, j, CZ), seg(par, i, j, DX), seg(par, i, j, DZ)
    if par[i, SWEEP] == LINEAR_SWEEP:
        c[0] = ax * uz - az * ux
        c[1] = bx * uz - bz * ux
        c[2] = cx * uz - cz * ux
        c[3] = uz * (dx - px) - ux * (dz - pz)
    else:
        k1 = pz * uy - py * uz
        k2 = py * ux - px * uy
        k3 = px * uz - pz * ux
        c[0] = ax * k1 + az * k2
        c[1] = bx * k1 + bz * k2
        c[2] = cx * k1 + cz * k2
        c[3] = dx * k1 + dz * k2 + k3


@kernel(inline=True)
def wall_roots(par, i, c, roots):
    """The roots of the wall equation, solved as POV-Ray solves each spline's."""
    spline = par[i, SPLINE]
    if spline == LINEAR:
        if abs(c[2]) > length_epsilon(par, i):
            roots[0] = -c[3] / c[2]
            return 1
        return 0
    if spline == QUADRATIC:
        return solve(c[1:], 2, False, 0.0, roots)
    return solve(c, 3, par[i, STURM] != 0.0, 0.0, roots)


@kernel(inline=True)
def wall_depth(par, i, j, w, px, py, pz, ux, uy, uz):
    """The distance along the unit ray to segment j's wall at w; nan when there is none."""
    x = at(seg(par, i, j, AX), seg(par, i, j, BX), seg(par, i, j, CX), seg(par, i, j, DX), w)
    z = at(seg(par, i, j, AZ), seg(par, i, j, BZ), seg(par, i, j, CZ), seg(par, i, j, DZ), w)
    if par[i, SWEEP] == LINEAR_SWEEP:
        if abs(ux) > EPSILON:
            return (x - px) / ux
        return (z - pz) / uz
    h = ux - x * uy
    if abs(h) > EPSILON:
        return (x * py - px) / h
    h = uz - z * uy
    if abs(h) > EPSILON:
        return (z * py - pz) / h
    return math.nan


@kernel(inline=True)
def cap_depth(par, i, height, px, py, pz, ux, uy, uz, c, roots):
    """The distance along the unit ray to the cap at ``height``, inf when the ray misses it."""
    k = (height - py) / uy
    u, v = px + k * ux, pz + k * uz
    if par[i, SWEEP] == CONIC_SWEEP:
        if not abs(height) > length_epsilon(par, i):
            return INF
        u, v = u / height, v / height
    if in_curve(par, i, u, v, c, roots):
        return k
    return INF


@kernel
def gather(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, ts, parts):
    """The crossings in (tmin, tmax), sorted into ts/parts (the nearest ones, as many as fit)."""
    n = 0
    h1, h2 = par[i, HEIGHT1], par[i, HEIGHT2]
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    ux, uy, uz = dx / length, dy / length, dz / length
    c = np.empty(4)
    roots = np.empty(4)
    if abs(uy) < EPSILON:
        if oy < h1 or oy > h2:
            return 0
    elif par[i, OPEN] == 0.0:
        for which in range(2):
            k = cap_depth(par, i, h2 if which == CAP else h1, ox, oy, oz, ux, uy, uz, c, roots)
            t = k / length
            if t > tmin and t < tmax:
                n = insert_nearest(ts, parts, n, t, which)
    if abs(ux) > EPSILON or abs(uz) > EPSILON:
        for j in range(np.int64(par[i, COUNT])):
            wall_equation(par, i, j, ox, oy, oz, ux, uy, uz, c)
            found = wall_roots(par, i, c, roots)
            for r in range(found):
                w = roots[r]
                if not (w >= 0.0 and w <= 1.0):
                    continue
                k = wall_depth(par, i, j, w, ox, oy, oz, ux, uy, uz)
                h = oy + k * uy
                if h >= h1 and h <= h2:
                    t = k / length
                    if t > tmin and t < tmax:
                        n = insert_nearest(ts, parts, n, t, wall_part(j, w))
    return n


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    ts = np.empty(1)
    parts = np.empty(1, np.int64)
    if gather(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, ts, parts) > 0:
        return ts[0], parts[0]
    return INF, 0


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    """Every crossing of the whole line, so the ray starts (at t = -inf) outside."""
    return gather(par, i, ox, oy, oz, dx, dy, dz, -INF, INF, ts, parts), False


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    """+y on the cap, -y on the base; on a wall POV-Ray's normal, turned outwards."""
    if part == BASE:
        return 0.0, -1.0, 0.0
    if part == CAP:
        return 0.0, 1.0, 0.0
    j, w = unpack(part - WALL)
    nx = slope(seg(par, i, j, AZ), seg(par, i, j, BZ), seg(par, i, j, CZ), w)
    nz = -slope(seg(par, i, j, AX), seg(par, i, j, BX), seg(par, i, j, CX), w)
    side = seg(par, i, j, SIDE)
    if par[i, SWEEP] == LINEAR_SWEEP:
        return side * nx, 0.0, side * nz
    if abs(py) > length_epsilon(par, i):
        ny = -(px * nx + pz * nz) / py
        s = side if py > 0.0 else -side
        return s * nx, s * ny, s * nz
    return 0.0, 1.0, 0.0


# -- the outline, as POV-Ray reads it ------------------------------------------------------------

def _same(p, q):
    return abs(p[0] - q[0]) < EPSILON and abs(p[1] - q[1]) < EPSILON


def close_outline(spline, points):
    """(points, status): POV-Ray's check that every loop of the outline is closed.

    status is "closed", "closed by povc" (a linear outline left open: its last loop is closed
    with the loop's first point, as POV-Ray does, with a warning) or "open" (any other spline:
    POV-Ray ignores such a prism, with a warning)."""
    points = [tuple(p) for p in points]
    n = len(points)
    if spline == BEZIER:
        closed, loop_start = True, 0
        for i in range(4, n, 4):
            if not _same(points[i], points[i - 1]):         # a new loop starts: the last must be closed
                if not _same(points[i - 1], points[loop_start]):
                    closed = False
                    break
                loop_start = i
        if not _same(points[n - 1], points[loop_start]):
            closed = False
        return points, "closed" if closed else "open"
    i, start = (1, points[0]) if spline == LINEAR else (2, points[1])
    skip = {LINEAR: 1, QUADRATIC: 2, CUBIC: 3}[spline]
    closed = False
    while i < n:
        closed = False
        if _same(start, points[i]):
            i += skip
            if i < n:
                start = points[i]
            closed = True
        i += 1
    if closed:
        return points, "closed"
    if spline == LINEAR:
        return points + [start], "closed by povc"
    return points, "open"


def outline_segments(spline, points):
    """The outline's segments as POV-Ray cuts the points into them: [(coefficients, rectangle)].

    A loop ends where a segment returns to the loop's first point; the next loop starts after
    it (a quadratic or cubic loop's first point only steers)."""
    n = len(points)
    window = splines.WINDOW[spline]
    first_point = points[0] if spline == LINEAR else points[1] if n > 1 else None
    out = []
    i = 0
    while i < n - 1:
        if i + window - 1 >= n:
            raise ValueError("too few points in prism: is the prism closed, are control points missing?")
        ctrl = points[i:i + window]
        if spline == BEZIER:
            out.append(splines.segment(BEZIER, ctrl[::-1]))        # POV-Ray runs it from the last point
            i += 3
        else:
            out.append(splines.segment(spline, ctrl))
            end = points[i + (1 if spline == LINEAR else 2)]
            if _same(end, first_point):
                i += {LINEAR: 1, QUADRATIC: 2, CUBIC: 3}[spline]
                following = i + (1 if spline == LINEAR else 2)
                if following < n:
                    first_point = points[following]
        i += 1
    return out


class Prism(Primitive):
    """prism { ... }: heights, the points (x, z) and the spline and sweep types by name."""
    keyword = "prism"

    def __init__(self, height1=0.0, height2=1.0, points=(), spline="linear_spline", sweep="linear_sweep",
                 open=False, sturm=False, **kw):
        super().__init__(**kw)
        self.spline, self.sweep = splines.SPLINES[spline], SWEEPS[sweep]
        self.height1, self.height2 = sorted((float(height1), float(height2)))
        self.open, self.sturm = bool(open), bool(sturm)
        points = [(float(p[0]), float(p[1])) for p in points]
        self.points, self.status = close_outline(self.spline, points)
        self.segments = outline_segments(self.spline, self.points)
        rects = np.array([r for _, r in self.segments])
        self.rectangle = (rects[:, 0].min(), rects[:, 1].max(), rects[:, 2].min(), rects[:, 3].max())
        self.sides = np.ones(len(self.segments))
        if self.status != "open":
            self.sides = self._outward_sides()
        # a linear outline of n segments has at most n + 2 crossings, a curved segment up to 3 walls;
        # beyond the kernels' list the farthest are dropped
        per = {LINEAR: 1, QUADRATIC: 2}.get(self.spline, 3)
        self.most_crossings = min(per * len(self.segments) + 2, MAX_CROSSINGS)

    def _row(self, count):
        u1, u2, v1, v2 = self.rectangle
        return [self.spline, self.sweep, self.height1, self.height2, count, float(self.open),
                float(self.sturm), u1, u2, v1, v2]

    def parameters(self):
        # POV-Ray ignores an outline that is not closed: no segments, nothing to cross
        return self._row(0 if self.status == "open" else len(self.segments))

    def more_parameters(self):
        out = []
        for ((a, b, c, d), (_, x2, y1, y2)), side in zip(self.segments, self.sides):
            out += [a[0], a[1], b[0], b[1], c[0], c[1], d[0], d[1], x2, y1, y2, side]
        return out

    def _outward_sides(self):
        """+1 for each segment whose POV-Ray normal (z'(w), -x'(w)) points out of the outline, else -1:
        tested just beside three of its points, the majority deciding (a point level with a vertex
        may be miscounted)."""
        row = self.parameter_row()
        c, roots = np.empty(4), np.empty(4)
        size = max(self.rectangle[1] - self.rectangle[0], self.rectangle[3] - self.rectangle[2], 1e-300)
        sides = np.ones(len(self.segments))
        for j, ((a, b, cc, d), _) in enumerate(self.segments):
            votes = 0
            for w in (0.381966, 0.5, 0.618034):
                x, z = at(a[0], b[0], cc[0], d[0], w), at(a[1], b[1], cc[1], d[1], w)
                nx, nz = slope(a[1], b[1], cc[1], w), -slope(a[0], b[0], cc[0], w)
                length = math.hypot(nx, nz)
                if length > 0:
                    step = 1e-7 * size / length
                    votes += 1 if in_curve(row, 0, x + step * nx, z + step * nz, c, roots) else -1
            if votes > 0:
                sides[j] = -1.0
        return sides

    def parser_local_box(self):
        """The box POV-Ray's parser gives the prism in its own space (min_extent: tracer/parser_boxes.py)."""
        u1, u2, v1, v2 = self.rectangle
        h1, h2 = self.height1, self.height2
        if self.sweep == CONIC_SWEEP:
            xs, zs = [u1 * h1, u1 * h2, u2 * h1, u2 * h2], [v1 * h1, v1 * h2, v2 * h1, v2 * h2]
            u1, u2, v1, v2 = min(xs), max(xs), min(zs), max(zs)
        return np.array([u1, h1, v1]), np.array([u2, h2, v2])

    def local_bounds(self):
        lo, hi = self.parser_local_box()
        pad = 1e-9 * max(float(np.max(hi - lo)), 1.0)
        return lo - pad, hi + pad
