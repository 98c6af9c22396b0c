"""Test oracle: the primitives' crossings and normals in numpy, for arrays of rays.

These were the tracer's numpy shapes before each primitive's math became kernel code in
its own module (``tracer/shapes``).  Kept here, out of the product, as a second reading of
the same formulas: ``tests/test_shape_oracle.py`` checks the compiled primitives against
them ray for ray.  Each function takes the shape (for its numbers) and rays in its space.
"""
import numpy as np

from tracer.shapes.polynomial import term_index


# -- real roots of many quartics at once (was tracer/roots.py) --

def _largest_cubic_root(a, b, c):
    """The largest real root of m^3 + a m^2 + b m + c (arrays), by Cardano or Viete."""
    p = b - a * a / 3.0
    q = 2.0 * a ** 3 / 27.0 - a * b / 3.0 + c
    disc = (q / 2.0) ** 2 + (p / 3.0) ** 3
    one = disc > 0
    sq = np.sqrt(np.where(one, disc, 0.0))
    w_one = np.cbrt(-q / 2.0 + sq) + np.cbrt(-q / 2.0 - sq)
    rad = np.sqrt(np.maximum(-p / 3.0, 0.0))
    with np.errstate(invalid="ignore", divide="ignore"):
        cos_arg = np.where(rad > 0, (-q / 2.0) / np.where(rad > 0, rad ** 3, 1.0), 0.0)
    w_three = 2.0 * rad * np.cos(np.arccos(np.clip(cos_arg, -1.0, 1.0)) / 3.0)
    m = np.where(one, w_one, w_three) - a / 3.0
    for _ in range(2):   # polish: the resolvent's root sets the accuracy of everything after
        f = ((m + a) * m + b) * m + c
        df = (3.0 * m + 2.0 * a) * m + b
        m = np.where(df != 0, m - f / np.where(df != 0, df, 1.0), m)
    return m


def quartic_real_roots(c3, c2, c1, c0, polish: int = 2):
    """Real roots of s^4 + c3 s^3 + c2 s^2 + c1 s + c0 for arrays of coefficients.

    Ferrari's method: depress the quartic, split it into two quadratics with
    the largest root of the resolvent cubic, then polish every root with
    Newton steps on the original polynomial.  Returns (N, 4) sorted, +inf
    where a root is complex.
    """
    with np.errstate(all="ignore"):
        a = c3
        p = c2 - 3.0 * a * a / 8.0
        q = c1 - a * c2 / 2.0 + a ** 3 / 8.0
        r = c0 - a * c1 / 4.0 + a * a * c2 / 16.0 - 3.0 * a ** 4 / 256.0
        m = np.maximum(_largest_cubic_root(p, p * p / 4.0 - r, -q * q / 8.0), 0.0)
        s2m = np.sqrt(2.0 * m)
        small = s2m <= 1e-12 * (1.0 + np.abs(p))
        # general case: u^2 -+ sqrt(2m) u + (p/2 + m +- q / (2 sqrt(2m))) = 0
        half = np.where(small, 0.0, q / (2.0 * np.where(small, 1.0, s2m)))
        roots = []
        for sign in (1.0, -1.0):
            bq = sign * s2m
            cq = p / 2.0 + m - sign * half
            disc = bq * bq - 4.0 * cq
            sq = np.sqrt(np.where(disc >= 0, disc, np.nan))
            roots += [(-bq - sq) / 2.0, (-bq + sq) / 2.0]
        # biquadratic case (q ~ 0): u^2 = (-p +- sqrt(p^2 - 4r)) / 2
        dq = p * p - 4.0 * r
        sdq = np.sqrt(np.where(dq >= 0, dq, np.nan))
        bi = []
        for u2 in ((-p - sdq) / 2.0, (-p + sdq) / 2.0):
            su = np.sqrt(np.where(u2 >= 0, u2, np.nan))
            bi += [-su, su]
        u = np.stack(roots, axis=1)
        u = np.where(small[:, None], np.stack(bi, axis=1), u)
        s = u - a[:, None] / 4.0
        s = np.where(np.isfinite(s), s, np.inf)
        fin = np.isfinite(s)
        k3, k2, k1, k0 = (v[:, None] for v in (c3, c2, c1, c0))
        for _ in range(polish):
            x = np.where(fin, s, 0.0)
            f = (((x + k3) * x + k2) * x + k1) * x + k0
            df = ((4.0 * x + 3.0 * k3) * x + 2.0 * k2) * x + k1
            step = np.where(df != 0, f / np.where(df != 0, df, 1.0), 0.0)
            step = np.clip(step, -0.1 * (1.0 + np.abs(x)), 0.1 * (1.0 + np.abs(x)))
            s = np.where(fin, x - step, np.inf)
    return np.sort(s, axis=1)


