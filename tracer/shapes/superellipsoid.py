"""superellipsoid { <e, n> }: Barr's superquadric in the unit box, placed by a transform.

The solid is where

    f(x, y, z) = (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) - 1  <  0.

e = n = 1 is the unit sphere, small exponents square it off towards the
cube, e = n = 2 is the octahedron and larger ones pinch it into a star.
f is evaluated as POV-Ray does, in the form that cannot overflow for tiny
exponents: with g(a, b, p) = max(a, b) (1 + (min/max)^p)^(1/p), the
value is g(g(|x|, |y|, 2/e), |z|, 2/n) - 1 (the same zero set as f).

Along a ray, f has no closed-form roots, and it is smooth and monotone
only within each piece that the nine planes x, y, z = 0, x = +-y,
x = +-z and y = +-z cut space into (in each piece one coordinate dominates
and none changes sign).  So the ray's span in the box |x|,|y|,|z| <= 1.01
is cut where it crosses those planes, and f is sampled at the cuts:

* a segment whose ends have opposite signs holds a root, found by a
  bracketing search that tries both the secant point and the midpoint
  each step and keeps the tighter bracket (20 steps at most, or until
  |f| < 1e-10);
* a segment whose ends agree may still dip through the surface (a ray
  grazing an edge): from its near end a secant iteration follows |f|
  downhill, giving up as soon as |f| grows; a sign change it meets is
  refined as above.

This is POV-Ray's algorithm and constants (superellipsoid.cpp).  The
normal is the gradient of f, simplified with the point lying on the surface.
"""
from __future__ import annotations

import math

import numpy as np

from ..compiled.jit import kernel
from .base import INF, Primitive

BOX = 1.01                  # the box whose span along the ray is searched
EPSILON = 1e-10             # a direction component smaller than this is parallel
ZERO_TOLERANCE = 1e-10      # |f| below this is a root
MAX_ITERATIONS = 20         # steps of the root refinement and of the downhill search
FIRST_STEP = 1e-4           # the downhill search's first step, a fraction of its segment
BOUNDS = 1.0001             # POV-Ray's bounding box of the shape
MOST = 20                   # crossings at most: ten segments, a dip in each


@kernel
def power(x, e):
    """x^e, by multiplication for the small integer exponents (as POV-Ray rounds them)."""
    k = int(e)
    if e == k and 0 <= k <= 6:
        if k == 0:
            return 1.0
        if k == 1:
            return x
        if k == 2:
            return x * x
        if k == 3:
            return x * x * x
        if k == 4:
            b = x * x
            return b * b
        if k == 5:
            b = x * x
            return b * b * x
        b = x * x
        return b * b * b
    return math.pow(x, e)


@kernel
def norm(a, b, p):
    """(a^p + b^p)^(1/p) of a, b >= 0, scaled by the larger so nothing overflows."""
    if a > b:
        s = 1.0 + power(b / a, p)
        if s != 1.0:
            s = power(s, 1.0 / p)
        return s * a
    if b != 0.0:
        s = 1.0 + power(a / b, p)
        if s != 1.0:
            s = power(s, 1.0 / p)
        return s * b
    return 0.0


@kernel
def value(par, i, x, y, z):
    """The implicit function (negative inside); par[i] = 2/e, e/n, 2/n."""
    return norm(norm(abs(x), abs(y), par[i, 0]), abs(z), par[i, 2]) - 1.0


@kernel(inline=True)
def value_at(par, i, ox, oy, oz, ux, uy, uz, t):
    return value(par, i, ox + t * ux, oy + t * uy, oz + t * uz)


