"""One glyph of text { }: a TrueType outline extruded along z from 0 to the thickness.

The outline is a list of segments in the glyph's x-y plane (``tracer/fonts.py``
builds it): lines and quadratic Bezier arcs P(s) = (1-s)^2 P0 + 2s(1-s) P1 + s^2 P2,
each a row of SEGMENT numbers (kind, x0, y0, x1, y1, x2, y2) in the overflow rows.
The solid is the inside of the outline (odd crossings of a ray in +x, as POV-Ray
counts them) for 0 <= z <= thickness.  A ray crosses it

* on the faces z = 0 and z = thickness, where the ray's point there is inside the outline;
* on the walls: the ray projected onto the x-y plane is the line
  Dy x - Dx y + (Py Dx - Px Dy) = 0; a line segment meets it by one linear equation, an
  arc by a quadratic in s (solved for s in [0, 1], as POV-Ray solves it); the crossing
  counts where its z lies in [0, thickness].

This is POV-Ray 3.7's method, with its tolerances (depths below 1e-6 dropped, near
tangent arcs missed where the discriminant is below 1e-10), so edges come out alike.
A crossing's part says where it is: 0 the front face, 1 the back face, else the
segment and, on an arc, its parameter s (to 2^-30), from which the normal follows.
The whole string is a union of glyphs placed by translations (``sdl`` builds it).
"""
from __future__ import annotations

import numpy as np

from ..compiled.jit import kernel
from ..fonts import ARC, SEGMENT
from .base import INF, Primitive, more

EPSILON = 1e-10             # POV-Ray's: parallel rays, tangent arcs, the inside test's edge
DEPTH_TOLERANCE = 1e-6      # crossings nearer than this are dropped (POV-Ray's TTF_Tolerance)
COEFF_LIMIT = 1e-20         # an arc's quadratic with a smaller s^2 coefficient is linear
DEPTH, COUNT, XMIN, YMIN, XMAX, YMAX = range(6)     # the row's own numbers
FACES = 2                   # parts 0 and 1: the faces; then the walls
S_STEPS = 2 ** 30           # an arc crossing's s, kept in its part
SEGMENT_STRIDE = 2 ** 31    # parts per segment (exact in doubles up to 2^22 segments)


@kernel(inline=True)
def segment(par, i, k):
    """Segment k of the outline: (kind, x0, y0, x1, y1, x2, y2)."""
    b = k * SEGMENT
    return (more(par, i, b), more(par, i, b + 1), more(par, i, b + 2), more(par, i, b + 3),
            more(par, i, b + 4), more(par, i, b + 5), more(par, i, b + 6))


@kernel(inline=True)
def unit_roots(c2, c1, c0):
    """The roots s in [0, 1] of c2 s^2 + c1 s + c0 as POV-Ray finds them: (count, s0, s1)."""
    a, b, c = c2, -c1, c0
    if abs(a) < COEFF_LIMIT:
        if abs(b) < COEFF_LIMIT:
            return 0, 0.0, 0.0
        q = c / b
        if q >= 0.0 and q <= 1.0:
            return 1, q, 0.0
        return 0, 0.0, 0.0
    d = b * b - 4.0 * a * c
    if d < EPSILON:
        return 0, 0.0, 0.0
    d = np.sqrt(d)
    t = 2.0 * a
    q = (b + d) / t
    if q >= 0.0 and q <= 1.0:
        q1 = (b - d) / t
        if q1 >= 0.0 and q1 <= 1.0:
            return 2, q, q1
        return 1, q, 0.0
    q = (b - d) / t
    if q >= 0.0 and q <= 1.0:
        return 1, q, 0.0
    return 0, 0.0, 0.0


@kernel(inline=True)
def arc_crossed(s, x, y, x0, y0, x1, y1, x2, y2):
    """Whether an arc's root s at height y is kept, and crosses to the right of x."""
    if s <= EPSILON:
        if (y <= y0 and y < y1) or (y >= y0 and y > y1):
            return 0
    elif s >= 1.0 - EPSILON:
        if (y < y2 and y < y1) or (y > y2 and y > y1):
            return 0
    xc = ((x0 - 2.0 * x1 + x2) * s + 2.0 * (x1 - x0)) * s + x0
    return 1 if xc > x else 0


