"""The parametric surface's search, as POV-Ray 3.7 traces it (fpmetric.cpp).

The surface is P(u, v) = (x(u, v), y(u, v), z(u, v)) over a rectangle.  A ray
(in the shape's space, its direction as the world's carries it, so t is the
world's) is first cut by the container, a box or a sphere: [t_enter, t_exit],
t_enter moved 4 accuracy on.  Then a stack of (u, v) pieces, the whole
rectangle first: for each piece every function is bounded over it (from its
values at the corners, the bound widened by max_gradient: ``_bounds``), and
the three slabs those bounds make are cut by the ray; a piece whose slabs
miss each other, the container's span or the nearest hit found so far is
dropped.  A piece is split in two across its longer side (the lower half
searched first) until its longer side, or the longest slab chord, is shorter
than the accuracy: then the entry into its last non-parallel slab is a hit
if it lies beyond t_enter, and the nearest such is the one crossing.  The
surface has no inside.

Which piece a hit came from is its ``path``: 1, then one bit per split (0 the
lower half), as POV-Ray numbers its precomputed sectors; the normal is
(P(u + a, v) - P(u, v)) x (P(u, v + a) - P(u, v)) at the piece's lower corner,
found again from the path.
"""

import math

import numpy as np

from ..layout import BOUND_HUGE, INF, ISO_PIECES, MAX_PIECES, PARAMETRIC_RECORD as REC, SCRATCH
from ..jit import kernel
from .function_vm import run_program
from ...shapes.base import more

EPSILON = 1e-10             # POV-Ray's EPSILON: a direction this small is parallel
DEPTH_TOLERANCE = 1e-6      # boxes.cpp: a box behind the ray
CLOSE_TOLERANCE = 1e-6      # boxes.cpp: faces crossed at nearly the same depth
# a piece's path is kept exactly in a double (53 bits): no deeper splits (POV-Ray's stack holds 32)
MAX_PATH = 2.0 ** 52
PIECE = 5                   # a piece on the stack in ``scratch``: u low, u high, v low, v high, path


@kernel(inline=True)
def _value(par, i, axis, code, constants, u, v, scratch, values, table):
    """Function ``axis`` (0 x, 1 y, 2 z) of parametric row ``i`` at (u, v)."""
    first = int(more(par, i, REC.FIRST + axis))
    count = int(more(par, i, REC.LENGTH + axis))
    return run_program(code, constants, first, count, u, v, 0.0, scratch, values, table)


@kernel(inline=True)
def _widened(dx, a, b, max_gradient):
    """(low, high) of a function along an edge of length ``dx`` with end values a and b: their range
    widened by what max_gradient allows beyond it (fpmetric.cpp's ``Interval``)."""
    dy = abs(a - b)
    ofs = max_gradient * (dx - dy / max_gradient) / 2
    if ofs < 0:
        ofs = 0.0
    return min(a, b) - ofs, max(a, b) + ofs


@kernel
def _bounds(par, i, axis, code, constants, u0, v0, u1, v1, accuracy, max_gradient, scratch, values, table):
    """(low, high) bound of function ``axis`` over the piece [u0, u1] x [v0, v1]: from the four corners
    (less the accuracy, as POV-Ray passes it as the threshold), each edge along v widened, then the
    two edges' bounds widened along u."""
    f00 = _value(par, i, axis, code, constants, u0, v0, scratch, values, table) - accuracy
    f01 = _value(par, i, axis, code, constants, u0, v1, scratch, values, table) - accuracy
    f10 = _value(par, i, axis, code, constants, u1, v0, scratch, values, table) - accuracy
    f11 = _value(par, i, axis, code, constants, u1, v1, scratch, values, table) - accuracy
    lo0, hi0 = _widened(v1 - v0, f00, f01, max_gradient)
    lo1, hi1 = _widened(v1 - v0, f10, f11, max_gradient)
    _, high = _widened(u1 - u0, hi0, hi1, max_gradient)
    low, _ = _widened(u1 - u0, lo0, lo1, max_gradient)
    return low, high


