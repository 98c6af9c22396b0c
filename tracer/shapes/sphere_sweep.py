"""sphere_sweep { linear_spline | b_spline | cubic_spline  n, <c>, r ... [tolerance t] }: a sphere moved
along a spline, its radius changing as it goes; the solid is every place the sphere passes through.

As POV-Ray 3.7 builds it (sphsweep.cpp, its parser): the n modelling spheres (centre and radius) make
segments, each a polynomial centre C(u) and radius r(u) for 0 <= u <= 1:

* ``linear_spline``: n - 1 segments, from sphere k to sphere k + 1 (C and r of first order);
* ``b_spline`` (a uniform cubic B-spline) and ``cubic_spline`` (Catmull-Rom): n - 3 segments of third
  order, segment k from the spheres k .. k + 3; the first and last spheres only steer (a Catmull-Rom
  segment runs from sphere k + 1 to k + 2, a B-spline's from near them).

The solid is the union of the segments' solids and the spheres where segments meet (and at both ends).
A segment's solid is bounded by its side, the envelope of the moving sphere (where a sphere meets its
neighbours, dF/du = 0 beside F = |p - C(u)|^2 - r(u)^2 = 0), and two closing discs: the planes of those
circles at u = 0 and u = 1 (the disc inside that end's sphere).  Along a unit ray p + t v the two
equations make, eliminating t, a polynomial in u of order 2 (linear) or 10 (cubic splines: Sturm
sequences, after POV-Ray's quick test that its Bernstein coefficients show a root in [0, 1] at all).
Each root u in [0, 1] is a crossing: for a linear segment the t that dF/du = 0 gives (or both crossings
of the sphere at u, where that t is ill-conditioned), for a cubic one both crossings of the sphere at u
(POV-Ray 3.7's preliminary workaround for its FS#81, kept as it is).

Then POV-Ray's merge: the candidates (spheres, discs, sides) sorted, each entering or leaving by its
normal, and a crossing kept only where the count of parts the ray is in goes from 0 to 1 or 1 to 0 (the
first and last always kept) — the union's boundary, whose first crossing beyond the sweep's
``tolerance`` (POV-Ray's depth tolerance, default 1e-6, along the ray's parameter: a distance for the
tracer's unit rays) is the hit.  Unlike POV-Ray, whose sphere test drops a sphere behind a ray that
starts outside it, every crossing of the whole line is found (the dropped spheres' crossings lie behind
the ray, where nothing is seen).  For CSG the candidates are instead kept where the inside test changes
(the union of the spheres: POV-Ray's test, roots of |q - C(u)|^2 - r(u)^2 in [0, 1], and the joints'
spheres, which POV-Ray's leaves out), so the list alternates in and out: 3.7's merge of a cubic side's
far sphere crossing can leave a crossing inside the solid and lose the true one beyond it.

Parts: a sphere's index; after the spheres, a segment's closing disc (2 s + end); after those, a side
crossing's segment and u packed into one integer (``splines.pack``), so the normal is POV-Ray's: from
the centre of the sphere at u.
"""
from __future__ import annotations

import math

import numpy as np

from ..compiled.jit import kernel
from ..polysolve import solve
from .base import INF, MAX_CROSSINGS, Primitive, kept_where_inside_changes, more
from .splines import pack, unpack

LINEAR_SWEEP, B_SPLINE_SWEEP, CUBIC_SWEEP = range(3)
SWEEPS = {"linear_spline": LINEAR_SWEEP, "b_spline": B_SPLINE_SWEEP, "cubic_spline": CUBIC_SWEEP}
LEAST_SPHERES = {LINEAR_SWEEP: 2, B_SPLINE_SWEEP: 4, CUBIC_SWEEP: 4}
EPSILON = 1e-10             # POV-Ray's: a half chord (squared) or a ray's slope to a disc this small is none
MAX_DISTANCE = 1e7          # POV-Ray's: crossings farther along the line than this are dropped
DEPTH_TOLERANCE = 1e-6      # POV-Ray's default ``tolerance``: the nearest a hit may be to the ray's origin
ZERO_TOLERANCE = 1e-4       # POV-Ray's: a linear side's dF/du slope in t this small takes the sphere at u
SOLVER_EPSILON = 1e-10      # the epsilon POV-Ray hands its solver for the sides' polynomials
# POV-Ray's matrices, row k the weights of the four spheres in the u^k coefficient (transcribed)
B_SPLINE_MATRIX = np.array([[1.0, 4.0, 1.0, 0.0], [-3.0, 0.0, 3.0, 0.0],
                            [3.0, -6.0, 3.0, 0.0], [-1.0, 3.0, -3.0, 1.0]]) / 6.0
