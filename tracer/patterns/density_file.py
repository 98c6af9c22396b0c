"""density_file df3 "file": the values of a 3D grid file (POV-Ray's df3) in the unit cube.

A df3 file is three big-endian 16-bit sizes (x, y, z), then one value per
cell, x fastest, of 8, 16 or 32 bits (big-endian) as the file's length
says; a value is read as a fraction of its type's largest.  The grid fills
the cube [0, 1)^3; outside it the value is 0.  ``interpolate 0`` takes the
cell holding the point, ``1`` blends the eight cells around it (trilinearly,
wrapping past the last cell to the first, as POV-Ray does).
"""
from __future__ import annotations

import numpy as np

from .registry import pattern

NO_INTERPOLATION, TRILINEAR = 0, 1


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
    if int(pig.interpolate) != TRILINEAR:
        raise ValueError(f"density_file interpolate {pig.interpolate} is not supported yet (only 0 and 1)")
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
