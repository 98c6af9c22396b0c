"""Test oracle: POV-Ray's lattice noise, vector noise and turbulence in numpy, array at a time.

These were tracer/noise.py's numpy branches before the kernels' noise (tracer/compiled/kernels/noise.py)
became the only one the tracer runs; tests/test_noise.py checks the kernels against them to the bit.
"""
import numpy as np

from tracer.noise import _smooth, fractal_sum, tables


def _lattice(c):
    """Cell index (wrapped to 4096) and fraction of one coordinate, as POV-Ray splits it."""
    n = np.where(c >= 0, np.trunc(c), np.trunc(c - (1.0 - 1e-10)))
    return (n.astype(np.int64) + 10000) & 0xFFF, c - n


def lattice_sum(x, y, z, offset=0):
    """The blended lattice sum; ``offset`` picks another slice of the table (vector noise)."""
    values, h = tables()
    values = values[offset:]
    ix, fx = _lattice(x)
    iy, fy = _lattice(y)
    iz, fz = _lattice(z)
    sx, sy, sz = _smooth(fx), _smooth(fy), _smooth(fz)
    total = np.zeros(np.shape(x))
    for dx, wx, ux in ((0, 1 - sx, fx), (1, sx, fx - 1)):
        for dy, wy, uy in ((0, 1 - sy, fy), (1, sy, fy - 1)):
            hxy = h[h[ix + dx] ^ (iy + dy)]
            for dz, wz, uz in ((0, 1 - sz, fz), (1, sz, fz - 1)):
                k = h[hxy ^ (iz + dz)] & 0xFF
                total += wx * wy * wz * (values[k] * 0.5 + values[k + 1] * ux
                                         + values[k + 2] * uy + values[k + 3] * uz)
    return total


def dnoise(x, y, z):
    x, y, z = np.broadcast_arrays(*(np.asarray(c, dtype=np.float64) for c in (x, y, z)))
    return np.stack([lattice_sum(x, y, z, k) for k in (0, 4, 8)], axis=-1)


def turbulence(p, octaves=6, omega=0.5, lam=2.0, generator=2):
    """The turbulence summed in numpy over the oracle's noise (tracer.noise.fractal_sum's reading)."""
    return fractal_sum(p, octaves, omega, lam, int(generator) & 3)


def turbulence_warp(p, amount, octaves=6, omega=0.5, lam=2.0):
    octaves = int(min(max(octaves, 1), 10))
    total = dnoise(p[:, 0], p[:, 1], p[:, 2])
    weight, scale = 1.0, 1.0
    for _ in range(2, octaves + 1):
        weight *= omega
        scale *= lam
        q = p * scale
        total = total + weight * dnoise(q[:, 0], q[:, 1], q[:, 2])
    return p + np.asarray(amount, dtype=np.float64) * total
