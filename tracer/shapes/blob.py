"""blob { threshold t  sphere { c, r, s }  cylinder { a, b, r, s } ... }: a surface of summed fields.

Each component adds a field around it, strength s falling to zero at its
radius R:  s (1 - d^2 / R^2)^2, d the distance to its centre (a sphere, which
a non-uniform transform makes an ellipsoid) or to its axis (a cylinder, capped
by two hemispheres that are components of their own).  The solid is where the
fields sum above the threshold.

Along a ray every component's field is a quartic in t inside the stretch
where the ray is within its radius, zero outside.  The stretches' ends are
sorted; between two consecutive ends the active components' quartics are
summed (added as a stretch begins, taken off as it ends) and the sum minus the
threshold is solved by POV-Ray's solver, its roots kept where they lie in
that stretch.  A stretch whose quartic, written as a Bezier curve over it,
has control points of one sign holds no root and is skipped.  The ray is
first moved to where the first stretch begins and scaled so the last one ends
at t = 1, as POV-Ray does, so the quartics are well conditioned.  This is
POV-Ray's algorithm and tolerances (blob.cpp), which are lengths for a blob of
a unit or more: a smaller blob's are shrunk with its size (``size_factor``), so
one whose numbers are 1000 times smaller keeps its surface (POV-Ray loses it).
The normal is the gradient of the summed field.
"""
from __future__ import annotations

import math

import numpy as np

from ..compiled.jit import kernel
from ..polysolve import MAX_DISTANCE, solve
from .base import INF, Primitive, first_root, more, size_factor

DEPTH_TOLERANCE = 1e-2      # crossings nearer than this (along the unit ray, times the size factor) are dropped
INSIDE_TOLERANCE = 1e-6     # inside where the field exceeds the threshold less this
SMALL_TOLERANCE = 1e-3      # a first stretch beginning nearer than this (times the size factor) is not moved to
EPSILON = 1e-10             # stretch ends closer than this are taken together; rays missing a component by
                            # less than this (a squared length, times its radius squared below 1) miss it
ROOT_TOLERANCE = 1e-11

# the components' kinds, and their numbers (STRIDE each, in the overflow rows)
SPHERE_COMPONENT, ELLIPSOID_COMPONENT, BASE_CAP, APEX_CAP, CYLINDER_COMPONENT = range(5)
KIND, C0, C1, C2, RADIUS2, LENGTH, CENTRE, INVERSE = 0, 1, 2, 3, 4, 5, 6, 9
STRIDE = INVERSE + 12      # the inverse transform: 3 rows of 4
THRESHOLD, COUNT, STURM, SIZE_FACTOR = 0, 1, 2, 3      # the row's own numbers


@kernel(inline=True)
def number(par, i, e, k):
    """Number k of component e."""
    return more(par, i, e * STRIDE + k)


@kernel(inline=True)
def into_component(par, i, e, x, y, z, w):
    """The point (w = 1) or direction (w = 0) (x, y, z) carried into component e's own space."""
    b = e * STRIDE + INVERSE
    return (more(par, i, b) * x + more(par, i, b + 1) * y + more(par, i, b + 2) * z + w * more(par, i, b + 3),
            more(par, i, b + 4) * x + more(par, i, b + 5) * y + more(par, i, b + 6) * z + w * more(par, i, b + 7),
            more(par, i, b + 8) * x + more(par, i, b + 9) * y + more(par, i, b + 10) * z + w * more(par, i, b + 11))


