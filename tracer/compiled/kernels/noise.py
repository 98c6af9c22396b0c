"""POV-Ray's solid noise, turbulence and multifractals, point by point (``noise_tables``' tables).

Generators 1 and 2 blend a lattice of values and gradients (the tables are arguments);
generator 3 is Perlin's gradient noise on a 2048 lattice, its tables compiled in as constants.
The batch entries at the end serve the numpy stages (``tracer/noise.py``).
"""

import math

import numpy as np

from ..jit import kernel
from ..noise_tables import PERLIN_SIZE, perlin_tables

# generator 3's gradients (4098, 3) and permutation (4098,): constants of the compiled code
PERLIN_GRADIENTS, PERLIN_PERMUTATION = perlin_tables()
_PERLIN_MASK = PERLIN_SIZE - 1
_PERLIN_ROLL = 10000000.023157213      # moves every coordinate far from 0, as POV-Ray does


@kernel(inline=True)
def _cell(c):
    """Cell index (wrapped to 4096) and fraction of one coordinate."""
    n = math.trunc(c) if c >= 0 else math.trunc(c - (1.0 - 1e-10))
    return (np.int64(n) + 10000) & 0xFFF, c - n


@kernel(inline=True)
def _smooth(u):
    return u * u * (3.0 - 2.0 * u)


@kernel(inline=True)
def _lattice_point(x, y, z, offset, values, h):
    """The blended lattice sum at one point (``offset`` picks another slice of the table: vector noise)."""
    ix, fx = _cell(x)
    iy, fy = _cell(y)
    iz, fz = _cell(z)
    sx, sy, sz = _smooth(fx), _smooth(fy), _smooth(fz)
    total = 0.0
    for a in range(2):
        wx = 1 - sx if a == 0 else sx
        ux = fx if a == 0 else fx - 1
        for b in range(2):
            wy = 1 - sy if b == 0 else sy
            uy = fy if b == 0 else fy - 1
            hxy = h[h[ix + a] ^ (iy + b)]
            for c in range(2):
                wz = 1 - sz if c == 0 else sz
                uz = fz if c == 0 else fz - 1
                k = (h[hxy ^ (iz + c)] & 0xFF) + offset
                total += wx * wy * wz * (values[k] * 0.5 + values[k + 1] * ux
                                         + values[k + 2] * uy + values[k + 3] * uz)
    return total


@kernel(inline=True)
def dnoise_point(x, y, z, values, h):
    """POV-Ray's vector noise at one point: three lattice sums sharing their corners."""
    ix, fx = _cell(x)
    iy, fy = _cell(y)
    iz, fz = _cell(z)
    sx, sy, sz = _smooth(fx), _smooth(fy), _smooth(fz)
    t0, t1, t2 = 0.0, 0.0, 0.0
    for a in range(2):
        wx = 1 - sx if a == 0 else sx
        ux = fx if a == 0 else fx - 1
        for b in range(2):
            wy = 1 - sy if b == 0 else sy
            uy = fy if b == 0 else fy - 1
            hxy = h[h[ix + a] ^ (iy + b)]
            for c in range(2):
                wz = 1 - sz if c == 0 else sz
                uz = fz if c == 0 else fz - 1
                k = h[hxy ^ (iz + c)] & 0xFF
                w = wx * wy * wz
                t0 += w * (values[k] * 0.5 + values[k + 1] * ux + values[k + 2] * uy + values[k + 3] * uz)
                t1 += w * (values[k + 4] * 0.5 + values[k + 5] * ux + values[k + 6] * uy + values[k + 7] * uz)
                t2 += w * (values[k + 8] * 0.5 + values[k + 9] * ux + values[k + 10] * uy + values[k + 11] * uz)
    return t0, t1, t2


@kernel(inline=True)
def _perlin_axis(c):
    """One coordinate's lattice cells (both ends) and its offsets from them."""
    t = c + _PERLIN_ROLL
    it = math.floor(t)
    b0 = np.int64(it) & _PERLIN_MASK
    return b0, (b0 + 1) & _PERLIN_MASK, t - it, t - it - 1.0


@kernel(inline=True)
def _gradient_dot(k, a, b, c):
    g = PERLIN_GRADIENTS
    return g[k, 0] * a + g[k, 1] * b + g[k, 2] * c


@kernel(inline=True)
def _lerp(t, a, b):
    return a + t * (b - a)


@kernel
def perlin_point(x, y, z):
    """Perlin's gradient noise at one point, in about [-1, 1]."""
    p = PERLIN_PERMUTATION
    bx0, bx1, rx0, rx1 = _perlin_axis(x)
    by0, by1, ry0, ry1 = _perlin_axis(y)
    bz0, bz1, rz0, rz1 = _perlin_axis(z)
    i, j = p[bx0], p[bx1]
    b00, b10, b01, b11 = p[i + by0], p[j + by0], p[i + by1], p[j + by1]
    sx, sy, sz = _smooth(rx0), _smooth(ry0), _smooth(rz0)
    a = _lerp(sx, _gradient_dot(b00 + bz0, rx0, ry0, rz0), _gradient_dot(b10 + bz0, rx1, ry0, rz0))
    b = _lerp(sx, _gradient_dot(b01 + bz0, rx0, ry1, rz0), _gradient_dot(b11 + bz0, rx1, ry1, rz0))
    near = _lerp(sy, a, b)
    a = _lerp(sx, _gradient_dot(b00 + bz1, rx0, ry0, rz1), _gradient_dot(b10 + bz1, rx1, ry0, rz1))
    b = _lerp(sx, _gradient_dot(b01 + bz1, rx0, ry1, rz1), _gradient_dot(b11 + bz1, rx1, ry1, rz1))
    return _lerp(sz, near, _lerp(sy, a, b))


