"""Patterns of the point's position alone: gradient, onion, leopard, radial, quilted, and the
density shapes planar, spherical, cylindrical and boxed.

The density shapes (POV-Ray made them for media densities) are 1 at their
centre (the plane y = 0, the origin, the y axis, the origin) falling linearly
to 0 at distance 1, and 0 beyond: POV-Ray's ``CLIP_DENSITY``.
"""
from __future__ import annotations

import numpy as np

from .pigments import single
from .registry import pattern


@pattern("gradient", vector=True)
def _gradient(p, pigment, gen):
    """The distance along the gradient's direction (POV-Ray normalises the vector when it parses it)."""
    direction = np.asarray(pigment.vector, dtype=np.float64)
    length = np.linalg.norm(direction)
    v = p @ (direction / length if length > 0 else direction)
    return np.where(v > 1.0, np.fmod(v, 1.0), v)


@pattern("onion")
def _onion(p, pigment, gen):
    return np.fmod(np.linalg.norm(p, axis=1), 1.0)


@pattern("leopard")
def _leopard(p, pigment, gen):
    """Spots on a cubic lattice of period 2 pi: the square of the mean of sin x, sin y and sin z."""
    return ((np.sin(p[:, 0]) + np.sin(p[:, 1]) + np.sin(p[:, 2])) / 3.0) ** 2


# radial's default colour map (POV-Ray's): cyan, yellow, magenta and back to cyan around the y axis
RADIAL_MAP = ((0.0, (0, 1, 1)), (0.333, (1, 1, 0)), (0.666, (1, 0, 1)), (1.0, (0, 1, 1)))


@pattern("radial", default_map=RADIAL_MAP)
def _radial(p, pigment, gen):
    """The angle around the y axis, in turns, from 0.25 on -z (0.25 on the axis itself)."""
    x, z = p[:, 0], p[:, 2]
    on_axis = (np.abs(x) < 0.001) & (np.abs(z) < 0.001)
    return np.where(on_axis, 0.25, 0.25 + (np.arctan2(x, z) + np.pi) / (2 * np.pi))


def _clip_density(distance):
    """1 - distance on [0, 1], 0 beyond (and 1 below 0): POV-Ray's CLIP_DENSITY."""
    return np.where(distance < 0.0, 1.0, np.where(distance > 1.0, 0.0, 1.0 - distance))


@pattern("planar")
def _planar(p, pigment, gen):
    return _clip_density(np.abs(p[:, 1]))


@pattern("spherical")
def _spherical(p, pigment, gen):
    return _clip_density(np.linalg.norm(p, axis=1))


@pattern("cylindrical")
def _cylindrical(p, pigment, gen):
    return _clip_density(np.sqrt(p[:, 0] ** 2 + p[:, 2] ** 2))


@pattern("boxed")
def _boxed(p, pigment, gen):
    return _clip_density(np.abs(p).max(axis=1))


def povray_floor(v):
    """POV-Ray's FLOOR macro: floor, except that a negative integer n gives n - 1."""
    return np.where(v >= 0.0, np.floor(v), -np.floor(-v) - 1.0)


def quilt_cubic(t, control0, control1):
    """POV-Ray's quilt_cubic: the Bezier cubic with ends 0 and 1 and inner controls ``control0``,
    ``control1`` (single precision, as POV-Ray keeps them) at t, over sqrt(3/4)."""
    c0, c1 = single(control0), single(control1)
    u = 1.0 - t
    return (t ** 3 + 3.0 * t * u * u * c0 + 3.0 * t * t * u * c1) * 1.154700538   # ~ 1 / sqrt(3/4)


@pattern("quilted", params={"control0": 1.0, "control1": 1.0}, frequency=0.0)
def _quilted(p, pig, gen):
    """Cushions in every unit cube: the offset from the cube's centre, scaled by a cubic in its length.

    The cubic's inner control values are control0 and control1 (its ends are 0
    and 1); the value is the mean of the scaled offset's absolute coordinates.
    """
    offset = p - povray_floor(p) - 0.5
    scale = quilt_cubic(np.linalg.norm(offset, axis=1), pig.control0, pig.control1)
    return np.abs(offset * scale[:, None]).sum(axis=1) / 3.0