CATMULL_ROM_MATRIX = np.array([[0.0, 2.0, 0.0, 0.0], [-1.0, 0.0, 1.0, 0.0],
                               [2.0, -5.0, 4.0, -1.0], [-1.0, 3.0, -3.0, 1.0]]) / 2.0
# POV-Ray's scale factors turning a polynomial's coefficients (highest power first) into multiples of
# its Bernstein coefficients on [0, 1], for orders 6 and 10 (transcribed)
BERNSTEIN_6 = np.array([60.0, 10.0, 4.0, 3.0, 4.0, 10.0, 60.0])
BERNSTEIN_10 = np.array([2520.0, 252.0, 56.0, 21.0, 12.0, 10.0, 12.0, 21.0, 56.0, 252.0, 2520.0])
# the row: the segments' order (1 linear, 3 cubic), the number of spheres and of segments, the tolerance
ORDER, SPHERES, SEGMENTS, TOLERANCE = range(4)
# each sphere in the overflow rows: centre and radius
SPHERE = 4
# then each segment: the centre's coefficients (u^0 .. u^3, x y z each), the radius's, the sphere at u = 1,
# the centre's and radius's derivatives at u = 1 (those at u = 0 are the u^1 coefficients)
CENTRE, RADIUS, END, END_SLOPE = 0, 12, 16, 20
SEGMENT = 24


@kernel(inline=True)
def seg(par, i, s, k):
    """Number k of segment s."""
    return more(par, i, SPHERE * np.int64(par[i, SPHERES]) + SEGMENT * s + k)


@kernel(inline=True)
def sphere_chord(px, py, pz, ux, uy, uz, cx, cy, cz, r):
    """(near, far) depths where the line p + t u (u a unit vector) meets the sphere at c of radius r,
    POV-Ray's test without its cull of spheres behind the origin; (inf, inf) when the half chord's
    square is below EPSILON."""
    vx, vy, vz = cx - px, cy - py, cz - pz
    closest = vx * ux + vy * uy + vz * uz
    half2 = r * r - (vx * vx + vy * vy + vz * vz) + closest * closest
    if half2 > EPSILON:
        half = math.sqrt(half2)
        return closest - half, closest + half
    return INF, INF


@kernel(inline=True)
def add(ct, cpart, entering, n, t, part, enters):
    """Add a candidate crossing (within MAX_DISTANCE of the origin); the new count."""
    if t > -MAX_DISTANCE and t < MAX_DISTANCE and n < ct.shape[0]:
        ct[n], cpart[n], entering[n] = t, part, enters
        n += 1
    return n


@kernel(inline=True)
def add_chord(ct, cpart, entering, n, px, py, pz, ux, uy, uz, cx, cy, cz, r, part):
    """Add both crossings of a sphere (entering, then leaving); the new count."""
    near, far = sphere_chord(px, py, pz, ux, uy, uz, cx, cy, cz, r)
    if near < INF:
        n = add(ct, cpart, entering, n, near, part, True)
        n = add(ct, cpart, entering, n, far, part, False)
    return n


@kernel(inline=True)
def centre_at(par, i, s, w):
    """The centre and radius of segment s's sphere at u = w (POV-Ray's sum of powers)."""
    cx, cy, cz, r = seg(par, i, s, CENTRE), seg(par, i, s, CENTRE + 1), seg(par, i, s, CENTRE + 2), \
        seg(par, i, s, RADIUS)
    power = 1.0
    for k in range(1, np.int64(par[i, ORDER]) + 1):
        power *= w
        cx += seg(par, i, s, CENTRE + 3 * k) * power
        cy += seg(par, i, s, CENTRE + 3 * k + 1) * power
        cz += seg(par, i, s, CENTRE + 3 * k + 2) * power
        r += seg(par, i, s, RADIUS + k) * power
    return cx, cy, cz, r


