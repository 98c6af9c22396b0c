"""Pigments: colour as a function of the point, in the pigment's own space.

Colours have five channels as in POV-Ray (red, green, blue, filter,
transmit); shading uses the first three.  A :class:`PatternPigment` is one
registered pattern (``tracer/patterns/registry.py``) through a wave and a map.
"""
from __future__ import annotations

import copy

import numpy as np

from .. import noise
from ..transform import IDENTITY, Transform
from .colors import rgbft
from .maps import ColorMap, PigmentMap
from .registry import WARP, lookup
from .surface import rows_of
from .warps import WarpedSpace
from .waves import WAVES


def single(v) -> float:
    """``v`` rounded to single precision, as POV-Ray 3.7 stores frequency, phase and a few pattern settings."""
    return float(np.float32(v))


class Pigment(WarpedSpace):
    """A colour at each point.  A texture-space point reaches the pattern through ``transform``'s
    inverse, then through ``warps`` in order (``warps.WarpedSpace``: warps and the transforms
    written before them, as POV-Ray keeps them in one list)."""
    # checker, image_map, average: their own (classic) turbulence, a warps.TurbulenceWarp after all the
    # warps, as POV-Ray keeps it last in the list (a pattern pigment applies its own in pattern_values)
    classic_turbulence = None

    def __init__(self, transform: Transform = IDENTITY):
        self.transform = transform     # the transforms written after the last warp: pigment space -> texture space

    def copy(self):
        return copy.copy(self)

    def transformed(self, t: Transform):
        out = self.copy()
        out.transform = self.transform.then(t)
        return out

    @property
    def is_warped(self) -> bool:
        """Whether anything but a transform moves the point before the pattern (warps, own turbulence)."""
        return bool(self.warps) or self.classic_turbulence is not None

    def pattern_point(self, p):
        """Texture-space points (N, 3) in pattern space: the transforms and warps undone in order."""
        return self.warped_point(p, () if self.classic_turbulence is None else (self.classic_turbulence,))

    def colors(self, p, surface=None) -> np.ndarray:
        """(N, 5) colours at points (N, 3) given in texture space (``surface``: the hit there, if any,
        for the patterns that need it: tracer/patterns/surface.py)."""
        p = self.pattern_point(p)
        # (a pigment's own pattern_colors may not know surfaces: asked only when there is one)
        return self.pattern_colors(p) if surface is None else self.pattern_colors(p, surface)

    def pattern_colors(self, p, surface=None) -> np.ndarray:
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

    @property
    def needs_surface(self) -> bool:
        """Whether a pattern in it needs the hit besides the point (slope, aoi: surface.py)."""
        return False


class Solid(Pigment):
    def __init__(self, color=(0, 0, 0), **kw):
        super().__init__(**kw)
        self.color = rgbft(color)

    def pattern_colors(self, p, surface=None):
        return np.broadcast_to(self.color, (len(p), 5))

    @property
    def is_constant(self) -> bool:
        return True

    def warped(self, warp):
        return self             # POV-Ray keeps a plain colour's warps but never uses them

    def colours(self):
        return [self.color]


class Checker(Pigment):
    """Unit cubes alternating between two colours; the cube at the origin's +x+y+z side is the first."""

    def __init__(self, color1=(0, 0, 1), color2=(0, 1, 0), **kw):
        super().__init__(**kw)
        self.color1, self.color2 = rgbft(color1), rgbft(color2)

    def colours(self):
        return [self.color1, self.color2]

    def pattern_colors(self, p, surface=None):
        return np.where((self.cells(p) == 0)[:, None], self.color1, self.color2)

    @staticmethod
    def cells(p):
        """0 or 1 for the cube each point (pigment space) is in."""
        # POV-Ray nudges the point a little so faces lying on integers are stable
        return np.floor(p + 1e-10).astype(np.int64).sum(axis=1) & 1

    def values_and_point(self, p, surface=None):
        """(0 or 1 per point, the point in pigment space) at texture-space points: a checker texture's entries."""
        p = self.pattern_point(p)
        return self.cells(p).astype(np.float64), p


class PigmentChecker(Checker):
    """``checker pigment { A } pigment { B }``: whole pigments in alternate cubes, each evaluated at
    the point the checker saw (numpy's: the kernel colours only a checker of two colours)."""

    def __init__(self, pigment1, pigment2, **kw):
        super().__init__(**kw)
        self.pigments = (pigment1, pigment2)

    def colours(self):
        return [c for pigment in self.pigments for c in pigment.colours()]

    def pattern_colors(self, p, surface=None):
        cells = self.cells(p)
        out = np.empty((len(p), 5))
        for k, pigment in enumerate(self.pigments):
            rows = np.nonzero(cells == k)[0]
            if len(rows):
                out[rows] = pigment.colors(p[rows], rows_of(surface, rows))
        return out