def stack(*cols):
    return np.stack(cols, axis=1)


def sphere_crossings(self, o, d):
    # |o + t d|^2 = 1, solved in the numerically stable form
    a = np.einsum("ij,ij->i", d, d)
    b = np.einsum("ij,ij->i", o, d)
    c = np.einsum("ij,ij->i", o, o) - 1.0
    disc = b * b - a * c
    hit = disc > 0
    root = np.sqrt(np.where(hit, disc, 0.0))
    q = -(b + np.copysign(root, b))
    with np.errstate(divide="ignore", invalid="ignore"):
        t0 = np.where(hit, q / a, np.inf)
        t1 = np.where(hit, c / np.where(q == 0, np.inf, q), np.inf)
    lo, hi = np.minimum(t0, t1), np.maximum(t0, t1)
    lo = np.where(hit, lo, np.inf)
    hi = np.where(hit, hi, np.inf)
    n = len(a)
    return stack(lo, hi), np.zeros(n, bool), np.zeros((n, 2), np.int8)


def sphere_local_normal(self, p, part):
    return p


def box_crossings(self, o, d):
    n = len(o)
    t0 = np.full(n, -np.inf)
    t1 = np.full(n, np.inf)
    p0 = np.zeros(n, np.int8)
    p1 = np.zeros(n, np.int8)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for k in range(3):
            dk, ok = d[:, k], o[:, k]
            ta = (self.lo[k] - ok) / dk
            tb = (self.hi[k] - ok) / dk
            # a zero direction component: inside the slab means (-inf, inf), outside empty
            parallel = dk == 0
            inside = (ok >= self.lo[k]) & (ok <= self.hi[k])
            ta = np.where(parallel, np.where(inside, -np.inf, np.inf), ta)
            tb = np.where(parallel, np.inf, tb)
            near, far = np.minimum(ta, tb), np.maximum(ta, tb)
            # part: axis * 2, plus 1 for the face on the 'hi' side
            later = near > t0
            t0 = np.where(later, near, t0)
            p0 = np.where(later, 2 * k + (ta > tb), p0).astype(np.int8)
            sooner = far < t1
            t1 = np.where(sooner, far, t1)
            p1 = np.where(sooner, 2 * k + (ta < tb), p1).astype(np.int8)
    hit = t0 <= t1          # a ray exactly along an edge touches the box, as in POV-Ray
    t0 = np.where(hit, t0, np.inf)
    t1 = np.where(hit, t1, np.inf)
    return stack(t0, t1), np.zeros(n, bool), stack(p0, p1)


def box_local_normal(self, p, part):
    n = np.zeros((len(part), 3))
    axis = part // 2
    n[np.arange(len(part)), axis] = np.where(part % 2 == 1, 1.0, -1.0)
    return n


def plane_crossings(self, o, d):
    dn = d @ self.normal
    height = o @ self.normal - self.distance      # > 0: outside
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        t = np.where(dn != 0, -height / dn, np.inf)
    # inside at t = -inf: coming from below the plane, or running parallel inside it
    start = np.where(dn != 0, dn > 0, height <= 0)
    t = np.where(np.isfinite(t), t, np.inf)[:, None]
    return t, start, np.zeros(t.shape, np.int8)


def plane_local_normal(self, p, part):
    return np.broadcast_to(self.normal, p.shape).copy()