@kernel(inline=True)
def maybe_root_in_unit(c, order):
    """POV-Ray's quick test before solving c (highest power first, order 6 or 10): False when the
    polynomial's Bernstein coefficients on [0, 1] all have one sign (no root there)."""
    scale = BERNSTEIN_6 if order == 6 else BERNSTEIN_10
    b = np.empty(order + 1)
    for k in range(order + 1):
        b[k] = c[k] * scale[k]
    non_negative, non_positive = True, True
    for k in range(order + 1):
        non_negative = non_negative and b[order - k] >= 0.0
        non_positive = non_positive and b[order - k] <= 0.0
        if not (non_negative or non_positive):
            return True
        for j in range(order - k):
            b[j] += b[j + 1]
    return False


@kernel(inline=True)
def closing_discs(par, i, s, px, py, pz, ux, uy, uz, ct, cpart, entering, n, first_disc):
    """Add the crossings of segment s's two closing discs: the plane (q - C) . C' + r r' = 0 at each
    end, within that end's sphere; the new count."""
    for end in range(2):
        if end == 0:
            cx, cy, cz, r = seg(par, i, s, CENTRE), seg(par, i, s, CENTRE + 1), seg(par, i, s, CENTRE + 2), \
                seg(par, i, s, RADIUS)
            gx, gy, gz, gr = seg(par, i, s, CENTRE + 3), seg(par, i, s, CENTRE + 4), seg(par, i, s, CENTRE + 5), \
                seg(par, i, s, RADIUS + 1)
        else:
            cx, cy, cz, r = seg(par, i, s, END), seg(par, i, s, END + 1), seg(par, i, s, END + 2), \
                seg(par, i, s, END + 3)
            gx, gy, gz, gr = seg(par, i, s, END_SLOPE), seg(par, i, s, END_SLOPE + 1), \
                seg(par, i, s, END_SLOPE + 2), seg(par, i, s, END_SLOPE + 3)
        slope = ux * gx + uy * gy + uz * gz
        if abs(slope) > EPSILON:
            t = -((px - cx) * gx + (py - cy) * gy + (pz - cz) * gz + r * gr) / slope
            if t > -MAX_DISTANCE and t < MAX_DISTANCE:
                qx, qy, qz = px + t * ux - cx, py + t * uy - cy, pz + t * uz - cz
                if qx * qx + qy * qy + qz * qz < r * r:
                    # the disc's normal is -C'(0) at the start and C'(1) at the end
                    enters = slope > 0.0 if end == 0 else slope < 0.0
                    n = add(ct, cpart, entering, n, t, first_disc + 2 * s + end, enters)
    return n


@kernel(inline=True)
def distance_terms(par, i, s, vx, vy, vz):
    """The coefficients (u^6 first) of |q - C(u)|^2 - r(u)^2 for segment s, v = q - C(0): the part of
    F(t, u) along a ray from q that does not hold t (zero above u^2 for a linear segment)."""
    c1x, c1y, c1z = seg(par, i, s, CENTRE + 3), seg(par, i, s, CENTRE + 4), seg(par, i, s, CENTRE + 5)
    c2x, c2y, c2z = seg(par, i, s, CENTRE + 6), seg(par, i, s, CENTRE + 7), seg(par, i, s, CENTRE + 8)
    c3x, c3y, c3z = seg(par, i, s, CENTRE + 9), seg(par, i, s, CENTRE + 10), seg(par, i, s, CENTRE + 11)
    r0, r1, r2, r3 = seg(par, i, s, RADIUS), seg(par, i, s, RADIUS + 1), seg(par, i, s, RADIUS + 2), \
        seg(par, i, s, RADIUS + 3)
    f = c3x * c3x + c3y * c3y + c3z * c3z - r3 * r3
    g = 2.0 * (c3x * c2x + c3y * c2y + c3z * c2z - r3 * r2)
    h = 2.0 * (c3x * c1x + c3y * c1y + c3z * c1z) + (c2x * c2x + c2y * c2y + c2z * c2z) \
        - 2.0 * r3 * r1 - r2 * r2
    i3 = -2.0 * ((c3x * vx + c3y * vy + c3z * vz) - (c2x * c1x + c2y * c1y + c2z * c1z) + r3 * r0 + r2 * r1)
    j = -2.0 * (c2x * vx + c2y * vy + c2z * vz + r2 * r0) + (c1x * c1x + c1y * c1y + c1z * c1z) - r1 * r1
    k = -2.0 * (c1x * vx + c1y * vy + c1z * vz + r1 * r0)
    l = vx * vx + vy * vy + vz * vz - r0 * r0
    return f, g, h, i3, j, k, l


