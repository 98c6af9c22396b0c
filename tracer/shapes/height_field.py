"""height_field { png "file" (tracer/height_images.py) | function W, H { f } [smooth] [water_level w] }: a terrain mesh.

The object space is POV-Ray's: the W x H samples span x in [0, 1] and
z in [0, 1] (the image's first row at z = 1), heights are 16-bit values
h / 65536 in y.  Internally everything runs in *grid space*, where sample
(i, j) sits at x = i, z = j and y is the raw 16-bit height (object space
scaled by (W - 1, 65536, H - 1); ray parameters t are unchanged).

Each grid cell (x, z) is two triangles split along the diagonal from
(x + 1, z) to (x, z + 1): (x, z), (x + 1, z), (x, z + 1) and
(x + 1, z + 1), (x, z + 1), (x + 1, z), tested with POV-Ray's tolerances.
As in POV-Ray, the first cell along the ray (inside the bounding box,
whose floor is the water level) that holds a hit ends the search, and
both of its triangles' hits are reported.

The cells are walked for all rays of a batch at once over a min/max
pyramid of the heights: a ray skips a whole node of the pyramid when its
height over the node stays outside the node's height range, and descends
otherwise; at the finest level it tests the cell's two triangles.

``smooth`` normals are POV-Ray's: per sample, the sum of the normalised
normals of the four triangles (sample, right, up), (sample, up, left), ...
around it, computed in grid space, normalised and stored as 16-bit
integers; at a hit the four corner normals of its cell are carried to the
world, normalised, blended bilinearly and normalised again.
"""
from __future__ import annotations

import numpy as np

from .. import compiled
from ..height_images import float32, hf_value, wrapped_hf_value

from .base import Shape

OFFSET = 0.001        # the bounding box's margin above and below (raw height units)
TOLERANCE = 1e-6      # the nearest distance a hit may have
EPS = 1e-10           # rays almost parallel to a triangle miss it


# ------------------------------------------------------------------ height data
def heights_from_function(fn, width, height):
    """``function W, H { f }``: f(u, v, 0) at u = i / (W - 1), v = j / (H - 1), stored as 16-bit grey."""
    w, h = int(width + 0.5), int(height + 0.5)
    if w < 2 or h < 2:
        raise ValueError("a height field function needs at least 2 x 2 samples")
    u = np.arange(w) / (w - 1)
    v = np.arange(h) / (h - 1)
    uu, vv = np.meshgrid(u, v)
    values = np.asarray(fn(uu.ravel(), vv.ravel(), np.zeros(uu.size)), dtype=np.float64)
    values = np.broadcast_to(values, (uu.size,)).reshape(h, w)
    stored = wrapped_hf_value(float32(values) * np.float32(65535))
    return hf_value(float32(stored) / np.float32(65535) * np.float32(65535))


