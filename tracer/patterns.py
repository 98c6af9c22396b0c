"""Pigments: colour as a function of the point, in the pigment's own space.

Colours have five channels as in POV-Ray (red, green, blue, filter,
transmit); shading uses the first three.
"""
from __future__ import annotations

import copy

import numpy as np

from . import compiled
from . import noise
from .transform import IDENTITY, Transform


def rgbft(c) -> np.ndarray:
    c = np.asarray(c, dtype=np.float64).ravel()
    out = np.zeros(5)
    if c.size == 1:
        out[:3] = c[0]
    else:
        out[: min(5, c.size)] = c[:5]
    return out


class Pigment:
    def __init__(self, transform: Transform = IDENTITY):
        self.transform = transform     # pigment space -> texture space

    def copy(self):
        return copy.copy(self)

    def transformed(self, t: Transform):
        out = self.copy()
        out.transform = self.transform.then(t)
        return out

    def colors(self, p) -> np.ndarray:
        """(N, 5) colours at points (N, 3) given in texture space."""
        if self.transform is not IDENTITY:
            p = self.transform.inverse_point(p)
        return self.pattern_colors(p)

    def pattern_colors(self, p) -> np.ndarray:
        raise NotImplementedError

    @property
    def is_constant(self) -> bool:
        return False

    def colours(self):
        """Every colour the pigment can produce (for deciding what a scene needs)."""
        return []

    @property
    def may_be_transparent(self) -> bool:
        return any(c[3] != 0 or c[4] != 0 for c in self.colours())


class Solid(Pigment):
    def __init__(self, color=(0, 0, 0), **kw):
        super().__init__(**kw)
        self.color = rgbft(color)

    def pattern_colors(self, p):
        return np.broadcast_to(self.color, (len(p), 5))

    @property
    def is_constant(self) -> bool:
        return True

    def colours(self):
        return [self.color]


class Checker(Pigment):
    """Unit cubes alternating between two colours; the cube at the origin's +x+y+z side is the first."""

    def __init__(self, color1=(0, 0, 1), color2=(0, 1, 0), **kw):
        super().__init__(**kw)
        self.color1, self.color2 = rgbft(color1), rgbft(color2)

    def colours(self):
        return [self.color1, self.color2]

    def pattern_colors(self, p):
        # POV-Ray nudges the point a little so faces lying on integers are stable
        cell = np.floor(p + 1e-10).astype(np.int64).sum(axis=1) & 1
        return np.where((cell == 0)[:, None], self.color1, self.color2)


# -- patterns with colour maps ------------------------------------------------------

class ColorMap:
    """Colours at pattern values, blended linearly in between (POV-Ray's colour_map).

    Below the first entry the first colour holds, above the last the last;
    two entries at the same value make a sharp step.
    """

    def __init__(self, entries):
        entries = sorted(((float(v), rgbft(c)) for v, c in entries), key=lambda e: e[0])
        self.values = np.array([v for v, _ in entries])
        self.colors = np.array([c for _, c in entries])

    def __call__(self, value, points=None):
        kernels = compiled.load()
        if kernels is not None:
            out = np.empty((len(value), 5))
            kernels.color_map(np.ascontiguousarray(value, dtype=np.float64), self.values, self.colors, out)
            return out
        prev, cur, frac = blend_entries(self.values, value)
        c = self.colors
        return c[prev] + frac[:, None] * (c[cur] - c[prev])


def blend_entries(v, value):
    """For each pattern value, the map entries around it (POV-Ray's Prev and Cur) and the blend."""
    # the first entry at or above the value ("Cur") and the one before it ("Prev")
    cur = np.searchsorted(v, value, side="left")
    cur = np.clip(cur, 0, len(v) - 1)
    exact = v[cur] == value
    prev = np.where(exact | (cur == 0), cur, cur - 1)
    above = value >= v[-1]
    cur = np.where(above, len(v) - 1, cur)
    prev = np.where(above, len(v) - 1, prev)
    span = v[cur] - v[prev]
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = np.where(span > 0, (value - v[prev]) / span, 0.0)
    return prev, cur, frac


