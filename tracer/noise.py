"""POV-Ray's solid noise, to the value, for arrays of points.

Generators 1 and 2 are a lattice noise: each integer lattice corner gets a
pseudo-random value and gradient from a table (``data/noise_rtable.txt``,
POV-Ray's numbers) through a hash of the corner's coordinates; the corners
are blended with the smoothstep s(u) = u^2 (3 - 2u).  The lattice repeats
every 4096 units.  Generator 2 (the default) rescales the raw sum, generator
1 shifts it by 0.5; both are clamped to [0, 1].  Generator 3 is Perlin's
gradient noise on a 2048 lattice with POV-Ray's own random gradients.
"""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np

from . import compiled

TABLE_FILE = Path(__file__).with_name("data") / "noise_rtable.txt"


def _lcg(s: int) -> int:
    return (s * 1812433253 + 12345) & 0xFFFFFFFF


@lru_cache(maxsize=None)
def tables():
    """(values E[267], hash H[8192]) as POV-Ray builds them at start-up."""
    rows = [line.split() for line in TABLE_FILE.read_text().splitlines() if line and not line.startswith("#")]
    values = np.array([float(v) for _, v in rows])
    h = list(range(4096))
    s = 0
    for i in range(4095, -1, -1):
        s = _lcg(s)
        j = ((s >> 16) & 0x7FFF) % 4096
        h[i], h[j] = h[j], h[i]
    return values, np.array(h + h, dtype=np.int64)


@lru_cache(maxsize=None)
def perlin_tables():
    """(gradients G[4098, 3], permutation P[4098]) for generator 3."""
    n = 2048
    s = 1
    grads = []
    for _ in range(n):
        while True:
            v = []
            for _ in range(3):
                s = _lcg(s)
                v.append((((s >> 16) & 0x7FFF) % (n << 1) - n) / n)
            ss = v[0] ** 2 + v[1] ** 2 + v[2] ** 2
            if 1e-5 <= ss <= 1.0:
                break
        r = 1.0 / np.sqrt(ss)
        grads.append([c * r for c in v])
    perm = list(range(n)) + [0] * (n + 2)
    i = n
    while i > 0:
        k = perm[i]
        s = _lcg(s)
        j = ((s >> 16) & 0x7FFF) % n
        perm[i] = perm[j]
        perm[j] = k
        i -= 2
    grads = grads + [None] * (n + 2)
    for i in range(n + 2):
        perm[n + i] = perm[i]
        grads[n + i] = grads[i]
    return np.array(grads, dtype=np.float64), np.array(perm, dtype=np.int64)


def _smooth(u):
    return u * u * (3.0 - 2.0 * u)


def _lattice_sum(x, y, z, offset=0):
    """The blended lattice sum (``kernels/noise.py``); ``offset`` picks another slice of the table (vector noise)."""
    values, h = tables()
    shape = np.shape(x)
    flat = [np.ascontiguousarray(np.broadcast_to(c, shape), dtype=np.float64).ravel() for c in (x, y, z)]
    out = np.empty(flat[0].shape)
    compiled.get().lattice_sum(*flat, int(offset), values, h, out)
    return out.reshape(shape)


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
        v = (_lattice_sum(x, y, z) + 1.05242) * 0.48985582
    else:
        v = _lattice_sum(x, y, z) + 0.5
    return np.clip(v, 0.0, 1.0)


def _points(p) -> np.ndarray:
    """Points (N, 3) as the kernels read them."""
    return np.ascontiguousarray(p, dtype=np.float64).reshape(-1, 3)


def dnoise(x, y, z):
    """POV-Ray's vector noise (3 components), the same for every noise generator."""
    x, y, z = np.broadcast_arrays(*(np.asarray(c, dtype=np.float64) for c in (x, y, z)))
    values, h = tables()
    out = np.empty(x.shape + (3,))
    compiled.get().dnoise(_points(np.stack([x, y, z], axis=-1)), values, h, out.reshape(-1, 3))
    return out


def turbulence(p, octaves=6, omega=0.5, lam=2.0, generator=2):
    """POV-Ray's scalar turbulence (the marble and wood kind): a fractal sum of noise."""
    gen = int(generator) & 3
    if gen != 3:
        values, h = tables()
        out = np.empty(len(p))
        compiled.get().turbulence(_points(p), int(octaves), float(omega), float(lam), gen, values, h, out)
        return out
    return fractal_sum(p, octaves, omega, lam, gen)     # generator 3 (Perlin's) is computed here alone


def fractal_sum(p, octaves, omega, lam, gen):
    """The turbulence's sum of noise octaves, in numpy (for Perlin's noise, which the kernels lack)."""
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


def turbulence_warp(p, amount, octaves=6, omega=0.5, lam=2.0):
    """Points (N, 3) displaced by ``amount`` times the fractal sum of vector noise."""
    octaves = int(min(max(octaves, 1), 10))
    values, h = tables()
    out = np.empty((len(p), 3))
    amount = np.ascontiguousarray(np.broadcast_to(np.asarray(amount, dtype=np.float64), (3,)))
    compiled.get().turbulence_warp(_points(p), amount, octaves, float(omega), float(lam), values, h, out)
    return out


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


class _Settings:
    """The scene-wide noise generator (``global_settings { noise_generator N }``), set per render."""
    generator = 2


settings = _Settings()