@kernel
def _box_span(lx, ly, lz, hx, hy, hz, ox, oy, oz, dx, dy, dz):
    """(found, depth in, depth out) of the ray with the container box, as boxes.cpp's ``Intersect``
    cuts it: depths from 0 on, faces crossed within CLOSE_TOLERANCE of the last not moving them."""
    tmin, tmax = 0.0, BOUND_HUGE
    for a in range(3):
        o = ox if a == 0 else (oy if a == 1 else oz)
        d = dx if a == 0 else (dy if a == 1 else dz)
        lo = lx if a == 0 else (ly if a == 1 else lz)
        hi = hx if a == 0 else (hy if a == 1 else hz)
        close = 0.0 if a == 0 else CLOSE_TOLERANCE
        if d < -EPSILON or d > EPSILON:
            far, near = (lo, hi) if d < 0 else (hi, lo)
            t = (far - o) / d
            if t < tmin:
                return False, 0.0, 0.0
            if t <= tmax - close:
                tmax = t
            t = (near - o) / d
            if t >= tmin + close:
                if t > tmax:
                    return False, 0.0, 0.0
                tmin = t
        elif o < lo or o > hi:
            return False, 0.0, 0.0
    if tmax < DEPTH_TOLERANCE:
        return False, 0.0, 0.0
    return True, tmin, tmax


@kernel
def _sphere_span(cx, cy, cz, radius, ox, oy, oz, dx, dy, dz):
    """(found, depth in, depth out) of the ray with the container sphere, as spheres.cpp's
    ``Intersect`` on the unit direction, the depths scaled back (the near one may be negative)."""
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    ux, uy, uz = dx / length, dy / length, dz / length
    px, py, pz = cx - ox, cy - oy, cz - oz
    oc2 = px * px + py * py + pz * pz
    closest = px * ux + py * uy + pz * uz
    r2 = radius * radius
    if oc2 >= r2 and closest < EPSILON:
        return False, 0.0, 0.0
    half2 = r2 - oc2 + closest * closest
    if not half2 > EPSILON:
        return False, 0.0, 0.0
    half = math.sqrt(half2)
    return True, (closest - half) / length, (closest + half) / length


@kernel
def _slab(low, high, o, d):
    """(entry, exit) depths of the ray through the slab low <= coordinate <= high."""
    a, b = (high - o) / d, (low - o) / d
    return (a, b) if a <= b else (b, a)


