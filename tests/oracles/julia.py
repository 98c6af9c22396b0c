"""Test oracle: the julia fractal's search, iteration and normals in numpy, a batch of rays at a time.

This was tracer/shapes/julia.py's numpy reading (run with ``POVC_KERNELS=numpy`` and inside CSG)
before the fractal's kernels (the same file, now) became the only ones the tracer runs;
tests/test_julia_kernels.py checks the kernels against it.
"""
import numpy as np

TOLERANCE = 1e-7
EPSILON = 1e-10


class NumpyJulia:
    """The numpy search over a :class:`tracer.shapes.julia.JuliaFractal`'s numbers."""

    def __init__(self, shape):
        for name in ("c", "algebra", "function", "iterations", "precision", "slice", "slice_distance",
                     "exit_value", "radius_squared"):
            setattr(self, name, getattr(shape, name))
        self.calls = []         # (rays' rows, escape steps) of every iteration, for counting

    # -- iteration -------------------------------------------------------------
    def _start(self, p, stack):
        s = self.slice
        w = (self.slice_distance - s[0] * p[:, 0] - s[1] * p[:, 1] - s[2] * p[:, 2]) / s[3]
        x, y, z = p[:, 0].copy(), p[:, 1].copy(), p[:, 2].copy()
        stack[:, 0, 0], stack[:, 1, 0], stack[:, 2, 0], stack[:, 3, 0] = x, y, z, w
        return x, y, z, w

    def _iterate(self, p, stack, direction=None):
        """Iterate points (writing the history); (inside, escape step, norm at escape)."""
        n = len(p)
        x, y, z, w = self._start(p, stack)
        c = self.c
        alive = np.ones(n, bool)
        step = np.full(n, self.iterations + 1, np.int64)
        norm = np.zeros(n)
        for i in range(1, self.iterations + 1):
            if self.algebra == "quaternion":
                d = y * y + z * z + w * w
                x2 = x * x
                total = d + x2
            else:
                yz = y * y + z * z
                xw = x * x + w * w
                total = xw + yz
            escaped = alive & (total > self.exit_value)
            if escaped.any():
                step[escaped] = i
                norm[escaped] = total[escaped]
                alive &= ~escaped
                if not alive.any():
                    break
            if self.algebra == "quaternion":
                if self.function == "sqr":
                    x2x = x * 2.0
                    ny = x2x * y + c[1]
                    nz = x2x * z + c[2]
                    nw = x2x * w + c[3]
                    nx = x2 - d + c[0]
                else:
                    tmp = 3.0 * x2 - d
                    nx = x * (x2 - 3.0 * d) + c[0]
                    ny = y * tmp + c[1]
                    nz = z * tmp + c[2]
                    nw = w * tmp + c[3]
            else:
                nx = xw - yz + c[0]
                ny = 2.0 * (x * y - z * w) + c[1]
                nz = 2.0 * (x * z - w * y) + c[2]
                nw = 2.0 * (x * w + y * z) + c[3]
            a = alive
            stack[a, 0, i], stack[a, 1, i], stack[a, 2, i], stack[a, 3, i] = nx[a], ny[a], nz[a], nw[a]
            x, y, z, w = (np.where(a, nx, x), np.where(a, ny, y), np.where(a, nz, z), np.where(a, nw, w))
        self.calls.append(np.minimum(step, self.iterations))
        return alive, step, norm

    def _d_iterate(self, p, direction, stack):
        """Iterate with a distance estimate: (inside, distance)."""
        inside, step, norm = self._iterate(p, stack)
        dist = np.full(len(p), self.precision)
        out = np.nonzero(~inside)[0]
        if len(out) == 0:
            return inside, dist
        st, nm = stack[out], norm[out]
        k = step[out]
        if self.algebra == "quaternion":
            base = 2.0 if self.function == "sqr" else 3.0
            x, y, z, w = st[:, 0, 0].copy(), st[:, 1, 0].copy(), st[:, 2, 0].copy(), st[:, 3, 0].copy()
            pw = np.full(len(out), 1.0 / base)
            for j in range(1, int(k.max())):
                m = j < k
                if not m.any():
                    break
                X, Y, Z, W = st[:, 0, j], st[:, 1, j], st[:, 2, j], st[:, 3, j]
                if self.function == "sqr":
                    xx = x * X - y * Y - z * Z - w * W
                    yy = x * Y + y * X + w * Z - z * W
                    zz = x * Z + z * X + y * W - w * Y
                    ww = x * W + w * X + z * Y - y * Z
                else:
                    xx = x * X - y * Y - z * Z - w * W
                    yy = x * Y + y * X - z * W + w * Z
                    zz = x * Z + y * W + z * X - w * Y
                    ww = x * W - y * Z + z * Y + w * X
                x, y, z, w = (np.where(m, xx, x), np.where(m, yy, y), np.where(m, zz, z), np.where(m, ww, w))
                pw = np.where(m, pw / base, pw)
            with np.errstate(divide="ignore", invalid="ignore"):
                dist[out] = pw * np.sqrt(nm / (x * x + y * y + z * z + w * w)) * np.log(nm)
            return inside, dist
        # hypercomplex z^2: a step from the gradient along the ray
        h = self._normal_hcompl(st, k - 1)
        step_len = np.einsum("ij,ij->i", h, direction[out])
        res = np.full(len(out), self.precision)
        ok = step_len < -TOLERANCE
        s2 = -2.0 * step_len
        ok &= (nm > self.precision * s2) & (nm < 30 * self.precision * s2)
        with np.errstate(divide="ignore", invalid="ignore"):
            res = np.where(ok, nm / s2, res)
        dist[out] = res
        return inside, dist

    # -- normals ---------------------------------------------------------------
    def _normal_hcompl(self, st, nmax):
        """POV-Ray's hypercomplex z^2 normal from histories ``st`` (M, 4, N+1) up to step nmax (M,)."""
        m = len(st)
        x, y, z, w = st[:, 0, 0].copy(), st[:, 1, 0].copy(), st[:, 2, 0].copy(), st[:, 3, 0].copy()
        pw = np.full(m, 2.0)
        top = int(nmax.max()) if m else 0
        for i in range(1, top):
            sel = i < nmax
            X, Y, Z, W = st[:, 0, i], st[:, 1, i], st[:, 2, i], st[:, 3, i]
            xx = X * x - Y * y - Z * z + W * w
            yy = Y * x + X * y - W * z - Z * w
            zz = Z * x - W * y + X * z - Y * w
            ww = W * x + Z * y + Y * z + X * w
            x, y, z, w = (np.where(sel, xx, x), np.where(sel, yy, y), np.where(sel, zz, z), np.where(sel, ww, w))
            pw = np.where(sel, pw * 2.0, pw)
        rows = np.arange(m)
        idx = np.clip(nmax, 0, st.shape[2] - 1)
        n1 = st[rows, 0, idx] * pw
        n2 = st[rows, 1, idx] * pw
        n3 = st[rows, 2, idx] * pw
        n4 = st[rows, 3, idx] * pw
        return np.stack([x * n1 + y * n2 + z * n3 + w * n4,
                         -y * n1 + x * n2 - w * n3 + z * n4,
                         -z * n1 - w * n2 + x * n3 + y * n4], 1)

    def _normal(self, st):
        """The normal from full histories (M, 4, N+1), as POV-Ray's Normal_Calc."""
        nmax = self.iterations
        if self.algebra == "hypercomplex":
            return self._normal_hcompl(st, np.full(len(st), nmax))
        m = len(st)
        n = [[np.full(m, 1.0 if r == col else 0.0) for col in range(4)] for r in range(3)]
        x, y, z, w = st[:, 0, 0], st[:, 1, 0], st[:, 2, 0], st[:, 3, 0]
        for i in range(1, nmax + 1):
            if self.function == "sqr":
                for row in n:
                    n1, n2, n3, n4 = row
                    tmp = n1 * x - n2 * y - n3 * z - n4 * w
                    row[1] = n1 * y + x * n2
                    row[2] = n1 * z + x * n3
                    row[3] = n1 * w + x * n4
                    row[0] = tmp
            else:
                tmp = y * y + z * z + w * w
                x2 = x * x
                x3 = x2 - tmp
                x4 = 3.0 * x2 - tmp
                for row in n:
                    n1, n2, n3, n4 = row
                    dtmp = 2.0 * (n2 * y + n3 * z + n4 * w)
                    dtmp2 = 6.0 * x * n1 - dtmp
                    row[0] = (n1 * x3 - x * dtmp) * 3.0
                    row[1] = n2 * x4 + y * dtmp2
                    row[2] = n3 * x4 + z * dtmp2
                    row[3] = n4 * x4 + w * dtmp2
            x, y, z, w = st[:, 0, i], st[:, 1, i], st[:, 2, i], st[:, 3, i]
        return np.stack([r[0] * x + r[1] * y + r[2] * z + r[3] * w for r in n], 1)

    # -- the search --------------------------------------------------------------
    def search(self, o, d):
        """(t (N,), start inside (N,), object-space normal (N, 3)) of the first crossing."""
        n = len(o)
        t_out = np.full(n, np.inf)
        normal_out = np.zeros((n, 3))
        start_inside = np.zeros(n, bool)
        length2 = np.einsum("ij,ij->i", d, d)
        ok = length2 > 0
        length = np.sqrt(np.where(ok, length2, 1.0))
        D = d / length[:, None]
        # the bounding sphere (POV-Ray's Sphere::Intersect, centre 0)
        oc = -o
        oc2 = np.einsum("ij,ij->i", oc, oc)
        tca = np.einsum("ij,ij->i", oc, D)
        ok &= ~((oc2 >= self.radius_squared) & (tca < EPSILON))
        half2 = self.radius_squared - oc2 + tca * tca
        ok &= half2 > EPSILON
        half = np.sqrt(np.where(ok, half2, 0.0))
        depth, depth_max = tca - half, tca + half
        ok &= depth_max >= TOLERANCE
        rows = np.nonzero(ok)[0]
        if len(rows) == 0:
            return t_out, start_inside, normal_out
        o, D = o[rows], D[rows]
        depth = np.maximum(depth[rows], TOLERANCE)
        dmax = depth_max[rows]
        m = len(rows)
        stack = np.zeros((m, 4, self.iterations + 1))
        pt = o + D * depth[:, None]
        cur, dist = self._d_iterate(pt, D, stack)
        start_inside[rows] = cur
        valid = np.ones(m, bool)
        if cur.any():
            c = np.nonzero(cur)[0]
            pt[c] += 2.0 * TOLERANCE * D[c]
            depth[c] += 2.0 * TOLERANCE
            valid[c[depth[c] > dmax[c]]] = False
            c = c[valid[c]]
            if len(c):
                sub = stack[c]
                cur[c], dist[c] = self._d_iterate(pt[c], D[c], sub)
                stack[c] = sub
        ip = pt.copy()
        crossed = np.zeros(m, bool)
        marching = valid.copy()
        while marching.any():
            a = np.nonzero(marching)[0]
            dist[a] = np.maximum(dist[a], self.precision)
            depth[a] += dist[a]
            gone = depth[a] > dmax[a]
            valid[a[gone]] = False
            marching[a[gone]] = False
            a = a[~gone]
            if len(a) == 0:
                break
            ip[a] = pt[a]
            pt[a] += dist[a, None] * D[a]
            sub = stack[a]
            nxt, dnext = self._d_iterate(pt[a], D[a], sub)
            stack[a] = sub
            changed = nxt != cur[a]
            ch = a[changed]
            depth[ch] -= dist[ch]
            crossed[ch] = True
            marching[ch] = False
            same = a[~changed]
            dist[same] = dnext[~changed]
        # bisection
        last = np.zeros(m, bool)
        b = np.nonzero(crossed)[0]
        while len(b):
            b = b[dist[b] > TOLERANCE]
            if len(b) == 0:
                break
            dist[b] *= 0.5
            mid = ip[b] + dist[b, None] * D[b]
            sub = stack[b]
            res, _, _ = self._iterate(mid, sub)
            stack[b] = sub
            last[b] = res
            keep = res == cur[b]
            k = b[keep]
            ip[k] = mid[keep]
            depth[k] += dist[k]
            over = k[depth[k] > dmax[k]]
            crossed[over] = False
            b = b[~np.isin(b, over)]
        hit = np.nonzero(crossed)[0]
        if len(hit) == 0:
            return t_out, start_inside, normal_out
        outside_start = hit[~cur[hit]]
        ip[outside_start] += dist[outside_start, None] * D[outside_start]
        depth[outside_start] += dist[outside_start]
        redo = np.concatenate([outside_start, hit[cur[hit] & (last[hit] != cur[hit])]])
        if len(redo):
            sub = stack[redo]
            self._iterate(ip[redo], sub)
            stack[redo] = sub
        normals = self._normal(stack[hit])
        t_out[rows[hit]] = depth[hit] / length[rows[hit]]
        normal_out[rows[hit]] = normals
        return t_out, start_inside, normal_out