@kernel
def refine(par, i, ox, oy, oz, ux, uy, uz, t0, v0, t1, v1):
    """A root between t0 and t1, where f has the signs v0 and v1 (opposite)."""
    for _ in range(MAX_ITERATIONS):
        if abs(v0) < ZERO_TOLERANCE:
            return t0
        if abs(v1) < ZERO_TOLERANCE:
            return t1
        ts = t0 + abs(v0) / abs(v1 - v0) * (t1 - t0)       # the secant point
        vs = value_at(par, i, ox, oy, oz, ux, uy, uz, ts)
        tm = t0 + 0.5 * (t1 - t0)                           # the midpoint
        vm = value_at(par, i, ox, oy, oz, ux, uy, uz, tm)
        if vs * vm < 0.0:                                   # they bracket it: keep both
            t0, v0, t1, v1 = ts, vs, tm, vm
        elif abs(vs) < abs(vm):                             # the secant is closer
            if v0 * vs < 0.0:
                t1, v1 = ts, vs
            else:
                t0, v0 = ts, vs
        else:                                               # the midpoint is closer
            if v0 * vm < 0.0:
                t1, v1 = tm, vm
            else:
                t0, v0 = tm, vm
    return t0 if abs(v0) < abs(v1) else t1


@kernel
def downhill(par, i, ox, oy, oz, ux, uy, uz, t0, v0, t1):
    """Whether f, of one sign v0 at t0 and at t1, dips through zero between them.

    Returns (how, t, after): how 0, nothing found; 1, f reaches zero at t (within the
    tolerance, from one side); 2, f changes sign at t and has the other sign at ``after``.
    Secant steps from t0 follow f towards zero, and stop when |f| grows, a step is longer
    than the segment, or the steps run out.  t1 < t0 searches backwards.
    """
    a, va = t0, v0
    b = t0 + FIRST_STEP * (t1 - t0)
    longest = abs(t1 - t0)
    for _ in range(MAX_ITERATIONS):
        if not (t1 - a) * (t1 - t0) > 0.0:      # a has not passed t1
            break
        vb = value_at(par, i, ox, oy, oz, ux, uy, uz, b)
        if (vb < 0.0) != (va < 0.0):
            return 2, refine(par, i, ox, oy, oz, ux, uy, uz, a, va, b, vb), b
        if abs(vb) < ZERO_TOLERANCE:
            return 1, b, b
        if (va > 0.0 and vb > va) or (va < 0.0 and vb < va) or vb == va:
            break
        step = vb * (b - a) / (vb - va)
        if abs(step) > longest:
            break
        a, va = b, vb
        b -= step
    return 0, INF, INF


@kernel(inline=True)
def plane_distance(k, ox, oy, oz, ux, uy, uz):
    """Where the ray crosses cutting plane k (x+y, x-y, x+z, x-z, y+z, y-z, x, y, z = 0); inf if parallel."""
    if k == 0:
        po, pd = ox + oy, ux + uy
    elif k == 1:
        po, pd = ox - oy, ux - uy
    elif k == 2:
        po, pd = ox + oz, ux + uz
    elif k == 3:
        po, pd = ox - oz, ux - uz
    elif k == 4:
        po, pd = oy + oz, uy + uz
    elif k == 5:
        po, pd = oy - oz, uy - uz
    elif k == 6:
        po, pd = ox, ux
    elif k == 7:
        po, pd = oy, uy
    else:
        po, pd = oz, uz
    if abs(pd) < EPSILON:
        return INF
    return -po / pd


@kernel(inline=True)
def next_cut(ox, oy, oz, ux, uy, uz, after, end):
    """The nearest cutting plane crossing in (after, end), or ``end``."""
    best = end
    for k in range(9):
        t = plane_distance(k, ox, oy, oz, ux, uy, uz)
        if t > after and t < best:
            best = t
    return best


@kernel(inline=True)
def box_span(ox, oy, oz, ux, uy, uz):
    """(enter, leave) of the ray (unit ``u``) in the box |x|,|y|,|z| <= 1.01; enter > leave if it misses."""
    enter, leave = -INF, INF
    for k in range(3):
        o = ox if k == 0 else (oy if k == 1 else oz)
        u = ux if k == 0 else (uy if k == 1 else uz)
        if abs(u) > EPSILON:
            ta, tb = (-BOX - o) / u, (BOX - o) / u
            enter = max(enter, min(ta, tb))
            leave = min(leave, max(ta, tb))
        elif o < -BOX or o > BOX:
            return INF, -INF
    return enter, leave


