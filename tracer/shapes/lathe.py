"""lathe { [spline] n, <r, y>... }: a 2-d profile rotated about the y axis.

The profile (``tracer/shapes/splines.py``) is a curve in the (r, y) plane,
r the distance from the y axis; turning it about the axis sweeps a surface
of revolution.  Its segments follow one another (segment i from point i
for linear, i+1 for quadratic and cubic splines; Bezier segments four
points each).  The solid is where a half-line from the point outwards (r
growing) crosses the profile an odd number of times, within the profile's
range of heights and radii (POV-Ray's inside test).

**Along a ray** o + t d (d normalised first) the point at height y(w) has
x^2 + z^2 = x(w)^2 where the ray is at that height, which is a polynomial in
w of twice the spline's order (2, 4 or 6), solved by POV-Ray's solver (a
sixth order always by Sturm sequences).  Each root w in [0, 1] gives t from
y(w); for a ray level with the xz plane, t solves the circle of radius x(w)
instead.  This is POV-Ray's algorithm (lathe.cpp), and so is the test that
skips a segment: its bounding ring (the radii and heights of its rectangle,
bcyl.cpp) crossed nowhere along the line.  The ring's radii are squared, so
a segment whose radius dips below 0 (a quadratic spline's end on the axis
overshooting it) has its ring inside out: POV-Ray meets its surface only
through the ring's inner wall, and a ray down through both its caps misses
it (the image shows no pocket there).  Every crossing of the whole line is
reported (the ray starts outside, at t = -inf).

Parts: the segment and w, packed into one integer (``splines.pack``), so
the normal is POV-Ray's: the profile's derivative turned about the axis,
pointing out of the solid (each segment's side found once).
"""
from __future__ import annotations

import math

import numpy as np

from .. import polysolve
from ..compiled.jit import kernel
from ..polysolve import solve
from . import splines
from .base import INF, MAX_CROSSINGS, Primitive, insert_nearest, more
from .splines import BEZIER, CUBIC, LINEAR, QUADRATIC, at, pack, slope, unpack

EPSILON = 1e-10             # POV-Ray's: a ray this nearly level runs in a plane y = const
# the row: spline type, number of segments, sturm
SPLINE, COUNT, STURM = range(3)
# each segment in the overflow rows: its coefficients (x is the radius), its outward side and its
# rectangle (radii and heights: its bounding ring)
AX, AY, BX, BY, CX, CY, DX, DY, SIDE, R1, R2, H1, H2 = range(13)
SEGMENT = 13
ORDER = {LINEAR: 2, QUADRATIC: 4, CUBIC: 6, BEZIER: 6}


@kernel(inline=True)
def seg(par, i, j, k):
    """Number k of segment j."""
    return more(par, i, j * SEGMENT + k)


@kernel(inline=True)
def profile_equation(par, i, j, px, py, pz, ux, uy, uz, c):
    """c := the polynomial in w (order 6, leading zeros for lower splines) whose roots are the ray's
    crossings of segment j's surface: uy^2 x(w)^2 = r (y(w) - py)^2 + ... (POV-Ray's terms)."""
    ax, ay, bx, by = seg(par, i, j, AX), seg(par, i, j, AY), seg(par, i, j, BX), seg(par, i, j, BY)
    cx, cy, dx, dy = seg(par, i, j, CX), seg(par, i, j, CY), seg(par, i, j, DX), seg(par, i, j, DY)
    r = ux * ux + uz * uz
    m = ux * px + uz * pz
    dy2 = uy * uy
    for k in range(7):
        c[k] = 0.0
    c[0] = ay * ay * r - ax * ax * dy2
    c[1] = 2.0 * (ay * by * r - ax * bx * dy2)
    c[2] = (2.0 * ay * cy + by * by) * r - (2.0 * ax * cx + bx * bx) * dy2
    c[3] = 2.0 * ((ay * dy + by * cy - ay * py) * r + ay * uy * m - (ax * dx + bx * cx) * dy2)
    c[4] = (2.0 * by * (dy - py) + cy * cy) * r + 2.0 * by * uy * m - (2.0 * bx * dx + cx * cx) * dy2
    c[5] = 2.0 * (cy * ((dy - py) * r + uy * m) - cx * dx * dy2)
    c[6] = (dy - py) * ((dy - py) * r + 2.0 * uy * m) + dy2 * (px * px + pz * pz - dx * dx)


