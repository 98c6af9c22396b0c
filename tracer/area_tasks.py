"""The start of an area light's grid sampling for a batch of points (the kernels' ``area_tasks``),
with POV-Ray's rule for oriented parallel and cylinder area lights.

``orient`` turns an area light's axes square to the ray from the lit point to the light's centre
(trace.cpp, through ``ComputeOneWhiteLightRay``).  For a parallel or cylinder light that ray runs
along the light's own axis, from ``point_at`` to the centre, whatever the point: so its grid is
turned once, the same for every point, as the kernels turn a grid seen from ``point_at``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import compiled
from .compiled.layout import LIGHT


@dataclass
class AreaTasks:
    """One task per point (point ``point[a]`` lit by area light ``light[a]``), as the kernels'
    ``area_requests`` and ``area_regions`` read them."""
    point: np.ndarray           # (N,) the lit point of each task
    light: np.ndarray           # (N,) its light
    start: np.ndarray           # (N + 1,) where each task's samples start in the grid store
    known: np.ndarray           # (N x size,) which samples are made (-1: none yet)
    random: np.ndarray          # (N,) each task's random generator (jitter)
    regions: np.ndarray         # (N, 6) each task's first region: the whole grid
    axes: np.ndarray            # (N, 6) each task's axes (axis1 then axis2), oriented where asked


def area_tasks(ps, k, points) -> AreaTasks:
    """The tasks of area light ``k`` (the prepared scene's) lighting ``points`` (N, 3, C order)."""
    kernels = compiled.get()
    spec, positions = ps.light_spec, np.ascontiguousarray(ps.light_positions, np.float64)
    n = len(points)
    size = int(spec[k, LIGHT.SIZE1]) * int(spec[k, LIGHT.SIZE2])
    tasks = AreaTasks(np.arange(n, dtype=np.int64), np.full(n, k, np.int64), np.empty(n + 1, np.int64),
                      np.empty(n * size, np.int64), np.empty(n, np.int64), np.empty((n, 6), np.int64),
                      np.empty((n, 6)))
    kernels.area_tasks(tasks.point, tasks.light, n, points, positions, spec, tasks.start, tasks.known, tasks.random,
                       tasks.regions, tasks.axes)
    if n and spec[k, LIGHT.ORIENT] != 0 and ps.lights[k].parallel:
        tasks.axes[:] = parallel_oriented_axes(ps, k)
    return tasks


def parallel_oriented_axes(ps, k) -> np.ndarray:
    """The axes (6,) of oriented parallel or cylinder area light ``k``: those of its grid seen from
    its ``point_at``."""
    at = np.ascontiguousarray(np.asarray(ps.lights[k].point_at, np.float64).reshape(1, 3))
    spec, positions = ps.light_spec, np.ascontiguousarray(ps.light_positions, np.float64)
    size = int(spec[k, LIGHT.SIZE1]) * int(spec[k, LIGHT.SIZE2])
    axes = np.empty((1, 6))
    compiled.get().area_tasks(np.zeros(1, np.int64), np.full(1, k, np.int64), 1, at, positions, spec,
                              np.empty(2, np.int64), np.empty(size, np.int64), np.empty(1, np.int64),
                              np.empty((1, 6), np.int64), axes)
    return axes[0]