# ------------------------------------------------------------------ the shape
class HeightField(Shape):
    def __init__(self, heights, *, smooth=False, water_level=0.0, **kw):
        super().__init__(**kw)
        rows = np.asarray(heights, dtype=np.int64)
        if rows.ndim != 2 or rows.shape[0] < 2 or rows.shape[1] < 2:
            raise ValueError("a height field needs at least 2 x 2 samples")
        # grid row z = 0 is the image's last row
        self.h = rows[::-1].astype(np.float64)          # h[z, x]
        self.nz, self.nx = self.h.shape
        self.smooth = bool(smooth)
        self.water = 65536.0 * float(water_level)
        self.scale = np.array([self.nx - 1.0, 65536.0, self.nz - 1.0])
        self.ymin = max(float(self.h.min()), self.water) - OFFSET
        self.ymax = float(self.h.max()) + OFFSET
        self._build_pyramid()
        if self.smooth:
            self.normals = self._vertex_normals()

    def local_bounds(self):
        return (np.array([0.0, self.ymin, 0.0]) / self.scale,
                np.array([self.nx - 1.0, self.ymax, self.nz - 1.0]) / self.scale)

    # -- acceleration ------------------------------------------------------
    def _build_pyramid(self):
        h = self.h
        c = np.stack([h[:-1, :-1], h[:-1, 1:], h[1:, :-1], h[1:, 1:]])
        lo, hi = c.min(axis=0), c.max(axis=0)          # per cell (z, x)
        self.levels = [(lo, hi)]
        while lo.shape[0] > 1 or lo.shape[1] > 1:
            pz, px = lo.shape[0] % 2, lo.shape[1] % 2
            lo = np.pad(lo, ((0, pz), (0, px)), constant_values=np.inf)
            hi = np.pad(hi, ((0, pz), (0, px)), constant_values=-np.inf)
            lo = np.minimum(np.minimum(lo[0::2, 0::2], lo[0::2, 1::2]), np.minimum(lo[1::2, 0::2], lo[1::2, 1::2]))
            hi = np.maximum(np.maximum(hi[0::2, 0::2], hi[0::2, 1::2]), np.maximum(hi[1::2, 0::2], hi[1::2, 1::2]))
            self.levels.append((lo, hi))
        # flat copies for fancy indexing: level -> (flat lo, flat hi, width)
        self._flat = [(a.ravel(), b.ravel(), a.shape[1]) for a, b in self.levels]
        # and all levels end to end, for the compiled walk
        self._lo_all = np.concatenate([f[0] for f in self._flat])
        self._hi_all = np.concatenate([f[1] for f in self._flat])
        self._offsets = np.cumsum([0] + [len(f[0]) for f in self._flat[:-1]]).astype(np.int64)
        self._widths = np.array([f[2] for f in self._flat], dtype=np.int64)

    # -- smooth normals ----------------------------------------------------
    def _vertex_normals(self):
        h = self.h
        nz, nx = h.shape
        total = np.zeros((nz, nx, 3))
        zz, xx = np.meshgrid(np.arange(nz), np.arange(nx), indexing="ij")
        # (dx1, dz1, dx2, dz2): the two other corners of each of the four triangles
        for dx1, dz1, dx2, dz2 in ((1, 0, 0, 1), (0, 1, -1, 0), (-1, 0, 0, -1), (0, -1, 1, 0)):
            x1, z1, x2, z2 = xx + dx1, zz + dz1, xx + dx2, zz + dz2
            ok = (x1 >= 0) & (x1 < nx) & (z1 >= 0) & (z1 < nz) & (x2 >= 0) & (x2 < nx) & (z2 >= 0) & (z2 < nz)
            y0 = h
            y1 = h[np.clip(z1, 0, nz - 1), np.clip(x1, 0, nx - 1)]
            y2 = h[np.clip(z2, 0, nz - 1), np.clip(x2, 0, nx - 1)]
            t0 = np.stack([np.full_like(y0, dx2), y2 - y0, np.full_like(y0, dz2)], -1)
            t1 = np.stack([np.full_like(y0, dx1), y1 - y0, np.full_like(y0, dz1)], -1)
            n = np.cross(t0, t1)
            length = np.linalg.norm(n, axis=-1, keepdims=True)
            n = np.where(length > EPS, n / np.where(length > EPS, length, 1.0), np.array([0.0, 1.0, 0.0]))
            n = np.where(n[..., 1:2] < 0, -n, n)
            total += np.where(ok[..., None], n, 0.0)
        length = np.linalg.norm(total, axis=-1, keepdims=True)
        total = np.where(length > EPS, total / np.where(length > EPS, length, 1.0), np.array([0.0, 1.0, 0.0]))
        return np.trunc(32767 * total)        # stored as shorts

    # -- crossings ---------------------------------------------------------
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
        kernels = compiled.load()
        if kernels is not None:
            # the same walk, ray by ray in compiled code
            c = np.ascontiguousarray
            kernels.hf_walk(c(o), c(d), c(tstart), c(tend), c(self.h), self._lo_all, self._hi_all,
                            self._offsets, self._widths, len(self.levels) - 1, result)
            return result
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