@kernel
def stretch(par, i, e, px, py, pz, dx, dy, dz, mindist):
    """(found, t0, t1): where the unit ray is within component e's reach (ends nearer than
    ``mindist`` moved to 0)."""
    kind = np.int64(number(par, i, e, KIND))
    r2 = number(par, i, e, RADIUS2)
    near = EPSILON * min(r2, 1.0)       # a squared length: relative to the component's radius below 1
    length = 1.0
    if kind == SPHERE_COMPONENT:
        qx, qy, qz = px, py, pz
        ux, uy, uz = dx, dy, dz
    else:
        qx, qy, qz = into_component(par, i, e, px, py, pz, 1.0)
        ux, uy, uz = into_component(par, i, e, dx, dy, dz, 0.0)
        length = math.sqrt(ux * ux + uy * uy + uz * uz)
        ux, uy, uz = ux * (1.0 / length), uy * (1.0 / length), uz * (1.0 / length)
    if kind == SPHERE_COMPONENT or kind == ELLIPSOID_COMPONENT:
        vx = qx - number(par, i, e, CENTRE)
        vy = qy - number(par, i, e, CENTRE + 1)
        vz = qz - number(par, i, e, CENTRE + 2)
        b = vx * ux + vy * uy + vz * uz
        d = b * b - (vx * vx + vy * vy + vz * vz) + r2
        if d < near:
            return False, 0.0, 0.0
        d = math.sqrt(d)
        t1, t0 = (-b + d) / length, (-b - d) / length
        if t1 < mindist:
            t1 = 0.0
        if t0 < mindist:
            t0 = 0.0
        if t1 == t0:
            return False, 0.0, 0.0
        if t1 < t0:
            t0, t1 = t1, t0
        return True, t0, t1
    if kind == CYLINDER_COMPONENT:
        t0, t1 = INF, -INF
        axis = number(par, i, e, LENGTH)
        a = ux * ux + uy * uy
        if a > EPSILON:
            b = qx * ux + qy * uy
            c = qx * qx + qy * qy - r2
            d = b * b - a * c
            if d > near:
                d = math.sqrt(d)
                for t in ((-b + d) / a, (-b - d) / a):
                    w = qz + t * uz
                    if w >= 0.0 and w <= axis:
                        t0, t1 = min(t0, t), max(t1, t)
        if abs(uz) > EPSILON:
            for t in (-qz / uz, (axis - qz) / uz):
                u, v = qx + t * ux, qy + t * uy
                if u * u + v * v <= r2:
                    t0, t1 = min(t0, t), max(t1, t)
        t0, t1 = t0 / length, t1 / length
        if t0 < mindist:
            t0 = 0.0
        if t1 < mindist:
            t1 = 0.0
        return t0 < t1, t0, t1
    # a hemisphere capping a cylinder: the base one below z = 0, the apex one above z = length
    if kind == APEX_CAP:
        qz -= number(par, i, e, LENGTH)
    b = qx * ux + qy * uy + qz * uz
    d = b * b - (qx * qx + qy * qy + qz * qz) + r2
    if d < near:
        return False, 0.0, 0.0
    d = math.sqrt(d)
    t0, t1 = -b - d, -b + d
    if t1 < t0:
        t0, t1 = t1, t0
    z0, z1 = qz + t0 * uz, qz + t1 * uz
    below = kind == BASE_CAP
    in0 = z0 >= 0.0 if below else z0 <= 0.0        # on the cylinder's side of the cap plane
    in1 = z1 >= 0.0 if below else z1 <= 0.0
    if in0 and in1:
        return False, 0.0, 0.0
    if not in0 and not in1:
        return True, t0 / length, t1 / length
    t = -qz / uz
    if in0:
        t0 = 0.0 if t < mindist else t
    else:
        t1 = 0.0 if t < mindist else t
    return True, t0 / length, t1 / length


@kernel
def field_along(par, i, e, px, py, pz, dx, dy, dz, scale, out):
    """out[0..4] := component e's field along p + t d as a quartic in t (highest power first)."""
    kind = np.int64(number(par, i, e, KIND))
    if kind == SPHERE_COMPONENT:
        vx = px - number(par, i, e, CENTRE)
        vy = py - number(par, i, e, CENTRE + 1)
        vz = pz - number(par, i, e, CENTRE + 2)
        t0 = vx * vx + vy * vy + vz * vz
        t1 = vx * dx + vy * dy + vz * dz
        t2 = scale * scale
    else:
        qx, qy, qz = into_component(par, i, e, px, py, pz, 1.0)
        ux, uy, uz = into_component(par, i, e, dx, dy, dz, 0.0)
        if kind == ELLIPSOID_COMPONENT:
            qx -= number(par, i, e, CENTRE)
            qy -= number(par, i, e, CENTRE + 1)
            qz -= number(par, i, e, CENTRE + 2)
        elif kind == APEX_CAP:
            qz -= number(par, i, e, LENGTH)
        if kind == CYLINDER_COMPONENT:
            t0 = qx * qx + qy * qy
            t1 = qx * ux + qy * uy
            t2 = ux * ux + uy * uy
        else:
            t0 = qx * qx + qy * qy + qz * qz
            t1 = qx * ux + qy * uy + qz * uz
            t2 = ux * ux + uy * uy + uz * uz
    c0, c1, c2 = number(par, i, e, C0), number(par, i, e, C1), number(par, i, e, C2)
    out[0] = c0 * t2 * t2
    out[1] = 4.0 * c0 * t1 * t2
    out[2] = 2.0 * c0 * (2.0 * t1 * t1 + t0 * t2) + c1 * t2
    out[3] = 2.0 * t1 * (2.0 * c0 * t0 + c1)
    out[4] = t0 * (c0 * t0 + c1) + c2


