"""POV-Ray's solid noise, turbulence and multifractals, for arrays of points.

The math is the kernels' (``tracer/compiled/kernels/noise.py``), run here over
batches of points; the tables it reads are built in ``compiled/noise_tables.py``.
Generators 1 and 2 are a lattice noise: each integer lattice corner gets a
pseudo-random value and gradient from a table through a hash of the corner's
coordinates, blended with the smoothstep s(u) = u^2 (3 - 2u); the lattice
repeats every 4096 units.  Generator 2 (the default) rescales the raw sum,
generator 1 shifts it by 0.5; both are clamped to [0, 1].  Generator 3 is
Perlin's gradient noise on a 2048 lattice with POV-Ray's own random gradients.
"""
from __future__ import annotations

import numpy as np

from . import compiled
from .compiled.noise_tables import _lcg, tables      # _lcg: POV-Ray's random step (ripples' wave sources)

__all__ = ["dnoise", "hetero_multifractal", "noise", "ridged_multifractal", "settings", "tables", "turbulence",
           "turbulence_warp"]


def _points(p) -> np.ndarray:
    """Points (N, 3) as the kernels read them."""
    return np.ascontiguousarray(p, dtype=np.float64).reshape(-1, 3)


def _stacked(x, y, z):
    """Coordinates broadcast together: their shape, and the points (N, 3)."""
    x, y, z = np.broadcast_arrays(*(np.asarray(c, dtype=np.float64) for c in (x, y, z)))
    return x.shape, _points(np.stack([x, y, z], axis=-1))


def noise(x, y, z, generator: int = 2):
    """POV-Ray's Noise() in [0, 1] at points (arrays broadcast together)."""
    shape, p = _stacked(x, y, z)
    values, h = tables()
    out = np.empty(len(p))
    compiled.get().noise_points(p, int(generator) & 3, values, h, out)
    return out.reshape(shape)


def dnoise(x, y, z):
    """POV-Ray's vector noise (3 components), the same for every noise generator."""
    shape, p = _stacked(x, y, z)
    values, h = tables()
    out = np.empty((len(p), 3))
    compiled.get().dnoise(p, values, h, out)
    return out.reshape(shape + (3,))


def turbulence(p, octaves=6, omega=0.5, lam=2.0, generator=2):
    """POV-Ray's scalar turbulence (the marble and wood kind): a fractal sum of noise."""
    values, h = tables()
    out = np.empty(len(p))
    compiled.get().turbulence(_points(p), int(octaves), float(omega), float(lam), int(generator) & 3, values, h, out)
    return out


def turbulence_warp(p, amount, octaves=6, omega=0.5, lam=2.0):
    """Points (N, 3) displaced by ``amount`` times the fractal sum of vector noise."""
    octaves = int(min(max(octaves, 1), 10))
    values, h = tables()
    out = np.empty((len(p), 3))
    amount = np.ascontiguousarray(np.broadcast_to(np.asarray(amount, dtype=np.float64), (3,)))
    compiled.get().turbulence_warp(_points(p), amount, octaves, float(omega), float(lam), values, h, out)
    return out


def ridged_multifractal(x, y, z, h, lacunarity, octaves, offset, gain, generator):
    """Musgrave's ridged multifractal as POV-Ray's f_ridged_mf computes it (the parameters are numbers)."""
    return _multifractal(compiled.get().ridged_multifractal, x, y, z, (h, lacunarity, octaves, offset, gain), generator)


def hetero_multifractal(x, y, z, h, lacunarity, octaves, offset, t, generator):
    """Musgrave's heterogeneous terrain as POV-Ray's f_hetero_mf computes it (the parameters are numbers)."""
    return _multifractal(compiled.get().hetero_multifractal, x, y, z, (h, lacunarity, octaves, offset, t), generator)


def _multifractal(kernel, x, y, z, params, generator):
    """A multifractal kernel over points (arrays broadcast together), its five parameters numbers."""
    shape, p = _stacked(x, y, z)
    values, table = tables()
    out = np.empty(len(p))
    kernel(p, *(float(v) for v in params), int(generator) & 3, values, table, out)
    return out.reshape(shape)


class _Settings:
    """The scene-wide noise generator (``global_settings { noise_generator N }``), set per render."""
    generator = 2


settings = _Settings()
