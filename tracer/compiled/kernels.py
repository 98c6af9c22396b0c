"""Closest-hit and shadow queries over flat primitives, one ray at a time, compiled.

The numpy tracer answers a batch of rays one array operation at a time; that
is clear, and fast for big batches, but every operation walks the whole batch
again.  For the common primitives (spheres, boxes, planes, cones, cylinders,
discs) placed by unions, these kernels do the same work ray by ray in
compiled code: carry the ray into the primitive's space by its inverse
transform, solve, keep the nearest crossing in (tmin, tmax).  A bounding
volume hierarchy over the primitives' world boxes is walked with a stack,
nearer child first; a shadow query stops at the first blocker.

The formulas are the numpy shapes' own (``tracer/shapes``), in the same
order, so both paths give the same crossings.  This module is compiled ahead
of time by ``tracer/compiled/build.py`` (numba's AOT compiler); the tracer
never imports it directly, only the compiled extension.
"""
import math

import numpy as np
from numba import njit

SPHERE, BOX, PLANE, CONE, DISC = 0, 1, 2, 3, 4
INF = math.inf


@njit
def _sphere(ox, oy, oz, dx, dy, dz, tmin, tmax):
    a = dx * dx + dy * dy + dz * dz
    b = ox * dx + oy * dy + oz * dz
    c = ox * ox + oy * oy + oz * oz - 1.0
    disc = b * b - a * c
    if not disc > 0:
        return INF, 0
    root = math.sqrt(disc)
    q = -(b + math.copysign(root, b))
    t0 = q / a
    t1 = c / q if q != 0 else 0.0
    lo, hi = min(t0, t1), max(t0, t1)
    if lo > tmin and lo < tmax:
        return lo, 0
    if hi > tmin and hi < tmax:
        return hi, 0
    return INF, 0


@njit
def _box(ox, oy, oz, dx, dy, dz, par, tmin, tmax):
    t0, t1 = -INF, INF
    p0, p1 = 0, 0
    for k in range(3):
        if k == 0:
            ok, dk = ox, dx
        elif k == 1:
            ok, dk = oy, dy
        else:
            ok, dk = oz, dz
        lo, hi = par[k], par[3 + k]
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
        return INF, 0
    if t0 > tmin and t0 < tmax:
        return t0, p0
    if t1 > tmin and t1 < tmax:
        return t1, p1
    return INF, 0


@njit
def _plane(ox, oy, oz, dx, dy, dz, par, tmin, tmax):
    dn = dx * par[0] + dy * par[1] + dz * par[2]
    if dn == 0:
        return INF, 0
    height = ox * par[0] + oy * par[1] + oz * par[2] - par[3]
    t = -height / dn
    if t > tmin and t < tmax and t < INF:
        return t, 0
    return INF, 0


@njit
def _cone(ox, oy, oz, dx, dy, dz, par, tmin, tmax):
    r0, r1, length, is_open = par[0], par[1], par[2], par[3]
    k = (r1 - r0) / length
    rz0 = r0 + k * oz
    a = dx * dx + dy * dy - (k * dz) * (k * dz)
    b = ox * dx + oy * dy - k * dz * rz0
    c = ox * ox + oy * oy - rz0 * rz0
    disc = b * b - a * c
    best, part = INF, 0
    # the candidates in the numpy shape's column order; the first of equal ones wins
    if disc >= 0 and a != 0:
        root = math.sqrt(disc)
        for s in ((-b - root) / a, (-b + root) / a):
            z = oz + s * dz
            r = r0 + k * z
            if (math.isfinite(s) and z >= 0 and z <= length and r >= 0
                    and s > tmin and s < tmax and s < best):
                best, part = s, 0
    if is_open == 0:
        for cap in range(2):
            z_cap = 0.0 if cap == 0 else length
            radius = r0 if cap == 0 else r1
            if dz == 0:
                continue
            s = (z_cap - oz) / dz
            x = ox + s * dx
            y = oy + s * dy
            if (math.isfinite(s) and x * x + y * y <= radius * radius and radius > 0
                    and s > tmin and s < tmax and s < best):
                best, part = s, 1 + cap
    return best, part


@njit
def _disc(ox, oy, oz, dx, dy, dz, par, tmin, tmax):
    if dz == 0:
        return INF, 0
    t = -oz / dz
    x = ox + t * dx
    y = oy + t * dy
    r2 = x * x + y * y
    if (math.isfinite(t) and r2 <= par[0] * par[0] and r2 >= par[1] * par[1]
            and t > tmin and t < tmax):
        return t, 0
    return INF, 0


@njit
def _local_ray(inv, i, ox, oy, oz, dx, dy, dz):
    lox = inv[i, 0, 0] * ox + inv[i, 0, 1] * oy + inv[i, 0, 2] * oz + inv[i, 0, 3]
    loy = inv[i, 1, 0] * ox + inv[i, 1, 1] * oy + inv[i, 1, 2] * oz + inv[i, 1, 3]
    loz = inv[i, 2, 0] * ox + inv[i, 2, 1] * oy + inv[i, 2, 2] * oz + inv[i, 2, 3]
    ldx = inv[i, 0, 0] * dx + inv[i, 0, 1] * dy + inv[i, 0, 2] * dz
    ldy = inv[i, 1, 0] * dx + inv[i, 1, 1] * dy + inv[i, 1, 2] * dz
    ldz = inv[i, 2, 0] * dx + inv[i, 2, 1] * dy + inv[i, 2, 2] * dz
    return lox, loy, loz, ldx, ldy, ldz


