"""julia_fractal { <c> quaternion|hypercomplex sqr|cube ... }: a 3D slice of a 4D Julia set.

A point (x, y, z) of object space is the 4D point (x, y, z, w) on the slice
hyperplane  slice . (x, y, z, w) = distance  (default w = 0); it is in the
set when the iteration q -> f(q) + c stays within the escape radius for
max_iteration steps.

POV-Ray's search, as kernel code one ray at a time (:func:`march`): the ray
(direction normalised in object space) is clipped to the bounding sphere;
from its entry it advances by a distance estimate (at least ``precision``,
which is 1 / precision-keyword) until the inside/outside state changes,
then halves the last step until it is shorter than 1e-7, keeping the end
on the starting side.  Only that one crossing is reported (POV-Ray's too),
so CSG of a fractal is decided by point-inside tests (``tracer/point_csg.py``),
never by interval lists.  The normal is computed from the iteration history
of a point (the point the search ends on is inside, so its history is whole).

Algebras and functions: quaternion sqr and cube, hypercomplex sqr.
A fractal is a primitive: the flat table's rows, the batch path and the CSG
point tests all run these kernels (``tests/oracles/julia.py`` keeps the numpy
reading they replaced, as an oracle).
"""
from __future__ import annotations

import math

import numpy as np

from .. import compiled
from ..compiled.jit import kernel
from .base import INF, Primitive, more

TOLERANCE = 1e-7
EPSILON = 1e-10

SUPPORTED = {("quaternion", "sqr"), ("quaternion", "cube"), ("hypercomplex", "sqr")}
FUNCTIONS = ("sqr", "cube", "exp", "reciprocal", "sin", "asin", "sinh", "asinh", "cos", "acos",
             "cosh", "acosh", "tan", "atan", "tanh", "atanh", "ln", "pwr")
QUATERNION_SQR, QUATERNION_CUBE, HYPERCOMPLEX_SQR = range(3)       # the row's MODE

# the row of ``par``: c, the slice's unit normal, its distance, max_iteration, the step's least
# length; then, in its overflow row: the escape value, the bounding sphere's squared radius, MODE
C, SLICE, SLICE_DISTANCE, ITERATIONS, PRECISION = 0, 4, 8, 9, 10
EXIT_VALUE, RADIUS_SQUARED, MODE = 0, 1, 2


class UnsupportedFractal(ValueError):
    pass


# ------------------------------------------------------------------ kernels
@kernel(inline=True)
def _iterate(par, i, mode, px, py, pz, hist):
    """Iterate one point, writing its history into ``hist`` (4, N+1): (inside, escape step, norm)."""
    iterations = np.int64(par[i, ITERATIONS])
    exit_value = more(par, i, EXIT_VALUE)
    c0, c1, c2, c3 = par[i, C], par[i, C + 1], par[i, C + 2], par[i, C + 3]
    x, y, z = px, py, pz
    w = (par[i, SLICE_DISTANCE] - par[i, SLICE] * px - par[i, SLICE + 1] * py - par[i, SLICE + 2] * pz) / par[
        i, SLICE + 3]
    hist[0, 0], hist[1, 0], hist[2, 0], hist[3, 0] = x, y, z, w
    for k in range(1, iterations + 1):
        if mode == HYPERCOMPLEX_SQR:
            yz = y * y + z * z
            xw = x * x + w * w
            total = xw + yz
            if total > exit_value:
                return False, k, total
            nx = xw - yz + c0
            ny = 2.0 * (x * y - z * w) + c1
            nz = 2.0 * (x * z - w * y) + c2
            nw = 2.0 * (x * w + y * z) + c3
        else:
            d = y * y + z * z + w * w
            x2 = x * x
            total = d + x2
            if total > exit_value:
                return False, k, total
            if mode == QUATERNION_CUBE:
                tmp = 3.0 * x2 - d
                nx = x * (x2 - 3.0 * d) + c0
                ny = y * tmp + c1
                nz = z * tmp + c2
                nw = w * tmp + c3
            else:
                x2x = x * 2.0
                ny = x2x * y + c1
                nz = x2x * z + c2
                nw = x2x * w + c3
                nx = x2 - d + c0
        hist[0, k], hist[1, k], hist[2, k], hist[3, k] = nx, ny, nz, nw
        x, y, z, w = nx, ny, nz, nw
    return True, iterations + 1, 0.0


