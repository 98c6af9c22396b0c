"""Rainbows: POV-Ray's atmospheric rainbow effect (its trace.cpp ComputeRainbow, parstxtr.cpp Parse_Rainbow).

A rainbow is a colour map laid over every non-shadow ray outside solid objects (POV-Ray's
"hollow" rays), by the angle between the ray and the antisolar ``direction``: the map's index

    index = (acos(d . direction) - angle) / width

(``angle`` being the arc's centre less half its ``width``, both in radians), taken where
0 <= index < 1 - EPSILON and the ray is within ``arc_angle`` of the ``up`` vector (measured in
the plane square to the direction).  The rainbow's colour Cr then replaces part of what the ray
saw, by k = max(exp(-depth / distance), fade (1 - Cr.transmit) + Cr.transmit):

    colour = k colour ((1 - f) + f Cr) + (1 - k) Cr,    f = Cr.filter (1 - k)

``fade`` (a smoothstep over the falloff region from falloff_angle to arc_angle) lets it thin out
at its ends.  Several rainbows over one ray average their results.  Rainbows act before the
atmosphere's media and the fog.  ``jitter`` moves the index by up to +-jitter at random: POV-Ray
draws that from each render thread's running random sequence (not reproducible across thread
counts), povc from a hash of the ray's direction (``jitter.jitter2d``): the same spread, other grains.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .fog import BOUND_HUGE
from .jitter import jitter2d

EPSILON = 1e-10          # POV-Ray's EPSILON: the map's last value itself is left out
DEFAULT_ARC = 180.0      # POV-Ray's default arc_angle and falloff_angle, kept unconverted (as it does)


@dataclass
class Rainbow:
    """One rainbow, its angles in radians as POV-Ray keeps them after parsing (``from_sdl``)."""
    color_map: object                  # a ColorMap: index -> rgbft
    angle: float                       # the arc's inner edge
    width: float
    distance: float
    antisolar: np.ndarray              # unit vectors, square to each other
    up: np.ndarray
    right: np.ndarray
    arc_angle: float
    falloff_angle: float
    jitter: float = 0.0

    @property
    def falloff_width(self) -> float:
        return self.arc_angle - self.falloff_angle

    @property
    def active(self) -> bool:
        """Whether POV-Ray draws it at all (it skips rainbows without a map, distance or width)."""
        return self.color_map is not None and self.distance != 0.0 and self.width != 0.0

    def over(self, d, depth):
        """(rows where the rainbow lies, the map's rgbft there (M, 5), k there (M,)) for unit
        directions ``d`` (N, 3) of rays that went ``depth`` (N,)."""
        x, y = d @ self.right, d @ self.up
        length = np.hypot(x, y)
        with np.errstate(invalid="ignore", divide="ignore"):
            y = np.where(length > 0.0, y / np.where(length > 0.0, length, 1.0), y)
        angle = np.abs(np.arccos(np.clip(y, -1.0, 1.0)))
        toward = d @ self.antisolar
        index = (np.arccos(np.clip(toward, -1.0, 1.0)) - self.angle) / self.width
        if self.jitter > 0.0:
            offset, _ = jitter2d(d[:, 0] * 65536.0, d[:, 1] * 65536.0 + d[:, 2] * 4096.0)
            index = index + 2.0 * offset * self.jitter
        rows = np.nonzero((angle <= self.arc_angle) & (toward >= 0.0) & (index >= 0.0) & (index <= 1.0 - EPSILON))[0]
        color = self.color_map(index[rows] - np.floor(index[rows]))     # the gradient x pattern's value
        if self.falloff_width > 0.0:
            fade = np.clip((angle[rows] - self.falloff_angle) / self.falloff_width, 0.0, None)
            fade = np.where(angle[rows] > self.falloff_angle, (3.0 - 2.0 * fade) * fade * fade, 0.0)
        else:
            fade = np.zeros(len(rows))
        transmit = color[:, 4]
        k = np.maximum(np.exp(-depth[rows] / self.distance), fade * (1.0 - transmit) + transmit)
        return rows, color, k


def apply(rainbows, d, depth, color) -> np.ndarray:
    """The colours (N, 3) of rays with unit directions ``d`` and depths ``depth`` (inf: escaped,
    POV-Ray's BOUND_HUGE) once the rainbows have changed what they saw (``color``)."""
    depth = np.where(np.isfinite(depth), depth, BOUND_HUGE)
    total, count = np.zeros_like(color), np.zeros(len(color))
    for rainbow in rainbows:
        rows, cr, k = rainbow.over(d, depth)
        ki = 1.0 - k
        f = cr[:, 3] * ki
        total[rows] += (k[:, None] * color[rows] * ((1.0 - f)[:, None] + f[:, None] * cr[:, :3])
                        + ki[:, None] * cr[:, :3])
        count[rows] += 1
    seen = count > 0
    out = color.copy()
    out[seen] = total[seen] / count[seen, None]
    return out


def wrapped(rainbows, d, depth, outside, then):
    """A function wrapping the step ``then`` (the atmosphere and the fog) so that the colours (N, 3)
    of rays ``outside`` solid objects are first changed by the rainbows (``apply``)."""
    rows = np.nonzero(outside)[0]

    def under_rainbows(color):
        if len(rows):
            color[rows] = apply(rainbows, d[rows], depth[rows], color[rows])
        return then(color)
    return under_rainbows