@kernel
def inside_outline(par, i, x, y):
    """Whether (x, y) is inside the outline: odd crossings of the ray towards +x."""
    count = 0
    for k in range(np.int64(par[i, COUNT])):
        kind, x0, y0, x1, y1, x2, y2 = segment(par, i, k)
        if kind != ARC:
            if y0 == y1:
                continue
            below0, below1 = y0 < y, y1 < y
            if below0 == below1:
                continue
            right0, right1 = x0 > x, x1 > x
            if right0 and right1:
                count += 1
                continue
            if not (right0 or right1):
                continue
            m = (y1 - y0) / (x1 - x0)
            b = (y1 - y) - m * (x1 - x)
            if b / m < EPSILON:
                count += 1
            continue
        if (y0 < y and y1 < y and y2 < y) or (y0 > y and y1 > y and y2 > y):
            continue
        n, s0, s1 = unit_roots(y0 - 2.0 * y1 + y2, 2.0 * (y1 - y0), y0 - y)
        if n > 0:
            count += arc_crossed(s0, x, y, x0, y0, x1, y1, x2, y2)
        if n > 1:
            count += arc_crossed(s1, x, y, x0, y0, x1, y1, x2, y2)
    return count % 2 == 1


@kernel(inline=True)
def keep(ts, parts, n, t, part, nearest, tmin, tmax):
    """Record crossing (t, part); the new count.  Listing: appended while there is room;
    ``nearest``: kept in slot 0 if it is in (tmin, tmax) and nearer than the one there."""
    if nearest:
        if t > tmin and t < tmax and (n == 0 or t < ts[0]):
            ts[0] = t
            parts[0] = part
            return 1
        return n
    if n < ts.shape[0]:
        ts[n] = t
        parts[n] = part
        return n + 1
    return n


@kernel
def wall_and_face_crossings(par, i, px, py, pz, dx, dy, dz, ts, parts, nearest, tmin, tmax):
    """The crossings of the ray with the glyph beyond DEPTH_TOLERANCE, unsorted, into ``ts``/``parts``
    (only the nearest in (tmin, tmax) when ``nearest``); their count."""
    depth = par[i, DEPTH]
    n = 0
    if abs(dz) >= EPSILON:
        t = -pz / dz
        if t > DEPTH_TOLERANCE and inside_outline(par, i, px + t * dx, py + t * dy):
            n = keep(ts, parts, n, t, 0, nearest, tmin, tmax)
        t += depth / dz
        if t > DEPTH_TOLERANCE and inside_outline(par, i, px + t * dx, py + t * dy):
            n = keep(ts, parts, n, t, 1, nearest, tmin, tmax)
    if abs(dx) < EPSILON and abs(dy) < EPSILON:
        return n            # along the walls
    along_x = abs(dx) >= EPSILON
    a, b, c = dy, -dx, py * dx - px * dy
    for k in range(np.int64(par[i, COUNT])):
        kind, x0, y0, x1, y1, x2, y2 = segment(par, i, k)
        if kind != ARC:
            d0, d1 = x1 - x0, y1 - y0
            det = d1 * dx - d0 * dy
            if abs(det) < EPSILON:
                continue
            s = (dx * (py - y0) - dy * (px - x0)) / det
            if s < 0.0 or s > 1.0:
                continue
            t = ((x0 + s * d0) - px) / dx if along_x else ((y0 + s * d1) - py) / dy
            z = pz + t * dz
            if z >= 0 and z <= depth and t > DEPTH_TOLERANCE:
                n = keep(ts, parts, n, t, FACES + k * SEGMENT_STRIDE, nearest, tmin, tmax)
            continue
        xt2, xt1, xt0 = x0 - 2.0 * x1 + x2, 2.0 * (x1 - x0), x0
        yt2, yt1, yt0 = y0 - 2.0 * y1 + y2, 2.0 * (y1 - y0), y0
        m, s0, s1 = unit_roots(a * xt2 + b * yt2, a * xt1 + b * yt1, a * xt0 + b * yt0 + c)
        for r in range(m):
            s = s0 if r == 0 else s1
            if along_x:
                t = ((s * s * xt2 + s * xt1 + xt0) - px) / dx
            else:
                t = ((s * s * yt2 + s * yt1 + yt0) - py) / dy
            z = pz + t * dz
            if z >= 0 and z <= depth and t > DEPTH_TOLERANCE:
                n = keep(ts, parts, n, t, FACES + k * SEGMENT_STRIDE + np.int64(s * S_STEPS + 0.5),
                         nearest, tmin, tmax)
    return n


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    """The nearest crossing in (tmin, tmax); its part is kept in scratch as a double (exact)."""
    n = wall_and_face_crossings(par, i, ox, oy, oz, dx, dy, dz, scratch[0:1], scratch[1:2], True, tmin, tmax)
    if n == 0:
        return INF, 0
    return scratch[0], np.int64(scratch[1])


