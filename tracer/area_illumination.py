"""area_illumination: POV-Ray's full area lighting (trace.cpp ComputeFullAreaDiffuseLight).

An area light normally lights a point as a point light at its centre would, only its shadow
being the grid's.  With ``area_illumination`` each of the grid's size1 x size2 points lights it
instead, as a light of 1 / (size1 size2) of the light's colour shadowed by the adaptive grid (as
without it, but not attenuated at the centre), attenuated by that grid point's own spotlight
cone and fading: its diffuse and highlights come from that point's direction, and the surface
need only face the point, not the centre.  Here each such light is
spread into its grid's lights before ``illuminate`` sums them (``integrator._add_lights``).

The grid points are the shadow samples' (the kernels' ``area_tasks``/``area_requests``, one
definition of the grid); ``jitter`` and ``orient``, which make them differ from point to point,
are refused with area_illumination by the parser.
"""
from __future__ import annotations

import numpy as np

from . import compiled
from . import lighting as L
from .compiled.layout import LIGHT


def full_area(ps, k) -> bool:
    """Whether the scene's light ``k`` lights by its whole grid now (not for radiosity's sample
    rays, which see area lights as point lights)."""
    return (bool(getattr(ps.lights[k], "area_illumination", False)) and ps.light_spec[k, LIGHT.AREA] != 0
            and not (ps.radiosity is not None and ps.radiosity.sampling))


def grid_positions(ps, k) -> np.ndarray:
    """The world positions (size1 x size2, 3) of area light ``k``'s grid points: the shadow
    samples' directions and lengths from a point well away from the light, laid back onto it."""
    kernels = compiled.get()
    spec, positions = ps.light_spec, np.ascontiguousarray(ps.light_positions, np.float64)
    n1, n2 = int(spec[k, LIGHT.SIZE1]), int(spec[k, LIGHT.SIZE2])
    axes = spec[k, LIGHT.AXIS1:LIGHT.AXIS1 + 3], spec[k, LIGHT.AXIS2:LIGHT.AXIS2 + 3]
    away = 10.0 * (1.0 + np.linalg.norm(axes[0]) + np.linalg.norm(axes[1]))
    point = (positions[k] + np.array([away, 0.0, 0.0]))[None, :]
    size = n1 * n2
    start, known = np.empty(2, np.int64), np.empty(size, np.int64)
    random, regions, task_axes = np.empty(1, np.int64), np.empty((1, 6), np.int64), np.empty((1, 6))
    kernels.area_tasks(np.zeros(1, np.int64), np.full(1, k, np.int64), 1, point, positions, spec, start, known,
                       random, regions, task_axes)
    # one region of a single grid point each: every point of the grid asked for once
    u, v = np.divmod(np.arange(size), n2)
    cells = np.stack([np.zeros(size, np.int64), u, v, u, v, np.zeros(size, np.int64)], axis=1)
    s_o, s_d, s_left = np.empty((4 * size, 3)), np.empty((4 * size, 3)), np.empty(4 * size)
    s_sample, s_task, asked = np.empty(4 * size, np.int64), np.empty(4 * size, np.int64), np.zeros(1, np.int64)
    kernels.area_requests(np.ascontiguousarray(cells), size, known, start, np.zeros(1, np.int64),
                          np.full(1, k, np.int64), task_axes, random, point, positions, spec,
                          float(ps.shadow_tolerance), s_o, s_d, s_left, s_sample, s_task, asked)
    m = int(asked[0])
    assert m == size
    return point + s_d[:m] * s_left[:m, None]


def spread(ps, p, n, l, reach, lit, highlights):
    """The lights (directions (L', N, 3), light arriving (L', N, 3), lit (L', N), highlights (L',))
    with each full-area light ``k`` of the scene's (rows of ``l``, ``reach``, ``lit``, ``highlights``)
    replaced by its grid's lights, for points ``p`` with unit normals ``n``."""
    keep = [k for k in range(len(l)) if not full_area(ps, k)]
    ls, reaches, lits, marks = [l[keep]], [reach[keep]], [lit[keep]], [highlights[keep]]
    for k in range(len(l)):
        if k in keep:
            continue
        grid = grid_positions(ps, k)
        specs = np.ascontiguousarray(np.repeat(ps.light_spec[k:k + 1], len(grid), axis=0))
        towards, _, attenuation = L.lights_toward(grid, specs, p)
        ls.append(towards)
        reaches.append(reach[k][None] / len(grid) * attenuation[..., None])
        lits.append(lit[k][None] & (np.einsum("ij,lij->li", n, towards) >= L.HORIZON))
        marks.append(np.full(len(grid), highlights[k]))
    return np.concatenate(ls), np.concatenate(reaches), np.concatenate(lits), np.concatenate(marks)