@kernel(inline=True)
def slope_terms(par, i, s, ux, uy, uz):
    """The coefficients (u^3 first) of -2 C(u)'s part along the unit direction u, without C(0)'s."""
    b = -2.0 * (seg(par, i, s, CENTRE + 9) * ux + seg(par, i, s, CENTRE + 10) * uy + seg(par, i, s, CENTRE + 11) * uz)
    c = -2.0 * (seg(par, i, s, CENTRE + 6) * ux + seg(par, i, s, CENTRE + 7) * uy + seg(par, i, s, CENTRE + 8) * uz)
    d = -2.0 * (seg(par, i, s, CENTRE + 3) * ux + seg(par, i, s, CENTRE + 4) * uy + seg(par, i, s, CENTRE + 5) * uz)
    return b, c, d


@kernel(inline=True)
def linear_side(par, i, s, px, py, pz, ux, uy, uz, ct, cpart, entering, n, first_side):
    """Add the crossings of linear segment s's side (a tapered cylinder's); the new count."""
    vx, vy, vz = px - seg(par, i, s, CENTRE), py - seg(par, i, s, CENTRE + 1), pz - seg(par, i, s, CENTRE + 2)
    # F(t, u) = t^2 + b t u + c t + d u^2 + e u + f along the unit ray
    _, _, b = slope_terms(par, i, s, ux, uy, uz)
    c = 2.0 * (vx * ux + vy * uy + vz * uz)
    _, _, _, _, d, e, f = distance_terms(par, i, s, vx, vy, vz)
    coef = np.empty(3)
    coef[0] = 4.0 * d * d - b * b * d
    coef[1] = 4.0 * d * e - 2.0 * b * c * d
    coef[2] = e * e - b * c * e + b * b * f
    roots = np.empty(2)
    for k in range(solve(coef, 2, True, SOLVER_EPSILON, roots)):
        w = roots[k]
        if w < 0.0 or w > 1.0:
            continue
        cx, cy, cz, r = centre_at(par, i, s, w)
        if abs(b) > ZERO_TOLERANCE:
            t = -(2.0 * d * w + e) / b
            if t > -MAX_DISTANCE and t < MAX_DISTANCE:
                facing = (px + t * ux - cx) * ux + (py + t * uy - cy) * uy + (pz + t * uz - cz) * uz
                n = add(ct, cpart, entering, n, t, first_side + pack(s, w), facing < 0.0)
        else:
            n = add_chord(ct, cpart, entering, n, px, py, pz, ux, uy, uz, cx, cy, cz, r, first_side + pack(s, w))
    return n


