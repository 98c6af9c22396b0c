"""POV-Ray's classic local illumination, for a batch of surface points: the lights.

    colour = pigment * (ambient * ambient_light + emission)
           + sum over lights that see the point of
                 light * ( pigment * diffuse * (N.L)^brilliance
                         + phong * (R.L)^phong_size
                         + specular * (N.H)^(1/roughness) )

N faces the viewer, L points to the light, R is the view ray reflected about
N, H is the half vector between L and the direction back to the viewer.
A light with N.L below 1e-10 adds nothing.  Highlights take the pigment's
colour in proportion to ``metallic``, less so at grazing light (a
Fresnel-like falloff); ``shadowless`` lights give no highlights.  That sum
is computed by the kernels' ``illuminate`` (``tracer/compiled/kernels/shading.py``;
its numpy reading is a test oracle, ``tests/oracles/lighting.py``); this module
holds the vector helpers and what reaches a point from each light.
"""
from __future__ import annotations

import numpy as np

# Lights this close to the horizon of a surface do not light it.
HORIZON = 1e-10


def dot(a, b):
    return np.einsum("ij,ij->i", a, b)


def normalize(v):
    length = np.sqrt(dot(v, v))
    return v / np.where(length > 0, length, 1.0)[:, None]


def face_forward(n, d):
    """Flip normals that face away from the viewer (POV-Ray shades both sides)."""
    return np.where((dot(n, d) > 0)[:, None], -n, n)


# ------------------------------------------------------------ light sources
# Light reaching a point from a light source, before shadows (POV-Ray's rules):
#   point lights: along the line to the light, over its length;
#   cylinder lights: parallel to the axis, over the distance to the light's
#     plane (through the location, across the axis);
#   parallel lights: along the axis point_at -> location, over the distance
#     to that plane (negative behind it);
#   spotlights: by cos(a)^tightness, a the angle off the axis, and by a
#     smooth step from cos(falloff) (nothing) to cos(radius) (all);
#   cylinder lights: by (1 - r/falloff)^tightness at distance r from the
#     axis, smoothed beyond radius; nothing behind the light;
#   fading (fade_power > 0 and fade_distance not 0): by 2 / (1 + (d/fade_distance)^fade_power).

def smooth_step(low, high, x):
    """0 below ``low``, 1 from ``high`` on, the cubic 3t^2 - 2t^3 between."""
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (x - low) / (high - low)
    return np.where(x < low, 0.0, np.where(x >= high, 1.0, (3.0 - 2.0 * t) * t * t))


def light_rays(light, p):
    """Unit directions (N, 3) from points ``p`` to ``light`` and the distance along them."""
    if light.kind == "cylinder":
        axis = light.location - light.point_at
        length = float(np.sqrt(axis @ axis))
        axis = axis / length if length > 0 else axis
        depth = (light.location - p) @ axis
        l = np.broadcast_to(axis, p.shape).copy()
    else:
        to_light = light.location - p
        depth = np.sqrt(dot(to_light, to_light))
        l = to_light / np.where(depth > 0, depth, 1.0)[:, None]
    if light.parallel:
        axis = light.direction
        depth = depth * -(l @ axis)
        l = np.broadcast_to(-axis, p.shape).copy()
    return l, depth


def light_attenuation(light, p, l, depth):
    """The fraction (N,) of ``light``'s colour reaching points ``p`` along ``l`` over ``depth``."""
    att = np.ones(len(p))
    if light.kind == "spot":
        cos = l @ light.direction
        cos = np.where(depth > 0, -cos, cos)
        with np.errstate(invalid="ignore", divide="ignore"):
            att = np.where(cos > 0, np.power(np.where(cos > 0, cos, 1.0), light.tightness), 0.0)
        inner = np.cos(np.radians(light.radius))
        if inner > 0:
            outer = np.cos(np.radians(light.falloff))
            att = np.where((cos > 0) & (cos < inner), att * smooth_step(outer, inner, cos), att)
    elif light.kind == "cylinder":
        axis = light.direction
        v = p - light.location
        k = v @ axis
        r = np.sqrt(dot(v - k[:, None] * axis, v - k[:, None] * axis))
        inside = (k > 0) & (r < light.falloff)
        with np.errstate(invalid="ignore", divide="ignore"):
            x = 1.0 - r / light.falloff
            att = np.where(inside, np.power(np.where(inside, x, 1.0), light.tightness), 0.0)
            if light.radius > 0:
                edge = smooth_step(0.0, 1.0 - light.radius / light.falloff, x)
                att = np.where(inside & (r > light.radius), att * edge, att)
    if light.fade_power > 0 and abs(light.fade_distance) > HORIZON:
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            fade = 2.0 / (1.0 + np.power(depth / light.fade_distance, light.fade_power))
        att = np.where(att > 0, att * fade, att)
    return att
