"""Closest-hit and shadow queries over flat primitives, one ray at a time, compiled.

The numpy tracer answers a batch of rays one array operation at a time; that
is clear, and fast for big batches, but every operation walks the whole batch
again.  For the common primitives (spheres, boxes, planes, cones, cylinders,
discs, quadrics, tori, isosurfaces, height fields) placed by unions, and CSG of them, these
kernels do the same work ray by ray in compiled code: carry the ray into the
primitive's space by its inverse transform, solve, keep the nearest crossing
in (tmin, tmax).  A bounding volume hierarchy over the primitives' world
boxes is walked with a stack, nearer child first; a shadow query stops at
the first blocker.  Isosurface functions run on a small stack machine, as
POV-Ray's own functions do; ``trace_paths`` traces whole ray trees (hits,
lights, shadows, mirrors) for scenes that need nothing else.

The formulas are the numpy shapes' own (``tracer/shapes``), in the same
order, so both paths give the same crossings.  This module is compiled ahead
of time by ``tracer/compiled/build.py`` (numba's AOT compiler); the tracer
never imports it directly, only the compiled extension.
"""
import math

import numpy as np
from numba import njit

SPHERE, BOX, PLANE, CONE, DISC, QUADRIC, CSG, TORUS, ROUND_SPHERE, ISOSURFACE, HEIGHT_FIELD = range(11)
# CSG programs (post-order): a leaf pushes a primitive's crossings, an
# operator combines the two lists on top, INVERT turns the top one inside out,
# CLIP keeps the crossings of the list below that lie inside the top one (clipped_by).
LEAF, UNION, INTERSECTION, DIFFERENCE, INVERT, CLIP = 0, 1, 2, 3, 4, 5
MAX_CROSSINGS = 32      # per interval list
MAX_DEPTH = 16          # interval lists on the stack
INF = math.inf


# -- each primitive's crossings, in its own space (the numpy shapes' formulas) -------
# One piece per primitive, shared by the closest-hit query (first crossing in
# range) and the CSG query (every crossing, ``_all_crossings``).

@njit(error_model="numpy", inline="always")
def _sphere_roots(ox, oy, oz, dx, dy, dz, r2):
    """Both crossings (lo, hi) of the sphere |p|^2 = r2, in the numerically stable form; inf, inf if none."""
    a = dx * dx + dy * dy + dz * dz
    b = ox * dx + oy * dy + oz * dz
    c = ox * ox + oy * oy + oz * oz - r2
    disc = b * b - a * c
    if not disc > 0:
        return INF, INF
    root = math.sqrt(disc)
    q = -(b + math.copysign(root, b))
    t0 = q / a
    t1 = c / q if q != 0 else 0.0
    return min(t0, t1), max(t0, t1)


@njit(error_model="numpy", inline="always")
def _box_span(ox, oy, oz, dx, dy, dz, par, i):
    """(t0, part0, t1, part1) where the ray enters and leaves the box; inf, 0, inf, 0 if it misses."""
    t0, t1 = -INF, INF
    p0, p1 = 0, 0
    for k in range(3):
        ok = ox if k == 0 else (oy if k == 1 else oz)
        dk = dx if k == 0 else (dy if k == 1 else dz)
        lo, hi = par[i, k], par[i, 3 + k]
        if dk == 0:
            ta = -INF if (ok >= lo and ok <= hi) else INF
            tb = INF
        else:
            ta = (lo - ok) / dk
            tb = (hi - ok) / dk
        near, far = min(ta, tb), max(ta, tb)
        if near > t0:
            t0 = near
            p0 = 2 * k + (1 if ta > tb else 0)
        if far < t1:
            t1 = far
            p1 = 2 * k + (1 if ta < tb else 0)
    if not t0 <= t1:
        return INF, 0, INF, 0
    return t0, p0, t1, p1


@njit(error_model="numpy", inline="always")
def _plane_crossing(ox, oy, oz, dx, dy, dz, par, i):
    """(t or inf, inside at t = -inf) for the half-space below the plane."""
    dn = dx * par[i, 0] + dy * par[i, 1] + dz * par[i, 2]
    height = ox * par[i, 0] + oy * par[i, 1] + oz * par[i, 2] - par[i, 3]
    if dn == 0:
        return INF, height <= 0
    t = -height / dn
    return (t if math.isfinite(t) else INF), dn > 0


@njit(error_model="numpy", inline="always")
def _cone_side(ox, oy, oz, dx, dy, dz, par, i):
    """The two side crossings of a cone (inf where not on the side between its caps)."""
    r0, r1, length = par[i, 0], par[i, 1], par[i, 2]
    k = (r1 - r0) / length
    rz0 = r0 + k * oz
    a = dx * dx + dy * dy - (k * dz) * (k * dz)
    b = ox * dx + oy * dy - k * dz * rz0
    c = ox * ox + oy * oy - rz0 * rz0
    disc = b * b - a * c
    if not (disc >= 0 and a != 0):
        return INF, INF
    root = math.sqrt(disc)
    s0, s1 = (-b - root) / a, (-b + root) / a
    z0, z1 = oz + s0 * dz, oz + s1 * dz
    ok0 = math.isfinite(s0) and z0 >= 0 and z0 <= length and r0 + k * z0 >= 0
    ok1 = math.isfinite(s1) and z1 >= 0 and z1 <= length and r0 + k * z1 >= 0
    return (s0 if ok0 else INF), (s1 if ok1 else INF)


@njit(error_model="numpy", inline="always")
def _cone_cap(ox, oy, oz, dx, dy, dz, par, i, cap):
    """The crossing of cap 0 (base) or 1 (top) of a closed cone; inf if none."""
    if par[i, 3] != 0 or dz == 0:
        return INF
    z_cap = 0.0 if cap == 0 else par[i, 2]
    radius = par[i, 0] if cap == 0 else par[i, 1]
    s = (z_cap - oz) / dz
    x = ox + s * dx
    y = oy + s * dy
    if math.isfinite(s) and x * x + y * y <= radius * radius and radius > 0:
        return s
    return INF


@njit(error_model="numpy", inline="always")
def _disc_crossing(ox, oy, oz, dx, dy, dz, par, i):
    """Where the ray crosses the annulus; inf if it does not."""
    if dz == 0:
        return INF
    t = -oz / dz
    x = ox + t * dx
    y = oy + t * dy
    r2 = x * x + y * y
    if math.isfinite(t) and r2 <= par[i, 0] * par[i, 0] and r2 >= par[i, 1] * par[i, 1]:
        return t
    return INF


@njit(error_model="numpy", inline="always")
def _quadric_form(par, i, ax, ay, az, bx, by, bz):
    """a^T M b for the symmetric 3x3 part M = (xx yy zz xy xz yz) of a quadric."""
    return (ax * (par[i, 0] * bx + par[i, 3] * by + par[i, 4] * bz)
            + ay * (par[i, 3] * bx + par[i, 1] * by + par[i, 5] * bz)
            + az * (par[i, 4] * bx + par[i, 5] * by + par[i, 2] * bz))


@njit(error_model="numpy", inline="always")
def _quadric_roots(ox, oy, oz, dx, dy, dz, par, i):
    """(t0, t1, inside at t = -inf): sorted crossings, inf padded.

    par: M (6), the linear half-coefficients (3), the constant.
    """
    a = _quadric_form(par, i, dx, dy, dz, dx, dy, dz)
    b = _quadric_form(par, i, ox, oy, oz, dx, dy, dz) + (dx * par[i, 6] + dy * par[i, 7] + dz * par[i, 8])
    c = (_quadric_form(par, i, ox, oy, oz, ox, oy, oz)
         + 2 * (ox * par[i, 6] + oy * par[i, 7] + oz * par[i, 8]) + par[i, 9])
    if abs(a) > 1e-12 * (abs(b) + abs(c) + 1e-300):
        disc = b * b - a * c
        if not disc > 0:
            return INF, INF, a < 0
        root = math.sqrt(disc)
        qq = -(b + math.copysign(root, b))
        r0 = qq / a if a != 0 else qq
        r1 = c / qq if qq != 0 else INF
        lo, hi = min(r0, r1), max(r0, r1)
        return (lo if math.isfinite(lo) else INF), (hi if math.isfinite(hi) else INF), a < 0
    if b != 0:
        t = -c / (2 * b)
        return (t if math.isfinite(t) else INF), INF, b > 0
    return INF, INF, c < 0


@njit(error_model="numpy", inline="always")
def _first(t0, p0, t1, p1, tmin, tmax):
    """The first of two sorted crossings in (tmin, tmax): (t, part), inf if neither."""
    if t0 > tmin and t0 < tmax:
        return t0, p0
    if t1 > tmin and t1 < tmax:
        return t1, p1
    return INF, 0


# -- the torus: tracer/roots.py's Ferrari quartic, one ray at a time ------------------

@njit(error_model="numpy", inline="always")
def _largest_cubic_root(a, b, c):
    """The largest real root of m^3 + a m^2 + b m + c, by Cardano or Viete, polished."""
    p = b - a * a / 3.0
    q = 2.0 * a ** 3 / 27.0 - a * b / 3.0 + c
    disc = (q / 2.0) ** 2 + (p / 3.0) ** 3
    if disc > 0:
        sq = math.sqrt(disc)
        w = np.cbrt(-q / 2.0 + sq) + np.cbrt(-q / 2.0 - sq)
    else:
        rad = math.sqrt(max(-p / 3.0, 0.0))
        cos_arg = (-q / 2.0) / rad ** 3 if rad > 0 else 0.0
        w = 2.0 * rad * math.cos(math.acos(min(max(cos_arg, -1.0), 1.0)) / 3.0)
    m = w - a / 3.0
    for _ in range(2):
        f = ((m + a) * m + b) * m + c
        df = (3.0 * m + 2.0 * a) * m + b
        if df != 0:
            m = m - f / df
    return m


@njit(error_model="numpy", inline="always")
def _quartic_roots(c3, c2, c1, c0, out):
    """Real roots of s^4 + c3 s^3 + c2 s^2 + c1 s + c0 into ``out`` (4), sorted, inf if complex."""
    a = c3
    p = c2 - 3.0 * a * a / 8.0
    q = c1 - a * c2 / 2.0 + a ** 3 / 8.0
    r = c0 - a * c1 / 4.0 + a * a * c2 / 16.0 - 3.0 * a ** 4 / 256.0
    m = max(_largest_cubic_root(p, p * p / 4.0 - r, -q * q / 8.0), 0.0)
    s2m = math.sqrt(2.0 * m)
    if s2m <= 1e-12 * (1.0 + abs(p)):
        # biquadratic: u^2 = (-p +- sqrt(p^2 - 4r)) / 2
        dq = p * p - 4.0 * r
        sdq = math.sqrt(dq) if dq >= 0 else math.nan
        k = 0
        for u2 in ((-p - sdq) / 2.0, (-p + sdq) / 2.0):
            su = math.sqrt(u2) if u2 >= 0 else math.nan
            out[k], out[k + 1] = -su, su
            k += 2
    else:
        half = q / (2.0 * s2m)
        k = 0
        for sign in (1.0, -1.0):
            bq = sign * s2m
            cq = p / 2.0 + m - sign * half
            disc = bq * bq - 4.0 * cq
            sq = math.sqrt(disc) if disc >= 0 else math.nan
            out[k], out[k + 1] = (-bq - sq) / 2.0, (-bq + sq) / 2.0
            k += 2
    for k in range(4):
        x = out[k] - a / 4.0
        if not math.isfinite(x):
            out[k] = INF
            continue
        for _ in range(2):
            f = (((x + c3) * x + c2) * x + c1) * x + c0
            df = ((4.0 * x + 3.0 * c3) * x + 2.0 * c2) * x + c1
            step = f / df if df != 0 else 0.0
            limit = 0.1 * (1.0 + abs(x))
            x = x - min(max(step, -limit), limit)
        out[k] = x
    for k in range(1, 4):           # sort the four in place
        x = out[k]
        j = k
        while j > 0 and out[j - 1] > x:
            out[j] = out[j - 1]
            j -= 1
        out[j] = x


@njit(error_model="numpy", inline="always")
def _torus_crossings(ox, oy, oz, dx, dy, dz, par, i, out):
    """The torus's crossings (4, sorted, inf padded; an odd last one dropped); their count."""
    R, r = par[i, 0], par[i, 1]
    for k in range(4):
        out[k] = INF
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    scale = length if length > 0 else 1.0
    ux, uy, uz = dx / scale, dy / scale, dz / scale
    bound = R + r
    b = ox * ux + oy * uy + oz * uz
    c = ox * ox + oy * oy + oz * oz - bound * bound
    disc = b * b - c
    if not disc > 0:
        return 0
    # start where the ray enters the bounding sphere: the quartic is well conditioned there
    shift = max(-b - math.sqrt(disc), 0.0)
    px, py, pz = ox + shift * ux, oy + shift * uy, oz + shift * uz
    a_ = px * ux + py * uy + pz * uz
    b_ = px * px + py * py + pz * pz + R * R - r * r
    dxz = ux * ux + uz * uz
    pdxz = px * ux + pz * uz
    pxz = px * px + pz * pz
    _quartic_roots(4 * a_, 4 * a_ * a_ + 2 * b_ - 4 * R * R * dxz, 4 * a_ * b_ - 8 * R * R * pdxz,
                   b_ * b_ - 4 * R * R * pxz, out)
    n = 0
    for k in range(4):
        out[k] = (out[k] + shift) / length
        if math.isfinite(out[k]):
            n += 1
    if n % 2 == 1:
        out[n - 1] = INF
        n -= 1
    return n


# -- functions: tracer/functions/program.py's stack machine -------------------------

(LOAD, STORE, CONST, ADD, SUB, MUL, DIV, POW, LT, LE, EQ, NE, GT, GE, AND, OR, ATAN2, FMOD, MIN, MAX,
 NEG, NOT, ABS, SQRT, EXP, LOG10, LN, SIN, COS, TAN, ASIN, ACOS, ATAN, SINH, COSH, TANH, ASINH, ACOSH,
 ATANH, FLOOR, CEIL, TRUNC, RADIANS, DEGREES, SQR, WHERE, SELECT3, SELECT4, NOISE, RIDGED_MF,
 HETERO_MF) = range(51)
MAX_STACK, MAX_SLOTS = 64, 64
# an isosurface's working space in ``scratch``: the machine's stack and slots, the halving
# search's stack of pieces, the crossings found
ISO_PIECES = MAX_STACK + MAX_SLOTS
MAX_PIECES = 128
ISO_CROSSINGS = ISO_PIECES + 5 * MAX_PIECES
MAX_ISO_CROSSINGS = 18
SCRATCH = ISO_CROSSINGS + 2 * MAX_ISO_CROSSINGS


@njit(error_model="numpy", inline="always")
def _cell(c):
    """Cell index (wrapped to 4096) and fraction of one coordinate."""
    n = math.trunc(c) if c >= 0 else math.trunc(c - (1.0 - 1e-10))
    return (np.int64(n) + 10000) & 0xFFF, c - n


@njit(error_model="numpy", inline="always")
def _smooth(u):
    return u * u * (3.0 - 2.0 * u)


