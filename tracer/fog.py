"""Fog: light lost and fog colour gained along every ray (POV-Ray's rules).

A ray that travelled ``depth`` (rays that escape: BOUND_HUGE) keeps the
fraction

    a = exp(-depth / distance)                      constant fog (fog_type 1)
    a = exp(-depth * density / distance)            ground fog (fog_type 2)

of what it saw, but never less than the fog colour's transmit.  The ground
fog's density is the mean along the ray of 1 / (1 + h^2) above the ground
(1 below it), h = (height along ``up`` - offset) / alt.  Turbulence thins
the fog by up to ``turb_depth`` at the ray's midpoint, less so for long rays.
The fog's filter tints what passes through:

    colour = (1 - a) * fog_rgb + a * ((1 - filter) + filter * fog_rgb) * colour

Several fogs multiply their attenuations and add their colours.  Shadow
rays are not fogged (POV-Ray does that only for media_attenuation lights).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import noise
from .grey import GREY

# The depth POV-Ray gives rays that hit nothing.
BOUND_HUGE = 2.0e10

CONSTANT, GROUND = 1, 2


@dataclass
class Fog:
    distance: float = 0.0
    color: np.ndarray = field(default_factory=lambda: np.zeros(5))     # rgbft
    type: int = CONSTANT
    offset: float = 0.0
    alt: float = 0.0
    up: np.ndarray = field(default_factory=lambda: np.array([0.0, 1.0, 0.0]))
    # None: no turbulence; else a vector (octaves, omega, lam as for patterns)
    turbulence: np.ndarray | None = None
    turb_depth: float = 0.5
    octaves: int = 6
    omega: float = 0.5
    lam: float = 2.0

    def __post_init__(self):
        c = np.zeros(5)
        given = np.asarray(self.color, dtype=np.float64).ravel()
        c[:min(5, given.size)] = given[:5]
        self.color = c
        self.up = np.asarray(self.up, dtype=np.float64)

    def copy(self) -> "Fog":
        return Fog(self.distance, self.color.copy(), self.type, self.offset, self.alt, self.up.copy(),
                   None if self.turbulence is None else self.turbulence.copy(), self.turb_depth,
                   self.octaves, self.omega, self.lam)

    @property
    def octave_count(self) -> int:
        """The octaves of turbulence used: ``octaves`` clamped to 1..10, as POV-Ray clamps them."""
        return int(min(max(self.octaves, 1), 10))

    def kept(self, o, d, depth, generator=2) -> np.ndarray:
        """The fraction (N,) of light that passes this fog along rays o + t d, t in [0, depth]."""
        width = np.asarray(depth, dtype=np.float64)
        density = 1.0
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            if self.type == GROUND:
                density = self._ground_density(o, d, width)
            if self.turbulence is not None:
                width = self._thinned(o, d, width, generator)
            return np.exp(-width * density / self.distance)

    def _ground_density(self, o, d, width):
        up = self.up
        start = (o @ up - self.offset) / self.alt
        end = ((o + width[:, None] * d) @ up - self.offset) / self.alt
        delta = start - end
        near = np.abs(delta) > 1e-10
        both_above = np.where(near, (np.arctan(start) - np.arctan(end)) / np.where(near, delta, 1.0),
                              1.0 / (start * start + 1.0))
        return np.where(start <= 0.0,
                        np.where(end <= 0.0, 1.0, (np.arctan(end) - start) / (end - start)),
                        np.where(end <= 0.0, (np.arctan(start) - end) / (start - end), both_above))

    def _thinned(self, o, d, width, generator):
        k = np.exp(-width / self.distance)
        out = width.copy()
        rows = np.nonzero(k > 0)[0]          # far rays: no turbulence left to apply
        if len(rows):
            mid = o[rows] + (width[rows] / 2.0)[:, None] * d[rows]
            turb = noise.turbulence(mid * self.turbulence, self.octave_count,
                                    self.omega, self.lam, generator)
            out[rows] = width[rows] * (1.0 - k[rows] * np.minimum(1.0, turb * self.turb_depth))
        return out


def apply(fogs, o, d, depth, color, transmit=None, generator=2) -> np.ndarray:
    """``color`` (N, 3) seen through ``fogs`` along rays o + t d over ``depth`` (inf: escaped).

    ``transmit``, when given, is scaled in place by the brightness of what passes.
    """
    kept, added = kept_and_added(fogs, o, d, depth, generator)
    if transmit is not None:
        transmit *= kept @ GREY
    return added + kept * color


def kept_and_added(fogs, o, d, depth, generator=2):
    """What of the light behind ``fogs`` passes along rays o + t d over ``depth`` (inf: escaped),
    and the fogs' own colour seen instead: (kept (N, 3), added (N, 3)).  Shadow rays keep only
    the first, as in POV-Ray."""
    depth = np.where(np.isfinite(depth), depth, BOUND_HUGE)
    kept = np.ones((len(o), 3))
    added = np.zeros((len(o), 3))
    for fog in fogs:
        if abs(fog.distance) <= 1e-10:
            continue
        a = np.maximum(fog.kept(o, d, depth, generator), fog.color[4])
        rgb, filt = fog.color[:3], fog.color[3]
        kept *= a[:, None] * ((1.0 - filt) + filt * rgb)
        added += (1.0 - a)[:, None] * rgb
    return kept, added