def cone_crossings(self, o, d):
    n = len(o)
    k = (self.r1 - self.r0) / self.length
    # x^2 + y^2 = (r0 + k z)^2
    rz0 = self.r0 + k * o[:, 2]
    a = d[:, 0] ** 2 + d[:, 1] ** 2 - (k * d[:, 2]) ** 2
    b = o[:, 0] * d[:, 0] + o[:, 1] * d[:, 1] - k * d[:, 2] * rz0
    c = o[:, 0] ** 2 + o[:, 1] ** 2 - rz0 ** 2
    disc = b * b - a * c
    ok = (disc >= 0) & (a != 0)
    root = np.sqrt(np.where(ok, disc, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        s0 = np.where(ok, (-b - root) / a, np.inf)
        s1 = np.where(ok, (-b + root) / a, np.inf)
    cols, parts = [], []
    for s in (s0, s1):
        with np.errstate(invalid="ignore"):
            z = o[:, 2] + s * d[:, 2]
            r = self.r0 + k * z
        good = np.isfinite(s) & (z >= 0) & (z <= self.length) & (r >= 0)
        cols.append(np.where(good, s, np.inf)); parts.append(np.zeros(n, np.int8))
    if not self.open:
        with np.errstate(divide="ignore", invalid="ignore"):
            for z_cap, radius, part in ((0.0, self.r0, 1), (self.length, self.r1, 2)):
                s = (z_cap - o[:, 2]) / d[:, 2]
                x = o[:, 0] + s * d[:, 0]
                y = o[:, 1] + s * d[:, 1]
                good = np.isfinite(s) & (x * x + y * y <= radius * radius) & (radius > 0)
                cols.append(np.where(good, s, np.inf)); parts.append(np.full(n, part, np.int8))
    t = np.stack(cols, axis=1)
    part = np.stack(parts, axis=1)
    order = np.argsort(t, axis=1)
    t = np.take_along_axis(t, order, axis=1)
    part = np.take_along_axis(part, order, axis=1)
    # a closed cone gives an even number of crossings; open ones are surfaces only
    return t, np.zeros(n, bool), part


def cone_local_normal(self, p, part):
    k = (self.r1 - self.r0) / self.length
    r = np.sqrt(p[:, 0] ** 2 + p[:, 1] ** 2)
    safe = np.where(r > 0, r, 1.0)
    side = np.stack([p[:, 0] / safe, p[:, 1] / safe, np.full(len(p), -k)], axis=1)
    n = np.where((part == 0)[:, None], side, 0.0)
    n[part == 1] = (0, 0, -1)
    n[part == 2] = (0, 0, 1)
    return n


def disc_crossings(self, o, d):
    with np.errstate(all="ignore"):        # rays parallel to the disc: t is inf or nan
        t = -o[:, 2] / d[:, 2]
        x = o[:, 0] + t * d[:, 0]
        y = o[:, 1] + t * d[:, 1]
        r2 = x * x + y * y
    # POV-Ray's inside is the half-space z < 0: the plane bounds it everywhere, with a surface on the
    # annulus only (part 0; -1 beyond it: in or out, nothing hit)
    crossed = np.isfinite(t)
    on = crossed & (r2 <= self.radius ** 2) & (r2 >= self.hole ** 2)
    n = len(o)
    start = np.where(crossed, d[:, 2] > 0, o[:, 2] < 0)
    return (np.where(crossed, t, np.inf)[:, None], start,
            np.where(on, 0, -1).astype(np.int8)[:, None])


def disc_local_normal(self, p, part):
    n = np.zeros_like(p); n[:, 2] = 1.0
    return n


def quadric_value(self, p):
    q = self.q
    return (np.einsum("ij,jk,ik->i", p, q[:3, :3], p) + 2 * p @ q[:3, 3] + q[3, 3])


def quadric_crossings(self, o, d):
    q = self.q
    m = q[:3, :3]
    a = np.einsum("ij,jk,ik->i", d, m, d)
    b = np.einsum("ij,jk,ik->i", o, m, d) + d @ q[:3, 3]
    c = quadric_value(self, o)
    n = len(o)
    t = np.full((n, 2), np.inf)
    quadratic = np.abs(a) > 1e-12 * (np.abs(b) + np.abs(c) + 1e-300)
    disc = b * b - a * c
    two = quadratic & (disc > 0)
    root = np.sqrt(np.where(two, disc, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        qq = -(b + np.copysign(root, b))
        r0 = np.where(two, qq / np.where(a != 0, a, 1.0), np.inf)
        r1 = np.where(two, c / np.where(qq != 0, qq, np.nan), np.inf)
        r1 = np.where(np.isnan(r1), np.inf, r1)
        t[:, 0], t[:, 1] = np.minimum(r0, r1), np.maximum(r0, r1)
        # degenerate to linear: 2 b t + c = 0
        lin = ~quadratic & (b != 0)
        t[lin, 0] = -c[lin] / (2 * b[lin])
    t.sort(axis=1)
    # inside at t = -inf: the leading coefficient's sign (or the linear / constant term's)
    start = np.where(quadratic, a < 0, np.where(b != 0, b > 0, c < 0))
    return t, start, np.zeros((n, 2), np.int8)


def quadric_local_normal(self, p, part):
    q = self.q
    return 2 * (p @ q[:3, :3] + q[:3, 3])


def torus_crossings(self, o, d):
    n = len(o)
    R, r = self.major, self.minor
    t = np.full((n, 4), np.inf)
    length = np.linalg.norm(d, axis=1)
    u = d / np.where(length > 0, length, 1.0)[:, None]
    # enter the bounding sphere (radius R + r) first
    bound = R + r
    b = np.einsum("ij,ij->i", o, u)
    c = np.einsum("ij,ij->i", o, o) - bound * bound
    disc = b * b - c
    near = disc > 0
    if not near.any():
        return t, np.zeros(n, bool), np.zeros((n, 4), np.int8)
    rows = np.nonzero(near)[0]
    shift = np.maximum(-b[rows] - np.sqrt(disc[rows]), 0.0)
    p = o[rows] + shift[:, None] * u[rows]
    v = u[rows]
    a_ = np.einsum("ij,ij->i", p, v)
    b_ = np.einsum("ij,ij->i", p, p) + R * R - r * r
    dxz = v[:, 0] ** 2 + v[:, 2] ** 2
    pdxz = p[:, 0] * v[:, 0] + p[:, 2] * v[:, 2]
    pxz = p[:, 0] ** 2 + p[:, 2] ** 2
    s = quartic_real_roots(
        4 * a_,
        4 * a_ * a_ + 2 * b_ - 4 * R * R * dxz,
        4 * a_ * b_ - 8 * R * R * pdxz,
        b_ * b_ - 4 * R * R * pxz,
    )
    t[rows] = (s + shift[:, None]) / length[rows, None]
    # a tangent ray can leave an odd count; drop the last lone crossing
    count = np.isfinite(t).sum(axis=1)
    odd = count % 2 == 1
    t[odd, np.maximum(count[odd] - 1, 0)] = np.inf
    return t, np.zeros(n, bool), np.zeros((n, 4), np.int8)


def torus_local_normal(self, p, part):
    R, r = self.major, self.minor
    k = np.einsum("ij,ij->i", p, p) + R * R - r * r
    g = 4 * k[:, None] * p
    g[:, 0] -= 8 * R * R * p[:, 0]
    g[:, 2] -= 8 * R * R * p[:, 2]
    return g



CROSSINGS = {"sphere": sphere_crossings, "box": box_crossings, "plane": plane_crossings, "cone": cone_crossings,
             "cylinder": cone_crossings, "disc": disc_crossings, "quadric": quadric_crossings,
             "torus": torus_crossings}
NORMALS = {"sphere": sphere_local_normal, "box": box_local_normal, "plane": plane_local_normal,
           "cone": cone_local_normal, "cylinder": cone_local_normal, "disc": disc_local_normal,
           "quadric": quadric_local_normal, "torus": torus_local_normal}


# -- a torus written as a polynomial surface --

def torus_quartic(R, r):
    """(x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) as POV-Ray's 35 coefficients."""
    c = np.zeros(35)
    k = R * R - r * r
    for powers, value in {(4, 0, 0): 1, (0, 4, 0): 1, (0, 0, 4): 1, (2, 2, 0): 2, (2, 0, 2): 2, (0, 2, 2): 2,
                          (2, 0, 0): 2 * k - 4 * R * R, (0, 2, 0): 2 * k, (0, 0, 2): 2 * k - 4 * R * R,
                          (0, 0, 0): k * k}.items():
        c[term_index(4, *powers)] = value
    return c