@kernel
def search(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, out, most, pairs):
    """The crossings in (tmin, tmax), in order, into ``out`` (at most ``most``); their count.

    The search starts at tmin (or where the ray enters the box) and ends where it leaves
    the box, or at the first segment beyond tmax.  ``pairs``: a dip found by the downhill
    search gives both its crossings and a touch none, so the count stays even (for CSG);
    otherwise the first is enough.
    """
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    if not length > 0:
        return 0
    ux, uy, uz = dx / length, dy / length, dz / length
    enter, leave = box_span(ox, oy, oz, ux, uy, uz)
    a = max(enter, tmin * length)
    if not a < leave:
        return 0
    far = tmax * length
    va = value_at(par, i, ox, oy, oz, ux, uy, uz, a)
    n = 0
    while a < leave and a < far and n < most:
        b = next_cut(ox, oy, oz, ux, uy, uz, a, leave)
        vb = value_at(par, i, ox, oy, oz, ux, uy, uz, b)
        if (va < 0.0) != (vb < 0.0):
            t = refine(par, i, ox, oy, oz, ux, uy, uz, a, va, b, vb) / length
            if t > tmin and t < tmax:
                out[n] = t
                n += 1
        else:
            how, t, after = downhill(par, i, ox, oy, oz, ux, uy, uz, a, va, b)
            if pairs:
                # the way back out of the dip: bracketed after a sign change, else searched
                # for from the segment's far end (a one-sided approach is no crossing alone)
                back = INF
                if how == 2 and after < b:
                    back = refine(par, i, ox, oy, oz, ux, uy, uz, after,
                                  value_at(par, i, ox, oy, oz, ux, uy, uz, after), b, vb)
                elif how == 1:
                    how_back, t_back, _ = downhill(par, i, ox, oy, oz, ux, uy, uz, b, vb, a)
                    if how_back > 0 and t_back > t and (value_at(par, i, ox, oy, oz, ux, uy, uz, 0.5 * (t + t_back))
                                                          < 0.0) != (va < 0.0):
                        back = t_back
                if back < INF and n + 2 <= most:
                    out[n] = t / length
                    out[n + 1] = back / length
                    n += 2
            elif how > 0 and t / length > tmin and t / length < tmax:
                out[n] = t / length
                n += 1
        a, va = b, vb
    return n


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    if search(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch, 1, False) > 0:
        return scratch[0], 0
    return INF, 0


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    n = search(par, i, ox, oy, oz, dx, dy, dz, -INF, INF, ts, MOST, True)
    for k in range(n):
        parts[k] = 0
    return n, False


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    """The gradient of f times a positive factor, using f = 0 (the point is on the surface)."""
    nx, ny, nz = px, py, pz
    zp = 0.0
    if pz != 0.0:
        zp = power(abs(pz), par[i, 2])             # |z|^(2/n)
        nz = zp / pz
    rest = 1.0 - zp                                # (|x|^(2/e) + |y|^(2/e))^(e/n) on the surface
    r = 0.0
    if abs(px) > abs(py):
        r = power(abs(py / px), par[i, 0])        # |y|^(2/e) / |x|^(2/e)
        nx = rest / px
        ny = rest * r / py if py != 0.0 else 0.0
    elif py != 0.0:
        r = power(abs(px / py), par[i, 0])
        nx = rest * r / px if px != 0.0 else 0.0
        ny = rest / py
    if pz != 0.0:
        nz *= 1.0 + r
    return nx, ny, nz


# the box every superellipsoid lies in (read-only)
UNIT_LO, UNIT_HI = np.full(3, -BOUNDS), np.full(3, BOUNDS)
UNIT_LO.flags.writeable = UNIT_HI.flags.writeable = False


class Superellipsoid(Primitive):
    keyword = "superellipsoid"
    most_crossings = MOST

    def __init__(self, exponents=(1.0, 1.0), **kw):
        super().__init__(**kw)
        self.e, self.n = (float(v) for v in exponents)

    def local_bounds(self):
        return UNIT_LO, UNIT_HI

    def parameters(self):
        e, n = self.e, self.n
        ratio = (lambda a, b: a / b if b != 0 else math.copysign(INF, a))    # POV-Ray does not guard 0
        return [ratio(2.0, e), ratio(e, n), ratio(2.0, n)]
