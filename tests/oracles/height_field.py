"""Test oracle: the height field's box test, pyramid walk and normals in numpy, a batch of rays at a time.

This was tracer/shapes/height_field.py's numpy reading (run with ``POVC_KERNELS=numpy`` and inside CSG)
before the walk's kernels (tracer/compiled/kernels/height_field.py) became the only ones the tracer
runs; tests/test_height_field_kernels.py checks the kernels against it.
"""
import numpy as np

TOLERANCE = 1e-6      # the nearest distance a hit may have
EPS = 1e-10           # rays almost parallel to a triangle miss it


class NumpyHeightField:
    """The numpy walk over a :class:`tracer.shapes.height_field.HeightField`'s grid and pyramid."""

    def __init__(self, shape):
        for name in ("h", "nx", "nz", "scale", "ymin", "ymax", "levels", "_flat", "smooth", "transform"):
            setattr(self, name, getattr(shape, name))
        self.normals = getattr(shape, "normals", None)

    def crossings(self, o, d):
        n = len(o)
        go = o * self.scale
        gd = d * self.scale
        t_out = np.full((n, 2), np.inf)
        t0, t1 = self._box(go, gd)
        live = np.nonzero(t0 <= t1)[0]
        if len(live):
            t_out[live] = self._walk(go[live], gd[live], t0[live], t1[live])
        order = np.argsort(t_out, axis=1)
        t_out = np.take_along_axis(t_out, order, 1)
        return t_out, np.zeros(n, bool), np.zeros((n, 2), np.int8)

    def _box(self, o, d):
        lo = np.array([0.0, self.ymin, 0.0])
        hi = np.array([self.nx - 1.0, self.ymax, self.nz - 1.0])
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = 1.0 / d
            ta, tb = (lo - o) * inv, (hi - o) * inv
        parallel = ~np.isfinite(inv) | (np.abs(d) < 1e-300)
        inside = (o >= lo) & (o <= hi)
        ta = np.where(parallel, np.where(inside, -np.inf, np.inf), ta)
        tb = np.where(parallel, np.where(inside, np.inf, -np.inf), tb)
        near = np.nan_to_num(np.minimum(ta, tb), nan=-np.inf).max(axis=1)
        far = np.nan_to_num(np.maximum(ta, tb), nan=np.inf).min(axis=1)
        near = np.maximum(near, TOLERANCE)
        return near, np.where(far > near, far, -np.inf)

    def _cell_hits(self, o, d, cx, cz, tmin, tmax):
        """Both triangles of cells (cx, cz): (N, 2) hit distances (inf where missed)."""
        h = self.h
        y1, y2 = h[cz, cx], h[cz, cx + 1]
        y3, y4 = h[cz + 1, cx], h[cz + 1, cx + 1]
        fx, fz = cx.astype(np.float64), cz.astype(np.float64)
        out = np.full((len(o), 2), np.inf)
        for k, (px, py, pz, nx_, nz_) in enumerate(((fx, y1, fz, y1 - y2, y1 - y3),
                                                     (fx + 1, y4, fz + 1, y3 - y4, y2 - y4))):
            dot = nx_ * d[:, 0] + d[:, 1] + nz_ * d[:, 2]
            ok = np.abs(dot) > EPS
            with np.errstate(divide="ignore", invalid="ignore"):
                depth = (nx_ * (px - o[:, 0]) + (py - o[:, 1]) + nz_ * (pz - o[:, 2])) / np.where(ok, dot, 1.0)
            ok &= (depth >= tmin) & (depth <= tmax)
            s = o[:, 0] + depth * d[:, 0] - fx
            t = o[:, 2] + depth * d[:, 2] - fz
            if k == 0:
                ok &= (s >= -0.0001) & (t >= -0.0001) & (s + t <= 1.0001)
            else:
                ok &= (s <= 1.0001) & (t <= 1.0001) & (s + t >= 0.9999)
            out[:, k] = np.where(ok, depth, np.inf)
        return out

    def _walk(self, o, d, tstart, tend):
        """The hits of the first cell along each ray that has any (grid space)."""
        m = len(o)
        result = np.full((m, 2), np.inf)
        top = len(self.levels) - 1
        level = np.full(m, top, np.int64)
        t = tstart.copy()
        rows = np.arange(m)
        ncx, ncz = self.nx - 1, self.nz - 1
        adx, adz = np.abs(d[:, 0]), np.abs(d[:, 2])
        step = 1e-7 / np.maximum(np.maximum(adx, adz), 1e-300)   # a nudge of 1e-7 cells
        with np.errstate(divide="ignore"):
            invx = np.where(adx > 0, 1.0 / np.where(adx > 0, d[:, 0], 1.0), np.inf)
            invz = np.where(adz > 0, 1.0 / np.where(adz > 0, d[:, 2], 1.0), np.inf)
        vertical = (adx < 1e-10) & (adz < 1e-10)
        act = rows
        for _ in range(100000):
            if len(act) == 0:
                break
            oa, da = o[act], d[act]
            ta, la = t[act], level[act]
            p = oa + ta[:, None] * da
            cx = np.clip(np.floor(p[:, 0]).astype(np.int64), 0, ncx - 1)
            cz = np.clip(np.floor(p[:, 2]).astype(np.int64), 0, ncz - 1)
            size = np.left_shift(1, la)
            nxi, nzi = cx >> la, cz >> la
            x0 = (nxi * size).astype(np.float64)
            z0 = (nzi * size).astype(np.float64)
            x1 = np.minimum(x0 + size, ncx)
            z1 = np.minimum(z0 + size, ncz)
            dxa, dza = da[:, 0], da[:, 2]
            with np.errstate(invalid="ignore"):
                tx = np.where(dxa > 0, (x1 - oa[:, 0]) * invx[act],
                              np.where(dxa < 0, (x0 - oa[:, 0]) * invx[act], np.inf))
                tz = np.where(dza > 0, (z1 - oa[:, 2]) * invz[act],
                              np.where(dza < 0, (z0 - oa[:, 2]) * invz[act], np.inf))
            texit = np.minimum(np.minimum(tx, tz), tend[act])
            texit = np.where(vertical[act], tend[act], texit)
            ya = oa[:, 1] + ta * da[:, 1]
            yb = oa[:, 1] + texit * da[:, 1]
            ylo, yhi = np.minimum(ya, yb), np.maximum(ya, yb)
            # the node's height range
            lo = np.empty(len(act))
            hi = np.empty(len(act))
            for lv in np.unique(la):
                sel = la == lv
                flo, fhi, width = self._flat[lv]
                idx = nzi[sel] * width + nxi[sel]
                lo[sel], hi[sel] = flo[idx], fhi[idx]
            overlap = (yhi >= lo - 1e-9) & (ylo <= hi + 1e-9)
            leaf = overlap & (la == 0)
            descend = overlap & (la > 0)
            advance = ~overlap
            done = np.zeros(len(act), bool)
            if leaf.any():
                li = np.nonzero(leaf)[0]
                r = act[li]
                hits = self._cell_hits(oa[li], da[li], cx[li], cz[li], tstart[r], tend[r])
                got = np.isfinite(hits).any(axis=1)
                result[r[got]] = hits[got]
                done[li[got]] = True
                advance[li[~got]] = True
            level[act[descend]] -= 1
            adv = np.nonzero(advance)[0]
            ra = act[adv]
            t[ra] = texit[adv] + step[ra]
            level[ra] = np.minimum(level[ra] + 1, top)
            done[adv[(t[ra] > tend[ra]) | vertical[ra]]] = True
            act = act[~done]
        return result

    # -- normals -------------------------------------------------------------
    def local_normal(self, p, part):
        g = p * self.scale
        px = np.clip(np.floor(g[:, 0]).astype(np.int64), 0, self.nx - 2)
        pz = np.clip(np.floor(g[:, 2]).astype(np.int64), 0, self.nz - 2)
        # POV-Ray takes the cell by truncation, then clamps it
        px = np.clip(np.trunc(g[:, 0]).astype(np.int64), None, self.nx - 2)
        pz = np.clip(np.trunc(g[:, 2]).astype(np.int64), None, self.nz - 2)
        px, pz = np.maximum(px, 0), np.maximum(pz, 0)
        x, z = g[:, 0] - px, g[:, 2] - pz
        s = self.scale
        if not self.smooth:
            h = self.h
            lower = x + z <= 1.0
            y1 = np.where(lower, h[pz, px], h[pz + 1, px + 1])
            y2 = np.where(lower, h[pz, px + 1], h[pz + 1, px])
            y3 = np.where(lower, h[pz + 1, px], h[pz, px + 1])
            nx_ = np.where(lower, y1 - y2, y2 - y1)
            nz_ = np.where(lower, y1 - y3, y3 - y1)
            return np.stack([nx_, np.ones_like(nx_), nz_], 1) * s
        # smooth: corner normals to the world, normalised, blended, back to object space
        m = self.transform
        corners = []
        for dz, dx in ((0, 0), (0, 1), (1, 0), (1, 1)):
            nrm = m.normal(self.normals[pz + dz, px + dx] * s)
            length = np.linalg.norm(nrm, axis=1, keepdims=True)
            corners.append(nrm / np.where(length > 0, length, 1.0))
        u, v = (1.0 - x)[:, None], (1.0 - z)[:, None]
        xx, zz = x[:, None], z[:, None]
        world = v * (u * corners[0] + xx * corners[1]) + zz * (u * corners[2] + xx * corners[3])
        return world @ m.matrix[:3, :3]