@kernel(inline=True)
def profile_roots(par, i, c, roots):
    """The roots w of the profile equation, solved at the spline's order as POV-Ray does."""
    order = 2
    spline = par[i, SPLINE]
    if spline == QUADRATIC:
        order = 4
    elif spline == CUBIC or spline == BEZIER:
        order = 6
    return solve(c[6 - order:], order, par[i, STURM] != 0.0, 0.0, roots)


@kernel(inline=True)
def ring_crossings(par, i, j, px, py, pz, ux, uy, uz):
    """How many times the line (``u`` unit) crosses the walls of segment j's bounding ring, as
    bcyl.cpp counts them: its caps where the squared distance from the axis lies between the
    squared radii, its inner and outer cylinders (of squared radius above EPSILON) between the
    heights.  None: POV-Ray does not look at the segment."""
    r1, r2 = seg(par, i, j, R1) ** 2, seg(par, i, j, R2) ** 2
    h1, h2 = seg(par, i, j, H1), seg(par, i, j, H2)
    a = ux * ux + uz * uz
    b = px * ux + pz * uz
    c = px * px + pz * pz
    count = 0
    if uy < -EPSILON or uy > EPSILON:
        for h in (h1, h2):
            k = (h - py) / uy
            w = k * (a * k + 2.0 * b) + c
            if w >= r1 and w <= r2:
                count += 1
    for radius in (r1, r2):
        if radius > EPSILON:
            disc = b * b - a * (c - radius)
            if disc > 0.0:
                root = math.sqrt(disc)
                for k in ((-b + root) / a, (-b - root) / a):
                    h = py + k * uy
                    if h >= h1 and h <= h2:
                        count += 1
    return count


@kernel
def gather(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, ts, parts):
    """The crossings in (tmin, tmax), sorted into ts/parts (the nearest ones, as many as fit)."""
    n = 0
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    ux, uy, uz = dx / length, dy / length, dz / length
    c = np.empty(7)
    roots = np.empty(6)
    circle = np.empty(3)
    radii = np.empty(2)
    for j in range(np.int64(par[i, COUNT])):
        if ring_crossings(par, i, j, ox, oy, oz, ux, uy, uz) == 0:
            continue
        profile_equation(par, i, j, ox, oy, oz, ux, uy, uz, c)
        found = profile_roots(par, i, c, roots)
        for q in range(found):
            w = roots[q]
            if not (w >= 0.0 and w <= 1.0):
                continue
            if abs(uy) > EPSILON:
                k = at(seg(par, i, j, AY), seg(par, i, j, BY), seg(par, i, j, CY), seg(par, i, j, DY), w) - oy
                t = k / (uy * length)
                if t > tmin and t < tmax:
                    n = insert_nearest(ts, parts, n, t, pack(j, w))
            else:
                # level with the xz plane: the ray meets the circle of radius x(w)
                k = at(seg(par, i, j, AX), seg(par, i, j, BX), seg(par, i, j, CX), seg(par, i, j, DX), w)
                circle[0] = ux * ux + uz * uz
                circle[1] = 2.0 * (ux * ox + uz * oz)
                circle[2] = ox * ox + oz * oz - k * k
                hits = solve(circle, 2, False, 0.0, radii)
                for h in range(hits):
                    t = radii[h] / length
                    if t > tmin and t < tmax:
                        n = insert_nearest(ts, parts, n, t, pack(j, w))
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
    """The profile's normal (y'(w), -x'(w)) turned about the axis to the point, outwards."""
    r = px * px + pz * pz
    if not r > EPSILON:
        return 0.0, 1.0, 0.0
    r = math.sqrt(r)
    j, w = unpack(part)
    sx = slope(seg(par, i, j, AX), seg(par, i, j, BX), seg(par, i, j, CX), w)
    sy = slope(seg(par, i, j, AY), seg(par, i, j, BY), seg(par, i, j, CY), w)
    side = seg(par, i, j, SIDE)
    return side * sy * px, -side * sx * r, side * sy * pz


# -- the profile, as POV-Ray reads it ------------------------------------------------------------