@kernel(inline=True)
def _hypercomplex_gradient(hist, nmax):
    """POV-Ray's hypercomplex z^2 normal from the history up to step ``nmax``."""
    x, y, z, w = hist[0, 0], hist[1, 0], hist[2, 0], hist[3, 0]
    pw = 2.0
    for k in range(1, nmax):
        X, Y, Z, W = hist[0, k], hist[1, k], hist[2, k], hist[3, k]
        xx = X * x - Y * y - Z * z + W * w
        yy = Y * x + X * y - W * z - Z * w
        zz = Z * x - W * y + X * z - Y * w
        ww = W * x + Z * y + Y * z + X * w
        x, y, z, w = xx, yy, zz, ww
        pw = pw * 2.0
    top = min(max(nmax, 0), hist.shape[1] - 1)
    n1, n2, n3, n4 = hist[0, top] * pw, hist[1, top] * pw, hist[2, top] * pw, hist[3, top] * pw
    return (x * n1 + y * n2 + z * n3 + w * n4, -y * n1 + x * n2 - w * n3 + z * n4,
            -z * n1 - w * n2 + x * n3 + y * n4)


@kernel(inline=True)
def _distance(par, i, mode, px, py, pz, ux, uy, uz, hist):
    """(inside, a distance the surface is at least as far as along the unit direction u, the
    iterations run) from one point's iteration."""
    precision = par[i, PRECISION]
    inside, k, norm = _iterate(par, i, mode, px, py, pz, hist)
    ran = min(k, np.int64(par[i, ITERATIONS]))
    if inside:
        return True, precision, ran
    if mode == HYPERCOMPLEX_SQR:
        # a step from the gradient along the ray
        hx, hy, hz = _hypercomplex_gradient(hist, k - 1)
        along = hx * ux + hy * uy + hz * uz
        twice = -2.0 * along
        if along < -TOLERANCE and norm > precision * twice and norm < 30 * precision * twice:
            return False, norm / twice, ran
        return False, precision, ran
    cube = mode == QUATERNION_CUBE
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
    return False, pw * math.sqrt(norm / (x * x + y * y + z * z + w * w)) * math.log(norm), ran


