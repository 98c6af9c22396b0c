"""isosurface { function { f } contained_by { box | sphere } ... }: the set f(p) < threshold.

Roots are found as POV-Ray finds them, on the ray in object space without
renormalising it (so t is the world parameter): the span inside the
container is halved again and again, left half first; a piece [a, b] is
dropped when h(a) + h(b) >= max_gradient * |D| * (b - a) (by the Lipschitz
bound h cannot reach zero inside it), and once a piece is shorter than
``accuracy`` its right end is the root if h is negative there.  The search
runs for every ray of a batch at once: each ray has its own stack of pieces,
and every step pops one piece per ray and evaluates the function once for
all the rays that split theirs.

``robust`` replaces the Lipschitz test by interval arithmetic on the
compiled function: a piece is dropped only when the function's range over
the piece's bounding box provably excludes zero, so no sign change inside
the container is ever missed, whatever ``max_gradient`` says.

Normals are the function's gradient, by forward differences with step
``accuracy`` (POV-Ray's way), central differences, or the exact gradient
of the compiled expression.
"""
from __future__ import annotations

import numpy as np

from .. import compiled

from .base import Shape

# Parts of the surface a crossing can lie on.
FUNCTION_SURFACE = 0
CONTAINER = 1
CONTAINER_SIDES = {"box": 6, "sphere": 1}


