"""sor { n, <r, y>... [open] }: a surface of revolution, radius squared a cubic in the height.

Between the heights of points i+1 and i+2 (i = 0 .. n-4) the squared radius
is the cubic A y^3 + B y^2 + C y + D through both points' r^2, with the
slopes of r^2 taken from the neighbouring points (2 r dr/dy, dr/dy from
points i and i+2, i+1 and i+3); so the first and last points only steer.
The heights must increase.  The solid is where x^2 + z^2 is at most the
cubic at the point's height, between the lowest and highest segment ends;
it is closed by a base and a cap disc unless ``open``.

**Along a ray** o + t d (d normalised first) x^2 + z^2 = r^2(y) is a cubic in
t itself, solved by POV-Ray's solver; a root counts for the segment whose
heights it lies between.  Sturm's method (``sturm``) finds only roots in
front of the origin, so the crossings reported are those ahead (beyond
POV-Ray's 1e-4), and whether the ray starts inside is POV-Ray's inside test
at a point before the first of them.  This is POV-Ray's algorithm and
constants (sor.cpp); its bounding cylinders only skip work and are left out.
Its tolerances are lengths (or squared lengths) for a sor of a unit or more; a
smaller one's shrink with its size (``size_factor``), so a sor whose numbers are
1000 times smaller keeps its caps and segments (POV-Ray loses its caps).

Parts: 0 the base, 1 the cap, 2 + j segment j's surface.
"""
from __future__ import annotations

import math

import numpy as np

from .. import polysolve
from ..compiled.jit import kernel
from ..polysolve import solve
from .base import INF, MAX_CROSSINGS, Primitive, insert_nearest, more, size_factor

EPSILON = 1e-10             # POV-Ray's
DEPTH_TOLERANCE = 1e-4      # crossings nearer than this along the ray are the surface it leaves
# the row: number of segments, open, sturm, the bounds, the squared radii of base and cap
COUNT, OPEN, STURM, RADIUS2, HEIGHT1, HEIGHT2, BASE_R2, CAP_R2, SIZE_FACTOR = range(9)
# each segment in the overflow rows: the cubic's coefficients and the heights it holds between
A, B, C, D, Y1, Y2 = range(6)
SEGMENT = 6
BASE, CAP, CURVE = 0, 1, 2


@kernel(inline=True)
def seg(par, i, j, k):
    """Number k of segment j."""
    return more(par, i, j * SEGMENT + k)


@kernel(inline=True)
def squared_radius(par, i, j, y):
    return y * (y * (y * seg(par, i, j, A) + seg(par, i, j, B)) + seg(par, i, j, C)) + seg(par, i, j, D)


@kernel
def inside(par, i, x, y, z):
    """POV-Ray's inside test: within the heights, and within the squared radius of the first
    segment whose heights hold y."""
    if not (y >= par[i, HEIGHT1] and y <= par[i, HEIGHT2]):
        return False
    r0 = x * x + z * z
    if not r0 <= par[i, RADIUS2] * par[i, RADIUS2]:
        return False
    for j in range(np.int64(par[i, COUNT])):
        if y >= seg(par, i, j, Y1) and y <= seg(par, i, j, Y2):
            return r0 <= squared_radius(par, i, j, y)
    return False


@kernel
def gather(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, ts, parts):
    """The crossings in (tmin, tmax) beyond DEPTH_TOLERANCE, sorted into ts/parts (the nearest ones,
    as many as fit)."""
    n = 0
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    ux, uy, uz = dx / length, dy / length, dz / length
    scale = par[i, SIZE_FACTOR]
    low = max(tmin, DEPTH_TOLERANCE * scale)
    if par[i, OPEN] == 0.0 and abs(uy) > EPSILON:
        for which in range(2):
            r2 = par[i, CAP_R2] if which == CAP else par[i, BASE_R2]
            if r2 > DEPTH_TOLERANCE * scale * scale:
                k = ((par[i, HEIGHT2] if which == CAP else par[i, HEIGHT1]) - oy) / uy
                u, v = ox + k * ux, oz + k * uz
                if u * u + v * v <= r2:
                    t = k / length
                    if t > low and t < tmax:
                        n = insert_nearest(ts, parts, n, t, which)
    c = np.empty(4)
    roots = np.empty(4)
    a = ux * ux + uz * uz
    sturm = par[i, STURM] != 0.0
    for j in range(np.int64(par[i, COUNT])):
        sa, sb, sc, sd = seg(par, i, j, A), seg(par, i, j, B), seg(par, i, j, C), seg(par, i, j, D)
        c[0] = sa * uy * uy * uy
        c[1] = uy * uy * (3.0 * sa * oy + sb) - a
        c[2] = uy * (oy * (3.0 * sa * oy + 2.0 * sb) + sc) - 2.0 * (ox * ux + oz * uz)
        c[3] = oy * (oy * (sa * oy + sb) + sc) + sd - ox * ox - oz * oz
        found = solve(c, 3, sturm, 0.0, roots)
        for q in range(found):
            k = roots[q]
            h = oy + k * uy
            if h >= seg(par, i, j, Y1) and h <= seg(par, i, j, Y2):
                t = k / length
                if t > low and t < tmax:
                    n = insert_nearest(ts, parts, n, t, CURVE + j)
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
    """The crossings ahead; the solid's state before the first is POV-Ray's inside test halfway to
    it (at t = 1 when there is none), so it holds for every t > 0."""
    n = gather(par, i, ox, oy, oz, dx, dy, dz, 0.0, INF, ts, parts)
    probe = 0.5 * ts[0] if n > 0 else 1.0
    return n, inside(par, i, ox + probe * dx, oy + probe * dy, oz + probe * dz)


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    if part == BASE:
        return 0.0, -1.0, 0.0
    if part == CAP:
        return 0.0, 1.0, 0.0
    j = part - CURVE
    k = 0.5 * (py * (3.0 * seg(par, i, j, A) * py + 2.0 * seg(par, i, j, B)) + seg(par, i, j, C))
    return px, -k, pz