def profile_segments(spline, points):
    """[(coefficients, rectangle)] of the profile's segments, one after another."""
    n = len(points)
    count = {LINEAR: n - 1, QUADRATIC: n - 2, CUBIC: n - 3, BEZIER: n // 4}[spline]
    step = 4 if spline == BEZIER else 1
    window = splines.WINDOW[spline]
    return [splines.segment(spline, points[s * step:s * step + window]) for s in range(count)]


def inside_profile(segments, bounds, sturm, r, y):
    """POV-Ray's inside test of the profile at (r, y), r >= 0: crossings of the half-line outwards."""
    r1, r2, h1, h2 = bounds
    if not (h1 <= y <= h2 and r1 <= r <= r2):
        return False
    count = 0
    roots = np.empty(4)
    for (a, b, c, d), (_, _, y1, y2) in segments:
        if y1 - EPSILON <= y <= y2 + EPSILON:
            found = polysolve.solve(np.array([a[1], b[1], c[1], d[1] - y]), 3, sturm, 0.0, roots)
            for w in roots[:found]:
                if 0.0 <= w <= 1.0 and at(a[0], b[0], c[0], d[0], w) - r >= 0.0:
                    count += 1
    return count % 2 == 1


class Lathe(Primitive):
    """lathe { ... }: the points (r, y) and the spline type by name."""
    keyword = "lathe"

    def __init__(self, points=(), spline="linear_spline", sturm=False, **kw):
        super().__init__(**kw)
        self.spline = splines.SPLINES[spline]
        self.sturm = bool(sturm)
        self.points = [(float(p[0]), float(p[1])) for p in points]
        self.segments = profile_segments(self.spline, self.points)
        rects = np.array([rect for _, rect in self.segments])
        self.profile_box = (rects[:, 0].min(), rects[:, 1].max(), rects[:, 2].min(), rects[:, 3].max())
        self.sides = self._outward_sides()
        self.closed = self._closed()
        self.most_crossings = min(ORDER[self.spline] * len(self.segments), MAX_CROSSINGS)

    def _closed(self):
        """Whether the profile bounds its solid: it ends where it starts, or both ends are on the axis
        (otherwise the solid's inside reaches past the surface, and CSG cannot read it from crossings)."""
        (a, b, c, d), _ = self.segments[-1]
        start = self.segments[0][0][3]
        end = tuple(at(a[k], b[k], c[k], d[k], 1.0) for k in range(2))
        same = abs(start[0] - end[0]) < 1e-9 and abs(start[1] - end[1]) < 1e-9
        return same or (abs(start[0]) < 1e-9 and abs(end[0]) < 1e-9)

    def _outward_sides(self):
        """+1 for each segment whose normal (y'(w), -x'(w)) points out of the solid, else -1: tested
        just beside three of its points, the majority deciding."""
        r1, r2, h1, h2 = self.profile_box
        size = max(r2 - r1, h2 - h1, 1e-300)
        sides = np.ones(len(self.segments))
        for j, ((a, b, c, d), _) in enumerate(self.segments):
            votes = 0
            for w in (0.381966, 0.5, 0.618034):
                r, y = at(a[0], b[0], c[0], d[0], w), at(a[1], b[1], c[1], d[1], w)
                nr, ny = slope(a[1], b[1], c[1], w), -slope(a[0], b[0], c[0], w)
                length = math.hypot(nr, ny)
                if length > 0:
                    step = 1e-7 * size / length
                    votes += 1 if inside_profile(self.segments, self.profile_box, self.sturm,
                                                 abs(r + step * nr), y + step * ny) else -1
            if votes > 0:
                sides[j] = -1.0
        return sides

    def parameters(self):
        return [self.spline, len(self.segments), float(self.sturm)]

    def more_parameters(self):
        out = []
        for ((a, b, c, d), rect), side in zip(self.segments, self.sides):
            out += [a[0], a[1], b[0], b[1], c[0], c[1], d[0], d[1], side, *rect]
        return out

    def parser_local_box(self):
        """The box POV-Ray's parser gives the lathe in its own space (min_extent: tracer/parser_boxes.py)."""
        _, r2, h1, h2 = self.profile_box
        return np.array([-r2, h1, -r2]), np.array([r2, h2, r2])

    def local_bounds(self):
        lo, hi = self.parser_local_box()
        pad = 1e-9 * max(hi[0], hi[1] - lo[1], 1.0)
        return lo - pad, hi + pad