@kernel(inline=True)
def inside(par, i, x, y, z):
    return z >= 0.0 and z <= par[i, DEPTH] and inside_outline(par, i, x, y)


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    """The crossings in front of the origin, sorted; the solid's state before the first is read
    at the midpoint up to it (at t = 1 when there are none)."""
    n = wall_and_face_crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts, False, 0.0, 0.0)
    for k in range(1, n):           # insertion sort: a handful of crossings
        t, part, m = ts[k], parts[k], k
        while m > 0 and ts[m - 1] > t:
            ts[m], parts[m] = ts[m - 1], parts[m - 1]
            m -= 1
        ts[m], parts[m] = t, part
    probe = 0.5 * ts[0] if n > 0 else 1.0
    return n, inside(par, i, ox + probe * dx, oy + probe * dy, oz + probe * dz)


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    if part < FACES:
        return 0.0, 0.0, (-1.0 if part == 0 else 1.0)
    k = (part - FACES) // SEGMENT_STRIDE
    s = ((part - FACES) % SEGMENT_STRIDE) / S_STEPS
    kind, x0, y0, x1, y1, x2, y2 = segment(par, i, k)
    if kind != ARC:
        return y1 - y0, -(x1 - x0), 0.0
    xt2, xt1 = x0 - 2.0 * x1 + x2, 2.0 * (x1 - x0)
    yt2, yt1 = y0 - 2.0 * y1 + y2, 2.0 * (y1 - y0)
    return 2.0 * yt2 * s + yt1, -2.0 * xt2 * s - xt1, 0.0


class Glyph(Primitive):
    """One glyph's outline (a ``tracer.fonts.Outline``) extruded from z = 0 to ``thickness``."""
    keyword = "glyph"

    def __init__(self, outline, thickness=1.0, **kw):
        super().__init__(**kw)
        self.outline = outline
        self.thickness = float(thickness)
        segments = np.asarray(outline.segments, dtype=np.float64).reshape(-1, SEGMENT)
        if len(segments) >= 2 ** 21:
            raise ValueError("a glyph of more than 2 million segments")
        self.segments = segments
        # a line crosses each segment at most twice, and the two faces
        self.most_crossings = min(2 * len(segments) + 2, 32)

    def parameters(self):
        lo, hi = self._box()
        return [self.thickness, len(self.segments), lo[0], lo[1], hi[0], hi[1]]

    def more_parameters(self):
        return self.segments.reshape(-1).tolist()

    def _box(self):
        """The outline's x-y box (em units): its control points' (arcs lie in their hull)."""
        if not len(self.segments):
            return np.zeros(2), np.zeros(2)
        xs, ys = self.segments[:, 1::2], self.segments[:, 2::2]
        return np.array([xs.min(), ys.min()]), np.array([xs.max(), ys.max()])

    def local_bounds(self):
        lo, hi = self._box()
        z0, z1 = sorted((0.0, self.thickness))
        return (np.array([lo[0], lo[1], z0 - DEPTH_TOLERANCE]),
                np.array([hi[0], hi[1], z1 + DEPTH_TOLERANCE]))
