"""poly { n, <...> }, cubic and quartic: the surface where a polynomial in x, y, z is zero.

The solid is where the polynomial is negative (below POV-Ray's inside
tolerance, 1e-4).  Its coefficients are listed in POV-Ray's order of terms:
x's power falling from n, then y's, then z's, so for order 2

    x^2, xy, xz, x, y^2, yz, y, z^2, z, 1

and (n+1)(n+2)(n+3)/6 terms in all (35 for a quartic).

Along a ray o + t u (u of unit length) every term x^i y^j z^k expands by the
binomial theorem into a polynomial in t; their sum, of order n in t, is
solved by POV-Ray's solver (``tracer/polysolve.py``), closed forms or Sturm
sequences as POV-Ray chooses them.  Roots nearer than 1e-4 along the unit
ray are the surface the ray starts on, and dropped, as POV-Ray drops them.
The normal is the polynomial's gradient.

A polynomial surface has no bounds of its own: it is searched along the
whole ray unless the scene bounds it (``bounded_by``, ``clipped_by``, CSG).
"""
from __future__ import annotations

import math

import numpy as np

from ..compiled.jit import kernel
from ..polysolve import MAX_ORDER, solve
from .base import Primitive, first_root, more

DEPTH_TOLERANCE = 1e-4      # roots nearer than this (along the unit ray) are dropped
INSIDE_TOLERANCE = 1e-4     # the solid is where the polynomial is below this
ROOT_TOLERANCE = 1e-4       # a cubic or quartic with a root this near t = 0 is solved one order lower
COEFF_LIMIT = 1e-20         # a quadratic's t^2 (or t) coefficient below this vanishes
EPSILON = 1e-10             # a plane the ray runs along is not crossed
ORDER, STURM = 0, 1         # the row's own numbers; the coefficients are in its overflow rows

# binomial coefficients C(n, k), n, k <= MAX_ORDER (exact in doubles)
BINOMIAL = np.array([[math.comb(n, k) for k in range(MAX_ORDER + 1)] for n in range(MAX_ORDER + 1)],
                    dtype=np.float64)


def term_count(order: int) -> int:
    """The number of coefficients of a polynomial of this order in x, y, z."""
    return (order + 1) * (order + 2) * (order + 3) // 6


def term_index(order: int, i: int, j: int, k: int) -> int:
    """Where the coefficient of x^i y^j z^k is in POV-Ray's order of terms."""
    index = 0
    for a in range(order, -1, -1):
        for b in range(order - a, -1, -1):
            for c in range(order - a - b, -1, -1):
                if (a, b, c) == (i, j, k):
                    return index
                index += 1
    raise ValueError(f"x^{i} y^{j} z^{k} is not a term of a polynomial of order {order}")


@kernel
def along_ray(par, i, order, ox, oy, oz, ux, uy, uz, equation):
    """equation[h] := the coefficient of t^(order - h) of the polynomial along o + t u."""
    origin_power = np.empty((3, order + 1))
    direction_power = np.empty((3, order + 1))
    part = np.empty((3, order + 1))
    for a in range(3):
        origin_power[a, 0] = 1.0
        direction_power[a, 0] = 1.0
    origin_power[0, 1], origin_power[1, 1], origin_power[2, 1] = ox, oy, oz
    direction_power[0, 1], direction_power[1, 1], direction_power[2, 1] = ux, uy, uz
    for e in range(2, order + 1):
        for a in range(3):
            origin_power[a, e] = origin_power[a, 1] * origin_power[a, e - 1]
            direction_power[a, e] = direction_power[a, 1] * direction_power[a, e - 1]
    for h in range(order + 1):
        equation[h] = 0.0
    # (o + t u)^e = sum over h of C(e, h) o^h u^(e-h) t^(e-h), for x, y and z in turn
    term = 0
    for ex in range(order, -1, -1):
        for h in range(ex + 1):
            part[0, h] = BINOMIAL[ex, h] * direction_power[0, ex - h] * origin_power[0, h]
        for ey in range(order - ex, -1, -1):
            for h in range(ey + 1):
                part[1, h] = BINOMIAL[ey, h] * direction_power[1, ey - h] * origin_power[1, h]
            for ez in range(order - ex - ey, -1, -1):
                c = more(par, i, term)
                if c != 0:
                    for h in range(ez + 1):
                        part[2, h] = BINOMIAL[ez, h] * direction_power[2, ez - h] * origin_power[2, h]
                    offset = order - (ex + ey + ez)
                    for a in range(ex + 1):
                        for b in range(ey + 1):
                            for d in range(ez + 1):
                                equation[offset + a + b + d] += c * part[0, a] * part[1, b] * part[2, d]
                term += 1


