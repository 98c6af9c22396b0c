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

from . import compiled
from .compiled.layout import CYLINDER_LIGHT, LIGHT, LIGHT_FIELDS, POINT_LIGHT, SPOT_LIGHT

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

LIGHT_KINDS = {"point": POINT_LIGHT, "spot": SPOT_LIGHT, "cylinder": CYLINDER_LIGHT}


def light_specs(lights) -> np.ndarray:
    """Each light's kind and shape as the kernel reads them (``layout.LIGHT``; ``shading.toward_light``),
    with the numbers computed as ``tracer/lighting.py`` computes them."""
    spec = np.zeros((len(lights), LIGHT_FIELDS))
    for k, light in enumerate(lights):
        axis = light.location - light.point_at
        length = float(np.sqrt(axis @ axis))
        spec[k, LIGHT.KIND], spec[k, LIGHT.PARALLEL] = LIGHT_KINDS[light.kind], float(light.parallel)
        spec[k, LIGHT.DIRECTION:LIGHT.DIRECTION + 3] = light.direction
        spec[k, LIGHT.AXIS:LIGHT.AXIS + 3] = axis / length if length > 0 else axis
        spec[k, LIGHT.TIGHTNESS] = light.tightness
        spec[k, LIGHT.COS_RADIUS] = np.cos(np.radians(light.radius))
        spec[k, LIGHT.COS_FALLOFF] = np.cos(np.radians(light.falloff))
        spec[k, LIGHT.RADIUS], spec[k, LIGHT.FALLOFF] = light.radius, light.falloff
        spec[k, LIGHT.FADE_DISTANCE], spec[k, LIGHT.FADE_POWER] = light.fade_distance, light.fade_power
        spec[k, LIGHT.FADES] = float(light.fade_power > 0 and abs(light.fade_distance) > 1e-10)
        area = light.area
        if area is not None and area.size1 * area.size2 > 1:
            spec[k, LIGHT.AREA] = 1.0
            spec[k, LIGHT.AXIS1:LIGHT.AXIS1 + 3], spec[k, LIGHT.AXIS2:LIGHT.AXIS2 + 3] = area.axis1, area.axis2
            spec[k, LIGHT.SIZE1], spec[k, LIGHT.SIZE2], spec[k, LIGHT.ADAPTIVE] = area.size1, area.size2, area.adaptive
            spec[k, LIGHT.JITTER], spec[k, LIGHT.CIRCULAR] = float(area.jitter), float(area.circular)
            spec[k, LIGHT.ORIENT] = float(area.orient)
    return spec


def lights_toward(position, spec, p):
    """For each light (rows of ``position`` and ``spec``) and point ``p`` (N, 3): unit directions
    to the light (L, N, 3), the distance along them (L, N; negative behind a parallel light)
    and the light's attenuation before shadows (L, N), by the kernels' ``toward_light``."""
    count, n = len(position), len(p)
    l, depth, att = np.empty((count, n, 3)), np.empty((count, n)), np.empty((count, n))
    compiled.get().lights_reaching(np.ascontiguousarray(position, np.float64), spec,
                                   np.ascontiguousarray(p, np.float64), l, depth, att)
    return l, depth, att


def parallel_grid_rays(o, d, depth, point_at):
    """The shadow rays of a parallel or cylinder area light's grid points, from those of a point
    light (origins ``o``, unit directions ``d`` to the grid points at ``depth``): POV-Ray sends
    them along the grid point's own axis, from it to ``point_at``, over the distance to the plane
    through the grid point across that axis. (new unit directions (N, 3), distances (N,))."""
    grid = o + d * depth[:, None]
    axis = normalize(grid - point_at)
    return axis, dot(grid - o, axis)


# POV-Ray's SMALL_TOLERANCE: how far short of a projected_through object's surface shadows are sought
PROJECTOR_TOLERANCE = 1e-3


def through_projector(projector, p, l, dist, min_hit):
    """POV-Ray's projected_through: (whether the light reaches each point ``p`` (N,) — its ray along
    unit ``l`` towards the light meets the object ``projector`` before the light, at ``dist`` —
    and how far (N,) shadows are sought along it: up to that first crossing, less POV-Ray's small
    tolerance; what lies between the object and the light casts no shadow)."""
    crossings = projector.intervals(p, l).t
    crossings = np.where(crossings > min_hit, crossings, np.inf)
    first = crossings.min(axis=1) if crossings.shape[1] else np.full(len(p), np.inf)
    passes = first < dist
    return passes, np.where(passes, first - PROJECTOR_TOLERANCE, dist)