@kernel(inline=True)
def cubic_side(par, i, s, px, py, pz, ux, uy, uz, ct, cpart, entering, n, first_side):
    """Add the crossings of cubic segment s's side (both of the sphere at each root u); the new count."""
    vx, vy, vz = px - seg(par, i, s, CENTRE), py - seg(par, i, s, CENTRE + 1), pz - seg(par, i, s, CENTRE + 2)
    # F(t, u) = t^2 + t (b u^3 + c u^2 + d u + e) + f u^6 + g u^5 + h u^4 + i3 u^3 + j u^2 + k u + l
    b, c, d = slope_terms(par, i, s, ux, uy, uz)
    e = 2.0 * (vx * ux + vy * uy + vz * uz)
    f, g, h, i3, j, k, l = distance_terms(par, i, s, vx, vy, vz)
    # (dF/du = 0 gives t = -P(u) / Q(u); F = 0 then reads P^2 - P Q A + B Q^2 = 0, of order 10)
    coef = np.empty(11)
    coef[0] = 36.0 * f * f - 9.0 * f * b * b
    coef[1] = 60.0 * f * g - 6.0 * g * b * b - 18.0 * b * c * f
    coef[2] = 48.0 * f * h + 25.0 * g * g - 3.0 * h * b * b - 13.0 * b * c * g - 8.0 * f * c * c \
        - 18.0 * b * d * f
    coef[3] = 36.0 * f * i3 + 40.0 * g * h - 18.0 * b * f * e - 8.0 * b * c * h - 6.0 * g * c * c \
        - 14.0 * b * d * g - 14.0 * c * d * f
    coef[4] = 24.0 * f * j + 30.0 * g * i3 + 16.0 * h * h - 15.0 * b * g * e - 12.0 * c * f * e \
        + 3.0 * j * b * b - 3.0 * b * c * i3 - 4.0 * h * c * c - 10.0 * b * d * h - 11.0 * c * d * g \
        - 5.0 * f * d * d
    coef[5] = 12.0 * f * k + 20.0 * g * j + 24.0 * h * i3 - 12.0 * b * h * e - 10.0 * c * g * e \
        - 6.0 * d * f * e + 6.0 * k * b * b + 2.0 * b * c * j - 2.0 * i3 * c * c - 6.0 * b * d * i3 \
        - 8.0 * c * d * h - 4.0 * g * d * d
    coef[6] = 10.0 * g * k + 16.0 * h * j + 9.0 * i3 * i3 - 9.0 * b * i3 * e - 8.0 * c * h * e \
        - 5.0 * d * g * e + 9.0 * l * b * b + 7.0 * b * c * k - 2.0 * b * d * j - 5.0 * c * d * i3 \
        - 3.0 * h * d * d
    coef[7] = 8.0 * h * k + 12.0 * i3 * j - 6.0 * b * j * e - 6.0 * c * i3 * e - 4.0 * d * h * e \
        + 12.0 * b * c * l + 2.0 * k * c * c + 2.0 * b * d * k - 2.0 * c * d * j - 2.0 * i3 * d * d
    coef[8] = 6.0 * i3 * k + 4.0 * j * j - 3.0 * b * k * e - 4.0 * c * j * e - 3.0 * d * i3 * e \
        + 4.0 * l * c * c + 6.0 * b * d * l + c * d * k - j * d * d
    coef[9] = 4.0 * j * k - 2.0 * c * k * e - 2.0 * d * j * e + 4.0 * c * d * l
    coef[10] = k * k - d * k * e + l * d * d
    if not maybe_root_in_unit(coef, 10):
        return n
    roots = np.empty(10)
    for q in range(solve(coef, 10, True, SOLVER_EPSILON, roots)):
        w = roots[q]
        if w < 0.0 or w > 1.0:
            continue
        cx, cy, cz, r = centre_at(par, i, s, w)
        n = add_chord(ct, cpart, entering, n, px, py, pz, ux, uy, uz, cx, cy, cz, r, first_side + pack(s, w))
    return n


@kernel(inline=True)
def inside(par, i, x, y, z):
    """Whether q is inside the union of the spheres: within a joint's sphere, or on the sphere at some
    u in [0, 1] of a segment (|q - C(u)|^2 - r(u)^2 has a root there: POV-Ray's inside test, which
    without the joints misses points inside both end spheres of every segment holding them)."""
    for k in range(np.int64(par[i, SPHERES])):
        qx, qy, qz = x - more(par, i, SPHERE * k), y - more(par, i, SPHERE * k + 1), z - more(par, i, SPHERE * k + 2)
        if qx * qx + qy * qy + qz * qz < more(par, i, SPHERE * k + 3) ** 2:
            return True
    order = 2 * np.int64(par[i, ORDER])
    coef = np.empty(7)
    roots = np.empty(6)
    for s in range(np.int64(par[i, SEGMENTS])):
        coef[0], coef[1], coef[2], coef[3], coef[4], coef[5], coef[6] = distance_terms(
            par, i, s, x - seg(par, i, s, CENTRE), y - seg(par, i, s, CENTRE + 1), z - seg(par, i, s, CENTRE + 2))
        if order == 6 and not maybe_root_in_unit(coef, 6):
            continue
        for k in range(solve(coef[6 - order:], order, True, SOLVER_EPSILON, roots)):
            if roots[k] >= 0.0 and roots[k] <= 1.0:
                return True
    return False


@kernel(inline=True)
def sort_candidates(ct, cpart, entering, n):
    """Sort the candidates by depth (insertion: the lists are short)."""
    for a in range(1, n):
        t, part, enters = ct[a], cpart[a], entering[a]
        b = a
        while b > 0 and ct[b - 1] > t:
            ct[b], cpart[b], entering[b] = ct[b - 1], cpart[b - 1], entering[b - 1]
            b -= 1
        ct[b], cpart[b], entering[b] = t, part, enters


