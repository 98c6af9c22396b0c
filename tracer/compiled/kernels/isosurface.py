"""The isosurface root search: POV-Ray's recursive halving of the span inside the container, and normals by differences."""

import math

import numpy as np

from ..layout import CONTAINER, INF, ISO, ISO_CROSSINGS, ISO_PIECES, MAX_PIECES
from ..jit import kernel
from .function_vm import run_program, run_program_inlined


@kernel(inline=True)
def _iso_f(iso, k, code, constants, x, y, z, scratch, values, table):
    return run_program(code, constants, np.int64(iso[k, ISO.FIRST]), np.int64(iso[k, ISO.LENGTH]), x, y, z, scratch,
                     values, table)


@kernel(inline=True)
def _container_span(iso, k, ox, oy, oz, dx, dy, dz):
    """(t enter clamped to 0, t exit, enter face (-1 when the ray starts inside), exit face); inf: none."""
    if iso[k, ISO.SPHERE_CONTAINER] == 1:
        length = math.sqrt(dx * dx + dy * dy + dz * dz)
        safe = length if length > 0 else 1.0
        ux, uy, uz = dx / safe, dy / safe, dz / safe
        cx, cy, cz = ox - iso[k, ISO.CENTER], oy - iso[k, ISO.CENTER + 1], oz - iso[k, ISO.CENTER + 2]
        b = cx * ux + cy * uy + cz * uz
        c = cx * cx + cy * cy + cz * cz - iso[k, ISO.RADIUS] ** 2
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
        lo, hi = iso[k, ISO.LO + a], iso[k, ISO.HI + a]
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


@kernel(inline=True)
def _iso_g(iso, k, code, constants, ox, oy, oz, dx, dy, dz, t, scratch, values, table):
    """f - threshold at ray parameter ``t``."""
    return _iso_f(iso, k, code, constants, ox + t * dx, oy + t * dy, oz + t * dz, scratch, values,
                  table) - iso[k, ISO.THRESHOLD]


@kernel
def _iso_root(iso, k, code, constants, ox, oy, oz, dx, dy, dz, t1, t2, sign, scratch, values, table,
              gradient):
    """POV-Ray's recursive halving on (t1, t2), left half first: (found, t).  An open surface
    seen from its positive side at t1 is searched with the sign flipped (for this search only)."""
    acc, mg = iso[k, ISO.ACCURACY], iso[k, ISO.MAX_GRADIENT]
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    f1 = sign * _iso_g(iso, k, code, constants, ox, oy, oz, dx, dy, dz, t1, scratch, values, table)
    if iso[k, ISO.OPEN] != 0 and f1 < 0:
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
            fm = sign * (run_program_inlined(code, constants, np.int64(iso[k, ISO.FIRST]), np.int64(iso[k, ISO.LENGTH]), ox + tm * dx,
                                           oy + tm * dy, oz + tm * dz, scratch, values, table) - iso[k, ISO.THRESHOLD])
            j = ISO_PIECES + 5 * sp
            scratch[j], scratch[j + 1], scratch[j + 2], scratch[j + 3], scratch[j + 4] = tm, fm, tb, fb, half
            scratch[j + 5], scratch[j + 6], scratch[j + 7], scratch[j + 8], scratch[j + 9] = ta, fa, tm, fm, half
            sp += 2
    return False, INF


@kernel(inline=True)
def _iso_push(scratch, n, t, part):
    scratch[ISO_CROSSINGS + 2 * n], scratch[ISO_CROSSINGS + 2 * n + 1] = t, part
    return n + 1


@kernel
def iso_search(iso, k, code, constants, ox, oy, oz, dx, dy, dz, solid, scratch, values, table, gradient):
    """An isosurface's crossings into ``scratch`` (unsorted), as ``Isosurface._search`` finds them:
    (how many, whether the ray starts inside).

    The container's walls where the inside shows and up to max_trace roots;
    for CSG (``solid``) the solid is also closed where the ray leaves the container.
    """
    t1, t2, face1, face2 = _container_span(iso, k, ox, oy, oz, dx, dy, dz)
    if not t1 < INF:
        return 0, False
    acc, mg, max_trace, is_open = iso[k, ISO.ACCURACY], iso[k, ISO.MAX_GRADIENT], np.int64(iso[k, ISO.MAX_TRACE]), iso[k, ISO.OPEN] != 0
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