@kernel
def parametric_search(par, i, code, constants, ox, oy, oz, dx, dy, dz, scratch, values, table):
    """(t, path) of the ray's one crossing with parametric row ``i`` (the ray in its space): t is
    inf when there is none; it may lie behind the origin (a sphere container around it), as
    POV-Ray reports it."""
    if more(par, i, REC.SPHERE_CONTAINER) != 0:
        found, depth1, depth2 = _sphere_span(more(par, i, REC.CENTER), more(par, i, REC.CENTER + 1),
                                             more(par, i, REC.CENTER + 2), more(par, i, REC.RADIUS),
                                             ox, oy, oz, dx, dy, dz)
    else:
        found, depth1, depth2 = _box_span(more(par, i, REC.LO), more(par, i, REC.LO + 1), more(par, i, REC.LO + 2),
                                          more(par, i, REC.HI), more(par, i, REC.HI + 1), more(par, i, REC.HI + 2),
                                          ox, oy, oz, dx, dy, dz)
    if not found:
        return INF, 0
    accuracy, max_gradient = more(par, i, REC.ACCURACY), more(par, i, REC.MAX_GRADIENT)
    if depth1 == depth2:
        depth1 = 0.0
    depth1 += 4 * accuracy
    if depth1 > depth2:
        return INF, 0
    sectors = int(more(par, i, REC.SECTORS))
    b = ISO_PIECES
    scratch[b], scratch[b + 1] = more(par, i, REC.U_MIN), more(par, i, REC.U_MAX)
    scratch[b + 2], scratch[b + 3], scratch[b + 4] = more(par, i, REC.V_MIN), more(par, i, REC.V_MAX), 1.0
    top = 0
    result, result_path = INF, 0.0
    potential = 0.0
    while top >= 0:
        j = ISO_PIECES + PIECE * top
        u0, u1, v0, v1, path = scratch[j], scratch[j + 1], scratch[j + 2], scratch[j + 3], scratch[j + 4]
        side, split_v = u1 - u0, False
        if v1 - v0 > side:
            side, split_v = v1 - v0, True
        sector = int(path) if path < sectors else -1
        chord = 0.0
        dropped = False
        enter_x, leave_x, enter_y, leave_y = 0.0, 0.0, 0.0, 0.0
        parallel_x, parallel_y = False, False
        for axis in range(3):
            o = ox if axis == 0 else (oy if axis == 1 else oz)
            d = dx if axis == 0 else (dy if axis == 1 else dz)
            start = more(par, i, REC.PRECOMPUTED + axis) if sector >= 0 else -1.0
            if start >= 0:
                low = more(par, i, int(start) + sector)
                high = more(par, i, int(start) + sectors + sector)
            else:
                low, high = _bounds(par, i, axis, code, constants, u0, v0, u1, v1, accuracy, max_gradient,
                                    scratch, values, table)
            if abs(d) < EPSILON:
                if axis == 0:
                    parallel_x = True
                elif axis == 1:
                    parallel_y = True
                if high < o or low > o:
                    dropped = True
                    break
                continue
            enter, leave = _slab(low, high, o, d)
            if enter > depth2 or leave < depth1:
                dropped = True
                break
            potential = enter
            if potential > result:
                dropped = True
                break
            if axis >= 1 and not parallel_x and (enter > leave_x or leave < enter_x):
                dropped = True
                break
            if axis == 2 and not parallel_y and (enter > leave_y or leave < enter_y):
                dropped = True
                break
            if leave - enter > chord:
                chord = leave - enter
            if axis == 0:
                enter_x, leave_x = enter, leave
            elif axis == 1:
                enter_y, leave_y = enter, leave
        if dropped:
            top -= 1
            continue
        if side > chord:
            side = chord
        if side < accuracy or path * 2 >= MAX_PATH or top + 1 >= MAX_PIECES:
            if result > potential and potential > depth1:
                result, result_path = potential, path
            top -= 1
            continue
        # the upper half stays in this slot, the lower half goes on top (searched first)
        k = ISO_PIECES + PIECE * (top + 1)
        scratch[k], scratch[k + 1], scratch[k + 2], scratch[k + 3], scratch[k + 4] = u0, u1, v0, v1, 2 * path
        scratch[j + 4] = 2 * path + 1
        if split_v:
            middle = (v1 + v0) / 2.0
            scratch[k + 3] = middle
            scratch[j + 2] = middle
        else:
            middle = (u1 + u0) / 2.0
            scratch[k + 1] = middle
            scratch[j] = middle
        top += 1
    if result < depth2:
        return result, int(result_path)
    return INF, 0


@kernel
def path_piece(par, i, path):
    """(u low, u high, v low, v high) of the piece ``path`` names: the splits the search made, again."""
    u0, u1 = more(par, i, REC.U_MIN), more(par, i, REC.U_MAX)
    v0, v1 = more(par, i, REC.V_MIN), more(par, i, REC.V_MAX)
    depth = 0
    while (path >> (depth + 1)) > 0:
        depth += 1
    for k in range(depth - 1, -1, -1):
        upper = (path >> k) & 1
        if v1 - v0 > u1 - u0:
            middle = (v1 + v0) / 2.0
            if upper:
                v0 = middle
            else:
                v1 = middle
        else:
            middle = (u1 + u0) / 2.0
            if upper:
                u0 = middle
            else:
                u1 = middle
    return u0, u1, v0, v1


