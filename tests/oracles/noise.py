"""Test oracle: POV-Ray's noise (every generator), turbulence and multifractals in numpy, array at a time.

These were tracer/noise.py's numpy readings before the kernels' noise (tracer/compiled/kernels/noise.py)
became the only one the tracer runs; tests/test_noise.py checks the kernels against them to the bit.
"""
import numpy as np

from tracer.compiled.noise_tables import perlin_tables, tables


def _smooth(u):
    return u * u * (3.0 - 2.0 * u)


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


def _perlin(x, y, z):
    g, p = perlin_tables()
    roll = 10000000.023157213
    parts = []
    for c in (x, y, z):
        t = c + roll
        it = np.floor(t)
        b0 = it.astype(np.int64) & 2047
        parts.append((b0, (b0 + 1) & 2047, t - it, t - it - 1.0))
    (bx0, bx1, rx0, rx1), (by0, by1, ry0, ry1), (bz0, bz1, rz0, rz1) = parts
    i, j = p[bx0], p[bx1]
    b00, b10, b01, b11 = p[i + by0], p[j + by0], p[i + by1], p[j + by1]
    sx, sy, sz = _smooth(rx0), _smooth(ry0), _smooth(rz0)
    dot = lambda k, a, b, c: g[k, 0] * a + g[k, 1] * b + g[k, 2] * c
    lerp = lambda t, a, b: a + t * (b - a)

    def layer(bz, rz):
        a = lerp(sx, dot(b00 + bz, rx0, ry0, rz), dot(b10 + bz, rx1, ry0, rz))
        b = lerp(sx, dot(b01 + bz, rx0, ry1, rz), dot(b11 + bz, rx1, ry1, rz))
        return lerp(sy, a, b)

    return lerp(sz, layer(bz0, rz0), layer(bz1, rz1))


def noise(x, y, z, generator: int = 2):
    """POV-Ray's Noise() in [0, 1] at points (arrays broadcast together)."""
    x, y, z = np.broadcast_arrays(*(np.asarray(c, dtype=np.float64) for c in (x, y, z)))
    generator = int(generator) & 3
    if generator == 3:
        v = 0.5 * (1.59 * _perlin(x, y, z) + 0.985)
    elif generator == 2:
        v = (lattice_sum(x, y, z) + 1.05242) * 0.48985582
    else:
        v = lattice_sum(x, y, z) + 0.5
    return np.clip(v, 0.0, 1.0)


def fractal_sum(p, octaves, omega, lam, gen):
    """The turbulence's sum of noise octaves."""
    n = lambda q: noise(q[:, 0], q[:, 1], q[:, 2], gen)
    value = np.clip(2.0 * n(p) - 0.5, 0.0, 1.0) if gen > 1 else n(p)
    scale, weight = lam, omega
    for i in range(2, int(octaves) + 1):
        term = n(p * scale)
        value = value + weight * ((2.0 * term - 0.5) if gen > 1 else term)
        if i < octaves:
            scale *= lam
            weight *= omega
    return value


def turbulence(p, octaves=6, omega=0.5, lam=2.0, generator=2):
    """The turbulence summed in numpy over the oracle's noise."""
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


def ridged_multifractal(x, y, z, h, lacunarity, octaves, offset, gain, generator):
    """Musgrave's ridged multifractal as POV-Ray's f_ridged_mf computes it."""
    generator = int(generator) & 3
    x, y, z = (np.asarray(c, dtype=np.float64) for c in (x, y, z))
    weights = []
    f, i = 1.0, 0
    while i <= octaves:
        weights.append(f ** (-h))
        f *= lacunarity
        i += 1
    signal = (offset - np.abs(noise(x, y, z, generator) * 2 - 1)) ** 2
    result = signal
    i = 1
    while i < octaves:
        x, y, z = x * lacunarity, y * lacunarity, z * lacunarity
        w = np.clip(signal * gain, 0.0, 1.0)
        signal = (offset - np.abs(noise(x, y, z, generator) * 2 - 1)) ** 2 * w
        result = result + signal * weights[i]
        i += 1
    return result


def hetero_multifractal(x, y, z, h, lacunarity, octaves, offset, t, generator):
    """Musgrave's heterogeneous terrain as POV-Ray's f_hetero_mf computes it."""
    generator = int(generator) & 3
    x, y, z = (np.asarray(c, dtype=np.float64) for c in (x, y, z))
    value = noise(x, y, z, generator) * 2 - 1 + offset
    x, y, z = x * lacunarity, y * lacunarity, z * lacunarity
    k = lacunarity ** (-h)
    e = k
    i = 1
    while i < octaves:
        inc = (noise(x, y, z, generator) * 2 - 1 + offset) * e
        for _ in range(int(t)):
            inc = inc * value
        value = value + inc
        x, y, z = x * lacunarity, y * lacunarity, z * lacunarity
        e *= k
        i += 1
    rest = octaves - int(octaves)
    if rest:
        inc = (noise(x, y, z, generator) * 2 - 1 + offset) * e
        value = value + rest * inc * value
    return value
