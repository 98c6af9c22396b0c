"""A spotlight: a point light lighting a cone from its location towards point_at.

Full within ``radius`` degrees of the axis, fading by a smooth step to nothing at ``falloff``
degrees, and by cos(angle)^``tightness`` throughout (POV-Ray's Attenuate_Light).
"""

import numpy as np

from ..compiled.jit import kernel
from ..tolerances import MAX_DISTANCE
from .base import EPSILON, LIGHT, LightType, beam_terms, own_fields, smooth_step
from .point import toward   # noqa: F401  (a spotlight shines from its point as a point light does)

SPOT = own_fields("SpotRow", "TIGHTNESS", "COS_RADIUS", "COS_FALLOFF")


@kernel(inline=True)
def attenuation(position, spec, k, px, py, pz, lx, ly, lz, depth):
    """cos^tightness of the angle between the axis and the way back from p, times the smooth step
    from cos(falloff) to cos(radius)."""
    ax, ay, az = spec[k, LIGHT.DIRECTION], spec[k, LIGHT.DIRECTION + 1], spec[k, LIGHT.DIRECTION + 2]
    cos = lx * ax + ly * ay + lz * az
    if depth > 0:
        cos = -cos
    att = cos ** spec[k, SPOT.TIGHTNESS] if cos > 0 else 0.0
    inner, outer = spec[k, SPOT.COS_RADIUS], spec[k, SPOT.COS_FALLOFF]
    if inner > 0 and cos > 0 and cos < inner:
        att = att * smooth_step(outer, inner, cos)
    return att


class SpotlightType(LightType):
    name = "spot"
    keyword = "spotlight"
    defaults = (30.0, 45.0)     # degrees

    @classmethod
    def own(cls, light) -> dict:
        return {SPOT.TIGHTNESS: light.tightness, SPOT.COS_RADIUS: np.cos(np.radians(light.radius)),
                SPOT.COS_FALLOFF: np.cos(np.radians(light.falloff))}

    @classmethod
    def media_span(cls, light, o, d):
        """The stretch of each ray inside the cone of half-angle ``falloff`` (POV-Ray's
        intersect_spotlight: the cone's quadric, and whether the origin is inside it)."""
        k1, k2, k3, k4, ok = beam_terms(light, o, d)
        with np.errstate(divide="ignore", invalid="ignore"):
            falloff = light.falloff if light.falloff is not None else 45.0
            cos_f = np.cos(np.radians(falloff))
            m = 1.0 / (cos_f * cos_f)
            length = np.sqrt(k4)
            in_cone = np.where(length > EPSILON, k2 / np.where(length > 0, length, 1.0) >= cos_f, False)
            a, b, c = 1.0 - k1 * k1 * m, k3 - k1 * k2 * m, k4 - k2 * k2 * m
            disc = b * b - a * c
            root = np.sqrt(np.maximum(disc, 0.0))
            lo, hi = np.minimum((-b + root) / a, (-b - root) / a), np.maximum((-b + root) / a, (-b - root) / a)
            l1, l2 = k2 + lo * k1, k2 + hi * k1
            two = (a != 0.0) & (disc > EPSILON)
            both_behind = (l1 <= 0.0) & (l2 <= 0.0)
            t1 = np.where(l1 <= 0.0, np.where(in_cone, 0.0, hi), np.where(l2 <= 0.0, np.where(in_cone, 0.0, lo), lo))
            t2 = np.where(l1 <= 0.0, np.where(in_cone, np.where(hi > 0.0, hi, MAX_DISTANCE), MAX_DISTANCE),
                          np.where(l2 <= 0.0, np.where(in_cone, lo, MAX_DISTANCE), hi))
            touch = (a != 0.0) & (disc <= EPSILON) & (disc > -EPSILON)
            mid = -b / a
            flat = (a == 0.0) & in_cone
            t1 = np.where(touch, np.where(in_cone, 0.0, mid), np.where(flat, 0.0, t1))
            t2 = np.where(touch, np.where(in_cone, mid, MAX_DISTANCE), np.where(flat, -c / b, t2))
            ok &= (two & ~both_behind) | touch | flat
        return ok, t1, t2