@njit(error_model="numpy", inline="always")
def _lattice_point(x, y, z, offset, values, h):
    """tracer/noise.py's blended lattice sum at one point."""
    ix, fx = _cell(x)
    iy, fy = _cell(y)
    iz, fz = _cell(z)
    sx, sy, sz = _smooth(fx), _smooth(fy), _smooth(fz)
    total = 0.0
    for a in range(2):
        wx = 1 - sx if a == 0 else sx
        ux = fx if a == 0 else fx - 1
        for b in range(2):
            wy = 1 - sy if b == 0 else sy
            uy = fy if b == 0 else fy - 1
            hxy = h[h[ix + a] ^ (iy + b)]
            for c in range(2):
                wz = 1 - sz if c == 0 else sz
                uz = fz if c == 0 else fz - 1
                k = (h[hxy ^ (iz + c)] & 0xFF) + offset
                total += wx * wy * wz * (values[k] * 0.5 + values[k + 1] * ux
                                         + values[k + 2] * uy + values[k + 3] * uz)
    return total


@njit(error_model="numpy", inline="always")
def _dnoise_point(x, y, z, values, h):
    """tracer/noise.py's vector noise at one point: three lattice sums sharing their corners."""
    ix, fx = _cell(x)
    iy, fy = _cell(y)
    iz, fz = _cell(z)
    sx, sy, sz = _smooth(fx), _smooth(fy), _smooth(fz)
    t0, t1, t2 = 0.0, 0.0, 0.0
    for a in range(2):
        wx = 1 - sx if a == 0 else sx
        ux = fx if a == 0 else fx - 1
        for b in range(2):
            wy = 1 - sy if b == 0 else sy
            uy = fy if b == 0 else fy - 1
            hxy = h[h[ix + a] ^ (iy + b)]
            for c in range(2):
                wz = 1 - sz if c == 0 else sz
                uz = fz if c == 0 else fz - 1
                k = h[hxy ^ (iz + c)] & 0xFF
                w = wx * wy * wz
                t0 += w * (values[k] * 0.5 + values[k + 1] * ux + values[k + 2] * uy + values[k + 3] * uz)
                t1 += w * (values[k + 4] * 0.5 + values[k + 5] * ux + values[k + 6] * uy + values[k + 7] * uz)
                t2 += w * (values[k + 8] * 0.5 + values[k + 9] * ux + values[k + 10] * uy + values[k + 11] * uz)
    return t0, t1, t2


@njit(error_model="numpy", inline="always")
def _noise(x, y, z, generator, values, h):
    """POV-Ray's Noise() of generators 1 and 2 (tracer/noise.py's ``noise``)."""
    if generator == 2:
        v = (_lattice_point(x, y, z, 0, values, h) + 1.05242) * 0.48985582
    else:
        v = _lattice_point(x, y, z, 0, values, h) + 0.5
    return min(max(v, 0.0), 1.0)


@njit(error_model="numpy")
def _turbulence_point(x, y, z, octaves, omega, lam, generator, values, h):
    """tracer/noise.py's scalar ``turbulence`` at one point (generators 1 and 2)."""
    v = _noise(x, y, z, generator, values, h)
    value = min(max(2.0 * v - 0.5, 0.0), 1.0) if generator > 1 else v
    scale, weight = lam, omega
    for i in range(2, octaves + 1):
        term = _noise(x * scale, y * scale, z * scale, generator, values, h)
        value = value + weight * ((2.0 * term - 0.5) if generator > 1 else term)
        if i < octaves:
            scale *= lam
            weight *= omega
    return value


@njit(error_model="numpy")
def _ridged_mf(x, y, z, h, lacunarity, octaves, offset, gain, generator, values, table):
    """tracer/noise.py's ``ridged_multifractal`` at one point."""
    v = _noise(x, y, z, generator, values, table) * 2 - 1
    signal = (offset - abs(v)) * (offset - abs(v))
    result = signal
    f = lacunarity
    i = 1
    while i < octaves:
        x, y, z = x * lacunarity, y * lacunarity, z * lacunarity
        w = min(max(signal * gain, 0.0), 1.0)
        v = _noise(x, y, z, generator, values, table) * 2 - 1
        signal = (offset - abs(v)) * (offset - abs(v)) * w
        result = result + signal * f ** (-h)
        f *= lacunarity
        i += 1
    return result


@njit(error_model="numpy")
def _hetero_mf(x, y, z, h, lacunarity, octaves, offset, t, generator, values, table):
    """tracer/noise.py's ``hetero_multifractal`` at one point."""
    value = _noise(x, y, z, generator, values, table) * 2 - 1 + offset
    x, y, z = x * lacunarity, y * lacunarity, z * lacunarity
    k = lacunarity ** (-h)
    e = k
    i = 1
    while i < octaves:
        inc = (_noise(x, y, z, generator, values, table) * 2 - 1 + offset) * e
        for _ in range(int(t)):
            inc = inc * value
        value = value + inc
        x, y, z = x * lacunarity, y * lacunarity, z * lacunarity
        e *= k
        i += 1
    rest = octaves - int(octaves)
    if rest != 0:
        inc = (_noise(x, y, z, generator, values, table) * 2 - 1 + offset) * e
        value = value + rest * inc * value
    return value


@njit(error_model="numpy", inline="always")
def _nan_min(a, b):
    """numpy's minimum: nan when either is."""
    if a != a or b != b:
        return math.nan
    return a if a < b else b


@njit(error_model="numpy", inline="always")
def _nan_max(a, b):
    if a != a or b != b:
        return math.nan
    return a if a > b else b


def _run_program(code, constants, first, count, x, y, z, scratch, values, table):
    """Run ``count`` instructions of ``code`` from ``first`` at the point (x, y, z)."""
    s = 0
    scratch[MAX_STACK], scratch[MAX_STACK + 1], scratch[MAX_STACK + 2] = x, y, z
    for pc in range(first, first + count):
        op, arg = code[pc, 0], code[pc, 1]
        if op == LOAD:
            scratch[s] = scratch[MAX_STACK + arg]
            s += 1
            continue
        if op == CONST:
            scratch[s] = constants[arg]
            s += 1
            continue
        if op == STORE:
            s -= 1
            scratch[MAX_STACK + arg] = scratch[s]
            continue
        if op <= MAX:                       # two operands
            s -= 1
            a, b = scratch[s - 1], scratch[s]
            if op == ADD:
                v = a + b
            elif op == SUB:
                v = a - b
            elif op == MUL:
                v = a * b
            elif op == DIV:
                v = a / b
            elif op == POW:
                v = a ** b
            elif op == LT:
                v = 1.0 if a < b else 0.0
            elif op == LE:
                v = 1.0 if a <= b else 0.0
            elif op == EQ:
                v = 1.0 if a == b else 0.0
            elif op == NE:
                v = 1.0 if a != b else 0.0
            elif op == GT:
                v = 1.0 if a > b else 0.0
            elif op == GE:
                v = 1.0 if a >= b else 0.0
            elif op == AND:
                v = 1.0 if (a != 0 and b != 0) else 0.0
            elif op == OR:
                v = 1.0 if (a != 0 or b != 0) else 0.0
            elif op == ATAN2:
                v = math.atan2(a, b)
            elif op == FMOD:
                v = np.fmod(a, b)
            elif op == MIN:
                v = _nan_min(a, b)
            else:
                v = _nan_max(a, b)
            scratch[s - 1] = v
            continue
        if op <= SQR:                       # one operand
            a = scratch[s - 1]
            if op == NEG:
                v = -a
            elif op == NOT:
                v = 1.0 if a == 0 else 0.0
            elif op == ABS:
                v = abs(a)
            elif op == SQRT:
                v = math.sqrt(a) if a >= 0 else math.nan
            elif op == EXP:
                v = math.exp(a)
            elif op == LOG10:
                v = math.log10(a) if a > 0 else (-math.inf if a == 0 else math.nan)
            elif op == LN:
                v = math.log(a) if a > 0 else (-math.inf if a == 0 else math.nan)
            elif op == SIN:
                v = math.sin(a)
            elif op == COS:
                v = math.cos(a)
            elif op == TAN:
                v = math.tan(a)
            elif op == ASIN:
                v = math.asin(a) if abs(a) <= 1 else math.nan
            elif op == ACOS:
                v = math.acos(a) if abs(a) <= 1 else math.nan
            elif op == ATAN:
                v = math.atan(a)
            elif op == SINH:
                v = math.sinh(a)
            elif op == COSH:
                v = math.cosh(a)
            elif op == TANH:
                v = math.tanh(a)
            elif op == ASINH:
                v = math.asinh(a)
            elif op == ACOSH:
                v = math.acosh(a) if a >= 1 else math.nan
            elif op == ATANH:
                v = math.atanh(a) if abs(a) < 1 else (math.copysign(math.inf, a) if abs(a) == 1 else math.nan)
            elif op == FLOOR:
                v = np.floor(a)
            elif op == CEIL:
                v = np.ceil(a)
            elif op == TRUNC:
                v = np.trunc(a)
            elif op == RADIANS:
                v = a * (math.pi / 180.0)
            elif op == DEGREES:
                v = a * (180.0 / math.pi)
            else:
                v = a * a
            scratch[s - 1] = v
            continue
        if op == WHERE:
            s -= 2
            scratch[s - 1] = scratch[s] if scratch[s - 1] != 0 else scratch[s + 1]
        elif op == SELECT3:
            s -= 2
            scratch[s - 1] = scratch[s] if scratch[s - 1] < 0 else scratch[s + 1]
        elif op == SELECT4:
            s -= 3
            a = scratch[s - 1]
            scratch[s - 1] = scratch[s] if a < 0 else (scratch[s + 1] if a == 0 else scratch[s + 2])
        elif op == NOISE:                   # x, y, z (the generator is the argument)
            s -= 2
            scratch[s - 1] = _noise(scratch[s - 1], scratch[s], scratch[s + 1], arg, values, table)
        else:                               # the multifractals: x, y, z and six parameters
            s -= 8
            b = s - 1
            if op == RIDGED_MF:
                scratch[b] = _ridged_mf(scratch[b], scratch[b + 1], scratch[b + 2], scratch[b + 3], scratch[b + 4],
                                        scratch[b + 5], scratch[b + 6], scratch[b + 7], arg, values, table)
            else:
                scratch[b] = _hetero_mf(scratch[b], scratch[b + 1], scratch[b + 2], scratch[b + 3], scratch[b + 4],
                                        scratch[b + 5], scratch[b + 6], scratch[b + 7], arg, values, table)
    return scratch[0]


# the machine as a function of its own, and inlined into the search's innermost step
_evaluate = njit(error_model="numpy")(_run_program)
_evaluate_inlined = njit(error_model="numpy", inline="always")(_run_program)


def evaluate(code, constants, x, y, z, values, table, out):
    """A program's value at points (x, y, z) into ``out`` (for tests and benchmarks)."""
    scratch = np.empty(SCRATCH)
    for i in range(x.shape[0]):
        out[i] = _evaluate(code, constants, 0, code.shape[0], x[i], y[i], z[i], scratch, values, table)


# -- isosurfaces (tracer/shapes/isosurface.py's search, ray by ray) -----------------
# an isosurface's row of ``iso``: container (0 box, 1 sphere), box corners (3 + 3), sphere
# centre (3) and radius, threshold, accuracy, max_gradient, max_trace, open, normal method
# (0 forward, 1 central differences), its program's first instruction and length
ISO_FIELDS = 19
CONTAINER = 1           # crossing parts: 0 the function's surface, 1 + face the container's


@njit(error_model="numpy", inline="always")
def _iso_f(iso, k, code, constants, x, y, z, scratch, values, table):
    return _evaluate(code, constants, np.int64(iso[k, 17]), np.int64(iso[k, 18]), x, y, z, scratch,
                     values, table)


@njit(error_model="numpy", inline="always")
def _container_span(iso, k, ox, oy, oz, dx, dy, dz):
    """(t enter clamped to 0, t exit, enter face (-1 when the ray starts inside), exit face); inf: none."""
    if iso[k, 0] == 1:
        length = math.sqrt(dx * dx + dy * dy + dz * dz)
        safe = length if length > 0 else 1.0
        ux, uy, uz = dx / safe, dy / safe, dz / safe
        cx, cy, cz = ox - iso[k, 7], oy - iso[k, 8], oz - iso[k, 9]
        b = cx * ux + cy * uy + cz * uz
        c = cx * cx + cy * cy + cz * cz - iso[k, 10] ** 2
        disc = b * b - c
        if not disc > 1e-10:
            return INF, INF, 0, 0
        root = math.sqrt(disc)
        t0, t1 = (-b - root) / length, (-b + root) / length
        if not t1 > 0:
            return INF, INF, 0, 0
        return max(t0, 0.0), t1, 0, 0
    near, far = -INF, INF
    enter_face, exit_face = 0, 0
    for a in range(3):
        o = ox if a == 0 else (oy if a == 1 else oz)
        v = dx if a == 0 else (dy if a == 1 else dz)
        lo, hi = iso[k, 1 + a], iso[k, 4 + a]
        if abs(v) < 1e-10:
            if o < lo or o > hi:
                return INF, INF, 0, 0          # parallel to these faces, outside them
            ta, tb = -INF, INF
        else:
            inv_v = 1.0 / v
            ta, tb = (lo - o) * inv_v, (hi - o) * inv_v
        if min(ta, tb) > near:
            near, enter_face = min(ta, tb), 2 * a + (1 if ta > tb else 0)
        if max(ta, tb) < far:
            far, exit_face = max(ta, tb), 2 * a + (1 if ta < tb else 0)
    if not (near <= far and far > 1e-6):
        return INF, INF, 0, 0
    if not near > 0:
        return 0.0, far, -1, exit_face
    return near, far, enter_face, exit_face


@njit(error_model="numpy", inline="always")
def _iso_g(iso, k, code, constants, ox, oy, oz, dx, dy, dz, t, scratch, values, table):
    """f - threshold at ray parameter ``t``."""
    return _iso_f(iso, k, code, constants, ox + t * dx, oy + t * dy, oz + t * dz, scratch, values,
                  table) - iso[k, 11]


@njit(error_model="numpy")
def _iso_root(iso, k, code, constants, ox, oy, oz, dx, dy, dz, t1, t2, sign, scratch, values, table,
              gradient):
    """POV-Ray's recursive halving on (t1, t2), left half first: (found, t).  An open surface
    seen from its positive side at t1 is searched with the sign flipped (for this search only)."""
    acc, mg = iso[k, 12], iso[k, 13]
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    f1 = sign * _iso_g(iso, k, code, constants, ox, oy, oz, dx, dy, dz, t1, scratch, values, table)
    if iso[k, 15] != 0 and f1 < 0:
        sign, f1 = -sign, -f1
    f2 = sign * _iso_g(iso, k, code, constants, ox, oy, oz, dx, dy, dz, t2, scratch, values, table)
    b = ISO_PIECES
    scratch[b], scratch[b + 1], scratch[b + 2], scratch[b + 3], scratch[b + 4] = t1, f1, t2, f2, t2 - t1
    sp = 1
    while sp > 0:
        sp -= 1
        j = ISO_PIECES + 5 * sp
        ta, fa, tb, fb, L = scratch[j], scratch[j + 1], scratch[j + 2], scratch[j + 3], scratch[j + 4]
        slope = abs(fb - fa) / (length * L)
        if math.isfinite(slope) and slope > gradient[k]:
            gradient[k] = slope
        if L < acc:
            if fb < 0:
                return True, tb
            continue
        if fa + fb - mg * length * L < 0 and sp + 2 <= MAX_PIECES:
            half = L / 2
            tm = ta + half
            fm = sign * (_evaluate_inlined(code, constants, np.int64(iso[k, 17]), np.int64(iso[k, 18]), ox + tm * dx,
                                           oy + tm * dy, oz + tm * dz, scratch, values, table) - iso[k, 11])
            j = ISO_PIECES + 5 * sp
            scratch[j], scratch[j + 1], scratch[j + 2], scratch[j + 3], scratch[j + 4] = tm, fm, tb, fb, half
            scratch[j + 5], scratch[j + 6], scratch[j + 7], scratch[j + 8], scratch[j + 9] = ta, fa, tm, fm, half
            sp += 2
    return False, INF