class PigmentMap:
    """Whole pigments at pattern values, blended in between (POV-Ray's pigment_map).

    Each entry's pigment is evaluated (with its own transforms) at the point
    the outer pattern saw, after its transforms and turbulence.
    """

    def __init__(self, entries):
        entries = sorted(((float(v), p) for v, p in entries), key=lambda e: e[0])
        self.values = np.array([v for v, _ in entries])
        self.pigments = [p for _, p in entries]

    @property
    def colors(self):
        return [c for p in self.pigments for c in p.colours()]

    def __call__(self, value, points):
        prev, cur, frac = blend_entries(self.values, value)
        out = np.zeros((len(value), 5))
        for k, pigment in enumerate(self.pigments):
            rows = np.nonzero((prev == k) | (cur == k))[0]
            if not len(rows):
                continue
            # each point's share of this entry: 1 - frac as the entry below it, frac as the one above
            share = np.where(prev[rows] == k, 1.0 - frac[rows], 0.0) + np.where(cur[rows] == k, frac[rows], 0.0)
            out[rows] += pigment.colors(points[rows]) * share[:, None]
        return out


GRAY_MAP = [(0.0, (0, 0, 0)), (1.0, (1, 1, 1))]
BOZO_MAP = [(0.4, (1, 1, 1)), (0.4, (0, 1, 0)), (0.6, (0, 1, 0)), (0.6, (0, 0, 1)),
            (0.8, (0, 0, 1)), (0.8, (1, 0, 0))]


def _granite(p, gen):
    total = np.zeros(len(p))
    freq = 1.0
    for _ in range(6):
        q = 4.0 * p * freq
        n = noise.noise(q[:, 0], q[:, 1], q[:, 2], gen)
        t = np.abs(0.5 - n) if gen == 1 else np.minimum(np.abs(1 - 2 * n), 0.5)
        total += t / freq
        freq *= 2.0
    return total


def _wrinkles(p, gen):
    f = lambda q: noise.noise(q[:, 0], q[:, 1], q[:, 2], gen)
    if gen == 1:
        total = f(p)
        for i in range(1, 10):
            total = total + 0.5 ** i * f(p * 2.0 ** i)
    else:
        g = lambda q: np.clip(2 * f(q) - 0.5, 0.0, 1.0)
        total = g(p)
        for i in range(1, 10):
            total = total + 0.5 ** i * g(p * 2.0 ** i)
    return total / 2.0


def cycloidal(v):
    """sin(2 pi v) on the fraction of v, as POV-Ray computes it (odd in v)."""
    frac = lambda a: np.floor((a - np.floor(a)) * 50000.0) / 50000.0
    return np.where(v >= 0, np.sin(frac(v) * 2 * np.pi), -np.sin(frac(-v) * 2 * np.pi))


def triangle_wave(v):
    offset = np.where(v >= 0, v - np.floor(v), v + 1.0 + np.floor(np.abs(v)))
    return np.where(offset >= 0.5, 2.0 * (1.0 - offset), 2.0 * offset)


WAVES = {
    "ramp": lambda v, e: v,
    "triangle": lambda v, e: triangle_wave(v),
    "sine": lambda v, e: (1.0 + cycloidal(v)) * 0.5,
    "scallop": lambda v, e: np.abs(cycloidal(v * 0.5)),
    "cubic": lambda v, e: v * v * (-2.0 * v + 3.0),
    "poly": lambda v, e: np.power(v, e),
}


def _marble(p, pig, gen):
    if pig.turbulence is None:
        return p[:, 0]
    return p[:, 0] + pig.turbulence[0] * noise.turbulence(p, pig.octaves, pig.omega, pig.lam, gen)


def _wood(p, pig, gen):
    x, y = p[:, 0], p[:, 1]
    if pig.turbulence is not None:
        warped = noise.turbulence_warp(p, 1.0, pig.octaves, pig.omega, pig.lam) - p
        x = x + cycloidal((x + warped[:, 0]) * pig.turbulence[0])
        y = y + cycloidal((y + warped[:, 1]) * pig.turbulence[1])
    return np.sqrt(x * x + y * y)


def _agate(p, pig, gen):
    """Agate: bands from the scalar turbulence (scaled by agate_turb) and z, sharpened."""
    turb = pig.agate_turb * noise.turbulence(p, pig.octaves, pig.omega, pig.lam, gen)
    value = 0.5 * (cycloidal(1.3 * turb + 1.1 * p[:, 2]) + 1.0)
    return np.where(value < 0.0, 0.0, np.power(np.minimum(value, 1.0), 0.77))


