"""Patterns built on turbulence: marble, wood (POV-Ray's classic turbulence), agate, spiral1, spiral2.

The spirals take their turbulence twice, as POV-Ray does: it warps the point
first (as for most patterns), and the scalar turbulence at the warped point,
times the turbulence's x, is added to the spiral's value.
"""
from __future__ import annotations

import numpy as np

from .. import noise
from .registry import OWN, pattern
from .waves import cycloidal, triangle_wave

AGATE_MAP = ((0.0, (1, 1, 1)), (0.5, (0.95, 0.75, 0.5)), (0.5, (0.9, 0.7, 0.5)), (0.6, (0.9, 0.7, 0.4)),
             (0.6, (1.0, 0.7, 0.4)), (1.0, (0.6, 0.3, 0.0)))
MARBLE_MAP = ((0.0, (0.9, 0.8, 0.8)), (0.9, (0.9, 0.08, 0.08)), (0.9, (0, 0, 0)))
WOOD_MAP = ((0.6, (0.666, 0.312, 0.2)), (0.6, (0.4, 0.1333, 0.066)))


@pattern("marble", default_map=MARBLE_MAP, turbulence=OWN, wave="triangle")
def _marble(p, pig, gen):
    if pig.turbulence is None:
        return p[:, 0]
    return p[:, 0] + pig.turbulence[0] * noise.turbulence(p, pig.octaves, pig.omega, pig.lam, gen)


@pattern("wood", default_map=WOOD_MAP, turbulence=OWN, wave="triangle")
def _wood(p, pig, gen):
    x, y = p[:, 0], p[:, 1]
    if pig.turbulence is not None:
        warped = noise.turbulence_warp(p, 1.0, pig.octaves, pig.omega, pig.lam) - p
        x = x + cycloidal((x + warped[:, 0]) * pig.turbulence[0])
        y = y + cycloidal((y + warped[:, 1]) * pig.turbulence[1])
    return np.sqrt(x * x + y * y)


@pattern("agate", default_map=AGATE_MAP, params={"agate_turb": 1.0})
def _agate(p, pig, gen):
    """Agate: bands from the scalar turbulence (scaled by agate_turb) and z, sharpened."""
    turb = pig.agate_turb * noise.turbulence(p, pig.octaves, pig.omega, pig.lam, gen)
    value = 0.5 * (cycloidal(1.3 * turb + 1.1 * p[:, 2]) + 1.0)
    return np.where(value < 0.0, 0.0, np.power(np.minimum(value, 1.0), 0.77))


def _spiral_parts(p, pig, gen):
    """(distance from the z axis, angle about it in turns from -y, the turbulence term) of each point."""
    x, y = p[:, 0], p[:, 1]
    radius = np.sqrt(x * x + y * y)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.arcsin(np.clip(y / radius, -1.0, 1.0))
    angle = np.where(radius == 0.0, 0.0, np.where(x < 0.0, 1.5 * np.pi - s, 0.5 * np.pi + s))
    if pig.turbulence is None:
        turb = 0.0
    else:
        turb = pig.turbulence[0] * noise.turbulence(p, pig.octaves, pig.omega, pig.lam, gen)
    return radius, angle / (2 * np.pi), turb


@pattern("spiral1", wave="triangle", params={"arms": 0})
def _spiral1(p, pig, gen):
    """``arms`` spiral arms about the z axis, winding along it: z + r + arms * angle (in turns)."""
    radius, turns, turb = _spiral_parts(p, pig, gen)
    return p[:, 2] + radius + int(pig.arms) * turns + turb


@pattern("spiral2", wave="triangle", params={"arms": 0})
def _spiral2(p, pig, gen):
    """Two sets of spirals crossing: the triangle wave of spiral1's value plus that of the radius."""
    radius, turns, turb = _spiral_parts(p, pig, gen)
    return triangle_wave(radius) + triangle_wave(p[:, 2] + radius + int(pig.arms) * turns + turb)