@kernel(inline=True)
def union_boundary(ct, cpart, entering, n):
    """POV-Ray's merge of the sorted candidates into the union's boundary: the first and the last kept,
    each other one only where the count of parts the ray is in goes 0 -> 1 (entering) or 1 -> 0
    (leaving), the count starting at 1 after the first; the count kept (in place)."""
    within = 1
    k = 1
    while k < n - 1:
        if entering[k]:
            keep = within == 0
            within += 1
        else:
            keep = within == 1
            within -= 1
        if keep:
            k += 1
        else:
            for m in range(k + 1, n):
                ct[m - 1], cpart[m - 1], entering[m - 1] = ct[m], cpart[m], entering[m]
            n -= 1
    return n


@kernel(inline=True)
def candidates(par, i, ox, oy, oz, dx, dy, dz, ct, cpart, entering):
    """Every candidate crossing of the line (the spheres', the discs', the sides'), sorted into
    ct/cpart/entering in the unit ray's depths; their count, and the ray's length (depths of the ray
    as given are these over it)."""
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    if length == 0.0:
        return 0, 1.0
    ux, uy, uz = dx / length, dy / length, dz / length
    spheres, segments = np.int64(par[i, SPHERES]), np.int64(par[i, SEGMENTS])
    n = 0
    for k in range(spheres):
        n = add_chord(ct, cpart, entering, n, ox, oy, oz, ux, uy, uz, more(par, i, SPHERE * k),
                      more(par, i, SPHERE * k + 1), more(par, i, SPHERE * k + 2), more(par, i, SPHERE * k + 3), k)
    first_side = spheres + 2 * segments
    for s in range(segments):
        n = closing_discs(par, i, s, ox, oy, oz, ux, uy, uz, ct, cpart, entering, n, spheres)
        if par[i, ORDER] == 1.0:
            n = linear_side(par, i, s, ox, oy, oz, ux, uy, uz, ct, cpart, entering, n, first_side)
        else:
            n = cubic_side(par, i, s, ox, oy, oz, ux, uy, uz, ct, cpart, entering, n, first_side)
    sort_candidates(ct, cpart, entering, n)
    return n, length


@kernel(inline=True)
def candidate_room(par, i):
    """How many candidate crossings a line can have: two per sphere, two discs and twenty side
    crossings per segment."""
    return 2 * np.int64(par[i, SPHERES]) + 22 * np.int64(par[i, SEGMENTS])


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    """The first crossing of POV-Ray's merge beyond the sweep's tolerance (and tmin)."""
    room = candidate_room(par, i)
    ct, cpart, entering = np.empty(room), np.empty(room, np.int64), np.empty(room, np.bool_)
    n, length = candidates(par, i, ox, oy, oz, dx, dy, dz, ct, cpart, entering)
    n = union_boundary(ct, cpart, entering, n)
    near = max(tmin, par[i, TOLERANCE])
    for k in range(n):
        t = ct[k] / length
        if t > near and t < tmax:
            return t, cpart[k]
    return INF, 0


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    """Every crossing of the whole line (the ray starts outside, at t = -inf), the nearest that fit:
    of the sorted candidates those where the inside test changes, so the list alternates in and out
    whatever POV-Ray's merge lets through (3.7's cubic sides add a sphere's far crossing inside the
    solid, and lose the side's count)."""
    room = candidate_room(par, i)
    ct, cpart, entering = np.empty(room), np.empty(room, np.int64), np.empty(room, np.bool_)
    n, length = candidates(par, i, ox, oy, oz, dx, dy, dz, ct, cpart, entering)
    inside_after = np.zeros(max(n, 1), np.bool_)
    for k in range(n - 1):
        t = 0.5 * (ct[k] + ct[k + 1]) / length
        inside_after[k] = inside(par, i, ox + t * dx, oy + t * dy, oz + t * dz)
    n = kept_where_inside_changes(ct, cpart, n, inside_after)
    n = min(n, ts.shape[0] - ts.shape[0] % 2)
    for k in range(n):
        ts[k], parts[k] = ct[k] / length, cpart[k]
    return n, False


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    """From the sphere's centre (a joint's, or the sphere at u of a side), or a closing disc's axis."""
    spheres, segments = np.int64(par[i, SPHERES]), np.int64(par[i, SEGMENTS])
    if part < spheres:
        k = SPHERE * part
        return px - more(par, i, k), py - more(par, i, k + 1), pz - more(par, i, k + 2)
    if part < spheres + 2 * segments:
        s, end = (part - spheres) // 2, (part - spheres) % 2
        if end == 0:
            return -seg(par, i, s, CENTRE + 3), -seg(par, i, s, CENTRE + 4), -seg(par, i, s, CENTRE + 5)
        return seg(par, i, s, END_SLOPE), seg(par, i, s, END_SLOPE + 1), seg(par, i, s, END_SLOPE + 2)
    s, w = unpack(part - spheres - 2 * segments)
    cx, cy, cz, _ = centre_at(par, i, s, w)
    return px - cx, py - cy, pz - cz