@njit
def _primitive(kind, inv, par, i, ox, oy, oz, dx, dy, dz, tmin, tmax):
    """(t, part) of the first crossing of primitive ``i`` in (tmin, tmax); inf when none."""
    lox, loy, loz, ldx, ldy, ldz = _local_ray(inv, i, ox, oy, oz, dx, dy, dz)
    kd = kind[i]
    if kd == SPHERE:
        return _sphere(lox, loy, loz, ldx, ldy, ldz, tmin, tmax)
    if kd == BOX:
        return _box(lox, loy, loz, ldx, ldy, ldz, par[i], tmin, tmax)
    if kd == PLANE:
        return _plane(lox, loy, loz, ldx, ldy, ldz, par[i], tmin, tmax)
    if kd == CONE:
        return _cone(lox, loy, loz, ldx, ldy, ldz, par[i], tmin, tmax)
    return _disc(lox, loy, loz, ldx, ldy, ldz, par[i], tmin, tmax)


@njit
def _local_normal(kind, par, i, px, py, pz, part):
    kd = kind[i]
    if kd == SPHERE:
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
    return 0.0, 0.0, 1.0


@njit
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


@njit
def _trace_one(r, o, d, tmin, tmax, casters, first, kind, inv, par, casts, unbounded,
               node_lo, node_hi, node_left, node_right, node_first, node_count, node_axis, order,
               stack):
    """Nearest (t, primitive, part) of ray ``r``.

    ``casters``: only primitives that cast shadows count; ``first``: the
    first one found will do (a shadow ray needs no more).
    """
    ox, oy, oz = o[r, 0], o[r, 1], o[r, 2]
    dx, dy, dz = d[r, 0], d[r, 1], d[r, 2]
    best, prim, part = tmax, -1, 0
    for u in range(unbounded.shape[0]):
        i = unbounded[u]
        if casters and casts[i] == 0:
            continue
        t, p = _primitive(kind, inv, par, i, ox, oy, oz, dx, dy, dz, tmin, best)
        if t < best:
            best, prim, part = t, i, p
            if first:
                return best, prim, part
    if node_lo.shape[0] == 0:
        return best, prim, part
    ix = 1.0 / dx if dx != 0 else math.copysign(INF, dx)
    iy = 1.0 / dy if dy != 0 else math.copysign(INF, dy)
    iz = 1.0 / dz if dz != 0 else math.copysign(INF, dz)
    top = 0
    stack[0] = 0
    top = 1
    while top > 0:
        top -= 1
        j = stack[top]
        enter, leave = _slab(ox, oy, oz, ix, iy, iz, node_lo, node_hi, j)
        if not (enter <= leave and leave > tmin and enter < best):
            continue
        if node_count[j] > 0:
            for q in range(node_first[j], node_first[j] + node_count[j]):
                i = order[q]
                if casters and casts[i] == 0:
                    continue
                t, p = _primitive(kind, inv, par, i, ox, oy, oz, dx, dy, dz, tmin, best)
                if t < best:
                    best, prim, part = t, i, p
                    if first:
                        return best, prim, part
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
    return best, prim, part


def closest(o, d, tmin, tmax, mode, kind, inv, par, casts, unbounded,
            node_lo, node_hi, node_left, node_right, node_first, node_count, node_axis, order,
            out_t, out_prim, out_normal):
    """Fill ``out_t`` (inf: no hit), ``out_prim`` (-1) and world ``out_normal`` per ray.

    ``mode`` 0: every primitive, the nearest hit with its normal; 1: shadow
    casters only, the first blocker found (any hit); 2: shadow casters only,
    the nearest (for transparent blockers), no normal.
    """
    stack = np.empty(128, np.int64)
    for r in range(o.shape[0]):
        t, i, part = _trace_one(r, o, d, tmin[r], tmax[r], mode != 0, mode == 1, kind, inv, par, casts,
                                unbounded, node_lo, node_hi, node_left, node_right, node_first,
                                node_count, node_axis, order, stack)
        if i < 0:
            out_t[r] = INF
            out_prim[r] = -1
            continue
        out_t[r] = t
        out_prim[r] = i
        if mode != 0:
            continue
        lox, loy, loz, ldx, ldy, ldz = _local_ray(inv, i, o[r, 0], o[r, 1], o[r, 2],
                                                  d[r, 0], d[r, 1], d[r, 2])
        nx, ny, nz = _local_normal(kind, par, i, lox + t * ldx, loy + t * ldy, loz + t * ldz, part)
        # object normal to world: the inverse transpose
        for k in range(3):
            out_normal[r, k] = inv[i, 0, k] * nx + inv[i, 1, k] * ny + inv[i, 2, k] * nz


# -- solid noise (tracer/noise.py's lattice sum, point by point) ------------------

@njit
def _cell(c):
    """Cell index (wrapped to 4096) and fraction of one coordinate."""
    n = math.trunc(c) if c >= 0 else math.trunc(c - (1.0 - 1e-10))
    return (np.int64(n) + 10000) & 0xFFF, c - n


@njit
def _smooth(u):
    return u * u * (3.0 - 2.0 * u)


def lattice_sum(x, y, z, offset, values, h, out):
    """The blended lattice noise sum at points (x, y, z) into ``out``."""
    for i in range(x.shape[0]):
        ix, fx = _cell(x[i])
        iy, fy = _cell(y[i])
        iz, fz = _cell(z[i])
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
        out[i] = total
