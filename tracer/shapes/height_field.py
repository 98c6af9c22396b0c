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

The cells are walked ray by ray over a min/max pyramid of the heights (kernel
code: ``tracer/compiled/kernels/height_field.py``, the flat table's rows and the
batch path here alike; ``tests/oracles/height_field.py`` keeps the numpy walk it
replaced): a ray skips a whole node of the pyramid when its height over the node
stays outside the node's height range, and descends otherwise; at the finest
level it tests the cell's two triangles.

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
        self._normals_flat = np.ascontiguousarray(self.normals.ravel()) if self.smooth else np.zeros(3)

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
        self._heights = np.ascontiguousarray(h.ravel())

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

    # -- crossings and normals: the kernels' (tracer/compiled/kernels/height_field.py) ----------
    def _grid(self):
        """The numbers the batch kernels take: grid scale, samples across and along, the box's floor
        and ceiling, the pyramid's top level."""
        return np.array([*self.scale, self.nx, self.nz, self.ymin, self.ymax, len(self.levels) - 1], dtype=np.float64)

    def _walk(self, o, d, trail):
        t = np.empty((len(o), 2))
        compiled.get().hf_crossings(np.ascontiguousarray(o, np.float64), np.ascontiguousarray(d, np.float64),
                                    self._grid(), self._heights, self._lo_all, self._hi_all, self._offsets,
                                    self._widths, trail, t)
        return t

    def crossings(self, o, d):
        n = len(o)
        return self._walk(o, d, np.zeros(0)), np.zeros(n, bool), np.zeros((n, 2), np.int8)

    def walked_cells(self, o, d) -> tuple[list, float]:
        """The cells (column, row) the walk tests along one object-space ray, in order, and the
        ray's first crossing (inf: none), for the explain tools."""
        trail = np.zeros(1 + 2 * 4 * (self.nx + self.nz))
        t = self._walk(np.reshape(o, (1, 3)), np.reshape(d, (1, 3)), trail)
        count = int(trail[0])
        cells = trail[1:1 + 2 * count].astype(np.int64).reshape(-1, 2)
        return [tuple(c) for c in cells.tolist()], float(t[0, 0])

    def local_normal(self, p, part):
        m = self.transform
        frame = np.concatenate([m.inverse[:3, :3].ravel(), m.matrix[:3, :3].ravel()])
        out = np.empty((len(p), 3))
        compiled.get().hf_normals(np.ascontiguousarray(p, np.float64), self._grid(), int(self.smooth), self._heights,
                                  self._normals_flat, frame, out)
        return out