@kernel(inline=True)
def quadratic_roots(par, i, ox, oy, oz, ux, uy, uz, roots):
    """The roots of a second-order surface along the ray, by the quadratic formula."""
    a = np.empty(10)
    for k in range(10):
        a[k] = more(par, i, k)
    tt = (a[0] * ux * ux + a[1] * ux * uy + a[2] * ux * uz + a[4] * uy * uy + a[5] * uy * uz + a[7] * uz * uz)
    t1 = (2 * a[0] * ox * ux + a[1] * (ox * uy + ux * oy) + a[2] * (ox * uz + ux * oz) + a[3] * ux
          + 2 * a[4] * oy * uy + a[5] * (oy * uz + uy * oz) + a[6] * uy + 2 * a[7] * oz * uz + a[8] * uz)
    t0 = (a[0] * ox * ox + a[1] * ox * oy + a[2] * ox * oz + a[3] * ox + a[4] * oy * oy
          + a[5] * oy * oz + a[6] * oy + a[7] * oz * oz + a[8] * oz + a[9])
    if abs(tt) < COEFF_LIMIT:
        if abs(t1) < COEFF_LIMIT:
            return 0
        roots[0] = -t0 / t1
        return 1
    d = t1 * t1 - 4.0 * tt * t0
    if d < 0.0:
        return 0
    d = math.sqrt(d)
    roots[0] = (-t1 + d) / (2.0 * tt)
    roots[1] = (-t1 - d) / (2.0 * tt)
    return 2


@kernel
def value(par, i, x, y, z):
    """The polynomial at (x, y, z)."""
    order = np.int64(par[i, ORDER])
    result = 0.0
    term = 0
    for ex in range(order, -1, -1):
        for ey in range(order - ex, -1, -1):
            for ez in range(order - ex - ey, -1, -1):
                c = more(par, i, term)
                if c != 0.0:
                    result += c * x ** ex * y ** ey * z ** ez
                term += 1
    return result


@kernel
def crossing_depths(par, i, ox, oy, oz, dx, dy, dz, out):
    """The ray's crossings (t along d, sorted into ``out``) as POV-Ray finds them; their count."""
    order = np.int64(par[i, ORDER])
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    inverse = 1.0 / length
    ux, uy, uz = dx * inverse, dy * inverse, dz * inverse
    roots = np.empty(MAX_ORDER)
    if order == 2:
        found = quadratic_roots(par, i, ox, oy, oz, ux, uy, uz, roots)
    else:
        equation = np.empty(order + 1)
        along_ray(par, i, order, ox, oy, oz, ux, uy, uz, equation)
        first = 0
        while first < order and equation[first] == 0.0:
            first += 1
        found = 0
        if order - first > 1:
            found = solve(equation[first:], order - first, par[i, STURM] != 0.0, ROOT_TOLERANCE, roots)
    n = 0
    for k in range(found):
        depth = roots[k]
        if not depth > DEPTH_TOLERANCE or n >= out.shape[0]:
            continue
        repeated = False
        for m in range(k):
            if roots[m] == depth:
                repeated = True
        if repeated:
            continue
        t = depth / length
        m = n
        while m > 0 and out[m - 1] > t:
            out[m] = out[m - 1]
            m -= 1
        out[m] = t
        n += 1
    return n


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    return first_root(scratch, crossing_depths(par, i, ox, oy, oz, dx, dy, dz, scratch), tmin, tmax)


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    """The crossings in front of the origin; the solid's state before the first is read at the
    midpoint up to it (at t = 1 when there are none), so it holds for every t > 0."""
    n = crossing_depths(par, i, ox, oy, oz, dx, dy, dz, ts)
    for k in range(n):
        parts[k] = 0
    probe = 0.5 * ts[0] if n > 0 else 1.0
    inside = value(par, i, ox + probe * dx, oy + probe * dy, oz + probe * dz) < INSIDE_TOLERANCE
    return n, inside