def pattern_value(name, p, gen, vector=None):
    """The value of a named POV-Ray pattern at points ``p`` (N, 3)."""
    if name in ("bozo", "spotted", "bumps"):
        return noise.noise(p[:, 0], p[:, 1], p[:, 2], gen)
    if name == "dents":
        return noise.noise(p[:, 0], p[:, 1], p[:, 2], gen) ** 3
    if name == "granite":
        return _granite(p, gen)
    if name == "wrinkles":
        return _wrinkles(p, gen)
    if name == "gradient":
        v = p @ np.asarray(vector, dtype=np.float64)
        return np.where(v > 1.0, np.fmod(v, 1.0), v)
    if name == "onion":
        return np.fmod(np.linalg.norm(p, axis=1), 1.0)
    raise ValueError(f"unknown pattern {name!r}")


PATTERNS = ("bozo", "spotted", "bumps", "dents", "granite", "wrinkles", "gradient", "onion",
            "marble", "wood", "agate")
# Patterns that use their turbulence themselves instead of warping the point.
CLASSIC_TURBULENCE = {"marble": _marble, "wood": _wood}
# Patterns that use the pigment's turbulence settings after the point was warped.
TURBULENT = {"agate": _agate}
AGATE_MAP = [(0.0, (1, 1, 1)), (0.5, (0.95, 0.75, 0.5)), (0.5, (0.9, 0.7, 0.5)), (0.6, (0.9, 0.7, 0.4)),
             (0.6, (1.0, 0.7, 0.4)), (1.0, (0.6, 0.3, 0.0))]
MARBLE_MAP = [(0.0, (0.9, 0.8, 0.8)), (0.9, (0.9, 0.08, 0.08)), (0.9, (0, 0, 0))]
WOOD_MAP = [(0.6, (0.666, 0.312, 0.2)), (0.6, (0.4, 0.1333, 0.066))]


class PatternPigment(Pigment):
    """A pattern's value, through the wave shaping, looked up in a colour map."""

    def __init__(self, pattern: str, color_map=None, *, vector=None, frequency=1.0, phase=0.0,
                 turbulence=None, octaves=6, omega=0.5, lam=2.0, noise_generator=None, **kw):
        super().__init__(**kw)
        if pattern not in PATTERNS:
            raise ValueError(f"unknown pattern {pattern!r}")
        self.pattern = pattern
        default = {"bozo": BOZO_MAP, "marble": MARBLE_MAP, "wood": WOOD_MAP,
                   "agate": AGATE_MAP}.get(pattern, GRAY_MAP)
        self.agate_turb = 1.0
        self.wave = "triangle" if pattern in CLASSIC_TURBULENCE else "ramp"
        self.wave_exponent = 1.0
        self.color_map = color_map if isinstance(color_map, (ColorMap, PigmentMap)) else ColorMap(color_map or default)
        self.vector = vector
        self.frequency, self.phase = float(frequency), float(phase)
        self.turbulence = None if turbulence is None else np.broadcast_to(np.asarray(turbulence, float), (3,))
        self.octaves, self.omega, self.lam = octaves, omega, lam
        self.noise_generator = noise_generator

    def colours(self):
        return list(self.color_map.colors)

    def pattern_colors(self, p):
        gen = noise.settings.generator if self.noise_generator is None else int(self.noise_generator)
        classic = CLASSIC_TURBULENCE.get(self.pattern)
        if classic is not None:
            value = classic(p, self, gen)
        else:
            if self.turbulence is not None and np.any(self.turbulence != 0):
                p = noise.turbulence_warp(p, self.turbulence, self.octaves, self.omega, self.lam)
            if self.pattern in TURBULENT:
                value = TURBULENT[self.pattern](p, self, gen)
            else:
                value = pattern_value(self.pattern, p, gen, self.vector)
        if self.frequency != 0.0:
            value = np.fmod(value * self.frequency + self.phase, 1.00001)
        value = np.where(value < 0.0, value - np.floor(value), value)
        value = WAVES[self.wave](value, self.wave_exponent)
        return self.color_map(value, p)
