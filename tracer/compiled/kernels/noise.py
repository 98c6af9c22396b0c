"""POV-Ray's solid noise, turbulence and multifractals, point by point (``tracer/noise.py``'s tables)."""

import math

import numpy as np

from ..jit import kernel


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
    """tracer/noise.py's blended lattice sum at one point."""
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
    """tracer/noise.py's vector noise at one point: three lattice sums sharing their corners."""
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
def noise(x, y, z, generator, values, h):
    """POV-Ray's Noise() of generators 1 and 2 (tracer/noise.py's ``noise``)."""
    if generator == 2:
        v = (_lattice_point(x, y, z, 0, values, h) + 1.05242) * 0.48985582
    else:
        v = _lattice_point(x, y, z, 0, values, h) + 0.5
    return min(max(v, 0.0), 1.0)


@kernel
def turbulence_point(x, y, z, octaves, omega, lam, generator, values, h):
    """tracer/noise.py's scalar ``turbulence`` at one point (generators 1 and 2)."""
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
    """tracer/noise.py's ``ridged_multifractal`` at one point."""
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
    """tracer/noise.py's ``hetero_multifractal`` at one point."""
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


def lattice_sum(x, y, z, offset, values, h, out):
    """The blended lattice noise sum at points (x, y, z) into ``out``."""
    for i in range(x.shape[0]):
        out[i] = _lattice_point(x[i], y[i], z[i], offset, values, h)


def dnoise(p, values, h, out):
    """tracer/noise.py's vector noise at points ``p`` (N, 3) into ``out`` (N, 3)."""
    for i in range(p.shape[0]):
        out[i, 0], out[i, 1], out[i, 2] = dnoise_point(p[i, 0], p[i, 1], p[i, 2], values, h)


def turbulence(p, octaves, omega, lam, generator, values, h, out):
    """tracer/noise.py's scalar turbulence at points ``p`` (N, 3) into ``out`` (N,)."""
    for i in range(p.shape[0]):
        out[i] = turbulence_point(p[i, 0], p[i, 1], p[i, 2], octaves, omega, lam, generator, values, h)


def turbulence_warp(p, amount, octaves, omega, lam, values, h, out):
    """tracer/noise.py's ``turbulence_warp``: points ``p`` (N, 3) displaced by ``amount`` (3,) times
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
