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
from .lights import light_specs   # noqa: F401  (each light's row of the table lights_toward reads)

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
# Each light type's direction, distance and attenuation is its module of ``tracer/lights`` (kernel
# code, one definition); ``lights_toward`` runs them for a batch of points.

def lights_toward(position, spec, p):
    """For each light (rows of ``position`` and ``spec``) and point ``p`` (N, 3): unit directions
    to the light (L, N, 3), the distance along them (L, N; negative behind a parallel light)
    and the light's attenuation before shadows (L, N), by the kernels' ``toward_light`` (the light
    types' own kernels, ``tracer/lights``)."""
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