@kernel
def blob_crossings(par, i, ox, oy, oz, dx, dy, dz, out, first_only):
    """The ray's crossings (t along d, sorted into ``out``); their count.  ``first_only``: stop
    after the first stretch holding one, as POV-Ray does for a blob outside CSG."""
    return crossings_beyond(par, i, ox, oy, oz, dx, dy, dz, out, first_only, DEPTH_TOLERANCE * par[i, SIZE_FACTOR])


@kernel
def crossings_beyond(par, i, ox, oy, oz, dx, dy, dz, out, first_only, depth_tolerance):
    """``blob_crossings`` keeping only the crossings farther than ``depth_tolerance`` (along the
    unit ray) from the origin."""
    count = np.int64(par[i, COUNT])
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    ux, uy, uz = dx * (1.0 / length), dy * (1.0 / length), dz * (1.0 / length)
    # the stretches' ends, sorted as POV-Ray inserts them (a tie goes before the ends already there)
    bound = np.empty(2 * count)
    element = np.empty(2 * count, np.int64)
    entering = np.empty(2 * count, np.bool_)
    n = 0
    for e in range(count):
        found, t0, t1 = stretch(par, i, e, ox, oy, oz, ux, uy, uz, depth_tolerance)
        if not found:
            continue
        for t, enter in ((t0, True), (t1, False)):
            k = 0
            while k < n and t > bound[k]:
                k += 1
            for m in range(n, k, -1):
                bound[m], element[m], entering[m] = bound[m - 1], element[m - 1], entering[m - 1]
            bound[k], element[k], entering[k] = t, e, enter
            n += 1
    if n == 0:
        return 0
    start = bound[0] if bound[0] >= SMALL_TOLERANCE * par[i, SIZE_FACTOR] else 0.0
    px, py, pz = ox + start * ux, oy + start * uy, oz + start * uz
    reach = 0.0
    for k in range(n):
        bound[k] -= start
        reach = max(reach, bound[k]) if k else bound[k]
    if reach != 0:
        ux, uy, uz = ux * reach, uy * reach, uz * reach
        for k in range(n):
            bound[k] /= reach
    else:
        reach = 1.0
    fields = np.empty((count, 5))
    total = np.zeros(5)
    total[4] = -par[i, THRESHOLD]
    roots = np.empty(4)
    w = np.empty(5)
    found = 0
    active = 0
    for k in range(n):
        e = element[k]
        if entering[k]:
            active += 1
            field_along(par, i, e, px, py, pz, ux, uy, uz, reach, fields[e])
            for a in range(5):
                total[a] += fields[e, a]
        else:
            for a in range(5):
                total[a] -= fields[e, a]
            active -= 1
            if active == 0:
                continue
        if k + 1 < n and abs(bound[k] - bound[k + 1]) < EPSILON:
            continue
        if k + 1 >= n:
            break
        # the quartic over [l, l + s] as a Bezier curve: no root if its control points agree in sign
        lo, s = bound[k], bound[k + 1] - bound[k]
        w[0] = total[0] * s * s * s * s
        w[1] = (total[1] + 4.0 * total[0] * lo) * s * s * s
        w[2] = (3.0 * lo * (2.0 * total[0] * lo + total[1]) + total[2]) * s * s
        w[3] = (2.0 * lo * (2.0 * lo * (total[0] * lo + 0.75 * total[1]) + total[2]) + total[3]) * s
        w[4] = lo * (lo * (lo * (total[0] * lo + total[1]) + total[2]) + total[3]) + total[4]
        b0, b1 = w[4], w[4] + 0.25 * w[3]
        b2 = w[4] + 0.5 * (w[3] + w[2] / 3.0)
        b3 = w[4] + 0.5 * (1.5 * w[3] + w[2] + 0.5 * w[1])
        b4 = w[4] + w[3] + w[2] + w[1] + w[0]
        if (b0 >= 0.0 and b1 >= 0.0 and b2 >= 0.0 and b3 >= 0.0 and b4 >= 0.0) or (
                b0 <= 0.0 and b1 <= 0.0 and b2 <= 0.0 and b3 <= 0.0 and b4 <= 0.0):
            continue
        solved = solve(total, 4, par[i, STURM] != 0.0, ROOT_TOLERANCE, roots)
        kept = False
        for r in range(solved):
            t = roots[r]
            if t >= bound[k] and t <= bound[k + 1]:
                along = t * reach + start           # along the unit ray, where POV-Ray measures its tolerance
                t = along / length
                if along > depth_tolerance and t < MAX_DISTANCE and found < out.shape[0]:
                    m = found
                    while m > 0 and out[m - 1] > t:
                        out[m] = out[m - 1]
                        m -= 1
                    out[m] = t
                    found += 1
                    kept = True
        if first_only and kept:
            break
    return found