@kernel(inline=True)
def noise(x, y, z, generator, values, h):
    """POV-Ray's Noise() in [0, 1]: generator 3 is Perlin's, 2 (the default) and 1 the lattice's."""
    if generator == 3:
        v = 0.5 * (1.59 * perlin_point(x, y, z) + 0.985)
    elif generator == 2:
        v = (_lattice_point(x, y, z, 0, values, h) + 1.05242) * 0.48985582
    else:
        v = _lattice_point(x, y, z, 0, values, h) + 0.5
    return min(max(v, 0.0), 1.0)


@kernel
def turbulence_point(x, y, z, octaves, omega, lam, generator, values, h):
    """POV-Ray's scalar turbulence at one point: a fractal sum of noise octaves."""
    v = noise(x, y, z, generator, values, h)
    value = min(max(2.0 * v - 0.5, 0.0), 1.0) if generator > 1 else v
    scale, weight = lam, omega
    for i in range(2, octaves + 1):
        term = noise(x * scale, y * scale, z * scale, generator, values, h)
        value = value + weight * ((2.0 * term - 0.5) if generator > 1 else term)
        if i < octaves:
            scale *= lam
            weight *= omega
    return value


@kernel
def ridged_mf(x, y, z, h, lacunarity, octaves, offset, gain, generator, values, table):
    """Musgrave's ridged multifractal at one point, as POV-Ray's f_ridged_mf computes it."""
    v = noise(x, y, z, generator, values, table) * 2 - 1
    signal = (offset - abs(v)) * (offset - abs(v))
    result = signal
    f = lacunarity
    i = 1
    while i < octaves:
        x, y, z = x * lacunarity, y * lacunarity, z * lacunarity
        w = min(max(signal * gain, 0.0), 1.0)
        v = noise(x, y, z, generator, values, table) * 2 - 1
        signal = (offset - abs(v)) * (offset - abs(v)) * w
        result = result + signal * f ** (-h)
        f *= lacunarity
        i += 1
    return result


@kernel
def hetero_mf(x, y, z, h, lacunarity, octaves, offset, t, generator, values, table):
    """Musgrave's heterogeneous terrain at one point, as POV-Ray's f_hetero_mf computes it."""
    value = noise(x, y, z, generator, values, table) * 2 - 1 + offset
    x, y, z = x * lacunarity, y * lacunarity, z * lacunarity
    k = lacunarity ** (-h)
    e = k
    i = 1
    while i < octaves:
        inc = (noise(x, y, z, generator, values, table) * 2 - 1 + offset) * e
        for _ in range(int(t)):
            inc = inc * value
        value = value + inc
        x, y, z = x * lacunarity, y * lacunarity, z * lacunarity
        e *= k
        i += 1
    rest = octaves - int(octaves)
    if rest != 0:
        inc = (noise(x, y, z, generator, values, table) * 2 - 1 + offset) * e
        value = value + rest * inc * value
    return value


def noise_points(p, generator, values, h, out):
    """POV-Ray's Noise() of ``generator`` at points ``p`` (N, 3) into ``out`` (N,)."""
    for i in range(p.shape[0]):
        out[i] = noise(p[i, 0], p[i, 1], p[i, 2], generator, values, h)


def ridged_multifractal(p, h, lacunarity, octaves, offset, gain, generator, values, table, out):
    """f_ridged_mf at points ``p`` (N, 3) into ``out`` (N,)."""
    for i in range(p.shape[0]):
        out[i] = ridged_mf(p[i, 0], p[i, 1], p[i, 2], h, lacunarity, octaves, offset, gain, generator, values, table)


def hetero_multifractal(p, h, lacunarity, octaves, offset, t, generator, values, table, out):
    """f_hetero_mf at points ``p`` (N, 3) into ``out`` (N,)."""
    for i in range(p.shape[0]):
        out[i] = hetero_mf(p[i, 0], p[i, 1], p[i, 2], h, lacunarity, octaves, offset, t, generator, values, table)


def dnoise(p, values, h, out):
    """POV-Ray's vector noise at points ``p`` (N, 3) into ``out`` (N, 3)."""
    for i in range(p.shape[0]):
        out[i, 0], out[i, 1], out[i, 2] = dnoise_point(p[i, 0], p[i, 1], p[i, 2], values, h)


def turbulence(p, octaves, omega, lam, generator, values, h, out):
    """POV-Ray's scalar turbulence at points ``p`` (N, 3) into ``out`` (N,)."""
    for i in range(p.shape[0]):
        out[i] = turbulence_point(p[i, 0], p[i, 1], p[i, 2], octaves, omega, lam, generator, values, h)


def turbulence_warp(p, amount, octaves, omega, lam, values, h, out):
    """The turbulence warp: points ``p`` (N, 3) displaced by ``amount`` (3,) times
    the fractal sum of vector noise, into ``out``."""
    for i in range(p.shape[0]):
        x, y, z = p[i, 0], p[i, 1], p[i, 2]
        t0, t1, t2 = dnoise_point(x, y, z, values, h)
        weight, scale = 1.0, 1.0
        for _ in range(2, octaves + 1):
            weight *= omega
            scale *= lam
            a, b, c = dnoise_point(x * scale, y * scale, z * scale, values, h)
            t0, t1, t2 = t0 + weight * a, t1 + weight * b, t2 + weight * c
        out[i, 0], out[i, 1], out[i, 2] = x + amount[0] * t0, y + amount[1] * t1, z + amount[2] * t2