@kernel
def iso_first(iso, k, code, constants, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch, values, table,
               gradient):
    """(t, part) of an isosurface's first crossing in (tmin, tmax) (``Isosurface.crossings``)."""
    n, _ = iso_search(iso, k, code, constants, ox, oy, oz, dx, dy, dz, False, scratch, values, table, gradient)
    best, part = INF, 0
    for j in range(n):
        t = scratch[ISO_CROSSINGS + 2 * j]
        if t > tmin and t < tmax and t < best:
            best, part = t, np.int64(scratch[ISO_CROSSINGS + 2 * j + 1])
    return best, part


@kernel
def iso_normal(iso, k, code, constants, px, py, pz, part, scratch, values, table):
    """The unit normal at a local point: the function's gradient by differences, or a wall's."""
    if part >= CONTAINER:
        face = part - CONTAINER
        if iso[k, ISO.SPHERE_CONTAINER] == 1:
            r = iso[k, ISO.RADIUS]
            return (px - iso[k, ISO.CENTER]) / r, (py - iso[k, ISO.CENTER + 1]) / r, (pz - iso[k, ISO.CENTER + 2]) / r
        face = min(max(face, 0), 5)
        s = 1.0 if face % 2 == 1 else -1.0
        axis = face // 2
        return (s if axis == 0 else 0.0), (s if axis == 1 else 0.0), (s if axis == 2 else 0.0)
    e = iso[k, ISO.ACCURACY]
    if iso[k, ISO.NORMAL_METHOD] == 1:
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


def iso_advance(stack, sp, found, result, length, accuracy, max_gradient, robust,
                pending, waiting, fm, verdict, out_rows, out_t, info):
    """Run each ray's halving search until it needs the function at a new midpoint, or (``robust``)
    the range test's verdict on a piece.

    Per ray, POV-Ray's recursive halving kept as a stack of pieces (t_a, h(t_a),
    t_b, h(t_b), length): first finish what the ray waited for (``waiting`` 1:
    push the two halves of the piece in ``pending`` now that its midpoint's
    value ``fm`` is known; 2: act on the range test's ``verdict`` on it); then
    pop pieces.  A piece shorter than the accuracy is a root when its far end is
    below zero (the search ends) and is dropped otherwise; a longer one is split
    unless max_gradient rules it out (h(a) + h(b) >= max_gradient |D| L), or,
    ``robust``, unless the function's range over it excludes the threshold:
    the robust search asks that verdict of every piece it pops (its caller
    computes it by interval arithmetic).  A ray that needs a value or a verdict
    goes to ``out_rows`` (a midpoint at ``out_t``; the piece asked about is
    ``pending``'s row) and waits.  Writes (number waiting, the steepest slope
    seen) to ``info``.
    """
    count = 0
    steepest = info[1]
    for r in range(sp.shape[0]):
        if found[r] != 0:
            continue
        ta, fa, tb, fb, L = pending[r, 0], pending[r, 1], pending[r, 2], pending[r, 3], pending[r, 4]
        asked = waiting[r]
        waiting[r] = 0
        if asked == 1:
            half, tm, f_m = L, pending[r, 5], fm[r]
            top = sp[r]
            stack[r, top, 0], stack[r, top, 1], stack[r, top, 2] = tm, f_m, tb
            stack[r, top, 3], stack[r, top, 4] = fb, half
            stack[r, top + 1, 0], stack[r, top + 1, 1], stack[r, top + 1, 2] = ta, fa, tm
            stack[r, top + 1, 3], stack[r, top + 1, 4] = f_m, half
            sp[r] = top + 2
        elif asked == 2:
            if L < accuracy:
                if fb < 0:
                    found[r] = 1
                    result[r] = tb
                    continue
            elif verdict[r] != 0:
                pending[r, 4] = L / 2
                pending[r, 5] = ta + L / 2
                waiting[r] = 1
                out_rows[count] = r
                out_t[count] = pending[r, 5]
                count += 1
                continue
        while sp[r] > 0:
            sp[r] -= 1
            top = sp[r]
            ta, fa, tb, fb, L = stack[r, top, 0], stack[r, top, 1], stack[r, top, 2], stack[r, top, 3], stack[r, top, 4]
            slope = abs(fb - fa) / (length[r] * L)
            if math.isfinite(slope) and slope > steepest:
                steepest = slope
            if robust != 0:
                pending[r, 0], pending[r, 1], pending[r, 2], pending[r, 3], pending[r, 4] = ta, fa, tb, fb, L
                waiting[r] = 2
                out_rows[count] = r
                out_t[count] = tb
                count += 1
                break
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