@kernel(inline=True)
def offset(par, i, e, x, y, z):
    """(kind, q, d^2, beside) of the point p for component e: q is p in the component's own
    space from its centre (sphere, ellipsoid, cap) or from its axis (cylinder, q's z then 0),
    d^2 its squared length, ``beside`` whether p is on the component's side of its end planes
    (a cylinder's between them, a cap's beyond its own; always for the others)."""
    kind = np.int64(number(par, i, e, KIND))
    if kind == SPHERE_COMPONENT:
        qx, qy, qz = x, y, z
    else:
        qx, qy, qz = into_component(par, i, e, x, y, z, 1.0)
    beside = True
    if kind == SPHERE_COMPONENT or kind == ELLIPSOID_COMPONENT:
        qx -= number(par, i, e, CENTRE)
        qy -= number(par, i, e, CENTRE + 1)
        qz -= number(par, i, e, CENTRE + 2)
    elif kind == CYLINDER_COMPONENT:
        beside = qz >= 0.0 and qz <= number(par, i, e, LENGTH)
        qz = 0.0
    else:
        if kind == APEX_CAP:
            qz -= number(par, i, e, LENGTH)
        beside = qz <= 0.0 if kind == BASE_CAP else qz >= 0.0
    return kind, qx, qy, qz, qx * qx + qy * qy + qz * qz, beside


@kernel
def field(par, i, x, y, z):
    """The summed field at (x, y, z) (a sphere's reaches to just short of its radius, as POV-Ray's)."""
    total = 0.0
    for e in range(np.int64(par[i, COUNT])):
        kind, qx, qy, qz, d2, beside = offset(par, i, e, x, y, z)
        r2 = number(par, i, e, RADIUS2)
        near = d2 < r2 if kind == SPHERE_COMPONENT or kind == ELLIPSOID_COMPONENT else d2 <= r2
        if beside and near:
            total += d2 * (d2 * number(par, i, e, C0) + number(par, i, e, C1)) + number(par, i, e, C2)
    return total


@kernel(inline=True)
def first(par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, scratch):
    # a search from 0 is a subsurface ray's (tracer/subsurface), whose crossings POV-Ray's blobs all keep
    tolerance = 0.0 if tmin == 0.0 else DEPTH_TOLERANCE * par[i, SIZE_FACTOR]
    return first_root(scratch, crossings_beyond(par, i, ox, oy, oz, dx, dy, dz, scratch, True, tolerance), tmin, tmax)


@kernel(inline=True)
def crossings(par, i, ox, oy, oz, dx, dy, dz, ts, parts):
    """Every crossing in front of the origin; the state before the first is read halfway to it."""
    n = blob_crossings(par, i, ox, oy, oz, dx, dy, dz, ts, False)
    for k in range(n):
        parts[k] = 0
    probe = 0.5 * ts[0] if n > 0 else 1.0
    inside = field(par, i, ox + probe * dx, oy + probe * dy, oz + probe * dz) > par[i, THRESHOLD] - INSIDE_TOLERANCE
    return n, inside


@kernel
def gradient(par, i, x, y, z):
    """The outward normal: minus the summed field's gradient (each component's in its own space,
    carried back by its transform's transpose)."""
    gx, gy, gz = 0.0, 0.0, 0.0
    for e in range(np.int64(par[i, COUNT])):
        kind, qx, qy, qz, d2, beside = offset(par, i, e, x, y, z)
        if not (beside and d2 <= number(par, i, e, RADIUS2)):
            continue
        v = -2.0 * number(par, i, e, C0) * d2 - number(par, i, e, C1)
        if kind != SPHERE_COMPONENT:
            b = e * STRIDE + INVERSE
            qx, qy, qz = (more(par, i, b) * qx + more(par, i, b + 4) * qy + more(par, i, b + 8) * qz,
                          more(par, i, b + 1) * qx + more(par, i, b + 5) * qy + more(par, i, b + 9) * qz,
                          more(par, i, b + 2) * qx + more(par, i, b + 6) * qy + more(par, i, b + 10) * qz)
        gx, gy, gz = gx + v * qx, gy + v * qy, gz + v * qz
    return gx, gy, gz


@kernel(inline=True)
def normal(par, i, px, py, pz, part):
    gx, gy, gz = gradient(par, i, px, py, pz)
    if gx * gx + gy * gy + gz * gz == 0.0:
        return 1.0, 0.0, 0.0
    return gx, gy, gz