# -- the segments, as POV-Ray makes them from the modelling spheres ----------------------------------

def sweep_segments(sweep, centres, radii):
    """[(centre coefficients (4, 3), radius coefficients (4,))] of each segment, u^0 first (the
    linear segments' u^2 and u^3 terms zero)."""
    centres, radii = np.asarray(centres, float), np.asarray(radii, float)
    out = []
    if sweep == LINEAR_SWEEP:
        for k in range(len(radii) - 1):
            c, r = np.zeros((4, 3)), np.zeros(4)
            c[0], r[0] = centres[k], radii[k]
            c[1], r[1] = centres[k + 1] - centres[k], radii[k + 1] - radii[k]
            out.append((c, r))
        return out
    matrix = B_SPLINE_MATRIX if sweep == B_SPLINE_SWEEP else CATMULL_ROM_MATRIX
    for k in range(len(radii) - 3):
        c, r = np.zeros((4, 3)), np.zeros(4)
        for power in range(4):
            # POV-Ray's order of sums: the first sphere's term, then the others'
            c[power], r[power] = centres[k] * matrix[power, 0], radii[k] * matrix[power, 0]
            for m in range(1, 4):
                c[power] = c[power] + matrix[power, m] * centres[k + m]
                r[power] = r[power] + matrix[power, m] * radii[k + m]
        out.append((c, r))
    return out


def segment_end(c, r, order):
    """The sphere at u = 1 and the derivatives there (C'(1), r'(1)), summed in POV-Ray's order."""
    centre, radius = c[0].copy(), r[0]
    slope, radius_slope = c[1].copy(), r[1]
    for power in range(1, order + 1):
        centre, radius = centre + c[power], radius + r[power]
        if power >= 2:
            slope, radius_slope = slope + power * c[power], radius_slope + power * r[power]
    return centre, radius, slope, radius_slope


class SphereSweep(Primitive):
    """sphere_sweep { spline n, <centre>, radius ... [tolerance t] }: ``spheres`` the modelling spheres
    [(centre, radius)], ``spline`` by its SDL name."""
    keyword = "sphere_sweep"

    def __init__(self, spline="linear_spline", spheres=(), tolerance=DEPTH_TOLERANCE, **kw):
        super().__init__(**kw)
        self.sweep = SWEEPS[spline]
        self.centres = np.array([c for c, _ in spheres], float).reshape(-1, 3)
        self.radii = np.array([r for _, r in spheres], float)
        if len(self.radii) < LEAST_SPHERES[self.sweep]:
            raise ValueError("Too few modeling spheres for interpolation type.")
        self.tolerance = float(tolerance)
        self.order = 1 if self.sweep == LINEAR_SWEEP else 3
        self.segments = sweep_segments(self.sweep, self.centres, self.radii)
        # the joints: each segment's sphere at u = 0, and the last one's at u = 1
        joints = [(c[0], r[0]) for c, r in self.segments]
        end = segment_end(*self.segments[-1], self.order)
        self.joints = joints + [(end[0], end[1])]
        self.most_crossings = min(2 * len(self.joints) + 4 * len(self.segments), MAX_CROSSINGS)

    def parameters(self):
        return [float(self.order), len(self.joints), len(self.segments), self.tolerance]

    def more_parameters(self):
        out = []
        for centre, radius in self.joints:
            out += [*centre, radius]
        for c, r in self.segments:
            centre, radius, slope, radius_slope = segment_end(c, r, self.order)
            out += [*c.reshape(-1), *r, *centre, radius, *slope, radius_slope]
        return out

    def local_bounds(self):
        """POV-Ray's box: the modelling spheres' boxes (twice their radii for Catmull-Rom, whose
        curve may leave their hull)."""
        grow = 2.0 if self.sweep == CUBIC_SWEEP else 1.0
        reach = grow * self.radii[:, None]
        return (self.centres - reach).min(axis=0), (self.centres + reach).max(axis=0)