class Isosurface(Shape):
    def __init__(self, function, *, container="box", corner1=(-1, -1, -1), corner2=(1, 1, 1),
                 center=(0, 0, 0), radius=1.0, threshold=0.0, accuracy=0.001, max_gradient=1.1,
                 max_trace=1, open=False, evaluate=None, robust=False, normal="forward", **kw):
        super().__init__(**kw)
        self.function = function               # tracer.functions.Function of (x, y, z)
        self.container = container
        c1, c2 = np.asarray(corner1, float), np.asarray(corner2, float)
        self.lo, self.hi = np.minimum(c1, c2), np.maximum(c1, c2)
        self.center, self.radius = np.asarray(center, float), float(radius)
        self.threshold = float(threshold)
        self.accuracy = float(accuracy) if accuracy > 0 else 0.001
        self.max_gradient = float(max_gradient) if max_gradient > 0 else 1.1
        self.max_trace = max(1, int(max_trace))
        self.open = bool(open)
        self.evaluate = evaluate
        self.robust = bool(robust)
        self.normal_method = normal
        self.gradient_found = 0.0               # the largest slope any search measured

    # -- the function ----------------------------------------------------------
    def f(self, p):
        return self.function(p[:, 0], p[:, 1], p[:, 2])

    def local_bounds(self):
        if self.container == "sphere":
            return self.center - self.radius, self.center + self.radius
        return self.lo, self.hi

    # -- the container ---------------------------------------------------------
    def container_span(self, o, d):
        """(t_enter, t_exit, enter_face, exit_face) of each ray with the container; t_enter clamped to 0."""
        n = len(o)
        if self.container == "sphere":
            length = np.linalg.norm(d, axis=1)
            u = d / np.where(length > 0, length, 1.0)[:, None]
            oc = o - self.center
            b = np.einsum("ij,ij->i", oc, u)
            c = np.einsum("ij,ij->i", oc, oc) - self.radius ** 2
            disc = b * b - c
            ok = disc > 1e-10
            root = np.sqrt(np.where(ok, disc, 0.0))
            t0, t1 = (-b - root) / length, (-b + root) / length
            ok &= t1 > 0
            face = np.zeros(n, np.int8)
            return np.where(ok, np.maximum(t0, 0), np.inf), np.where(ok, t1, np.inf), face, face
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = 1.0 / np.where(np.abs(d) < 1e-10, np.nan, d)
            ta = (self.lo - o) * inv
            tb = (self.hi - o) * inv
        parallel = np.isnan(ta)
        inside = (o >= self.lo) & (o <= self.hi)
        ta = np.where(parallel, np.where(inside, -np.inf, np.inf), ta)
        tb = np.where(parallel, np.where(inside, np.inf, -np.inf), tb)
        near, far = np.minimum(ta, tb), np.maximum(ta, tb)
        na, fa = np.argmax(near, axis=1), np.argmin(far, axis=1)
        rows = np.arange(n)
        t0, t1 = near[rows, na], far[rows, fa]
        # a ray parallel to a pair of faces and outside them misses the box
        ok = (t0 <= t1) & (t1 > 1e-6) & ~np.any(parallel & ~inside, axis=1)
        enter_face = (na * 2 + (ta[rows, na] > tb[rows, na])).astype(np.int8)
        exit_face = (fa * 2 + (ta[rows, fa] < tb[rows, fa])).astype(np.int8)
        entered = t0 > 0
        t0 = np.where(entered, t0, 0.0)
        enter_face = np.where(entered, enter_face, -1).astype(np.int8)
        return np.where(ok, t0, np.inf), np.where(ok, t1, np.inf), enter_face, exit_face

    def container_normal(self, p, face):
        if self.container == "sphere":
            return (p - self.center) / self.radius
        n = np.zeros((len(face), 3))
        axis = np.clip(face, 0, 5) // 2
        n[np.arange(len(face)), axis] = np.where(face % 2 == 1, 1.0, -1.0)
        return n

    # -- crossings ---------------------------------------------------------------
    def crossings(self, o, d):
        """The crossings POV-Ray reports: container walls and up to max_trace roots."""
        t, _, part = self._search(o, d, solid=False)
        return t, np.zeros(len(o), bool), part

    def solid_crossings(self, o, d):
        """Crossings that bound the solid, for CSG: every interval is closed inside the container."""
        return self._search(o, d, solid=True)

    def _search(self, o, d, *, solid):
        n = len(o)
        acc, mg = self.accuracy, self.max_gradient
        width = self.max_trace + 2
        out_t = np.full((n, width), np.inf)
        out_part = np.zeros((n, width), np.int8)
        start_inside = np.zeros(n, bool)
        t1, t2, face1, face2 = self.container_span(o, d)
        live = np.nonzero(np.isfinite(t1))[0]
        if len(live) == 0:
            return out_t, start_inside, out_part
        o, d = o[live], d[live]
        t1, t2, face1, face2 = t1[live], t2[live], face1[live], face2[live]
        m = len(live)
        rows_all = np.arange(m)
        g = lambda t, rows: self.f(o[rows] + t[:, None] * d[rows]) - self.threshold
        sign = np.ones(m)
        count = np.zeros(m, np.int64)
        slot_t = np.full((m, width), np.inf)
        slot_part = np.zeros((m, width), np.int8)

        def push(rows, t, part):
            slot_t[rows, count[rows]] = t
            slot_part[rows, count[rows]] = part
            count[rows] += 1

        inside0 = np.zeros(m, bool)
        far_wall = np.zeros(m, bool)
        if not self.open:
            g1 = g(t1, rows_all)
            entering = t1 > acc
            wall = entering & (g1 < 0)
            push(rows_all[wall], t1[wall], CONTAINER + face1[wall])
            sign[wall] = -1.0
            started = ~entering
            near = started & (g1 < 4 * mg * acc)
            t1 = np.where(near, 5 * acc, t1)
            r = rows_all[near]
            if len(r):
                sign[r[g(t1[r], r) < 0]] = -1.0
            # a ray leaving from the surface starts where the search does, 5 accuracy out
            inside0 = started & np.where(near, sign < 0, g1 < 0)
            far_wall = started & (g(t2, rows_all) < 0)
        tmax = np.minimum(t2, 2e10)
        tmin = np.minimum(t1, tmax)
        if self.open:
            # an open surface's ray origin lying on the surface: step off it first
            r = rows_all[(tmin < acc) & (sign > 0)]
            if len(r):
                r = r[np.abs(g(tmin[r], r)) < 4 * mg * acc]
                tmin[r] = 5 * acc
                sign[r[g(tmin[r], r) < 0]] = -1.0
        searching = (tmax - tmin >= acc) & (count < self.max_trace)
        while searching.any():
            rows = rows_all[searching]
            found, t = self._find_root(o[rows], d[rows], tmin[rows], tmax[rows], sign[rows])
            got = rows[found]
            push(got, t[found], FUNCTION_SURFACE)
            tmin[got] = t[found] + 5 * acc
            sign[got] = -sign[got]
            searching[:] = False
            searching[got] = (tmax[got] - tmin[got] >= acc) & (count[got] < self.max_trace)
        if solid:
            # leave the solid where the ray leaves the container, if no exit was found
            still_inside = inside0 ^ (count % 2 == 1)
            r = rows_all[still_inside] if not self.open else rows_all[:0]
        else:
            r = rows_all[far_wall]
        push(r, t2[r], CONTAINER + np.clip(face2[r], 0, 5))
        order = np.argsort(slot_t, axis=1)
        out_t[live] = np.take_along_axis(slot_t, order, 1)
        out_part[live] = np.take_along_axis(slot_part, order, 1)
        start_inside[live] = inside0 & ~self.open
        return out_t, start_inside, out_part

    def search_start(self, o, d, t1, t2, sign):
        """The first piece of POV-Ray's halving on each ray's span [t1, t2], shared with the test
        oracle: (value along the ray, sign, ray lengths, stack of pieces, stack pointers).

        Each ray's stack holds pieces (ta, fa, tb, fb, L), its top at sp - 1; an ``open`` surface
        flips the sign of rays that start outside-negative so a root is where the value turns
        negative."""
        n = len(o)
        acc = self.accuracy
        length = np.ascontiguousarray(np.linalg.norm(d, axis=1))
        h = lambda t, rows, s: s * (self.f(o[rows] + t[:, None] * d[rows]) - self.threshold)
        rows = np.arange(n)
        f1 = h(t1, rows, sign)
        if self.open:
            flip = f1 < 0
            sign = np.where(flip, -sign, sign)
            f1 = np.where(flip, -f1, f1)
        f2 = h(t2, rows, sign)
        span = t2 - t1
        depth = int(np.ceil(np.log2(max(float(span.max()), acc) / acc))) + 3
        stack = np.zeros((n, depth + 1, 5))
        stack[:, 0] = np.stack([t1, f1, t2, f2, span], axis=1)
        sp = np.ones(n, np.int64)
        return h, sign, length, stack, sp

    def _find_root(self, o, d, t1, t2, sign):
        """POV-Ray's recursive halving, as one stack per ray; returns (found, t).

        The bookkeeping is the kernels' (``iso_advance``); numpy evaluates what it asks for: the
        function at the midpoints of the pieces it halves, and, for a robust search, the interval
        test (:meth:`_may_cross`) of every piece it pops."""
        n = len(o)
        acc, mg = self.accuracy, self.max_gradient
        h, sign, length, stack, sp = self.search_start(o, d, t1, t2, sign)
        found, result = np.zeros(n, np.int64), np.full(n, np.inf)
        # per ray: the piece it waits on (ta, fa, tb, fb, L or half, midpoint), what it waits for
        # (1: the function at the midpoint, into fm; 2: the range test, into verdict)
        pending, waiting, fm, verdict = np.zeros((n, 6)), np.zeros(n, np.int64), np.zeros(n), np.zeros(n, np.int64)
        out_rows, out_t, info = np.zeros(n, np.int64), np.zeros(n), np.zeros(2)
        kernels = compiled.get()
        while True:
            kernels.iso_advance(stack, sp, found, result, length, float(acc), float(mg), int(self.robust),
                                pending, waiting, fm, verdict, out_rows, out_t, info)
            k = int(info[0])
            if k == 0:
                break
            asked = out_rows[:k]
            test = waiting[asked] == 2
            r = asked[test]
            if len(r):
                verdict[r] = self._may_cross(o[r], d[r], pending[r, 0], pending[r, 2], sign[r])
            r = asked[~test]
            if len(r):
                fm[r] = h(out_t[:k][~test], r, sign[r])
        self.gradient_found = max(self.gradient_found, float(info[1]))
        return found.astype(bool), result

    def _may_cross(self, o, d, ta, tb, sign):
        """Interval arithmetic: can f - threshold be zero on the box around the piece?"""
        from ..functions.intervals import function_range
        pa = o + ta[:, None] * d
        pb = o + tb[:, None] * d
        lo, hi = function_range(self.function, np.minimum(pa, pb), np.maximum(pa, pb))
        return (lo - self.threshold <= 0) & (hi - self.threshold >= 0)

    # -- normals -----------------------------------------------------------------
    def local_normal(self, p, part):
        n = np.empty_like(p)
        wall = part >= CONTAINER
        if wall.any():
            n[wall] = self.container_normal(p[wall], part[wall] - CONTAINER)
        if (~wall).any():
            n[~wall] = self.gradient(p[~wall])
        return n

    def gradient(self, p):
        """The function's gradient at object-space points, by the chosen method."""
        if self.normal_method == "exact":
            from ..functions.gradient import gradient_function
            gx, gy, gz = gradient_function(self.function)
            x, y, z = p[:, 0], p[:, 1], p[:, 2]
            g = np.stack([gx(x, y, z), gy(x, y, z), gz(x, y, z)], axis=1)
        else:
            e = self.accuracy
            steps = np.eye(3) * e
            if self.normal_method == "central":
                g = np.stack([self.f(p + s) - self.f(p - s) for s in steps], axis=1)
            else:
                f0 = self.f(p)
                g = np.stack([self.f(p + s) - f0 for s in steps], axis=1)
        zero = ~np.any(g != 0, axis=1)
        g[zero] = (1.0, 0.0, 0.0)
        return g / np.linalg.norm(g, axis=1)[:, None]