# -- the components, as the scene gives them -------------------------------------------------------

class BlobComponent:
    """One component: a sphere (centre, radius) or a cylinder (base, apex, radius), its strength,
    and the transforms applied to it alone (a sphere stays a sphere under uniform scaling)."""

    def __init__(self, kind, strength, radius, centre=(0, 0, 0), base=None, apex=None):
        self.kind, self.strength, self.radius2 = kind, float(strength), float(radius) ** 2
        self.centre = np.asarray(centre, dtype=np.float64)
        self.length = 0.0
        self.matrix = None              # component space -> blob space (4x4), None for a plain sphere
        if kind == CYLINDER_COMPONENT:
            base, apex = np.asarray(base, dtype=np.float64), np.asarray(apex, dtype=np.float64)
            axis = apex - base
            self.length = float(np.sqrt(axis @ axis))
            if self.length < EPSILON:
                raise ValueError("degenerate cylindrical component in blob")
            self.matrix = _frame(base, axis / self.length)
            self.created_frame = self.matrix        # its axis and base, for POV-Ray's boxes (tracer/parser_boxes.py)

    def transformed(self, m: np.ndarray):
        """Apply the 4x4 matrix ``m`` (POV-Ray keeps a sphere a sphere under moves and uniform
        scaling, moving its centre and scaling its radius; anything else makes it an ellipsoid)."""
        lin = m[:3, :3]
        if self.matrix is None:
            s = np.cbrt(np.linalg.det(lin))
            if s > 0 and np.allclose(lin.T @ lin, s * s * np.eye(3), rtol=0, atol=1e-12 * s * s):
                self.centre = lin @ self.centre + m[:3, 3]
                self.radius2 *= s * s
                return self
            self.kind, self.matrix = ELLIPSOID_COMPONENT, np.eye(4)
        self.matrix = m @ self.matrix
        return self

    def elements(self):
        """The kernel's components: a cylinder brings its two capping hemispheres."""
        kinds = [self.kind] + ([BASE_CAP, APEX_CAP] if self.kind == CYLINDER_COMPONENT else [])
        return [(k, self) for k in kinds]

    def numbers(self, kind):
        s, r2 = self.strength, self.radius2
        inverse = np.eye(4) if self.matrix is None else np.linalg.inv(self.matrix)
        return [kind, s / (r2 * r2), -(2.0 * s) / r2, s, r2, self.length, *self.centre, *inverse[:3].reshape(-1)]

    def box(self):
        """A box around the component's reach, in blob space."""
        r = np.sqrt(self.radius2)
        if self.kind == SPHERE_COMPONENT:
            return self.centre - r, self.centre + r
        lo = np.array([-r, -r, -r]) + (self.centre if self.kind == ELLIPSOID_COMPONENT else 0.0)
        hi = np.array([r, r, r + self.length]) + (self.centre if self.kind == ELLIPSOID_COMPONENT else 0.0)
        corners = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
        placed = corners @ self.matrix.T
        return placed[:, :3].min(axis=0), placed[:, :3].max(axis=0)


def _frame(origin, axis):
    """A right-handed frame with z along ``axis`` at ``origin`` (component space -> blob space)."""
    helper = np.array([1.0, 0.0, 0.0]) if abs(axis[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, axis)
    x /= np.linalg.norm(x)
    y = np.cross(axis, x)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = x, y, axis, origin
    return m


class Blob(Primitive):
    keyword = "blob"

    def __init__(self, components=(), threshold=1.0, sturm=False, **kw):
        super().__init__(**kw)
        if not components:
            raise ValueError("a blob needs at least one component")
        # POV-Ray keeps its components in the reverse of the order written
        self.components = list(components)[::-1]
        self.threshold = float(threshold)
        self.sturm = bool(sturm)
        self._elements = [e for c in self.components for e in c.elements()]
        self.most_crossings = min(4 * len(self._elements), 32)

    def parameters(self):
        return [self.threshold, len(self._elements), float(self.sturm), self.size_factor()]

    def size_factor(self):
        """The size factor of the blob's tolerances: from the box of all its components (its
        largest side)."""
        boxes = [c.box() for c in self.components]
        lo, hi = np.min([b[0] for b in boxes], axis=0), np.max([b[1] for b in boxes], axis=0)
        return size_factor(float(np.max(hi - lo)))

    def more_parameters(self):
        return [v for kind, c in self._elements for v in c.numbers(kind)]

    def local_bounds(self):
        boxes = [c.box() for c in self.components if c.strength > 0]
        if not boxes:
            return None
        return np.min([b[0] for b in boxes], axis=0), np.max([b[1] for b in boxes], axis=0)