class PatternPigment(Pigment):
    """A registered pattern's value (``pattern`` its name), through the wave shaping, looked up in a map.

    The pattern's entry (``registry.PATTERNS``) gives the default map and wave,
    its own parameters (``agate_turb``) and whether the turbulence warps the
    point first or is the pattern's own.
    """

    def __init__(self, pattern: str, color_map=None, *, vector=None, frequency=None, phase=0.0,
                 turbulence=None, octaves=6, omega=0.5, lam=2.0, noise_generator=None, **kw):
        super().__init__(**kw)
        entry = lookup(pattern)
        self.pattern = pattern
        for name, value in entry.params.items():
            setattr(self, name, value)
        self.wave = entry.wave
        self.wave_exponent = 1.0
        self.color_map = color_map if isinstance(color_map, (ColorMap, PigmentMap)) else ColorMap(color_map or entry.default_map)
        self.vector = vector
        # the pattern's default frequency unless given (0, no frequency, for the tilings)
        self.frequency = entry.frequency if frequency is None else float(frequency)
        self.phase = float(phase)
        self.turbulence = None if turbulence is None else np.broadcast_to(np.asarray(turbulence, float), (3,))
        self.octaves, self.omega, self.lam = octaves, omega, lam
        self.noise_generator = noise_generator

    def colours(self):
        return list(self.color_map.colors)

    @property
    def needs_surface(self) -> bool:
        inner = [getattr(self, "pigment", None)] + list(getattr(self.color_map, "pigments", []))
        return (self.pattern != "pigment_pattern" and lookup(self.pattern).surface) or any(
            p is not None and p.needs_surface for p in inner)

    def pattern_colors(self, p, surface=None):
        value, q = self.pattern_values(p, surface)
        return self.color_map(value, q, surface)

    def pattern_values(self, p, surface=None):
        """(the pattern's values (N,) after frequency, phase and wave, the point after the
        turbulence warp (N, 3)) at points in pattern space: what a map is looked up with."""
        p = self.turbulent_points(p)
        return self.shaped_values(p, surface), p

    def turbulent_points(self, p):
        """Points (N, 3) in pattern space after the turbulence warp (the points themselves for a
        pattern that takes its turbulence itself, or without turbulence)."""
        if lookup(self.pattern).turbulence == WARP and self.turbulence is not None and np.any(self.turbulence != 0):
            p = noise.turbulence_warp(p, self.turbulence, self.octaves, self.omega, self.lam)
        return p

    def shaped_values(self, p, surface=None):
        """The pattern's values (N,) at already warped points: its function, then frequency and
        phase modulo 1 and the wave (POV-Ray's Evaluate_TPat); ``surface`` the hit, for the
        patterns that need it (slope, aoi)."""
        gen = noise.settings.generator if self.noise_generator is None else int(self.noise_generator)
        entry = lookup(self.pattern)
        value = entry.value(p, self, gen, surface) if entry.surface else entry.value(p, self, gen)
        if self.frequency != 0.0:
            value = np.fmod(value * single(self.frequency) + single(self.phase), 1.00001)
        value = np.where(value < 0.0, value - np.floor(value), value)
        return WAVES[self.wave](value, self.wave_exponent)

    def values_and_point(self, p, surface=None):
        """``pattern_values`` at points in texture space (the pigment's transforms and warps undone first)."""
        return self.pattern_values(self.pattern_point(p), surface)


class AveragePigment(Pigment):
    """``average pigment_map { [w P] ... }``: the pigments' colours weighted by w, at the same point."""

    def __init__(self, pigment_map: PigmentMap | None = None, **kw):
        super().__init__(**kw)
        self.pigment_map = pigment_map

    def colours(self):
        return [] if self.pigment_map is None else self.pigment_map.colors

    @property
    def needs_surface(self) -> bool:
        return self.pigment_map is not None and any(p.needs_surface for p in self.pigment_map.pigments)

    def pattern_colors(self, p, surface=None):
        if self.pigment_map is None:
            raise ValueError("an average pigment needs a pigment_map")
        weights = np.float32(self.pigment_map.values).astype(np.float64)    # POV-Ray keeps them in single precision
        out = np.zeros((len(p), 5))
        for w, pigment in zip(weights, self.pigment_map.pigments):
            out += pigment.colors(p, surface) * w
        return out / weights.sum()