def points_size_factor(points):
    """The size factor of a sor's (or lathe's) tolerances: its points' widest radius or height span."""
    radii, heights = [abs(p[0]) for p in points], [p[1] for p in points]
    return size_factor(max(max(radii), max(heights) - min(heights)))


def segments(points):
    """[(A, B, C, D, y1, y2, r1, r2)] of the n - 3 segments, as POV-Ray computes them (its
    EPSILON a length for heights, and r^2's for the coefficients, times the size factor)."""
    out = []
    scale = points_size_factor(points)
    for i in range(len(points) - 3):
        p0, p1, p2, p3 = points[i:i + 4]
        if abs(p2[1] - p0[1]) < EPSILON * scale or abs(p3[1] - p1[1]) < EPSILON * scale:
            raise ValueError("incorrect point in surface of revolution: two heights two apart are equal")
        k = np.array([p1[0] * p1[0], p2[0] * p2[0],
                      2.0 * p1[0] * ((p2[0] - p0[0]) / (p2[1] - p0[1])),
                      2.0 * p2[0] * ((p3[0] - p1[0]) / (p3[1] - p1[1]))])
        w1, w2 = p1[1], p2[1]
        m = np.array([[w1 * w1 * w1, w1 * w1, w1, 1.0], [w2 * w2 * w2, w2 * w2, w2, 1.0],
                      [3.0 * w1 * w1, 2.0 * w1, 1.0, 0.0], [3.0 * w2 * w2, 2.0 * w2, 1.0, 0.0]])
        # A y^3 + B y^2 + C y + D is a squared radius: each term compared at the sor's size
        terms = zip(np.linalg.inv(m) @ k, (3, 2, 1, 0))
        coefficients = [0.0 if abs(v) * scale ** power < EPSILON * scale * scale else float(v) for v, power in terms]
        a, b, c, d = coefficients
        radii = [p1[0], p2[0]]
        roots = np.empty(2)
        found = polysolve.solve(np.array([3.0 * a, 2.0 * b, c]), 2, False, 0.0, roots)
        for y in roots[:found]:
            if w1 <= y <= w2:
                r2 = y * (y * (y * a + b) + c) + d
                if r2 >= 0:
                    radii.append(math.sqrt(r2))
        out.append((a, b, c, d, w1, w2, min(radii), max(radii)))
    return out


class Sor(Primitive):
    """sor { n, <r, y>... }: the points (radius, height)."""
    keyword = "sor"

    def __init__(self, points=(), open=False, sturm=False, **kw):
        super().__init__(**kw)
        self.points = [(float(p[0]), float(p[1])) for p in points]
        self.open, self.sturm = bool(open), bool(sturm)
        self.segments = segments(self.points)
        self.radius2 = max(s[7] for s in self.segments)
        self.height1 = min(s[4] for s in self.segments)
        self.height2 = max(s[5] for s in self.segments)
        a, b, c, d, _, top, _, _ = self.segments[-1]
        self.cap_r2 = max(top * (top * (a * top + b) + c) + d, 0.0)
        a, b, c, d, bottom, _, _, _ = self.segments[0]
        self.base_r2 = max(bottom * (bottom * (a * bottom + b) + c) + d, 0.0)
        self.most_crossings = min(3 * len(self.segments) + 2, MAX_CROSSINGS)

    def parameters(self):
        return [len(self.segments), float(self.open), float(self.sturm), self.radius2, self.height1,
                self.height2, self.base_r2, self.cap_r2, points_size_factor(self.points)]

    def more_parameters(self):
        return [v for s in self.segments for v in s[:6]]

    def parser_local_box(self):
        """The box POV-Ray's parser gives the sor in its own space (min_extent: tracer/parser_boxes.py)."""
        r, h1, h2 = self.radius2, self.height1, self.height2
        return np.array([-r, h1, -r]), np.array([r, h2, r])

    def local_bounds(self):
        lo, hi = self.parser_local_box()
        pad = 1e-9 * max(hi[0], hi[1] - lo[1], 1.0)
        return lo - pad, hi + pad