@kernel
def march(par, i, ox, oy, oz, dx, dy, dz, hist):
    """(t, inside at the start, iterations run) of the ray's one crossing (t inf: none): POV-Ray's
    march by distance estimates and the halving of its last step.  ``hist`` (4, N+1) ends with
    the history of the last point iterated."""
    mode = np.int64(more(par, i, MODE))
    iterations = np.int64(par[i, ITERATIONS])
    precision = par[i, PRECISION]
    length2 = dx * dx + dy * dy + dz * dz
    if not length2 > 0:
        return INF, False, 0
    length = math.sqrt(length2)
    ux, uy, uz = dx / length, dy / length, dz / length
    # the bounding sphere (POV-Ray's Sphere::Intersect, centre 0)
    radius2 = more(par, i, RADIUS_SQUARED)
    oc2 = ox * ox + oy * oy + oz * oz
    tca = -ox * ux - oy * uy - oz * uz
    if oc2 >= radius2 and tca < EPSILON:
        return INF, False, 0
    half2 = radius2 - oc2 + tca * tca
    if not half2 > EPSILON:
        return INF, False, 0
    half = math.sqrt(half2)
    depth, dmax = tca - half, tca + half
    if not dmax >= TOLERANCE:
        return INF, False, 0
    depth = max(depth, TOLERANCE)
    px, py, pz = ox + ux * depth, oy + uy * depth, oz + uz * depth
    cur, dist, count = _distance(par, i, mode, px, py, pz, ux, uy, uz, hist)
    start = cur
    if cur:
        px, py, pz = px + 2.0 * TOLERANCE * ux, py + 2.0 * TOLERANCE * uy, pz + 2.0 * TOLERANCE * uz
        depth += 2.0 * TOLERANCE
        if depth > dmax:
            return INF, start, count
        cur, dist, ran = _distance(par, i, mode, px, py, pz, ux, uy, uz, hist)
        count += ran
    ix, iy, iz = px, py, pz
    while True:
        dist = max(dist, precision)
        depth += dist
        if depth > dmax:
            return INF, start, count
        ix, iy, iz = px, py, pz
        px, py, pz = px + dist * ux, py + dist * uy, pz + dist * uz
        nxt, dnext, ran = _distance(par, i, mode, px, py, pz, ux, uy, uz, hist)
        count += ran
        if nxt != cur:
            depth -= dist
            break
        dist = dnext
    last = False
    while dist > TOLERANCE:
        dist *= 0.5
        mx, my, mz = ix + dist * ux, iy + dist * uy, iz + dist * uz
        res, k, _ = _iterate(par, i, mode, mx, my, mz, hist)
        count += min(k, iterations)
        last = res
        if res == cur:
            ix, iy, iz = mx, my, mz
            depth += dist
            if depth > dmax:
                return INF, start, count
    if not cur:
        ix, iy, iz = ix + dist * ux, iy + dist * uy, iz + dist * uz
        depth += dist
    if (not cur) or last != cur:
        _, k, _ = _iterate(par, i, mode, ix, iy, iz, hist)
        count += min(k, iterations)
    return depth / length, start, count


@kernel
def history_normal(par, i, hist):
    """The normal (object space, any length) from a point's whole history, POV-Ray's Normal_Calc."""
    mode = np.int64(more(par, i, MODE))
    iterations = np.int64(par[i, ITERATIONS])
    if mode == HYPERCOMPLEX_SQR:
        return _hypercomplex_gradient(hist, iterations)
    n = np.zeros((3, 4))
    for r in range(3):
        n[r, r] = 1.0
    x, y, z, w = hist[0, 0], hist[1, 0], hist[2, 0], hist[3, 0]
    for k in range(1, iterations + 1):
        if mode == QUATERNION_SQR:
            for r in range(3):
                n1, n2, n3, n4 = n[r, 0], n[r, 1], n[r, 2], n[r, 3]
                n[r, 0] = n1 * x - n2 * y - n3 * z - n4 * w
                n[r, 1] = n1 * y + x * n2
                n[r, 2] = n1 * z + x * n3
                n[r, 3] = n1 * w + x * n4
        else:
            tmp = y * y + z * z + w * w
            x2 = x * x
            x3 = x2 - tmp
            x4 = 3.0 * x2 - tmp
            for r in range(3):
                n1, n2, n3, n4 = n[r, 0], n[r, 1], n[r, 2], n[r, 3]
                dtmp = 2.0 * (n2 * y + n3 * z + n4 * w)
                dtmp2 = 6.0 * x * n1 - dtmp
                n[r, 0] = (n1 * x3 - x * dtmp) * 3.0
                n[r, 1] = n2 * x4 + y * dtmp2
                n[r, 2] = n3 * x4 + z * dtmp2
                n[r, 3] = n4 * x4 + w * dtmp2
        x, y, z, w = hist[0, k], hist[1, k], hist[2, k], hist[3, k]
    return (n[0, 0] * x + n[0, 1] * y + n[0, 2] * z + n[0, 3] * w,
            n[1, 0] * x + n[1, 1] * y + n[1, 2] * z + n[1, 3] * w,
            n[2, 0] * x + n[2, 1] * y + n[2, 2] * z + n[2, 3] * w)


@kernel(inline=True)
def history(par, i):
    """A fresh iteration history (4, N+1) for row ``i``'s fractal."""
    return np.zeros((4, np.int64(par[i, ITERATIONS]) + 1))


