"""area_illumination: POV-Ray's full area lighting (trace.cpp ComputeFullAreaDiffuseLight).

An area light normally lights a point as a point light at its centre would, only its shadow
being the grid's.  With ``area_illumination`` each of the grid's size1 x size2 points lights it
instead, as a light of 1 / (size1 size2) of the light's colour shadowed by the adaptive grid (as
without it, but not attenuated at the centre), attenuated by that grid point's own spotlight
cone and fading: its diffuse and highlights come from that point's direction, and the surface
need only face the point, not the centre.  Here each such light is
spread into its grid's lights before ``illuminate`` sums them (``light_reaching._add_lights``).

The grid points are the shadow samples' (the kernels' ``area_tasks``/``area_requests``, one
definition of the grid), found for each lit point (``jitter`` and ``orient`` move them from point
to point; POV-Ray draws a jittered grid point's offsets afresh for its lighting, povc takes its
shadow sample's: the same distribution).  A parallel or cylinder light's grid point lights along
its own axis, from it to ``point_at`` (``lighting.parallel_grid_rays``, as its shadow rays go).
A grid point's attenuation is POV-Ray's ``Attenuate_Light`` for the ray to it: a spotlight's cone
about that ray, the fading over its length, a cylinder light's beam about the light's own axis at
the lit point (the centre's, as POV-Ray computes it).
"""
from __future__ import annotations

import numpy as np

from . import compiled
from . import lighting as L
from .area_tasks import area_tasks
from .lights import LIGHT_TYPES
from .lights.base import LIGHT
from .lights.point import PointLightType


def full_area(ps, k) -> bool:
    """Whether the scene's light ``k`` lights by its whole grid now (not for radiosity's sample
    rays, which see area lights as point lights)."""
    return (bool(getattr(ps.lights[k], "area_illumination", False)) and ps.light_spec[k, LIGHT.AREA] != 0
            and not (ps.radiosity is not None and ps.radiosity.sampling))


def grid_rays(ps, k, points):
    """The rays from each of ``points`` (N, 3) to area light ``k``'s grid points, as its shadow
    samples go (jittered and oriented for each point): (unit directions (N, S, 3), lengths (N, S)),
    S = size1 x size2 in the grid's order, by the kernels' ``area_tasks`` and ``area_requests``."""
    spec, positions = ps.light_spec, np.ascontiguousarray(ps.light_positions, np.float64)
    n1, n2 = int(spec[k, LIGHT.SIZE1]), int(spec[k, LIGHT.SIZE2])
    count, size = len(points), n1 * n2
    points = np.ascontiguousarray(points, np.float64)
    tasks = area_tasks(ps, k, points)
    # one region of a single grid point each: every point of every task's grid asked for once
    task, cell = np.divmod(np.arange(count * size), size)
    u, v = np.divmod(cell, n2)
    cells = np.ascontiguousarray(np.stack([task, u, v, u, v, np.zeros_like(u)], axis=1))
    total = count * size
    s_o, s_d, s_left = np.empty((total, 3)), np.empty((total, 3)), np.empty(total)
    s_sample, s_task, asked = np.empty(total, np.int64), np.empty(total, np.int64), np.zeros(1, np.int64)
    compiled.get().area_requests(cells, total, tasks.known, tasks.start, tasks.point, tasks.light, tasks.axes,
                                 tasks.random, points, positions, spec, float(ps.shadow_tolerance), s_o, s_d, s_left,
                                 s_sample, s_task, asked)
    assert int(asked[0]) == total
    return s_d.reshape(count, size, 3), s_left.reshape(count, size)


def lightlets(ps, k, points):
    """How each grid point of area light ``k`` lights ``points`` (N, 3): (unit directions to it
    (S, N, 3), its attenuation (S, N)), POV-Ray's ray to it (parallel lights: along its own axis)
    and ``Attenuate_Light`` along that ray."""
    d, length = grid_rays(ps, k, points)
    count, size = length.shape
    d, length = d.reshape(-1, 3), length.reshape(-1)
    light = ps.lights[k]
    if light.parallel:
        origins = np.repeat(points, size, axis=0)
        d, length = L.parallel_grid_rays(origins, d, length, np.asarray(light.point_at, np.float64))
    # the kernels' own attenuation, of a light moved to where the ray ends, seen from the origin:
    # a spotlight's cone about the ray and the fading over its length
    spec = ps.light_spec[k].copy()
    spec[LIGHT.PARALLEL] = 0.0
    beam = LIGHT_TYPES[int(spec[LIGHT.KIND])].beam_at_centre
    if beam:
        spec[LIGHT.KIND] = PointLightType.kind    # the fading alone here; the beam is the centre's (below)
    specs = np.ascontiguousarray(np.repeat(spec[None], len(d), axis=0))
    attenuation = L.lights_toward(d * length[:, None], specs, np.zeros((1, 3)))[2][:, 0].reshape(count, size)
    if beam:
        # POV-Ray's cylinder beam (``beam_at_centre``): about the light's axis through its centre, at the lit point, not faded
        centre = ps.light_spec[k:k + 1].copy()
        centre[0, LIGHT.FADES] = 0.0
        attenuation = attenuation * L.lights_toward(ps.light_positions[k:k + 1], centre, points)[2][0][:, None]
    towards = np.ascontiguousarray(d.reshape(count, size, 3).transpose(1, 0, 2))
    return towards, np.ascontiguousarray(attenuation.T)


def spread(ps, p, n, l, reach, lit, highlights):
    """The lights (directions (L', N, 3), light arriving (L', N, 3), lit (L', N), highlights (L',))
    with each full-area light ``k`` of the scene's (rows of ``l``, ``reach``, ``lit``, ``highlights``)
    replaced by its grid's lights, for points ``p`` with unit normals ``n``."""
    keep = [k for k in range(len(l)) if not full_area(ps, k)]
    ls, reaches, lits, marks = [l[keep]], [reach[keep]], [lit[keep]], [highlights[keep]]
    for k in range(len(l)):
        if k in keep:
            continue
        towards, attenuation = lightlets(ps, k, p)
        size = len(towards)
        ls.append(towards)
        reaches.append(reach[k][None] / size * attenuation[..., None])
        lits.append(lit[k][None] & (np.einsum("ij,lij->li", n, towards) >= L.HORIZON))
        marks.append(np.full(size, highlights[k]))
    return np.concatenate(ls), np.concatenate(reaches), np.concatenate(lits), np.concatenate(marks)