@kernel
def gradient(par, i, x, y, z):
    """The polynomial's gradient at (x, y, z): closed forms up to order four, as POV-Ray's."""
    order = np.int64(par[i, ORDER])
    if order == 2:
        a0, a1, a2, a3, a4 = more(par, i, 0), more(par, i, 1), more(par, i, 2), more(par, i, 3), more(par, i, 4)
        a5, a6, a7, a8 = more(par, i, 5), more(par, i, 6), more(par, i, 7), more(par, i, 8)
        return (2 * a0 * x + a1 * y + a2 * z + a3, a1 * x + 2 * a4 * y + a5 * z + a6,
                a2 * x + a5 * y + 2 * a7 * z + a8)
    if order == 3:
        a = np.empty(19)
        for k in range(19):
            a[k] = more(par, i, k)
        x2, y2, z2 = x * x, y * y, z * z
        return (3 * a[0] * x2 + 2 * x * (a[1] * y + a[2] * z + a[3]) + a[4] * y2 + y * (a[5] * z + a[6])
                + a[7] * z2 + a[8] * z + a[9],
                a[1] * x2 + x * (2 * a[4] * y + a[5] * z + a[6]) + 3 * a[10] * y2 + 2 * y * (a[11] * z + a[12])
                + a[13] * z2 + a[14] * z + a[15],
                a[2] * x2 + x * (a[5] * y + 2 * a[7] * z + a[8]) + a[11] * y2 + y * (2 * a[13] * z + a[14])
                + 3 * a[16] * z2 + 2 * a[17] * z + a[18])
    if order == 4:
        a = np.empty(34)
        for k in range(34):
            a[k] = more(par, i, k)
        x2, y2, z2 = x * x, y * y, z * z
        x3, y3, z3 = x * x2, y * y2, z * z2
        return (4 * a[0] * x3 + 3 * x2 * (a[1] * y + a[2] * z + a[3])
                + 2 * x * (a[4] * y2 + y * (a[5] * z + a[6]) + a[7] * z2 + a[8] * z + a[9])
                + a[10] * y3 + y2 * (a[11] * z + a[12]) + y * (a[13] * z2 + a[14] * z + a[15])
                + a[16] * z3 + a[17] * z2 + a[18] * z + a[19],
                a[1] * x3 + x2 * (2 * a[4] * y + a[5] * z + a[6])
                + x * (3 * a[10] * y2 + 2 * y * (a[11] * z + a[12]) + a[13] * z2 + a[14] * z + a[15])
                + 4 * a[20] * y3 + 3 * y2 * (a[21] * z + a[22]) + 2 * y * (a[23] * z2 + a[24] * z + a[25])
                + a[26] * z3 + a[27] * z2 + a[28] * z + a[29],
                a[2] * x3 + x2 * (a[5] * y + 2 * a[7] * z + a[8])
                + x * (a[11] * y2 + y * (2 * a[13] * z + a[14]) + 3 * a[16] * z2 + 2 * a[17] * z + a[18])
                + a[21] * y3 + y2 * (2 * a[23] * z + a[24]) + y * (3 * a[26] * z2 + 2 * a[27] * z + a[28])
                + 4 * a[30] * z3 + 3 * a[31] * z2 + 2 * a[32] * z + a[33])
    gx, gy, gz = 0.0, 0.0, 0.0
    term = 0
    for ex in range(order, -1, -1):
        for ey in range(order - ex, -1, -1):
            for ez in range(order - ex - ey, -1, -1):
                c = more(par, i, term)
                if ex >= 1:
                    gx += ex * c * (x ** (ex - 1) * y ** ey * z ** ez)
                if ey >= 1:
                    gy += ey * c * (x ** ex * y ** (ey - 1) * z ** ez)
                if ez >= 1:
                    gz += ez * c * (x ** ex * y ** ey * z ** (ez - 1))
                term += 1
    return gx, gy, gz


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    gx, gy, gz = gradient(par, i, px, py, pz)
    if gx * gx + gy * gy + gz * gz > 0.0:
        return gx, gy, gz
    return 1.0, 0.0, 0.0


class Poly(Primitive):
    """poly { order, <coefficients> }: a polynomial surface of order 2 to 35."""
    keyword = "poly"

    def __init__(self, order=2, coefficients=(), sturm=False, **kw):
        super().__init__(**kw)
        order = int(order)
        if not 2 <= order <= MAX_ORDER:
            raise ValueError(f"the order of a polynomial surface must be 2 to {MAX_ORDER}, not {order}")
        coefficients = [float(c) for c in coefficients]
        if len(coefficients) != term_count(order):
            raise ValueError(f"a polynomial of order {order} has {term_count(order)} coefficients, "
                             f"not {len(coefficients)}")
        self.order = order
        self.coefficients = coefficients
        self.sturm = bool(sturm)
        self.most_crossings = order

    def parameters(self):
        return [self.order, float(self.sturm)]

    def more_parameters(self):
        return self.coefficients


class Cubic(Poly):
    """cubic { <20 coefficients> }"""
    keyword = "cubic"

    def __init__(self, coefficients=(), **kw):
        super().__init__(3, coefficients, **kw)


class Quartic(Poly):
    """quartic { <35 coefficients> }"""
    keyword = "quartic"

    def __init__(self, coefficients=(), **kw):
        super().__init__(4, coefficients, **kw)