@kernel(inline=True)
def escape_step(par, i, px, py, pz):
    """The step at which the point escapes (max_iteration + 1: never, it is inside)."""
    _, k, _ = _iterate(par, i, np.int64(more(par, i, MODE)), px, py, pz, history(par, i))
    return k


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    t, _, _ = march(par, i, ox, oy, oz, dx, dy, dz, history(par, i))
    if t > tmin and t < tmax:
        return t, 0
    return INF, 0


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    t, start, _ = march(par, i, ox, oy, oz, dx, dy, dz, history(par, i))
    if t < INF:
        ts[0], parts[0] = t, 0
        return 1, start
    return 0, start


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    hist = history(par, i)
    _iterate(par, i, np.int64(more(par, i, MODE)), px, py, pz, hist)
    return history_normal(par, i, hist)


# ------------------------------------------------------------------ the shape
class JuliaFractal(Primitive):
    keyword = "julia_fractal"
    most_crossings = 1
    csg_by_points = True        # one crossing per ray: CSG asks whether points are inside

    def __init__(self, c=(1, 0, 0, 0), *, algebra="quaternion", function="sqr", max_iteration=20,
                 precision=20.0, slice=(0, 0, 0, 1), slice_distance=0.0, **kw):
        super().__init__(**kw)
        if (algebra, function) not in SUPPORTED:
            if algebra == "quaternion" and function not in ("sqr", "cube"):
                raise UnsupportedFractal(f"julia_fractal: quaternion supports only sqr and cube, not {function}")
            raise UnsupportedFractal(f"julia_fractal: the {algebra} function '{function}' is not supported yet")
        self.c = np.asarray(c, dtype=np.float64)
        self.algebra, self.function = algebra, function
        self.iterations = max(1, int(np.floor(max_iteration)))
        self.precision = 1.0 / max(float(precision), 1.0)
        s = np.asarray(slice, dtype=np.float64)
        norm = np.sqrt(s @ s)
        if norm < EPSILON:
            raise ValueError("julia_fractal: the slice vector is zero")
        if abs(s[3]) < EPSILON:
            raise ValueError("julia_fractal: the slice vector's t component is zero")
        self.slice = s / norm
        self.slice_distance = float(slice_distance)
        if algebra == "quaternion":
            r = 1.0 + np.sqrt(self.c @ self.c) + TOLERANCE
            r = min(r, 2.0)
            self.exit_value = r * r + TOLERANCE
        else:
            r = 4.0
            self.exit_value = 16.0
        self.radius = r
        self.radius_squared = r * r
        self.mode = (HYPERCOMPLEX_SQR if algebra == "hypercomplex"
                     else QUATERNION_CUBE if function == "cube" else QUATERNION_SQR)

    def local_bounds(self):
        return -np.full(3, self.radius), np.full(3, self.radius)

    def parameters(self):
        return [*self.c, *self.slice, self.slice_distance, self.iterations, self.precision]

    def more_parameters(self):
        return [self.exit_value, self.radius_squared, self.mode]

    # -- what the explain tools and the CSG point tests ask ------------------------
    def escape_steps(self, p) -> np.ndarray:
        """The step at which each object-space point ``p`` (N, 3) escapes (max_iteration + 1: inside)."""
        out = np.empty(len(p), np.int64)
        compiled.get().julia_escape_steps(self.parameter_row(), np.ascontiguousarray(p, np.float64), out)
        return out

    def inside_points(self, p) -> np.ndarray:
        """Whether object-space points ``p`` (N, 3) are in the set."""
        return self.escape_steps(p) > self.iterations

    def search_iterations(self, o, d) -> np.ndarray:
        """The iterations the search runs along each object-space ray (every point it iterates,
        each counted to its escape step or to max_iteration)."""
        out = np.empty(len(o), np.int64)
        compiled.get().julia_search_iterations(self.parameter_row(), np.ascontiguousarray(o, np.float64),
                                               np.ascontiguousarray(d, np.float64), out)
        return out
