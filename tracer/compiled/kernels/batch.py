"""The primitives' kernels over arrays of rays, for the batch (numpy) path of the tracer.

``tracer.shapes.base.Primitive.crossings`` and ``local_normal`` call these, so the
numpy stages (CSG of shapes the kernels do not flatten, ``povc ray``) use the
very functions the compiled kernels use: one definition of each primitive.
"""
import numpy as np

from ..layout import INF, MAX_CROSSINGS
from ...shapes import sphere
from .primitives import local_crossings, local_normal
from .shading import layer_opacity, toward_light


def primitive_crossings(kind, par, o, d, out_t, out_part, out_start):
    """Every crossing of each ray (``o``, ``d`` in the primitive's space, one row ``par``) into
    ``out_t`` (inf padded) and ``out_part``; whether each starts inside into ``out_start``."""
    ts = np.empty(MAX_CROSSINGS)
    parts = np.empty(MAX_CROSSINGS, np.int64)
    width = out_t.shape[1]
    for r in range(o.shape[0]):
        n, start = local_crossings(kind, par, 0, o[r, 0], o[r, 1], o[r, 2], d[r, 0], d[r, 1], d[r, 2], ts, parts)
        for k in range(width):
            out_t[r, k] = ts[k] if k < n else INF
            out_part[r, k] = parts[k] if k < n else 0
        out_start[r] = 1 if start else 0


def primitive_normals(kind, par, p, part, out):
    """The normal at each point ``p`` (the primitive's space) on surface ``part`` into ``out``."""
    for r in range(p.shape[0]):
        out[r, 0], out[r, 1], out[r, 2] = local_normal(kind, par, 0, p[r, 0], p[r, 1], p[r, 2], part[r])


def round_sphere_hits(centers, radii, o, d, tmin, tmax, out_t, out_k):
    """The nearest crossing in (tmin, tmax) of each ray (world space) with any of the round
    spheres (``centers``, ``radii``): its t into ``out_t`` (inf: none) and which sphere into
    ``out_k`` (-1), the sphere's own ``roots``; the first sphere wins a tie."""
    for r in range(o.shape[0]):
        best, which = INF, -1
        for k in range(centers.shape[0]):
            lo, hi = sphere.roots(o[r, 0] - centers[k, 0], o[r, 1] - centers[k, 1], o[r, 2] - centers[k, 2],
                                  d[r, 0], d[r, 1], d[r, 2], radii[k] * radii[k])
            t = lo if (lo > tmin[r] and lo < tmax[r]) else (hi if (hi > tmin[r] and hi < tmax[r]) else INF)
            if t < best:
                best, which = t, k
        out_t[r], out_k[r] = best, which


def lights_reaching(position, spec, p, out_l, out_depth, out_att):
    """For every light ``k`` (``position``, ``spec`` rows as ``layout.LIGHT``) and point ``p``: the unit
    direction towards the light into ``out_l[k]``, the distance along it into ``out_depth[k]`` and
    the light's attenuation (spot cone, cylinder beam, fading) into ``out_att[k]``: the kernels' own
    ``toward_light``, for the stage-by-stage integrator."""
    for k in range(position.shape[0]):
        for r in range(p.shape[0]):
            lx, ly, lz, depth, att = toward_light(position, spec, k, p[r, 0], p[r, 1], p[r, 2])
            out_l[k, r, 0], out_l[k, r, 1], out_l[k, r, 2] = lx, ly, lz
            out_depth[k, r], out_att[k, r] = depth, att


def layer_opacities(colors, legacy, out):
    """``layer_opacity`` of each pigment colour (rows of red, green, blue, filter, transmit) into ``out``."""
    for r in range(colors.shape[0]):
        out[r] = layer_opacity(colors[r, 0], colors[r, 1], colors[r, 2], colors[r, 3], colors[r, 4], legacy != 0)
