"""The primitives' kernels over arrays of rays, for the batch (numpy) path of the tracer.

``tracer.shapes.base.Primitive.crossings`` and ``local_normal`` call these, so the
numpy stages (CSG of shapes the kernels do not flatten, ``povc ray``) use the
very functions the compiled kernels use: one definition of each primitive (and of
the height field's walk and normal, ``HeightField.crossings``/``local_normal``).
"""
import numpy as np

from ..layout import INF, MAX_CROSSINGS
from ...shapes import sphere
from .height_field import hf_normal_at, hf_span
from .primitives import local_crossings, local_normal
from .lights import toward_light
from .shading import layer_opacity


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


def hf_crossings(o, d, grid, heights, lo_all, hi_all, offsets, widths, trail, out_t):
    """Both crossings (sorted, inf if missed) of each ray (``o``, ``d`` in the height field's object
    space) with the first cell along it that has any into ``out_t``; ``grid``: the scale into grid
    space, samples across and along, the box's floor and ceiling, the pyramid's top level
    (``HeightField._grid``).  A ``trail`` of some length records the cells the walk tests (one ray)."""
    sx, sy, sz = grid[0], grid[1], grid[2]
    nx, nz, top = np.int64(grid[3]), np.int64(grid[4]), np.int64(grid[7])
    record = trail.shape[0] > 0
    for r in range(o.shape[0]):
        out_t[r, 0], out_t[r, 1] = hf_span(o[r, 0] * sx, o[r, 1] * sy, o[r, 2] * sz, d[r, 0] * sx, d[r, 1] * sy,
                                           d[r, 2] * sz, nx, nz, grid[5], grid[6], heights, 0, lo_all, 0, hi_all, 0,
                                           offsets, 0, widths, 0, top, record, trail)


def hf_normals(p, grid, smooth, heights, normals, frame, out):
    """The height field's object-space normal at each point ``p`` into ``out``; ``frame``: its own
    transform's inverse then linear part (3 x 3 each, row by row)."""
    nx, nz = np.int64(grid[3]), np.int64(grid[4])
    for r in range(p.shape[0]):
        out[r, 0], out[r, 1], out[r, 2] = hf_normal_at(grid[0], grid[1], grid[2], nx, nz, smooth != 0, heights, 0,
                                                       normals, 0, frame, 0, 9, p[r, 0], p[r, 1], p[r, 2])