@njit(error_model="numpy", inline="always")
def _iso_push(scratch, n, t, part):
    scratch[ISO_CROSSINGS + 2 * n], scratch[ISO_CROSSINGS + 2 * n + 1] = t, part
    return n + 1


@njit(error_model="numpy")
def _iso_search(iso, k, code, constants, ox, oy, oz, dx, dy, dz, solid, scratch, values, table, gradient):
    """An isosurface's crossings into ``scratch`` (unsorted), as ``Isosurface._search`` finds them:
    (how many, whether the ray starts inside).

    The container's walls where the inside shows and up to max_trace roots;
    for CSG (``solid``) the solid is also closed where the ray leaves the container.
    """
    t1, t2, face1, face2 = _container_span(iso, k, ox, oy, oz, dx, dy, dz)
    if not t1 < INF:
        return 0, False
    acc, mg, max_trace, is_open = iso[k, 12], iso[k, 13], np.int64(iso[k, 14]), iso[k, 15] != 0
    sign, n = 1.0, 0
    inside = False
    started = not t1 > acc                     # the ray starts inside the container
    if not is_open:
        g1 = _iso_g(iso, k, code, constants, ox, oy, oz, dx, dy, dz, t1, scratch, values, table)
        if not started:
            if g1 < 0:
                n = _iso_push(scratch, n, t1, CONTAINER + face1)
                sign = -1.0
        else:
            inside = g1 < 0
            if g1 < 4 * mg * acc:
                t1 = 5 * acc
                if _iso_g(iso, k, code, constants, ox, oy, oz, dx, dy, dz, t1, scratch, values, table) < 0:
                    sign = -1.0
                inside = sign < 0
    top = min(t2, 2e10)
    low = min(t1, top)
    if is_open and low < acc and sign > 0:
        if abs(_iso_g(iso, k, code, constants, ox, oy, oz, dx, dy, dz, low, scratch, values, table)) < 4 * mg * acc:
            low = 5 * acc
            if _iso_g(iso, k, code, constants, ox, oy, oz, dx, dy, dz, low, scratch, values, table) < 0:
                sign = -1.0
    # max_trace counts every crossing kept, the entry wall too
    while top - low >= acc and n < max_trace:
        found, t = _iso_root(iso, k, code, constants, ox, oy, oz, dx, dy, dz, low, top, sign, scratch,
                             values, table, gradient)
        if not found:
            break
        n = _iso_push(scratch, n, t, 0)
        low = t + 5 * acc
        sign = -sign
    if solid:
        close = not is_open and (inside != (n % 2 == 1))
    else:
        close = (not is_open and started
                 and _iso_g(iso, k, code, constants, ox, oy, oz, dx, dy, dz, t2, scratch, values, table) < 0)
    if close:
        n = _iso_push(scratch, n, t2, CONTAINER + min(max(face2, 0), 5))
    return n, inside


@njit(error_model="numpy")
def _iso_first(iso, k, code, constants, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch, values, table,
               gradient):
    """(t, part) of an isosurface's first crossing in (tmin, tmax) (``Isosurface.crossings``)."""
    n, _ = _iso_search(iso, k, code, constants, ox, oy, oz, dx, dy, dz, False, scratch, values, table, gradient)
    best, part = INF, 0
    for j in range(n):
        t = scratch[ISO_CROSSINGS + 2 * j]
        if t > tmin and t < tmax and t < best:
            best, part = t, np.int64(scratch[ISO_CROSSINGS + 2 * j + 1])
    return best, part


@njit(error_model="numpy")
def _iso_normal(iso, k, code, constants, px, py, pz, part, scratch, values, table):
    """The unit normal at a local point: the function's gradient by differences, or a wall's."""
    if part >= CONTAINER:
        face = part - CONTAINER
        if iso[k, 0] == 1:
            r = iso[k, 10]
            return (px - iso[k, 7]) / r, (py - iso[k, 8]) / r, (pz - iso[k, 9]) / r
        face = min(max(face, 0), 5)
        s = 1.0 if face % 2 == 1 else -1.0
        axis = face // 2
        return (s if axis == 0 else 0.0), (s if axis == 1 else 0.0), (s if axis == 2 else 0.0)
    e = iso[k, 12]
    if iso[k, 16] == 1:
        gx = (_iso_f(iso, k, code, constants, px + e, py, pz, scratch, values, table)
              - _iso_f(iso, k, code, constants, px - e, py, pz, scratch, values, table))
        gy = (_iso_f(iso, k, code, constants, px, py + e, pz, scratch, values, table)
              - _iso_f(iso, k, code, constants, px, py - e, pz, scratch, values, table))
        gz = (_iso_f(iso, k, code, constants, px, py, pz + e, scratch, values, table)
              - _iso_f(iso, k, code, constants, px, py, pz - e, scratch, values, table))
    else:
        f0 = _iso_f(iso, k, code, constants, px, py, pz, scratch, values, table)
        gx = _iso_f(iso, k, code, constants, px + e, py, pz, scratch, values, table) - f0
        gy = _iso_f(iso, k, code, constants, px, py + e, pz, scratch, values, table) - f0
        gz = _iso_f(iso, k, code, constants, px, py, pz + e, scratch, values, table) - f0
    if gx == 0 and gy == 0 and gz == 0:
        return 1.0, 0.0, 0.0
    length = math.sqrt(gx * gx + gy * gy + gz * gz)
    return gx / length, gy / length, gz / length


@njit(error_model="numpy", inline="always")
def _local_ray(inv, i, ox, oy, oz, dx, dy, dz):
    lox = inv[i, 0, 0] * ox + inv[i, 0, 1] * oy + inv[i, 0, 2] * oz + inv[i, 0, 3]
    loy = inv[i, 1, 0] * ox + inv[i, 1, 1] * oy + inv[i, 1, 2] * oz + inv[i, 1, 3]
    loz = inv[i, 2, 0] * ox + inv[i, 2, 1] * oy + inv[i, 2, 2] * oz + inv[i, 2, 3]
    ldx = inv[i, 0, 0] * dx + inv[i, 0, 1] * dy + inv[i, 0, 2] * dz
    ldy = inv[i, 1, 0] * dx + inv[i, 1, 1] * dy + inv[i, 1, 2] * dz
    ldz = inv[i, 2, 0] * dx + inv[i, 2, 1] * dy + inv[i, 2, 2] * dz
    return lox, loy, loz, ldx, ldy, ldz


@njit(error_model="numpy", inline="always")
def _primitive(kind, inv, par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, roots):
    """(t, part) of the first crossing of primitive ``i`` in (tmin, tmax); inf when none."""
    kd = kind[i]
    if kd == ROUND_SPHERE:
        lo, hi = _sphere_roots(ox - par[i, 0], oy - par[i, 1], oz - par[i, 2], dx, dy, dz,
                               par[i, 3] * par[i, 3])
        return _first(lo, 0, hi, 0, tmin, tmax)
    lox, loy, loz, ldx, ldy, ldz = _local_ray(inv, i, ox, oy, oz, dx, dy, dz)
    if kd == SPHERE:
        lo, hi = _sphere_roots(lox, loy, loz, ldx, ldy, ldz, 1.0)
        return _first(lo, 0, hi, 0, tmin, tmax)
    if kd == BOX:
        t0, p0, t1, p1 = _box_span(lox, loy, loz, ldx, ldy, ldz, par, i)
        return _first(t0, p0, t1, p1, tmin, tmax)
    if kd == PLANE:
        t, _ = _plane_crossing(lox, loy, loz, ldx, ldy, ldz, par, i)
        return _first(t, 0, INF, 0, tmin, tmax)
    if kd == CONE:
        # the candidates in the numpy shape's column order; the first of equal ones wins
        best, part = INF, 0
        s0, s1 = _cone_side(lox, loy, loz, ldx, ldy, ldz, par, i)
        for s, p in ((s0, 0), (s1, 0), (_cone_cap(lox, loy, loz, ldx, ldy, ldz, par, i, 0), 1),
                     (_cone_cap(lox, loy, loz, ldx, ldy, ldz, par, i, 1), 2)):
            if s > tmin and s < tmax and s < best:
                best, part = s, p
        return best, part
    if kd == QUADRIC:
        t0, t1, _ = _quadric_roots(lox, loy, loz, ldx, ldy, ldz, par, i)
        return _first(t0, 0, t1, 0, tmin, tmax)
    if kd == TORUS:
        n = _torus_crossings(lox, loy, loz, ldx, ldy, ldz, par, i, roots)
        for k in range(n):
            if roots[k] > tmin and roots[k] < tmax:
                return roots[k], 0
        return INF, 0
    t = _disc_crossing(lox, loy, loz, ldx, ldy, ldz, par, i)
    return _first(t, 0, INF, 0, tmin, tmax)


@njit(error_model="numpy", inline="always")
def _local_normal(kind, par, i, px, py, pz, part):
    kd = kind[i]
    if kd == SPHERE or kd == ROUND_SPHERE:
        return px, py, pz
    if kd == BOX:
        s = 1.0 if part % 2 == 1 else -1.0
        axis = part // 2
        return (s if axis == 0 else 0.0), (s if axis == 1 else 0.0), (s if axis == 2 else 0.0)
    if kd == PLANE:
        return par[i, 0], par[i, 1], par[i, 2]
    if kd == CONE:
        if part == 1:
            return 0.0, 0.0, -1.0
        if part == 2:
            return 0.0, 0.0, 1.0
        k = (par[i, 1] - par[i, 0]) / par[i, 2]
        r = math.sqrt(px * px + py * py)
        safe = r if r > 0 else 1.0
        return px / safe, py / safe, -k
    if kd == TORUS:
        R, r = par[i, 0], par[i, 1]
        k = px * px + py * py + pz * pz + R * R - r * r
        return 4 * k * px - 8 * R * R * px, 4 * k * py, 4 * k * pz - 8 * R * R * pz
    if kd == QUADRIC:
        return (2 * (px * par[i, 0] + py * par[i, 3] + pz * par[i, 4] + par[i, 6]),
                2 * (px * par[i, 3] + py * par[i, 1] + pz * par[i, 5] + par[i, 7]),
                2 * (px * par[i, 4] + py * par[i, 5] + pz * par[i, 2] + par[i, 8]))
    return 0.0, 0.0, 1.0


# -- every crossing, for CSG (the numpy shapes' ``crossings``) ----------------------

@njit(error_model="numpy", inline="always")
def _put(ts, parts, n, t, part):
    """Insert crossing (t, part) into the sorted list of ``n``; equal ones keep their order."""
    k = n
    while k > 0 and ts[k - 1] > t:
        ts[k] = ts[k - 1]
        parts[k] = parts[k - 1]
        k -= 1
    ts[k] = t
    parts[k] = part
    return n + 1