@kernel
def parametric_normal(par, i, code, constants, path, scratch, values, table):
    """The (unnormalised) normal in the shape's space at the hit of piece ``path``: the cross product
    of the surface's forward differences along u and along v, one accuracy long."""
    u, _, v, _ = path_piece(par, i, path)
    a = more(par, i, REC.ACCURACY)
    px = _value(par, i, 0, code, constants, u, v, scratch, values, table)
    py = _value(par, i, 1, code, constants, u, v, scratch, values, table)
    pz = _value(par, i, 2, code, constants, u, v, scratch, values, table)
    rux = _value(par, i, 0, code, constants, u + a, v, scratch, values, table) - px
    ruy = _value(par, i, 1, code, constants, u + a, v, scratch, values, table) - py
    ruz = _value(par, i, 2, code, constants, u + a, v, scratch, values, table) - pz
    rvx = _value(par, i, 0, code, constants, u, v + a, scratch, values, table) - px
    rvy = _value(par, i, 1, code, constants, u, v + a, scratch, values, table) - py
    rvz = _value(par, i, 2, code, constants, u, v + a, scratch, values, table) - pz
    return ruy * rvz - ruz * rvy, ruz * rvx - rux * rvz, rux * rvy - ruy * rvx


@kernel
def precompute(par, i, code, constants, scratch, values, table):
    """Fill parametric row ``i``'s precompute tables (POV-Ray's ``Precompute_Parametric_Values``): the
    bounds of each precomputed function over every sector down to depth levels, the last level's
    from the function, each parent's the union of its two children's."""
    accuracy, max_gradient = more(par, i, REC.ACCURACY), more(par, i, REC.MAX_GRADIENT)
    sectors = int(more(par, i, REC.SECTORS))
    leaves = sectors // 2
    first, width = int(par[i, par.shape[1] - 1]), par.shape[1]      # the record's first row (MORE)
    for node in range(sectors - 1, 0, -1):
        if node >= leaves:
            u0, u1, v0, v1 = path_piece(par, i, node)
        for axis in range(3):
            start = int(more(par, i, REC.PRECOMPUTED + axis))
            if start < 0:
                continue
            if node >= leaves:
                low, high = _bounds(par, i, axis, code, constants, u0, v0, u1, v1, accuracy, max_gradient,
                                    scratch, values, table)
            else:
                low = min(more(par, i, start + 2 * node), more(par, i, start + 2 * node + 1))
                high = max(more(par, i, start + sectors + 2 * node), more(par, i, start + sectors + 2 * node + 1))
            at = start + node
            par[first + at // width, at % width] = low
            at = start + sectors + node
            par[first + at // width, at % width] = high


# -- over arrays of rays, for the numpy path (tracer/shapes/parametric.py) --------------------------

def parametric_hits(par, code, constants, values, table, o, d, out_t, out_path):
    """``parametric_search`` of the one parametric in ``par`` (row 0) for each ray (its space)."""
    scratch = np.empty(SCRATCH)
    for r in range(o.shape[0]):
        out_t[r], out_path[r] = parametric_search(par, 0, code, constants, o[r, 0], o[r, 1], o[r, 2],
                                                  d[r, 0], d[r, 1], d[r, 2], scratch, values, table)


def parametric_normals(par, code, constants, values, table, path, out):
    """``parametric_normal`` of the one parametric in ``par`` (row 0) at each hit's piece."""
    scratch = np.empty(SCRATCH)
    for r in range(path.shape[0]):
        out[r, 0], out[r, 1], out[r, 2] = parametric_normal(par, 0, code, constants, path[r], scratch, values, table)


def parametric_precompute(par, code, constants, values, table):
    """``precompute`` the tables of the one parametric in ``par`` (row 0), in place."""
    scratch = np.empty(SCRATCH)
    precompute(par, 0, code, constants, scratch, values, table)
