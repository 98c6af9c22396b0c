"""density_file df3 "file": the values of a 3D grid file (POV-Ray's df3) in the unit cube.

A df3 file is three big-endian 16-bit sizes (x, y, z), then one value per
cell, x fastest, of 8, 16 or 32 bits (big-endian) as the file's length
says; a value is read as a fraction of its type's largest.  The grid fills
the cube [0, 1)^3; outside it the value is 0.  ``interpolate 0`` takes the
cell holding the point, ``1`` blends the eight cells around it (trilinearly,
wrapping past the last cell to the first, as POV-Ray does), ``2`` the 64
around it (Catmull-Rom cubics along z, then y, then x, in single precision
as POV-Ray computes them).  Below 0 (a cubic's overshoot) the value is 0.
"""
from __future__ import annotations

import numpy as np

from .registry import pattern

NO_INTERPOLATION, TRILINEAR, TRICUBIC = 0, 1, 2
INTERPOLATIONS = (NO_INTERPOLATION, TRILINEAR, TRICUBIC)
SIZE_T = 1 << 64        # POV-Ray's cell indices are unsigned: one before 0 wraps modulo 2^64


def read_df3(path) -> np.ndarray:
    """The file's values (z, y, x) as fractions of their type's largest value."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 6:
        raise ValueError(f"{path}: not a df3 density file (shorter than its header)")
    sx, sy, sz = np.frombuffer(data[:6], dtype=">u2").astype(np.int64)
    body = data[6:]
    cells = int(sx * sy * sz)
    for width, dtype, top in ((4, ">u4", 4294967295.0), (2, ">u2", 65535.0), (1, "u1", 255.0)):
        if cells * width == len(body):
            values = np.frombuffer(body, dtype=dtype).astype(np.float64) / top
            return values.reshape(int(sz), int(sy), int(sx))
    raise ValueError(f"{path}: invalid density file size")


@pattern("density_file", params={"density": None, "interpolate": NO_INTERPOLATION})
def _density_file(p, pig, gen):
    if pig.density is None:
        raise ValueError("a density_file pattern needs its file")
    grid = pig.density
    sz, sy, sx = grid.shape
    out = np.zeros(len(p))
    inside = np.all((p >= 0.0) & (p < 1.0), axis=1)
    if not inside.any():
        return out
    q = p[inside] * np.array([sx, sy, sz], dtype=np.float64)
    low = q.astype(np.int64)
    if int(pig.interpolate) == NO_INTERPOLATION:
        ok = np.all(low < np.array([sx, sy, sz]), axis=1)
        value = np.zeros(len(q))
        value[ok] = grid[low[ok, 2], low[ok, 1], low[ok, 0]]
        out[inside] = value
        return out
    if int(pig.interpolate) == TRICUBIC:
        out[inside] = np.maximum(_tricubic(grid, q, low), 0.0)
        return out
    if int(pig.interpolate) != TRILINEAR:
        raise ValueError(f"density_file interpolate {pig.interpolate} is not supported yet (only 0, 1 and 2)")
    x1, y1, z1 = low[:, 0], low[:, 1], low[:, 2]
    x2, y2, z2 = (x1 + 1) % sx, (y1 + 1) % sy, (z1 + 1) % sz
    xx, yy, zz = (q[:, i] - np.floor(q[:, i]) for i in range(3))
    xi, yi = 1.0 - xx, 1.0 - yy
    f = lambda z, y, x: grid[z, y, x]
    out[inside] = (((f(z1, y1, x1) * xi + f(z1, y1, x2) * xx) * yi + (f(z1, y2, x1) * xi + f(z1, y2, x2) * xx) * yy)
                   * (1.0 - zz)
                   + ((f(z2, y1, x1) * xi + f(z2, y1, x2) * xx) * yi + (f(z2, y2, x1) * xi + f(z2, y2, x2) * xx) * yy)
                   * zz)
    return out


def _cell(index, size):
    """A neighbour's cell along one axis as POV-Ray finds it: (index mod 2^64) mod size."""
    wrapped = np.where(index < 0, (SIZE_T - 1) % size if size else 0, index % max(size, 1))
    # -1 is the only negative index (one before the first cell); its unsigned value is 2^64 - 1
    return wrapped.astype(np.int64)


def _cubic(t, fa, fb, fc, fd):
    """The Catmull-Rom cubic through fb (t = 0) and fc (t = 1), in POV-Ray's single precision."""
    f32, f64 = np.float32, np.float64
    b = f32(f64(fc - fa) * 0.5)
    d = f32(f64(fd - fb) * 0.5)
    e = f32(2.0 * f64(fb - fc) + f64(b) + f64(d))
    f = f32(-3.0 * f64(fb - fc) - 2.0 * f64(b) - f64(d))
    return ((e * t + f) * t + b) * t + fb


def _tricubic(grid, q, low):
    """The 4 x 4 x 4 cells around each point (cell coordinates q, their floor ``low``) blended."""
    sz, sy, sx = grid.shape
    frac = (q - np.floor(q)).astype(np.float32)
    ks = [_cell(low[:, 2] + k, sz) for k in (-1, 0, 1, 2)]
    along_z = np.empty((4, 4, len(q)), np.float32)
    for i in range(4):
        ii = _cell(low[:, 0] + i - 1, sx)
        for j in range(4):
            jj = _cell(low[:, 1] + j - 1, sy)
            fa, fb, fc, fd = (grid[k, jj, ii].astype(np.float32) for k in ks)
            along_z[i, j] = _cubic(frac[:, 2], fa, fb, fc, fd)
    along_y = [_cubic(frac[:, 1], *along_z[i]) for i in range(4)]
    return _cubic(frac[:, 0], *along_y).astype(np.float64)
