"""A cylinder light: parallel rays along its axis (point_at to location), lighting a cylinder round it.

Its light reaches p parallel to the axis, over the distance to the plane through the location across
the axis; by (1 - r/falloff)^``tightness`` at the distance r from the axis, smoothed beyond ``radius``,
none at ``falloff`` or behind the light (POV-Ray's Attenuate_Light).
"""
import math

import numpy as np

from ..compiled.jit import kernel
from ..tolerances import MAX_DISTANCE
from .base import EPSILON, LIGHT, LightType, beam_terms, own_fields, smooth_step

CYLINDER = own_fields("CylinderRow", "AXIS:3", "TIGHTNESS", "RADIUS", "FALLOFF")


@kernel(inline=True)
def toward(position, spec, k, px, py, pz):
    """(the unit axis towards the location, the distance from p to the plane across it there)."""
    lx, ly, lz = spec[k, CYLINDER.AXIS], spec[k, CYLINDER.AXIS + 1], spec[k, CYLINDER.AXIS + 2]
    depth = (position[k, 0] - px) * lx + (position[k, 1] - py) * ly + (position[k, 2] - pz) * lz
    return lx, ly, lz, depth


@kernel(inline=True)
def attenuation(position, spec, k, px, py, pz, lx, ly, lz, depth):
    """The beam's falloff at p's distance from the axis; nothing behind the light."""
    ax, ay, az = spec[k, LIGHT.DIRECTION], spec[k, LIGHT.DIRECTION + 1], spec[k, LIGHT.DIRECTION + 2]
    vx, vy, vz = px - position[k, 0], py - position[k, 1], pz - position[k, 2]
    along = vx * ax + vy * ay + vz * az
    wx, wy, wz = vx - along * ax, vy - along * ay, vz - along * az
    r = math.sqrt(wx * wx + wy * wy + wz * wz)
    radius, falloff = spec[k, CYLINDER.RADIUS], spec[k, CYLINDER.FALLOFF]
    inside = along > 0 and r < falloff
    x = 1.0 - r / falloff
    att = x ** spec[k, CYLINDER.TIGHTNESS] if inside else 0.0
    if radius > 0 and inside and r > radius:
        att = att * smooth_step(0.0, 1.0 - radius / falloff, x)
    return att


class CylinderLightType(LightType):
    name = "cylinder"
    keyword = "cylinder"
    defaults = (0.75, 1.0)      # distances from the axis
    parallel = True
    beam_at_centre = True

    @classmethod
    def own(cls, light) -> dict:
        axis = light.location - light.point_at
        length = float(np.sqrt(axis @ axis))
        return {CYLINDER.AXIS: axis / length if length > 0 else axis, CYLINDER.TIGHTNESS: light.tightness,
                CYLINDER.RADIUS: light.radius, CYLINDER.FALLOFF: light.falloff}

    @classmethod
    def media_span(cls, light, o, d):
        """The stretch of each ray inside the cylinder of radius ``falloff`` round the axis, ahead
        of the light (POV-Ray's intersect_cylinderlight)."""
        k1, k2, k3, k4, ok = beam_terms(light, o, d)
        with np.errstate(divide="ignore", invalid="ignore"):
            radius = light.falloff if light.falloff is not None else 1.0
            a = 1.0 - k1 * k1
            b, c = k3 - k1 * k2, k4 - k2 * k2 - radius * radius
            disc = b * b - a * c
            root = np.sqrt(np.maximum(disc, 0.0))
            lo, hi = np.minimum((-b + root) / a, (-b - root) / a), np.maximum((-b + root) / a, (-b - root) / a)
            l1, l2 = k2 + lo * k1, k2 + hi * k1
            t1 = np.where(l1 <= 0.0, 0.0, lo)
            t2 = np.where((l1 > 0.0) & (l2 <= 0.0), (MAX_DISTANCE - k2) / k1, hi)
            ok &= (a != 0.0) & (disc > EPSILON) & ~((l1 <= 0.0) & (l2 <= 0.0))
        return ok, t1, t2
