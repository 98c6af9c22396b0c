"""area_illumination: POV-Ray's full area lighting (trace.cpp ComputeFullAreaDiffuseLight).

An area light normally lights a point as a point light at its centre would, only its shadow
being the grid's.  With ``area_illumination`` each of the grid's size1 x size2 points lights it
instead, as a light of 1 / (size1 size2) of the light's colour shadowed by the adaptive grid (as
without it, but not attenuated at the centre), attenuated by that grid point's own spotlight
cone and fading: its diffuse and highlights come from that point's direction, and the surface
need only face the point, not the centre.  Here each such light is
spread into its grid's lights before ``illuminate`` sums them (``light_reaching._add_lights``).

The grid points are the shadow samples' (the kernels' ``area_tasks``/``area_requests``, one
definition of the grid).  Where ``jitter`` or ``orient`` make them differ from point to point,
their directions are found for each point, and only plain point lights (no spotlight, no
fading: nothing to attenuate) are taken there; the parser refuses the others.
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


def grid_rays(ps, k, points):
    """The rays from each of ``points`` (N, 3) to area light ``k``'s grid points, as its shadow
    samples go (jittered and oriented for each point): (unit directions (N, S, 3), lengths (N, S)),
    S = size1 x size2 in the grid's order, by the kernels' ``area_tasks`` and ``area_requests``."""
    kernels = compiled.get()
    spec, positions = ps.light_spec, np.ascontiguousarray(ps.light_positions, np.float64)
    n1, n2 = int(spec[k, LIGHT.SIZE1]), int(spec[k, LIGHT.SIZE2])
    count, size = len(points), n1 * n2
    points = np.ascontiguousarray(points, np.float64)
    task_point, task_light = np.arange(count, dtype=np.int64), np.full(count, k, np.int64)
    start, known = np.empty(count + 1, np.int64), np.empty(count * size, np.int64)
    random, regions, task_axes = np.empty(count, np.int64), np.empty((count, 6), np.int64), np.empty((count, 6))
    kernels.area_tasks(task_point, task_light, count, points, positions, spec, start, known, random, regions,
                       task_axes)
    # one region of a single grid point each: every point of every task's grid asked for once
    task, cell = np.divmod(np.arange(count * size), size)
    u, v = np.divmod(cell, n2)
    cells = np.ascontiguousarray(np.stack([task, u, v, u, v, np.zeros_like(u)], axis=1))
    total = count * size
    s_o, s_d, s_left = np.empty((total, 3)), np.empty((total, 3)), np.empty(total)
    s_sample, s_task, asked = np.empty(total, np.int64), np.empty(total, np.int64), np.zeros(1, np.int64)
    kernels.area_requests(cells, total, known, start, task_point, task_light, task_axes, random, points, positions,
                          spec, float(ps.shadow_tolerance), s_o, s_d, s_left, s_sample, s_task, asked)
    assert int(asked[0]) == total
    return s_d.reshape(count, size, 3), s_left.reshape(count, size)


def grid_positions(ps, k) -> np.ndarray:
    """The world positions (size1 x size2, 3) of area light ``k``'s grid points (neither jittered
    nor oriented): its grid rays from a point well away from the light, laid back onto it."""
    spec = ps.light_spec
    axes = spec[k, LIGHT.AXIS1:LIGHT.AXIS1 + 3], spec[k, LIGHT.AXIS2:LIGHT.AXIS2 + 3]
    away = 10.0 * (1.0 + np.linalg.norm(axes[0]) + np.linalg.norm(axes[1]))
    point = (ps.light_positions[k] + np.array([away, 0.0, 0.0]))[None, :]
    d, length = grid_rays(ps, k, point)
    return point + d[0] * length[0, :, None]


def _per_point(ps, k) -> bool:
    """Whether light ``k``'s grid points differ from lit point to lit point (jitter, orient)."""
    return ps.light_spec[k, LIGHT.JITTER] != 0 or ps.light_spec[k, LIGHT.ORIENT] != 0


def spread(ps, p, n, l, reach, lit, highlights):
    """The lights (directions (L', N, 3), light arriving (L', N, 3), lit (L', N), highlights (L',))
    with each full-area light ``k`` of the scene's (rows of ``l``, ``reach``, ``lit``, ``highlights``)
    replaced by its grid's lights, for points ``p`` with unit normals ``n``."""
    keep = [k for k in range(len(l)) if not full_area(ps, k)]
    ls, reaches, lits, marks = [l[keep]], [reach[keep]], [lit[keep]], [highlights[keep]]
    for k in range(len(l)):
        if k in keep:
            continue
        if _per_point(ps, k):
            # a plain point light (the parser's rule): no attenuation, the directions alone
            towards = np.ascontiguousarray(grid_rays(ps, k, p)[0].transpose(1, 0, 2))
            attenuation = np.ones(towards.shape[:2])
        else:
            grid = grid_positions(ps, k)
            specs = np.ascontiguousarray(np.repeat(ps.light_spec[k:k + 1], len(grid), axis=0))
            towards, _, attenuation = L.lights_toward(grid, specs, p)
        size = len(towards)
        ls.append(towards)
        reaches.append(reach[k][None] / size * attenuation[..., None])
        lits.append(lit[k][None] & (np.einsum("ij,lij->li", n, towards) >= L.HORIZON))
        marks.append(np.full(size, highlights[k]))
    return np.concatenate(ls), np.concatenate(reaches), np.concatenate(lits), np.concatenate(marks)