@njit(error_model="numpy", inline="always")
def _all_crossings(kind, inv, par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    """Sorted finite crossings of primitive ``i`` into ``ts``/``parts``: (count, inside at -inf)."""
    lox, loy, loz, ldx, ldy, ldz = _local_ray(inv, i, ox, oy, oz, dx, dy, dz)
    kd = kind[i]
    n = 0
    start = False
    if kd == TORUS:
        n = _torus_crossings(lox, loy, loz, ldx, ldy, ldz, par, i, ts)
        for k in range(n):
            parts[k] = 0
        return n, start
    # up to four candidates (inf: none), put in order
    c0, c1, c2, c3 = INF, INF, INF, INF
    q0, q1, q2, q3 = 0, 0, 0, 0
    if kd == SPHERE:
        c0, c1 = _sphere_roots(lox, loy, loz, ldx, ldy, ldz, 1.0)
    elif kd == BOX:
        c0, q0, c1, q1 = _box_span(lox, loy, loz, ldx, ldy, ldz, par, i)
        c0 = c0 if math.isfinite(c0) else INF
    elif kd == PLANE:
        c0, start = _plane_crossing(lox, loy, loz, ldx, ldy, ldz, par, i)
    elif kd == CONE:
        c0, c1 = _cone_side(lox, loy, loz, ldx, ldy, ldz, par, i)
        c2, q2 = _cone_cap(lox, loy, loz, ldx, ldy, ldz, par, i, 0), 1
        c3, q3 = _cone_cap(lox, loy, loz, ldx, ldy, ldz, par, i, 1), 2
    elif kd == DISC:
        c0 = _disc_crossing(lox, loy, loz, ldx, ldy, ldz, par, i)
        c1 = c0             # entering and leaving at once: a surface with no volume
    elif kd == QUADRIC:
        c0, c1, start = _quadric_roots(lox, loy, loz, ldx, ldy, ldz, par, i)
    for t, p in ((c0, q0), (c1, q1), (c2, q2), (c3, q3)):
        if t < INF:
            n = _put(ts, parts, n, t, p)
    return n, start


@njit(error_model="numpy")
def _iso_row(inv, par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, functions):
    """(t, part) of isosurface row ``i``'s first crossing in (tmin, tmax), the ray carried into its space.

    ``functions`` holds the isosurfaces' table, their programs, the noise tables,
    the steepest slopes and a scratch array: one argument, so that the loops over
    rays pass it around for nothing (numba counts references per argument per call).
    """
    iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient, scratch, hf, hf_data = functions
    lox, loy, loz, ldx, ldy, ldz = _local_ray(inv, i, ox, oy, oz, dx, dy, dz)
    return _iso_first(iso, np.int64(par[i, 0]), fn_code, fn_constants, lox, loy, loz, ldx, ldy, ldz, tmin, tmax,
                      scratch, noise_values, noise_hash, iso_gradient)


@njit(error_model="numpy")
def _special_row(kind, inv, par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, functions):
    """(t, part) of an isosurface's or a height field's first crossing in (tmin, tmax)."""
    if kind[i] == ISOSURFACE:
        return _iso_row(inv, par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, functions)
    hf, hf_data = functions[7], functions[8]
    lox, loy, loz, ldx, ldy, ldz = _local_ray(inv, i, ox, oy, oz, dx, dy, dz)
    return _hf_first(hf, hf_data, np.int64(par[i, 0]), lox, loy, loz, ldx, ldy, ldz, tmin, tmax)


@njit(error_model="numpy")
def _special_normals(o, d, inv, par, kind, out_t, out_prim, iso_parts, functions, out_normal):
    """World normals of the rays that hit isosurfaces or height fields (a loop of its own: a call in
    the loop over every ray would slow all of them)."""
    iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient, scratch, hf, hf_data = functions
    for r in range(o.shape[0]):
        prim = out_prim[r]
        if prim < 0 or kind[prim] < ISOSURFACE:
            continue
        lox, loy, loz, ldx, ldy, ldz = _local_ray(inv, prim, o[r, 0], o[r, 1], o[r, 2], d[r, 0], d[r, 1], d[r, 2])
        t = out_t[r]
        if kind[prim] == ISOSURFACE:
            nx, ny, nz = _iso_normal(iso, np.int64(par[prim, 0]), fn_code, fn_constants, lox + t * ldx,
                                     loy + t * ldy, loz + t * ldz, iso_parts[r], scratch, noise_values, noise_hash)
        else:
            nx, ny, nz = _hf_normal(hf, hf_data, np.int64(par[prim, 0]), lox + t * ldx, loy + t * ldy, loz + t * ldz)
        for k in range(3):
            out_normal[r, k] = inv[prim, 0, k] * nx + inv[prim, 1, k] * ny + inv[prim, 2, k] * nz


@njit(error_model="numpy")
def _iso_crossings(kind, inv, par, i, ox, oy, oz, dx, dy, dz, ts, parts, functions):
    """Isosurface leaf ``i``'s crossings of a CSG ray, sorted into ``ts``/``parts``: (count, inside at -inf)."""
    iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient, scratch, hf, hf_data = functions
    lox, loy, loz, ldx, ldy, ldz = _local_ray(inv, i, ox, oy, oz, dx, dy, dz)
    m, start = _iso_search(iso, np.int64(par[i, 0]), fn_code, fn_constants, lox, loy, loz, ldx, ldy, ldz,
                           True, scratch, noise_values, noise_hash, iso_gradient)
    n = 0
    for k in range(m):
        n = _put(ts, parts, n, scratch[ISO_CROSSINGS + 2 * k], np.int64(scratch[ISO_CROSSINGS + 2 * k + 1]))
    return n, start


@njit(error_model="numpy", inline="always")
def _inside(op, a, b):
    if op == UNION:
        return a or b
    if op == INTERSECTION:
        return a and b
    return a and not b


@njit(error_model="numpy", inline="always")
def _combine(op, tol, st, sp, spart, sn, sstart, x, y, tt, tp, tpart):
    """List ``x`` := op(list x, list y) on the stack (tracer/intervals.py's ``combine``)."""
    i, j, m = 0, 0, 0
    in_a, in_b = sstart[x], sstart[y]
    before = _inside(op, in_a, in_b)
    start = before
    while i < sn[x] or j < sn[y]:
        if j >= sn[y] or (i < sn[x] and st[x, i] <= st[y, j]):
            t, p, part = st[x, i], sp[x, i], spart[x, i]
            in_a = not in_a
            i += 1
        else:
            t, p, part = st[y, j], sp[y, j], spart[y, j]
            in_b = not in_b
            j += 1
        state = _inside(op, in_a, in_b)
        if state != before:
            tt[m], tp[m], tpart[m] = t, p, part
            m += 1
        before = state
    # slivers: two consecutive crossings closer than the tolerance cancel (greedily)
    n = 0
    k = 0
    while k < m:
        if tol > 0 and k + 1 < m and tt[k + 1] - tt[k] < tol:
            k += 2
            continue
        st[x, n], sp[x, n], spart[x, n] = tt[k], tp[k], tpart[k]
        n += 1
        k += 1
    sn[x] = n
    sstart[x] = start


@njit(error_model="numpy", inline="always")
def _clip(st, sp, spart, sn, sstart, x, y):
    """List ``x`` := its crossings inside the solid of list ``y`` (tracer/clip.py), no surfaces added."""
    inside, j, m = sstart[y], 0, 0
    for i in range(sn[x]):
        t = st[x, i]
        while j < sn[y] and st[y, j] < t:
            inside = not inside
            j += 1
        if inside:
            st[x, m], sp[x, m], spart[x, m] = t, sp[x, i], spart[x, i]
            m += 1
    sn[x] = m


@njit(error_model="numpy")
def _csg(kind, inv, par, first, count, prog_op, prog_arg, prog_tol, ox, oy, oz, dx, dy, dz,
         tmin, tmax, st, sp, spart, sn, sstart, tt, tp, tpart, scratch_t, scratch_part, functions):
    """First crossing in (tmin, tmax) of a CSG program's result: (t, leaf primitive, part)."""
    top = 0
    for pc in range(first, first + count):
        op = prog_op[pc]
        if op == LEAF:
            leaf = prog_arg[pc]
            if kind[leaf] == ISOSURFACE:
                n, start = _iso_crossings(kind, inv, par, leaf, ox, oy, oz, dx, dy, dz, scratch_t, scratch_part,
                                          functions)
            else:
                n, start = _all_crossings(kind, inv, par, leaf, ox, oy, oz, dx, dy, dz, scratch_t, scratch_part)
            for k in range(n):
                st[top, k], sp[top, k], spart[top, k] = scratch_t[k], leaf, scratch_part[k]
            sn[top] = n
            sstart[top] = start
            top += 1
        elif op == INVERT:
            sstart[top - 1] = not sstart[top - 1]
        elif op == CLIP:
            _clip(st, sp, spart, sn, sstart, top - 2, top - 1)
            top -= 1
        else:
            _combine(op, prog_tol[pc], st, sp, spart, sn, sstart, top - 2, top - 1, tt, tp, tpart)
            top -= 1
    for k in range(sn[0]):
        t = st[0, k]
        if t > tmin and t < tmax:
            return t, sp[0, k], spart[0, k]
    return INF, -1, 0


@njit(error_model="numpy", inline="always")
def _slab(ox, oy, oz, ix, iy, iz, lo, hi, j):
    """Entry and exit of a ray against box ``j`` (fmin/fmax semantics: nan is skipped)."""
    enter, leave = -INF, INF
    for k in range(3):
        if k == 0:
            o, inv_d = ox, ix
        elif k == 1:
            o, inv_d = oy, iy
        else:
            o, inv_d = oz, iz
        ta = (lo[j, k] - o) * inv_d
        tb = (hi[j, k] - o) * inv_d
        if ta != ta and tb != tb:      # 0 * inf: this slab says nothing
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


@njit(error_model="numpy", inline="always")
def _dir_inverse(v):
    return 1.0 / v if v != 0 else math.copysign(INF, v)


def _closest_kernel(with_isosurfaces):
    """The closest-hit loop, with or without isosurface rows: a call to their search anywhere in
    the loop over rays slows every ray (numba keeps its arguments' references), so scenes
    without isosurfaces get a loop without it."""

    @njit(error_model="numpy")
    def _closest(o, d, tmin, tmax, mode, kind, inv, par, casts, unbounded,
                 node_lo, node_hi, node_left, node_right, node_first, node_count, node_axis, order,
                 prog_first, prog_count, prog_op, prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient,
                 hf, hf_data, out_t, out_prim, out_normal):
        """Fill ``out_t`` (inf: no hit), ``out_prim`` (-1) and world ``out_normal`` per ray.

        ``mode`` 0: every primitive, the nearest hit with its normal; 1: shadow
        casters only, the first blocker found (any hit); 2: shadow casters only,
        the nearest (for transparent blockers), no normal.  The hierarchy is
        walked with a stack, nearer child first; a CSG row runs its program.
        Every array is passed once, here: the loop over rays calls only small
        inlined helpers, so no array changes hands (and reference counts) per ray.
        """
        casters, first = mode != 0, mode == 1
        stack = np.empty(128, np.int64)
        roots = np.empty(4)
        st, sp = np.empty((MAX_DEPTH, MAX_CROSSINGS)), np.empty((MAX_DEPTH, MAX_CROSSINGS), np.int64)
        spart, sn = np.empty((MAX_DEPTH, MAX_CROSSINGS), np.int64), np.zeros(MAX_DEPTH, np.int64)
        sstart = np.zeros(MAX_DEPTH, np.bool_)
        tt, tp, tpart = np.empty(2 * MAX_CROSSINGS), np.empty(2 * MAX_CROSSINGS, np.int64), np.empty(2 * MAX_CROSSINGS, np.int64)
        scratch_t, scratch_part = np.empty(MAX_CROSSINGS), np.empty(MAX_CROSSINGS, np.int64)
        scratch = np.empty(SCRATCH)
        iso_parts = np.zeros(o.shape[0] if with_isosurfaces else 0, np.int64)
        functions = (iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient, scratch, hf, hf_data)
        for r in range(o.shape[0]):
            ox, oy, oz = o[r, 0], o[r, 1], o[r, 2]
            dx, dy, dz = d[r, 0], d[r, 1], d[r, 2]
            near = tmin[r]
            best, prim, part = tmax[r], -1, 0
            done = False
            for u in range(unbounded.shape[0]):
                i = unbounded[u]
                if casters and casts[i] == 0:
                    continue
                if kind[i] == CSG:
                    t, hit, p = _csg(kind, inv, par, prog_first[i], prog_count[i], prog_op, prog_arg, prog_tol,
                                     ox, oy, oz, dx, dy, dz, near, best, st, sp, spart, sn, sstart, tt, tp, tpart,
                                     scratch_t, scratch_part, functions)
                elif with_isosurfaces and kind[i] >= ISOSURFACE:
                    t, p = _special_row(kind, inv, par, i, ox, oy, oz, dx, dy, dz, near, best, functions)
                    hit = i
                else:
                    t, p = _primitive(kind, inv, par, i, ox, oy, oz, dx, dy, dz, near, best, roots)
                    hit = i
                if t < best:
                    best, prim, part = t, hit, p
                    if first:
                        done = True
                        break
            if not done and node_lo.shape[0] > 0:
                ix, iy, iz = _dir_inverse(dx), _dir_inverse(dy), _dir_inverse(dz)
                stack[0] = 0
                top = 1
                while top > 0 and not done:
                    top -= 1
                    j = stack[top]
                    enter, leave = _slab(ox, oy, oz, ix, iy, iz, node_lo, node_hi, j)
                    if not (enter <= leave and leave > near and enter < best):
                        continue
                    if node_count[j] > 0:
                        for q in range(node_first[j], node_first[j] + node_count[j]):
                            i = order[q]
                            if casters and casts[i] == 0:
                                continue
                            if kind[i] == CSG:
                                t, hit, p = _csg(kind, inv, par, prog_first[i], prog_count[i], prog_op, prog_arg,
                                                 prog_tol, ox, oy, oz, dx, dy, dz, near, best, st, sp, spart, sn,
                                                 sstart, tt, tp, tpart, scratch_t, scratch_part, functions)
                            elif with_isosurfaces and kind[i] >= ISOSURFACE:
                                t, p = _special_row(kind, inv, par, i, ox, oy, oz, dx, dy, dz, near, best,
                                                    functions)
                                hit = i
                            else:
                                t, p = _primitive(kind, inv, par, i, ox, oy, oz, dx, dy, dz, near, best, roots)
                                hit = i
                            if t < best:
                                best, prim, part = t, hit, p
                                if first:
                                    done = True
                                    break
                        continue
                    # push the farther child first, so the nearer one is visited next
                    ax = node_axis[j]
                    dir_ax = dx if ax == 0 else (dy if ax == 1 else dz)
                    if dir_ax < 0:
                        stack[top] = node_left[j]
                        stack[top + 1] = node_right[j]
                    else:
                        stack[top] = node_right[j]
                        stack[top + 1] = node_left[j]
                    top += 2
            if prim < 0:
                out_t[r] = INF
                out_prim[r] = -1
                continue
            out_t[r] = best
            out_prim[r] = prim
            if mode != 0:
                continue
            if with_isosurfaces and kind[prim] >= ISOSURFACE:
                iso_parts[r] = part            # its normal comes below, out of this loop
                continue
            lox, loy, loz, ldx, ldy, ldz = _local_ray(inv, prim, ox, oy, oz, dx, dy, dz)
            nx, ny, nz = _local_normal(kind, par, prim, lox + best * ldx, loy + best * ldy, loz + best * ldz, part)
            # object normal to world: the inverse transpose
            for k in range(3):
                out_normal[r, k] = inv[prim, 0, k] * nx + inv[prim, 1, k] * ny + inv[prim, 2, k] * nz
        if with_isosurfaces and mode == 0:
            _special_normals(o, d, inv, par, kind, out_t, out_prim, iso_parts, functions, out_normal)

    return _closest


# the loop for scenes with isosurfaces or height fields, and the one for scenes with neither
_closest_plain, _closest_isosurfaces = _closest_kernel(False), _closest_kernel(True)


@njit(error_model="numpy")
def _closest(o, d, tmin, tmax, mode, kind, inv, par, casts, unbounded,
             node_lo, node_hi, node_left, node_right, node_first, node_count, node_axis, order,
             prog_first, prog_count, prog_op, prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values,
             noise_hash, iso_gradient, hf, hf_data, out_t, out_prim, out_normal):
    if iso.shape[0] > 0 or hf.shape[0] > 0:
        _closest_isosurfaces(o, d, tmin, tmax, mode, kind, inv, par, casts, unbounded, node_lo, node_hi, node_left,
                             node_right, node_first, node_count, node_axis, order, prog_first, prog_count, prog_op,
                             prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient,
                             hf, hf_data, out_t, out_prim, out_normal)
    else:
        _closest_plain(o, d, tmin, tmax, mode, kind, inv, par, casts, unbounded, node_lo, node_hi, node_left,
                       node_right, node_first, node_count, node_axis, order, prog_first, prog_count, prog_op,
                       prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient,
                       hf, hf_data, out_t, out_prim, out_normal)


def closest(o, d, tmin, tmax, mode, kind, inv, par, casts, unbounded,
            node_lo, node_hi, node_left, node_right, node_first, node_count, node_axis, order,
            prog_first, prog_count, prog_op, prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient,
            hf, hf_data, out_t, out_prim, out_normal):
    """``_closest``, exported."""
    _closest(o, d, tmin, tmax, mode, kind, inv, par, casts, unbounded, node_lo, node_hi, node_left,
             node_right, node_first, node_count, node_axis, order, prog_first, prog_count, prog_op,
             prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient, hf, hf_data,
             out_t, out_prim, out_normal)


# -- whole ray trees: hits, lights, shadows and mirrors in one kernel ------------------

HORIZON = 1e-10         # lights this close to a surface's horizon do not light it


@njit(error_model="numpy", inline="always")
def _lit_by(l0, l1, l2, cos, dx, dy, dz, nx, ny, nz, diffuse, brilliance, phong, phong_size, specular,
            roughness, metallic, highlights):
    """(diffuse part, highlight part scaled by the pigment, highlight part not) of one light's
    contribution at a hit, per unit of its colour (``illuminate``'s terms)."""
    c = cos if cos > 0 else 0.0
    k_diffuse = diffuse * (c ** brilliance if c > 0 else 0.0)
    if not highlights:
        return k_diffuse, 0.0, 0.0
    dn = dx * nx + dy * ny + dz * nz
    rx, ry, rz = dx - 2.0 * dn * nx, dy - 2.0 * dn * ny, dz - 2.0 * dn * nz
    cr = rx * l0 + ry * l1 + rz * l2
    k_phong = phong * (max(cr, 0.0) ** phong_size) if (cr > 0 and phong > 0) else 0.0
    hx, hy, hz = l0 - dx, l1 - dy, l2 - dz
    length = math.sqrt(hx * hx + hy * hy + hz * hz)
    if length > 0:
        hx, hy, hz = hx / length, hy / length, hz / length
    ch = nx * hx + ny * hy + nz * hz
    k_specular = specular * (max(ch, 0.0) ** (1.0 / roughness)) if (ch > 0 and specular > 0) else 0.0
    k_high = k_phong + k_specular
    m = 0.0
    if metallic != 0:
        x = math.acos(min(max(cos, -1.0), 1.0)) / (math.pi / 2)
        fresnel = min(max(0.014567225 / (x - 1.12) ** 2 - 0.011612903, 0.0), 1.0)
        m = metallic * (1.0 - fresnel)
    return k_diffuse, k_high * m, k_high * (1.0 - m)


POINT_LIGHT, SPOT_LIGHT, CYLINDER_LIGHT = 0, 1, 2


@njit(error_model="numpy", inline="always")
def _smooth_step(low, high, x):
    if x < low:
        return 0.0
    if x >= high:
        return 1.0
    t = (x - low) / (high - low)
    return (3.0 - 2.0 * t) * t * t


@njit(error_model="numpy", inline="always")
def _toward_light(position, spec, k, px, py, pz):
    """(unit direction to light ``k``, distance along it, attenuation) at a point (tracer/lighting.py).

    ``spec[k]``: kind, parallel, unit direction (3), a cylinder light's unit axis
    towards its location (3), tightness, cos(radius), cos(falloff), radius,
    falloff, fade_distance, fade_power, whether it fades.
    """
    kind = spec[k, 0]
    if kind == CYLINDER_LIGHT:
        lx, ly, lz = spec[k, 5], spec[k, 6], spec[k, 7]
        depth = (position[k, 0] - px) * lx + (position[k, 1] - py) * ly + (position[k, 2] - pz) * lz
    else:
        lx, ly, lz = position[k, 0] - px, position[k, 1] - py, position[k, 2] - pz
        depth = math.sqrt(lx * lx + ly * ly + lz * lz)
        if depth > 0:
            lx, ly, lz = lx / depth, ly / depth, lz / depth
    ax, ay, az = spec[k, 2], spec[k, 3], spec[k, 4]
    if spec[k, 1] != 0:                       # parallel: along the axis, over the distance to its plane
        depth = depth * -(lx * ax + ly * ay + lz * az)
        lx, ly, lz = -ax, -ay, -az
    att = 1.0
    tightness = spec[k, 8]
    if kind == SPOT_LIGHT:
        cos = lx * ax + ly * ay + lz * az
        if depth > 0:
            cos = -cos
        att = cos ** tightness if cos > 0 else 0.0
        inner, outer = spec[k, 9], spec[k, 10]
        if inner > 0 and cos > 0 and cos < inner:
            att = att * _smooth_step(outer, inner, cos)
    elif kind == CYLINDER_LIGHT:
        vx, vy, vz = px - position[k, 0], py - position[k, 1], pz - position[k, 2]
        along = vx * ax + vy * ay + vz * az
        wx, wy, wz = vx - along * ax, vy - along * ay, vz - along * az
        r = math.sqrt(wx * wx + wy * wy + wz * wz)
        radius, falloff = spec[k, 11], spec[k, 12]
        inside = along > 0 and r < falloff
        x = 1.0 - r / falloff
        att = x ** tightness if inside else 0.0
        if radius > 0 and inside and r > radius:
            att = att * _smooth_step(0.0, 1.0 - radius / falloff, x)
    if spec[k, 15] != 0 and att > 0:
        att = att * (2.0 / (1.0 + (depth / spec[k, 13]) ** spec[k, 14]))
    return lx, ly, lz, depth, att


# POV-Ray's weights for the brightness of a colour (tracer/wavefront.py's GREY).
GREY_R, GREY_G, GREY_B = 0.297, 0.589, 0.114


@njit(error_model="numpy", inline="always")
def _fade(interiors, k, depth, shadow):
    """(r, g, b) left of light that went ``depth`` through interior ``k`` (-1: the air), as
    ``wavefront.fade`` computes it; shadow rays fade only with a positive fade_power."""
    if k < 0 or not abs(interiors[k, 1]) > 1e-10 or (shadow and not interiors[k, 2] > 0):
        return 1.0, 1.0, 1.0
    x = depth / interiors[k, 1]
    power = interiors[k, 2]
    if power >= 1000:
        return (math.exp(-(1.0 - interiors[k, 3]) * x), math.exp(-(1.0 - interiors[k, 4]) * x),
                math.exp(-(1.0 - interiors[k, 5]) * x))
    a = 1.0 + x ** power
    return (interiors[k, 3] + (1.0 - interiors[k, 3]) / a, interiors[k, 4] + (1.0 - interiors[k, 4]) / a,
            interiors[k, 5] + (1.0 - interiors[k, 5]) / a)


SOLID, CHECKER = 1, 2        # pigments the kernel colours itself (0: a pattern left to numpy)


@njit(error_model="numpy", inline="always")
def _norm2(x, y, z):
    """x^2 + y^2 + z^2 added in the order numpy's einsum adds a row of three (``lighting.dot``), so
    rays and normals normalised here are the numpy path's to the last bit."""
    return (x * x + z * z) + y * y


@njit(error_model="numpy", inline="always")
def _texture_point(prim, px, py, pz, row_texture, row_frame, row_framed):
    """World point p on row ``prim`` in the frame its texture is resolved in (its owner's)."""
    if row_texture[prim] >= 0 and row_framed[prim]:
        m = row_frame
        return (m[prim, 0, 0] * px + m[prim, 0, 1] * py + m[prim, 0, 2] * pz + m[prim, 0, 3],
                m[prim, 1, 0] * px + m[prim, 1, 1] * py + m[prim, 1, 2] * pz + m[prim, 1, 3],
                m[prim, 2, 0] * px + m[prim, 2, 1] * py + m[prim, 2, 2] * pz + m[prim, 2, 3])
    return px, py, pz


@njit(error_model="numpy", inline="always")
def _pigment_at(tex, prim, px, py, pz, constant, constant_color, checker_color, pigment_frame, pigment_framed,
                row_texture, row_frame, row_framed):
    """The rgbft of a solid or checker pigment at world point p on row ``prim`` (tracer/patterns.py).

    The point goes to the texture owner's frame, then by the texture's and the
    pigment's inverse transforms, each as ``Transform.inverse_point`` applies it.
    """
    if constant[tex] == SOLID:
        return (constant_color[tex, 0], constant_color[tex, 1], constant_color[tex, 2], constant_color[tex, 3],
                constant_color[tex, 4])
    px, py, pz = _texture_point(prim, px, py, pz, row_texture, row_frame, row_framed)
    for k in range(2 if pigment_framed[tex] else 1):
        f = pigment_frame
        px, py, pz = (f[tex, k, 0, 0] * px + f[tex, k, 0, 1] * py + f[tex, k, 0, 2] * pz + f[tex, k, 0, 3],
                      f[tex, k, 1, 0] * px + f[tex, k, 1, 1] * py + f[tex, k, 1, 2] * pz + f[tex, k, 1, 3],
                      f[tex, k, 2, 0] * px + f[tex, k, 2, 1] * py + f[tex, k, 2, 2] * pz + f[tex, k, 2, 3])
    # POV-Ray nudges the point a little so faces lying on integers are stable
    cell = (np.int64(np.floor(px + 1e-10)) + np.int64(np.floor(py + 1e-10)) + np.int64(np.floor(pz + 1e-10))) & 1
    return (checker_color[tex, cell, 0], checker_color[tex, cell, 1], checker_color[tex, cell, 2],
            checker_color[tex, cell, 3], checker_color[tex, cell, 4])


# -- fog (tracer/fog.py) ------------------------------------------------------------
BOUND_HUGE = 2.0e10     # the depth of rays that escape
GROUND_FOG = 2
# a row of the fog table: distance, rgbft, type, offset, alt, up (3), turbulent, turbulence (3),
# turb_depth, octaves, omega, lambda
FOG_FIELDS = 20


@njit(error_model="numpy")
def _ground_density(fog, ox, oy, oz, dx, dy, dz, width):
    """The mean density of a ground fog along the ray over ``width``."""
    ux, uy, uz, offset, alt = fog[9], fog[10], fog[11], fog[7], fog[8]
    start = ((ox * ux + oy * uy + oz * uz) - offset) / alt
    ex, ey, ez = ox + width * dx, oy + width * dy, oz + width * dz
    end = ((ex * ux + ey * uy + ez * uz) - offset) / alt
    if start <= 0.0:
        return 1.0 if end <= 0.0 else (math.atan(end) - start) / (end - start)
    if end <= 0.0:
        return (math.atan(start) - end) / (start - end)
    delta = start - end
    if abs(delta) > 1e-10:
        return (math.atan(start) - math.atan(end)) / delta
    return 1.0 / (start * start + 1.0)


@njit(error_model="numpy")
def _fog_along(fogs, ox, oy, oz, dx, dy, dz, depth, generator, values, h):
    """(what the ray keeps of what it saw (rgb), the fog colour it gains (rgb)) over ``depth``."""
    k0, k1, k2 = 1.0, 1.0, 1.0
    a0, a1, a2 = 0.0, 0.0, 0.0
    for f in range(fogs.shape[0]):
        fog = fogs[f]
        distance = fog[0]
        width, density = depth, 1.0
        if fog[6] == GROUND_FOG:
            density = _ground_density(fog, ox, oy, oz, dx, dy, dz, width)
        if fog[12] != 0:
            # turbulence thins the fog at the ray's midpoint
            k = math.exp(-width / distance)
            if k > 0:
                half = width / 2.0
                turb = _turbulence_point((ox + half * dx) * fog[13], (oy + half * dy) * fog[14],
                                         (oz + half * dz) * fog[15], int(fog[17]), fog[18], fog[19], generator,
                                         values, h)
                width = width * (1.0 - k * min(1.0, turb * fog[16]))
        a = max(math.exp(-width * density / distance), fog[5])
        r, g, b, filt = fog[1], fog[2], fog[3], fog[4]
        k0 *= a * ((1.0 - filt) + filt * r)
        k1 *= a * ((1.0 - filt) + filt * g)
        k2 *= a * ((1.0 - filt) + filt * b)
        a0 += (1.0 - a) * r
        a1 += (1.0 - a) * g
        a2 += (1.0 - a) * b
    return k0, k1, k2, a0, a1, a2


# -- normal patterns (tracer/normals.py) ----------------------------------------------
BUMPS, DENTS, WRINKLES = 1, 2, 3


@njit(error_model="numpy", inline="always")
def _unit(x, y, z):
    length = math.sqrt(_norm2(x, y, z))
    if length > 0:
        return x / length, y / length, z / length
    return x, y, z


@njit(error_model="numpy")
def _tilted(tex, px, py, pz, nx, ny, nz, kind, amount, generator, point, linear, inverse, values, h):
    """The unit normal n (facing the ray) tilted by texture ``tex``'s normal pattern at texture point p."""
    f = point
    qx = f[tex, 0, 0] * px + f[tex, 0, 1] * py + f[tex, 0, 2] * pz + f[tex, 0, 3]
    qy = f[tex, 1, 0] * px + f[tex, 1, 1] * py + f[tex, 1, 2] * pz + f[tex, 1, 3]
    qz = f[tex, 2, 0] * px + f[tex, 2, 1] * py + f[tex, 2, 2] * pz + f[tex, 2, 3]
    # into pattern space by the chain's transpose
    nx, ny, nz = _unit(nx, ny, nz)
    m = linear
    mx, my, mz = _unit(nx * m[tex, 0, 0] + ny * m[tex, 1, 0] + nz * m[tex, 2, 0],
                       nx * m[tex, 0, 1] + ny * m[tex, 1, 1] + nz * m[tex, 2, 1],
                       nx * m[tex, 0, 2] + ny * m[tex, 1, 2] + nz * m[tex, 2, 2])
    a = amount[tex]
    if kind[tex] == BUMPS:
        v0, v1, v2 = _dnoise_point(qx, qy, qz, values, h)
        v0, v1, v2 = a * v0, a * v1, a * v2
    elif kind[tex] == DENTS:
        s = _noise(qx, qy, qz, generator[tex], values, h)
        w = s * s * s * a
        v0, v1, v2 = _dnoise_point(qx, qy, qz, values, h)
        v0, v1, v2 = w * v0, w * v1, w * v2
    else:
        v0, v1, v2 = 0.0, 0.0, 0.0
        scale = 1.0
        for _ in range(10):
            u0, u1, u2 = _dnoise_point(qx * scale, qy * scale, qz * scale, values, h)
            v0, v1, v2 = v0 + abs(u0 / scale), v1 + abs(u1 / scale), v2 + abs(u2 / scale)
            scale *= 2.0
        v0, v1, v2 = a * v0, a * v1, a * v2
    mx, my, mz = _unit(mx + v0, my + v1, mz + v2)
    m = inverse
    return _unit(mx * m[tex, 0, 0] + my * m[tex, 1, 0] + mz * m[tex, 2, 0],
                 mx * m[tex, 0, 1] + my * m[tex, 1, 1] + mz * m[tex, 2, 1],
                 mx * m[tex, 0, 2] + my * m[tex, 1, 2] + mz * m[tex, 2, 2])


@njit(error_model="numpy", inline="always")
def _mirror(dx, dy, dz, nx, ny, nz, wx, wy, wz, tilted):
    """d mirrored about n (not normalised); about a ``tilted`` normal, kept above the surface's
    own normal w as tracer/wavefront.py's ``reflect`` does."""
    dn = dx * nx + dy * ny + dz * nz
    rx, ry, rz = dx - 2.0 * dn * nx, dy - 2.0 * dn * ny, dz - 2.0 * dn * nz
    if tilted:
        below = rx * wx + ry * wy + rz * wz
        if below < 0.0:
            if rx * nx + ry * ny + rz * nz < 0.0:
                dw = dx * wx + dy * wy + dz * wz
                return dx - 2.0 * dw * wx, dy - 2.0 * dw * wy, dz - 2.0 * dw * wz
            return rx - 2.0 * below * wx, ry - 2.0 * below * wy, rz - 2.0 * below * wz
    return rx, ry, rz


def camera_rays(camera, width, height, x0, y0, columns, rows, o, d):
    """Primary rays (unit directions) through the centres of a tile's pixels, row by row, as
    ``Camera.rays_through`` and ``lighting.normalize`` make them.  ``camera``: location,
    direction, right, up (3 each) and whether it is orthographic."""
    i = 0
    for y in range(y0, y0 + rows):
        v = 0.5 - (y + 0.5) / height
        for x in range(x0, x0 + columns):
            u = (x + 0.5) / width - 0.5
            for a in range(3):
                offset = u * camera[6 + a] + v * camera[9 + a]
                if camera[12] != 0:
                    o[i, a], d[i, a] = camera[a] + offset, camera[3 + a]
                else:
                    o[i, a], d[i, a] = camera[a], camera[3 + a] + offset
            length = math.sqrt(_norm2(d[i, 0], d[i, 1], d[i, 2]))
            if length > 0:
                d[i, 0], d[i, 1], d[i, 2] = d[i, 0] / length, d[i, 1] / length, d[i, 2] / length
            i += 1


def trace_paths(o, d, kind, inv, par, casts, unbounded,
                node_lo, node_hi, node_left, node_right, node_first, node_count, node_axis, order,
                prog_first, prog_count, prog_op, prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values,
                noise_hash, iso_gradient, hf, hf_data, row_texture, row_frame, row_framed,
                constant, constant_color, checker_color, pigment_frame, pigment_framed, base, diffuse, brilliance,
                phong, phong_size, specular, roughness, metallic, reflection, texture_interior, interiors,
                light_position, light_color, light_casts, light_spec, settings, background,
                fogs, solid_texture, solid, normal_kind, normal_amount, normal_generator, normal_point,
                normal_linear, normal_inverse,
                color, found, transmit, rec_ray, rec_texture, rec_point, rec_factor, counts):
    """Colours of rays ``o`` + t ``d`` (unit) through scenes of flat primitives.

    A wavefront inside the kernel: the nearest hits of every live ray, the
    shadow rays of all their lights in one query (continued through
    transparent blockers, filtered and faded), the lighting, and the mirrored
    and transmitted rays that carry enough weight on to the next level, until
    none is left or ``max_trace_level`` is reached.  Lighting is linear in the
    pigment, so a hit whose pigment is a pattern (always opaque here) leaves
    a record (ray, texture, texture point, the factor its pigment multiplies)
    for numpy to finish; so does a ray that escapes to a sky sphere (its
    direction).  ``constant_color`` is the rgbft of constant pigments.
    ``settings``: min hit distance, shadow tolerance, max distance, adc
    bailout, max trace level, whether a sky sphere takes the escaped rays,
    whether any pigment lets light through, the noise generator.

    Fog (``fogs``, FOG_FIELDS per fog) is linear too: a ray outside every
    solid object adds the fog colour it gains and passes on what it keeps to
    all it sees; ``solid`` counts the solid objects each ray starts in,
    ``solid_texture`` says which textures' objects are solid.  Normal
    patterns (``normal_kind`` per texture, 0: none) tilt the shading normal.
    ``transmit`` receives what each ray keeps (grey) through the fog, for
    antialiasing.  ``counts`` receives the records written (or needed, if
    more than ``rec_ray`` holds) and the rays traced.
    """
    min_hit, tolerance, max_distance = settings[0], settings[1], settings[2]
    bailout, max_level, has_sky = settings[3], int(settings[4]), settings[5] != 0
    transparency = settings[6] != 0
    generator = int(settings[7])
    n_fogs = fogs.shape[0]
    tilts = False
    for k in range(normal_kind.shape[0]):
        tilts = tilts or normal_kind[k] != 0
    shadow_mode = 2 if transparency else 1      # the nearest caster (to filter by), or any
    n_lights = light_position.shape[0]
    lights = max(n_lights, 1)
    capacity = rec_ray.shape[0]
    n = o.shape[0]
    ro, rd = o.copy(), d.copy()
    owner = np.arange(n)
    medium = np.full(n, -1, np.int64)
    within = solid.copy()              # how many solid objects each ray is in (fog stays outside them)
    weight, tint = np.ones(n), np.ones((n, 3))
    records, rays, level = 0, 0, 1
    for i in range(n):
        color[i, 0] = color[i, 1] = color[i, 2] = 0.0
        transmit[i] = 1.0
    while n > 0:
        rays += n
        t, prim, normal = np.empty(n), np.empty(n, np.int64), np.empty((n, 3))
        _closest(ro, rd, np.full(n, min_hit), np.full(n, max_distance), 0, kind, inv, par, casts, unbounded,
                 node_lo, node_hi, node_left, node_right, node_first, node_count, node_axis, order,
                 prog_first, prog_count, prog_op, prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values,
                 noise_hash, iso_gradient, hf, hf_data, t, prim, normal)
        # the points, their normals facing the ray, and a shadow ray per light that may reach them
        point = np.empty((n, 3))
        to_light = np.empty((n, lights, 3))
        state = np.zeros((n, lights), np.int64)     # 0 unlit, 1 lit, 2 + k: shadow ray k
        strength = np.ones((n, lights))
        raw = np.empty((n, 3))                        # the surface's own normal, facing the ray
        entering = np.empty(n, np.int64)              # 1 where the surface faced the ray, else -1
        s_o, s_d = np.empty((n * n_lights, 3)), np.empty((n * n_lights, 3))
        s_left = np.empty(n * n_lights)               # the distance still to go to the light
        s_inside = np.empty(n * n_lights, np.int64)   # the interior the shadow ray is in
        s_passed = np.ones((n * n_lights, 3))         # the light that gets through
        shadows = 0
        for i in range(n):
            if level == 1:
                found[i] = 1 if prim[i] >= 0 else 0
            if prim[i] < 0:
                continue
            for a in range(3):
                point[i, a] = ro[i, a] + t[i] * rd[i, a]
            nx, ny, nz = normal[i, 0], normal[i, 1], normal[i, 2]
            length = math.sqrt(_norm2(nx, ny, nz))
            if length > 0:
                nx, ny, nz = nx / length, ny / length, nz / length
            facing = nx * rd[i, 0] + ny * rd[i, 1] + nz * rd[i, 2]
            entering[i] = 1 if facing < 0 else -1
            if facing > 0:
                nx, ny, nz = -nx, -ny, -nz
            raw[i, 0], raw[i, 1], raw[i, 2] = nx, ny, nz
            if tilts:
                tex = row_texture[prim[i]]
                if tex < 0:
                    tex = 0
                if normal_kind[tex] != 0:
                    px, py, pz = _texture_point(prim[i], point[i, 0], point[i, 1], point[i, 2], row_texture,
                                                row_frame, row_framed)
                    nx, ny, nz = _tilted(tex, px, py, pz, nx, ny, nz, normal_kind, normal_amount,
                                         normal_generator, normal_point, normal_linear, normal_inverse,
                                         noise_values, noise_hash)
            normal[i, 0], normal[i, 1], normal[i, 2] = nx, ny, nz
            for k in range(n_lights):
                lx, ly, lz, dist, att = _toward_light(light_position, light_spec, k, point[i, 0], point[i, 1],
                                                      point[i, 2])
                to_light[i, k, 0], to_light[i, k, 1], to_light[i, k, 2] = lx, ly, lz
                strength[i, k] = att
                if nx * lx + ny * ly + nz * lz < HORIZON:
                    continue
                if light_spec[k, 0] != POINT_LIGHT or light_spec[k, 1] != 0 or light_spec[k, 15] != 0:
                    # attenuated lights: points they leave dark are skipped
                    if not (abs(att * light_color[k, 0]) >= HORIZON or abs(att * light_color[k, 1]) >= HORIZON
                            or abs(att * light_color[k, 2]) >= HORIZON):
                        continue
                if light_casts[k] == 0 or dist <= 2.0 * tolerance:
                    state[i, k] = 1
                    continue
                for a in range(3):
                    s_o[shadows, a] = point[i, a]
                s_d[shadows, 0], s_d[shadows, 1], s_d[shadows, 2] = lx, ly, lz
                s_left[shadows] = dist
                s_inside[shadows] = medium[i]
                state[i, k] = 2 + shadows
                shadows += 1
        # shadow rays: the first blocker stops an opaque scene's; a transparent blocker filters the
        # light and the ray goes on from it
        going = np.arange(shadows)
        while going.shape[0] > 0:
            m = going.shape[0]
            rays += m
            q_o, q_d, q_max = np.empty((m, 3)), np.empty((m, 3)), np.empty(m)
            for j in range(m):
                g = going[j]
                for a in range(3):
                    q_o[j, a], q_d[j, a] = s_o[g, a], s_d[g, a]
                q_max[j] = s_left[g] - tolerance
            q_t, blocker = np.empty(m), np.empty(m, np.int64)
            _closest(q_o, q_d, np.full(m, tolerance), q_max, shadow_mode, kind, inv, par, casts,
                     unbounded, node_lo, node_hi, node_left, node_right, node_first, node_count, node_axis, order,
                     prog_first, prog_count, prog_op, prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values,
                     noise_hash, iso_gradient, hf, hf_data, q_t, blocker, np.empty((m, 3)))
            on = 0
            for j in range(m):
                g = going[j]
                if blocker[j] < 0:
                    continue
                tb = row_texture[blocker[j]]
                if tb < 0:
                    tb = 0
                # patterns left to numpy are opaque here: only the kernel's own pigments let light through
                clear = transparency and constant[tb] != 0
                if clear:
                    b0, b1, b2, bf, bt = _pigment_at(tb, blocker[j], q_o[j, 0] + q_t[j] * q_d[j, 0],
                                                     q_o[j, 1] + q_t[j] * q_d[j, 1], q_o[j, 2] + q_t[j] * q_d[j, 2],
                                                     constant, constant_color, checker_color, pigment_frame,
                                                     pigment_framed, row_texture, row_frame, row_framed)
                    clear = abs(bf) + abs(bt) >= bailout
                if not clear:
                    s_passed[g, 0] = s_passed[g, 1] = s_passed[g, 2] = 0.0
                    continue
                s_passed[g, 0] *= b0 * bf + bt
                s_passed[g, 1] *= b1 * bf + bt
                s_passed[g, 2] *= b2 * bf + bt
                if interiors.shape[0] > 0:
                    hit_interior = texture_interior[tb]
                    leaving = s_inside[g] >= 0 and s_inside[g] == hit_interior
                    e0, e1, e2 = _fade(interiors, s_inside[g] if leaving else -1, q_t[j], True)
                    s_passed[g, 0] *= e0
                    s_passed[g, 1] *= e1
                    s_passed[g, 2] *= e2
                    s_inside[g] = -1 if leaving else hit_interior
                for a in range(3):
                    s_o[g, a] = q_o[j, a] + q_t[j] * q_d[j, a]
                s_left[g] -= q_t[j]
                going[on] = g
                on += 1
            going = going[:on].copy()
        # lighting, and the rays going on (each may mirror and pass through)
        live = 0
        nro, nrd, ntint = np.empty((2 * n, 3)), np.empty((2 * n, 3)), np.empty((2 * n, 3))
        nweight, nowner, nmedium = np.empty(2 * n), np.empty(2 * n, np.int64), np.empty(2 * n, np.int64)
        nwithin = np.empty(2 * n, np.int64)
        for i in range(n):
            r = owner[i]
            if n_fogs > 0 and within[i] == 0:
                # the fog between the ray's origin and what it meets (or the far distance)
                depth = t[i] if prim[i] >= 0 else BOUND_HUGE
                k0, k1, k2, a0, a1, a2 = _fog_along(fogs, ro[i, 0], ro[i, 1], ro[i, 2], rd[i, 0], rd[i, 1],
                                                    rd[i, 2], depth, generator, noise_values, noise_hash)
                color[r, 0] += tint[i, 0] * a0
                color[r, 1] += tint[i, 1] * a1
                color[r, 2] += tint[i, 2] * a2
                tint[i, 0], tint[i, 1], tint[i, 2] = tint[i, 0] * k0, tint[i, 1] * k1, tint[i, 2] * k2
                if level == 1:
                    transmit[i] = k0 * GREY_R + k1 * GREY_G + k2 * GREY_B
            if prim[i] < 0:
                if has_sky:
                    if records < capacity:
                        rec_ray[records], rec_texture[records] = r, -1
                        for a in range(3):
                            rec_point[records, a] = rd[i, a]
                            rec_factor[records, a] = tint[i, a]
                    records += 1
                else:
                    for a in range(3):
                        color[r, a] += tint[i, a] * background[a]
                continue
            tex = row_texture[prim[i]]
            if tex < 0:
                tex = 0
            nx, ny, nz = normal[i, 0], normal[i, 1], normal[i, 2]
            dx, dy, dz = rd[i, 0], rd[i, 1], rd[i, 2]
            # light on the body (scaled by its opacity), on metallic highlights (by the pigment), on the rest
            f0, f1, f2 = base[tex, 0], base[tex, 1], base[tex, 2]
            p0, p1, p2 = 0.0, 0.0, 0.0
            h0, h1, h2 = 0.0, 0.0, 0.0
            for k in range(n_lights):
                s = state[i, k]
                if s == 0:
                    continue
                att = strength[i, k]
                r0, r1, r2 = light_color[k, 0] * att, light_color[k, 1] * att, light_color[k, 2] * att
                if s >= 2:
                    g = s - 2
                    if s_passed[g, 0] == 0 and s_passed[g, 1] == 0 and s_passed[g, 2] == 0:
                        continue
                    r0, r1, r2 = r0 * s_passed[g, 0], r1 * s_passed[g, 1], r2 * s_passed[g, 2]
                l0, l1, l2 = to_light[i, k, 0], to_light[i, k, 1], to_light[i, k, 2]
                kd, kp, kw = _lit_by(l0, l1, l2, nx * l0 + ny * l1 + nz * l2, dx, dy, dz, nx, ny, nz,
                                     diffuse[tex], brilliance[tex], phong[tex], phong_size[tex], specular[tex],
                                     roughness[tex], metallic[tex], light_casts[k] != 0)
                f0, f1, f2 = f0 + r0 * kd, f1 + r1 * kd, f2 + r2 * kd
                p0, p1, p2 = p0 + r0 * kp, p1 + r1 * kp, p2 + r2 * kp
                h0, h1, h2 = h0 + r0 * kw, h1 + r1 * kw, h2 + r2 * kw
            color[r, 0] += tint[i, 0] * h0
            color[r, 1] += tint[i, 1] * h1
            color[r, 2] += tint[i, 2] * h2
            c0, c1, c2, fl, tr = 0.0, 0.0, 0.0, 0.0, 0.0
            if constant[tex] != 0:
                c0, c1, c2, fl, tr = _pigment_at(tex, prim[i], point[i, 0], point[i, 1], point[i, 2], constant,
                                                 constant_color, checker_color, pigment_frame, pigment_framed,
                                                 row_texture, row_frame, row_framed)
                opacity = 1.0 - fl - tr
                color[r, 0] += tint[i, 0] * (c0 * opacity * f0 + c0 * p0)
                color[r, 1] += tint[i, 1] * (c1 * opacity * f1 + c1 * p1)
                color[r, 2] += tint[i, 2] * (c2 * opacity * f2 + c2 * p2)
            else:
                if records < capacity:
                    rec_ray[records], rec_texture[records] = r, tex
                    rec_point[records, 0], rec_point[records, 1], rec_point[records, 2] = _texture_point(
                        prim[i], point[i, 0], point[i, 1], point[i, 2], row_texture, row_frame, row_framed)
                    rec_factor[records, 0] = tint[i, 0] * (f0 + p0)
                    rec_factor[records, 1] = tint[i, 1] * (f1 + p1)
                    rec_factor[records, 2] = tint[i, 2] * (f2 + p2)
                records += 1
            if level >= max_level:
                continue
            dn = dx * nx + dy * ny + dz * nz
            # light passing through: filtered by the pigment, bent by the interior, faded inside it
            if transparency and constant[tex] != 0:
                t0, t1, t2 = c0 * fl + tr, c1 * fl + tr, c2 * fl + tr
                w = weight[i] * max(abs(t0), abs(t1), abs(t2))
                if min(1.0, abs(t0 * GREY_R + t1 * GREY_G + t2 * GREY_B)) > bailout and w >= bailout:
                    hit_interior = texture_interior[tex]
                    leaving = medium[i] >= 0 and medium[i] == hit_interior
                    ior_here = interiors[medium[i], 0] if medium[i] >= 0 else 1.0
                    ior_hit = interiors[hit_interior, 0] if hit_interior >= 0 else 1.0
                    ratio = ior_hit if leaving else ior_here / ior_hit
                    cos = -dn
                    kk = 1.0 + ratio * ratio * (cos * cos - 1.0)
                    bends = abs(ratio - 1.0) >= 1e-10
                    total = bends and kk < 0
                    e0, e1, e2 = 1.0, 1.0, 1.0
                    if interiors.shape[0] > 0:
                        e0, e1, e2 = _fade(interiors, medium[i] if leaving else -1, t[i], False)
                    beyond = within[i]
                    if total:             # total internal reflection: mirrored, unfiltered
                        vx, vy, vz = _mirror(dx, dy, dz, nx, ny, nz, raw[i, 0], raw[i, 1], raw[i, 2], tilts)
                        k0, k1, k2, into = e0, e1, e2, medium[i]
                    else:
                        if solid_texture[tex] != 0:
                            beyond = max(beyond + entering[i], 0)
                        vx, vy, vz = dx, dy, dz
                        if bends:
                            b = ratio * cos - math.sqrt(kk)
                            vx, vy, vz = ratio * dx + b * nx, ratio * dy + b * ny, ratio * dz + b * nz
                        k0, k1, k2 = t0 * e0, t1 * e1, t2 * e2
                        into = -1 if leaving else hit_interior
                    if total or bends:
                        length = math.sqrt(_norm2(vx, vy, vz))
                        if length > 0:
                            vx, vy, vz = vx / length, vy / length, vz / length
                    for a in range(3):
                        nro[live, a] = point[i, a]
                    nrd[live, 0], nrd[live, 1], nrd[live, 2] = vx, vy, vz
                    ntint[live, 0], ntint[live, 1], ntint[live, 2] = tint[i, 0] * k0, tint[i, 1] * k1, tint[i, 2] * k2
                    nweight[live], nowner[live], nmedium[live] = w, r, into
                    nwithin[live] = beyond
                    live += 1
            # the mirrored ray, when it still matters
            w = weight[i] * max(reflection[tex, 0], reflection[tex, 1], reflection[tex, 2])
            if not w >= bailout:
                continue
            mx, my, mz = _mirror(dx, dy, dz, nx, ny, nz, raw[i, 0], raw[i, 1], raw[i, 2], tilts)
            length = math.sqrt(_norm2(mx, my, mz))
            if length > 0:
                mx, my, mz = mx / length, my / length, mz / length
            for a in range(3):
                nro[live, a] = point[i, a]
                ntint[live, a] = tint[i, a] * reflection[tex, a]
            nrd[live, 0], nrd[live, 1], nrd[live, 2] = mx, my, mz
            nweight[live], nowner[live], nmedium[live] = w, r, medium[i]
            nwithin[live] = within[i]
            live += 1
        n = live
        ro, rd, tint = nro[:n].copy(), nrd[:n].copy(), ntint[:n].copy()
        weight, owner, medium = nweight[:n].copy(), nowner[:n].copy(), nmedium[:n].copy()
        within = nwithin[:n].copy()
        level += 1
    counts[0], counts[1] = records, rays


# -- solid noise (tracer/noise.py's lattice sum, point by point) ------------------

def lattice_sum(x, y, z, offset, values, h, out):
    """The blended lattice noise sum at points (x, y, z) into ``out``."""
    for i in range(x.shape[0]):
        out[i] = _lattice_point(x[i], y[i], z[i], offset, values, h)


def dnoise(p, values, h, out):
    """tracer/noise.py's vector noise at points ``p`` (N, 3) into ``out`` (N, 3)."""
    for i in range(p.shape[0]):
        out[i, 0], out[i, 1], out[i, 2] = _dnoise_point(p[i, 0], p[i, 1], p[i, 2], values, h)


def turbulence(p, octaves, omega, lam, generator, values, h, out):
    """tracer/noise.py's scalar turbulence at points ``p`` (N, 3) into ``out`` (N,)."""
    for i in range(p.shape[0]):
        out[i] = _turbulence_point(p[i, 0], p[i, 1], p[i, 2], octaves, omega, lam, generator, values, h)


def turbulence_warp(p, amount, octaves, omega, lam, values, h, out):
    """tracer/noise.py's ``turbulence_warp``: points ``p`` (N, 3) displaced by ``amount`` (3,) times
    the fractal sum of vector noise, into ``out``."""
    for i in range(p.shape[0]):
        x, y, z = p[i, 0], p[i, 1], p[i, 2]
        t0, t1, t2 = _dnoise_point(x, y, z, values, h)
        weight, scale = 1.0, 1.0
        for _ in range(2, octaves + 1):
            weight *= omega
            scale *= lam
            a, b, c = _dnoise_point(x * scale, y * scale, z * scale, values, h)
            t0, t1, t2 = t0 + weight * a, t1 + weight * b, t2 + weight * c
        out[i, 0], out[i, 1], out[i, 2] = x + amount[0] * t0, y + amount[1] * t1, z + amount[2] * t2


# -- the bounding hierarchy's build (tracer/flat.py's ``_build_hierarchy``) ---------

@njit(error_model="numpy", inline="always")
def _area(lx, ly, lz, hx, hy, hz):
    """Half the surface area of a box (tracer/flat.py's ``_surface_area``)."""
    ex, ey, ez = max(hx - lx, 0.0), max(hy - ly, 0.0), max(hz - lz, 0.0)
    return ex * ey + ey * ez + ez * ex


@njit(error_model="numpy")
def _sorted_by(perm, start, end, centers, ax):
    """perm[start:end] sorted (stably) by the boxes' centres on axis ``ax``."""
    part = perm[start:end].copy()
    keys = np.empty(end - start)
    for k in range(end - start):
        keys[k] = centers[part[k], ax]
    return part[np.argsort(keys, kind="mergesort")]


@njit(error_model="numpy")
def _best_cut(part, lo, hi):
    """(cost, position) of the cheapest split of boxes ``part`` (in order) by the surface area heuristic."""
    n = part.shape[0]
    left = np.empty(n)
    lx, ly, lz, hx, hy, hz = INF, INF, INF, -INF, -INF, -INF
    for k in range(n - 1):
        b = part[k]
        lx, ly, lz = min(lx, lo[b, 0]), min(ly, lo[b, 1]), min(lz, lo[b, 2])
        hx, hy, hz = max(hx, hi[b, 0]), max(hy, hi[b, 1]), max(hz, hi[b, 2])
        left[k] = _area(lx, ly, lz, hx, hy, hz)
    best, cut = INF, 0
    lx, ly, lz, hx, hy, hz = INF, INF, INF, -INF, -INF, -INF
    costs = np.empty(n)
    for k in range(n - 1, 0, -1):
        b = part[k]
        lx, ly, lz = min(lx, lo[b, 0]), min(ly, lo[b, 1]), min(lz, lo[b, 2])
        hx, hy, hz = max(hx, hi[b, 0]), max(hy, hi[b, 1]), max(hz, hi[b, 2])
        costs[k] = left[k - 1] * k + _area(lx, ly, lz, hx, hy, hz) * (n - k)
    for k in range(1, n):
        if costs[k] < best:
            best, cut = costs[k], k
    return best, cut


def build_hierarchy(lo, hi, alone, leaf_size, sah_limit, node_lo, node_hi, left, right, first, count, axis,
                    order, sizes):
    """The bounding hierarchy over boxes lo, hi (n, 3), as tracer/flat.py's ``_build_hierarchy``
    builds it: nodes in depth-first order, split by the surface area heuristic (the median of the
    widest axis above ``sah_limit`` boxes and for a few), leaves of at most ``leaf_size`` boxes,
    a leaf of its own for each box marked ``alone``.
    ``order`` receives the boxes of the leaves in turn, ``sizes`` the number of nodes."""
    n = lo.shape[0]
    centers = (lo + hi) * 0.5
    perm = np.arange(n)
    # pending nodes: (start, end, parent, as its right child)
    stack = np.empty((2 * n + 2, 4), np.int64)
    stack[0, 0], stack[0, 1], stack[0, 2], stack[0, 3] = 0, n, -1, 0
    top, nodes, leaves = 1, 0, 0
    while top > 0:
        top -= 1
        start, end, parent, is_right = stack[top, 0], stack[top, 1], stack[top, 2], stack[top, 3]
        j = nodes
        nodes += 1
        if parent >= 0:
            if is_right:
                right[parent] = j
            else:
                left[parent] = j
        for a in range(3):
            node_lo[j, a], node_hi[j, a] = INF, -INF
        for k in range(start, end):
            b = perm[k]
            for a in range(3):
                node_lo[j, a] = min(node_lo[j, a], lo[b, a])
                node_hi[j, a] = max(node_hi[j, a], hi[b, a])
        left[j] = right[j] = -1
        first[j] = count[j] = axis[j] = 0
        m = end - start
        crowded = False
        for k in range(start, end):
            crowded = crowded or alone[perm[k]] != 0
        if m <= leaf_size and (m == 1 or not crowded):
            first[j], count[j] = leaves, m
            for k in range(start, end):
                order[leaves] = perm[k]
                leaves += 1
            continue
        if m > sah_limit or m <= 4 * leaf_size:
            ax, widest = 0, -INF
            for a in range(3):
                c_lo, c_hi = INF, -INF
                for k in range(start, end):
                    c_lo, c_hi = min(c_lo, centers[perm[k], a]), max(c_hi, centers[perm[k], a])
                if c_hi - c_lo > widest:
                    ax, widest = a, c_hi - c_lo
            perm[start:end] = _sorted_by(perm, start, end, centers, ax)
            cut = m // 2
        else:
            best, ax, cut = INF, 0, 0
            for a in range(3):
                part = _sorted_by(perm, start, end, centers, a)
                cost, k = _best_cut(part, lo, hi)
                if cost < best:
                    best, ax, cut = cost, a, k
            perm[start:end] = _sorted_by(perm, start, end, centers, ax)
        axis[j] = ax
        # the left child first: pushed last
        stack[top, 0], stack[top, 1], stack[top, 2], stack[top, 3] = start + cut, end, j, 1
        stack[top + 1, 0], stack[top + 1, 1], stack[top + 1, 2], stack[top + 1, 3] = start, start + cut, j, 0
        top += 2
    sizes[0] = nodes


# -- colour maps (tracer/patterns.py's ColorMap) ---------------------------------------

def color_map(value, v, c, out):
    """The colours (N, 5) of pattern values through the map with entries at ``v`` (sorted) of
    colours ``c``: ``blend_entries`` and the blend, value by value."""
    m = v.shape[0]
    last = m - 1
    for i in range(value.shape[0]):
        x = value[i]
        cur = 0
        while cur < m and not v[cur] >= x:      # the first entry at or above x (NaN: none)
            cur += 1
        cur = min(cur, last)
        prev = cur if (v[cur] == x or cur == 0) else cur - 1
        if x >= v[last]:
            cur = prev = last
        span = v[cur] - v[prev]
        frac = (x - v[prev]) / span if span > 0 else 0.0
        for a in range(5):
            out[i, a] = c[prev, a] + frac * (c[cur, a] - c[prev, a])


# -- local illumination (tracer/lighting.py's terms, hit by hit) ----------------------

def illuminate(n, d, body, pigment, diffuse, brilliance, phong, phong_size, specular, roughness,
               metallic, l, reach, lit, highlights, color):
    """Add each light's diffuse light and highlights to ``color`` at the hits it reaches.

    ``l`` (lights, N, 3) are unit directions to the lights, ``reach`` the light
    arriving (colour, attenuation and shadows already applied), ``lit`` where
    it arrives at all; ``highlights`` is 0 for shadowless lights (no highlights).
    """
    for k in range(l.shape[0]):
        for i in range(n.shape[0]):
            if lit[k, i] == 0:
                continue
            nx, ny, nz = n[i, 0], n[i, 1], n[i, 2]
            lx, ly, lz = l[k, i, 0], l[k, i, 1], l[k, i, 2]
            cos = nx * lx + ny * ly + nz * lz
            c = cos if cos > 0 else 0.0
            k_diffuse = diffuse[i] * (c ** brilliance[i] if c > 0 else 0.0)
            for a in range(3):
                color[i, a] += reach[k, i, a] * body[i, a] * k_diffuse
            if highlights[k] == 0:
                continue
            dx, dy, dz = d[i, 0], d[i, 1], d[i, 2]
            dn = dx * nx + dy * ny + dz * nz
            rx, ry, rz = dx - 2.0 * dn * nx, dy - 2.0 * dn * ny, dz - 2.0 * dn * nz
            cr = rx * lx + ry * ly + rz * lz
            k_phong = phong[i] * (max(cr, 0.0) ** phong_size[i]) if (cr > 0 and phong[i] > 0) else 0.0
            hx, hy, hz = lx - dx, ly - dy, lz - dz
            length = math.sqrt(hx * hx + hy * hy + hz * hz)
            if length > 0:
                hx, hy, hz = hx / length, hy / length, hz / length
            ch = nx * hx + ny * hy + nz * hz
            k_specular = (specular[i] * (max(ch, 0.0) ** (1.0 / roughness[i]))
                          if (ch > 0 and specular[i] > 0) else 0.0)
            k_high = k_phong + k_specular
            m = 0.0
            if metallic[i] != 0:
                x = math.acos(min(max(cos, -1.0), 1.0)) / (math.pi / 2)
                fresnel = min(max(0.014567225 / (x - 1.12) ** 2 - 0.011612903, 0.0), 1.0)
                m = metallic[i] * (1.0 - fresnel)
            for a in range(3):
                tint = 1.0 + m * (pigment[i, a] - 1.0) if m != 0 else 1.0
                color[i, a] += reach[k, i, a] * tint * k_high


# -- the isosurface root search's bookkeeping (tracer/shapes/isosurface.py) -----------

def iso_advance(stack, sp, found, result, length, accuracy, max_gradient,
                pending, waiting, fm, out_rows, out_t, info):
    """Run each ray's halving search until it needs the function at a new midpoint.

    Per ray, as ``Isosurface._find_root`` does: first push the two halves of
    the piece waiting for its midpoint value ``fm``; then pop pieces: a piece
    shorter than the accuracy is a root when its far end is below zero (the
    search ends) and is dropped otherwise; a longer one that max_gradient
    cannot rule out is split: its midpoint goes to ``out_rows``/``out_t`` and
    the ray waits.  Writes (number waiting, the steepest slope seen) to ``info``.
    """
    count = 0
    steepest = info[1]
    for r in range(sp.shape[0]):
        if found[r] != 0:
            continue
        if waiting[r] != 0:
            ta, fa, tb, fb, half, tm = (pending[r, 0], pending[r, 1], pending[r, 2], pending[r, 3],
                                        pending[r, 4], pending[r, 5])
            f_m = fm[r]
            top = sp[r]
            stack[r, top, 0], stack[r, top, 1], stack[r, top, 2] = tm, f_m, tb
            stack[r, top, 3], stack[r, top, 4] = fb, half
            stack[r, top + 1, 0], stack[r, top + 1, 1], stack[r, top + 1, 2] = ta, fa, tm
            stack[r, top + 1, 3], stack[r, top + 1, 4] = f_m, half
            sp[r] = top + 2
            waiting[r] = 0
        while sp[r] > 0:
            sp[r] -= 1
            top = sp[r]
            ta, fa, tb, fb, L = stack[r, top, 0], stack[r, top, 1], stack[r, top, 2], stack[r, top, 3], stack[r, top, 4]
            slope = abs(fb - fa) / (length[r] * L)
            if math.isfinite(slope) and slope > steepest:
                steepest = slope
            if L < accuracy:
                if fb < 0:
                    found[r] = 1
                    result[r] = tb
                    break
                continue
            if fa + fb - max_gradient * length[r] * L < 0:
                half = L / 2
                tm = ta + half
                pending[r, 0], pending[r, 1], pending[r, 2] = ta, fa, tb
                pending[r, 3], pending[r, 4], pending[r, 5] = fb, half, tm
                waiting[r] = 1
                out_rows[count] = r
                out_t[count] = tm
                count += 1
                break
    info[0] = count
    info[1] = steepest


# -- julia fractals, quaternion algebra (tracer/shapes/julia.py's search, ray by ray) --

@njit(error_model="numpy", inline="always")
def _julia_iterate(px, py, pz, c, s, slice_distance, iterations, exit_value, cube, hist):
    """Iterate one point, writing its history into ``hist`` (4, N+1): (inside, escape step, norm)."""
    x, y, z = px, py, pz
    w = (slice_distance - s[0] * px - s[1] * py - s[2] * pz) / s[3]
    hist[0, 0], hist[1, 0], hist[2, 0], hist[3, 0] = x, y, z, w
    for i in range(1, iterations + 1):
        d = y * y + z * z + w * w
        x2 = x * x
        total = d + x2
        if total > exit_value:
            return False, i, total
        if cube:
            tmp = 3.0 * x2 - d
            nx = x * (x2 - 3.0 * d) + c[0]
            ny = y * tmp + c[1]
            nz = z * tmp + c[2]
            nw = w * tmp + c[3]
        else:
            x2x = x * 2.0
            ny = x2x * y + c[1]
            nz = x2x * z + c[2]
            nw = x2x * w + c[3]
            nx = x2 - d + c[0]
        hist[0, i], hist[1, i], hist[2, i], hist[3, i] = nx, ny, nz, nw
        x, y, z, w = nx, ny, nz, nw
    return True, iterations + 1, 0.0


@njit(error_model="numpy", inline="always")
def _julia_distance(px, py, pz, c, s, slice_distance, iterations, exit_value, cube, precision, hist):
    """(inside, a distance the surface is at least as far as) from one point's iteration."""
    inside, k, norm = _julia_iterate(px, py, pz, c, s, slice_distance, iterations, exit_value, cube, hist)
    if inside:
        return True, precision
    base = 3.0 if cube else 2.0
    x, y, z, w = hist[0, 0], hist[1, 0], hist[2, 0], hist[3, 0]
    pw = 1.0 / base
    for j in range(1, k):
        X, Y, Z, W = hist[0, j], hist[1, j], hist[2, j], hist[3, j]
        if cube:
            xx = x * X - y * Y - z * Z - w * W
            yy = x * Y + y * X - z * W + w * Z
            zz = x * Z + y * W + z * X - w * Y
            ww = x * W - y * Z + z * Y + w * X
        else:
            xx = x * X - y * Y - z * Z - w * W
            yy = x * Y + y * X + w * Z - z * W
            zz = x * Z + z * X + y * W - w * Y
            ww = x * W + w * X + z * Y - y * Z
        x, y, z, w = xx, yy, zz, ww
        pw = pw / base
    return False, pw * math.sqrt(norm / (x * x + y * y + z * z + w * w)) * math.log(norm)


def julia_search(o, D, depth, dmax, c, s, slice_distance, iterations, precision, exit_value, cube,
                 tolerance, start_inside, crossed, stack):
    """March each ray by distance estimates, then halve the last step (julia.py's ``_search``).

    ``depth`` comes in as each ray's entry into the bounding sphere and goes out
    as the crossing's depth where ``crossed``; ``stack`` (M, 4, N+1) ends with
    the history the normal is computed from.
    """
    for r in range(o.shape[0]):
        hist = stack[r]
        dx, dy, dz = D[r, 0], D[r, 1], D[r, 2]
        px, py, pz = o[r, 0] + dx * depth[r], o[r, 1] + dy * depth[r], o[r, 2] + dz * depth[r]
        cur, dist = _julia_distance(px, py, pz, c, s, slice_distance, iterations, exit_value, cube,
                                    precision, hist)
        start_inside[r] = cur
        crossed[r] = 0
        if cur:
            px, py, pz = px + 2.0 * tolerance * dx, py + 2.0 * tolerance * dy, pz + 2.0 * tolerance * dz
            depth[r] += 2.0 * tolerance
            if depth[r] > dmax[r]:
                continue
            cur, dist = _julia_distance(px, py, pz, c, s, slice_distance, iterations, exit_value, cube,
                                        precision, hist)
        ix, iy, iz = px, py, pz
        hit = False
        while True:
            dist = max(dist, precision)
            depth[r] += dist
            if depth[r] > dmax[r]:
                break
            ix, iy, iz = px, py, pz
            px, py, pz = px + dist * dx, py + dist * dy, pz + dist * dz
            nxt, dnext = _julia_distance(px, py, pz, c, s, slice_distance, iterations, exit_value, cube,
                                         precision, hist)
            if nxt != cur:
                depth[r] -= dist
                hit = True
                break
            dist = dnext
        if not hit:
            continue
        last = False
        while dist > tolerance:
            dist *= 0.5
            mx, my, mz = ix + dist * dx, iy + dist * dy, iz + dist * dz
            res, _, _ = _julia_iterate(mx, my, mz, c, s, slice_distance, iterations, exit_value, cube, hist)
            last = res
            if res == cur:
                ix, iy, iz = mx, my, mz
                depth[r] += dist
                if depth[r] > dmax[r]:
                    hit = False
                    break
        if not hit:
            continue
        if not cur:
            ix, iy, iz = ix + dist * dx, iy + dist * dy, iz + dist * dz
            depth[r] += dist
        if (not cur) or last != cur:
            _julia_iterate(ix, iy, iz, c, s, slice_distance, iterations, exit_value, cube, hist)
        crossed[r] = 1


# -- height fields (tracer/shapes/height_field.py's walk down the min/max pyramid) ----

@njit(error_model="numpy", inline="always")
def _hf_triangle(ox, oy, oz, dx, dy, dz, px, py, pz, nx, nz, fx, fz, upper, tmin, tmax):
    dot = nx * dx + dy + nz * dz
    if not abs(dot) > 1e-10:      # EPS: almost parallel rays miss
        return INF
    depth = (nx * (px - ox) + (py - oy) + nz * (pz - oz)) / dot
    if not (depth >= tmin and depth <= tmax):
        return INF
    s = ox + depth * dx - fx
    t = oz + depth * dz - fz
    if upper:
        ok = s <= 1.0001 and t <= 1.0001 and s + t >= 0.9999
    else:
        ok = s >= -0.0001 and t >= -0.0001 and s + t <= 1.0001
    return depth if ok else INF


@njit(error_model="numpy", inline="always")
def _hf_walk_ray(ox, oy, oz, dx, dy, dz, tstart, tend, h, h0, nx, nz, lo_all, lo0, hi_all, hi0, offsets, o0,
                 widths, w0, top):
    """The two triangle hits (inf if missed) of the first cell along one ray that has any (grid space).

    The heights are ``h[h0 + z * nx + x]``; level ``k`` of the min/max pyramid is
    ``widths[w0 + k]`` nodes wide and starts ``offsets[o0 + k]`` after ``lo0`` in ``lo_all``
    (``hi0`` in ``hi_all``).
    """
    nz_cells, nx_cells = nz - 1, nx - 1
    adx, adz = abs(dx), abs(dz)
    step = 1e-7 / max(max(adx, adz), 1e-300)
    invx = 1.0 / dx if adx > 0 else INF
    invz = 1.0 / dz if adz > 0 else INF
    vertical = adx < 1e-10 and adz < 1e-10
    level = top
    t = tstart
    for _ in range(100000):
        cx = min(max(np.int64(math.floor(ox + t * dx)), 0), nx_cells - 1)
        cz = min(max(np.int64(math.floor(oz + t * dz)), 0), nz_cells - 1)
        size = np.int64(1) << level
        nxi, nzi = cx >> level, cz >> level
        x0, z0 = float(nxi * size), float(nzi * size)
        x1, z1 = min(x0 + size, nx_cells), min(z0 + size, nz_cells)
        tx = (x1 - ox) * invx if dx > 0 else ((x0 - ox) * invx if dx < 0 else INF)
        tz = (z1 - oz) * invz if dz > 0 else ((z0 - oz) * invz if dz < 0 else INF)
        texit = tend if vertical else min(min(tx, tz), tend)
        ya, yb = oy + t * dy, oy + texit * dy
        ylo, yhi = min(ya, yb), max(ya, yb)
        k = np.int64(offsets[o0 + level]) + nzi * np.int64(widths[w0 + level]) + nxi
        if yhi >= lo_all[lo0 + k] - 1e-9 and ylo <= hi_all[hi0 + k] + 1e-9:
            if level > 0:
                level -= 1
                continue
            row, up = h0 + cz * nx, h0 + (cz + 1) * nx
            y1, y2, y3, y4 = h[row + cx], h[row + cx + 1], h[up + cx], h[up + cx + 1]
            fx, fz = float(cx), float(cz)
            a = _hf_triangle(ox, oy, oz, dx, dy, dz, fx, y1, fz, y1 - y2, y1 - y3, fx, fz, False, tstart, tend)
            b = _hf_triangle(ox, oy, oz, dx, dy, dz, fx + 1, y4, fz + 1, y3 - y4, y2 - y4, fx, fz, True,
                             tstart, tend)
            if a < INF or b < INF:
                return a, b
        t = texit + step
        level = min(level + 1, top)
        if t > tend or vertical:
            break
    return INF, INF


def hf_walk(o, d, tstart, tend, h, lo_all, hi_all, offsets, widths, top, result):
    """The two triangle hits (inf if missed) of the first cell along each ray that has any (grid space)."""
    heights = h.reshape(-1)
    for r in range(o.shape[0]):
        result[r, 0], result[r, 1] = _hf_walk_ray(o[r, 0], o[r, 1], o[r, 2], d[r, 0], d[r, 1], d[r, 2], tstart[r],
                                                  tend[r], heights, 0, h.shape[1], h.shape[0], lo_all, 0, hi_all,
                                                  0, offsets, 0, widths, 0, top)


# -- height fields as rows of the closest-hit loop (tracer/shapes/height_field.py) ---------
# A row of the height fields' table: samples across (x) and along (z), where in ``hf_data``
# the heights, the pyramid's minima and maxima, its levels' offsets and widths and the smooth
# normals start, the top level, the box's floor and ceiling, smooth, the grid scale (3), the
# shape's own transform's inverse and linear part (3 x 3 each, row by row).
HF_FIELDS = 33
HF_TOLERANCE = 1e-6


@njit(error_model="numpy", inline="always")
def _hf_slab(o, d, lo, hi):
    """One axis of the height field's box test, as ``HeightField._box`` takes it: (near, far)."""
    inv = 1.0 / d if d != 0 else (INF if math.copysign(1.0, d) > 0 else -INF)
    if not math.isfinite(inv) or abs(d) < 1e-300:
        inside = o >= lo and o <= hi
        ta, tb = (-INF, INF) if inside else (INF, -INF)
    else:
        ta, tb = (lo - o) * inv, (hi - o) * inv
    if ta != ta or tb != tb:
        return -INF, INF
    return min(ta, tb), max(ta, tb)


@njit(error_model="numpy")
def _hf_first(hf, data, k, ox, oy, oz, dx, dy, dz, tmin, tmax):
    """(t, 0) of height field ``k``'s first crossing in (tmin, tmax), the ray in its object space."""
    sx, sy, sz = hf[k, 12], hf[k, 13], hf[k, 14]
    ox, oy, oz, dx, dy, dz = ox * sx, oy * sy, oz * sz, dx * sx, dy * sy, dz * sz        # into grid space
    nx, nz = np.int64(hf[k, 0]), np.int64(hf[k, 1])
    a0, b0 = _hf_slab(ox, dx, 0.0, nx - 1.0)
    a1, b1 = _hf_slab(oy, dy, hf[k, 8], hf[k, 9])
    a2, b2 = _hf_slab(oz, dz, 0.0, nz - 1.0)
    near = max(max(max(a0, a1), a2), HF_TOLERANCE)
    far = min(min(b0, b1), b2)
    if not far > near:
        return INF, 0
    h0, lo0, hi0, o0, w0, top = (np.int64(hf[k, 2]), np.int64(hf[k, 3]), np.int64(hf[k, 4]), np.int64(hf[k, 5]),
                                 np.int64(hf[k, 6]), np.int64(hf[k, 7]))
    a, b = _hf_walk_ray(ox, oy, oz, dx, dy, dz, near, far, data, h0, nx, nz, data, lo0, data, hi0, data, o0, data, w0,
                        top)
    return _first(min(a, b), 0, max(a, b), 0, tmin, tmax)


@njit(error_model="numpy")
def _hf_normal(hf, data, k, px, py, pz):
    """Height field ``k``'s object-space normal at object point p (``HeightField.local_normal``)."""
    sx, sy, sz = hf[k, 12], hf[k, 13], hf[k, 14]
    nx, nz, h0 = np.int64(hf[k, 0]), np.int64(hf[k, 1]), np.int64(hf[k, 2])
    gx, gz = px * sx, pz * sz
    cx = max(min(np.int64(math.trunc(gx)), nx - 2), 0)
    cz = max(min(np.int64(math.trunc(gz)), nz - 2), 0)
    x, z = gx - cx, gz - cz
    if hf[k, 10] == 0:
        row, up = h0 + cz * nx, h0 + (cz + 1) * nx
        if x + z <= 1.0:
            y1, y2, y3 = data[row + cx], data[row + cx + 1], data[up + cx]
            return (y1 - y2) * sx, 1.0 * sy, (y1 - y3) * sz
        y1, y2, y3 = data[up + cx + 1], data[up + cx], data[row + cx + 1]
        return (y2 - y1) * sx, 1.0 * sy, (y3 - y1) * sz
    # smooth: the corner normals into the parent's frame, normalised, blended, and back
    n0 = np.int64(hf[k, 11])
    a0, a1, a2 = _hf_corner(hf, data, k, n0 + 3 * (cz * nx + cx), sx, sy, sz)
    b0, b1, b2 = _hf_corner(hf, data, k, n0 + 3 * (cz * nx + cx + 1), sx, sy, sz)
    c0, c1, c2 = _hf_corner(hf, data, k, n0 + 3 * ((cz + 1) * nx + cx), sx, sy, sz)
    d0, d1, d2 = _hf_corner(hf, data, k, n0 + 3 * ((cz + 1) * nx + cx + 1), sx, sy, sz)
    u, v = 1.0 - x, 1.0 - z
    wx = v * (u * a0 + x * b0) + z * (u * c0 + x * d0)
    wy = v * (u * a1 + x * b1) + z * (u * c1 + x * d1)
    wz = v * (u * a2 + x * b2) + z * (u * c2 + x * d2)
    return (wx * hf[k, 24] + wy * hf[k, 27] + wz * hf[k, 30],
            wx * hf[k, 25] + wy * hf[k, 28] + wz * hf[k, 31],
            wx * hf[k, 26] + wy * hf[k, 29] + wz * hf[k, 32])


@njit(error_model="numpy", inline="always")
def _hf_corner(hf, data, k, q, sx, sy, sz):
    """A smooth height field's stored normal at ``data[q:q + 3]``, scaled out of grid space, carried by
    the inverse transpose of the shape's own transform and normalised."""
    ax, ay, az = data[q] * sx, data[q + 1] * sy, data[q + 2] * sz
    mx = ax * hf[k, 15] + ay * hf[k, 18] + az * hf[k, 21]
    my = ax * hf[k, 16] + ay * hf[k, 19] + az * hf[k, 22]
    mz = ax * hf[k, 17] + ay * hf[k, 20] + az * hf[k, 23]
    length = math.sqrt(mx * mx + my * my + mz * mz)
    if length > 0:
        return mx / length, my / length, mz / length
    return mx, my, mz
