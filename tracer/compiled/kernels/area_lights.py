"""Area lights: the shadow of a grid of lights, sampled as POV-Ray samples it (trace.cpp).

An area light is lit like a point light at its centre (direction, attenuation,
highlights); only its shadow is the grid's.  For each lit point the grid's four
corners are sampled (a shadow ray to each), then each quarter of the grid in
turn, its corners sampled too, while the quarter is wider than 2 x 2 and either
its level is below the light's ``adaptive`` or two neighbouring corners differ
by more than 0.1 (the sum of the channels' differences).  A region's light is
the mean of its quarters', a quarter not split again the mean of its corners:
so each corner of a region at level L weighs 1 / 4^(L+1).  A sample, once made,
is kept for the neighbours that share it.

The wavefront: all the points' regions of one level ask for their new corners
at once, one batch of shadow rays (``shadows.pass_through``), then every region
decides whether it splits.

The grid's shape (where grid point (u, v) lies, jittered, circular, oriented) is
the area light's module, ``tracer/lights/area.py``.
"""

import math

import numpy as np

from ..jit import kernel
from ..layout import LIGHT
from ...lights.area import grid_point, oriented_axes
from .shadows import pass_through

SPLIT_DIFFERENCE = 0.1          # corners differing by more than this split a region (POV-Ray's)
CORNER_U = (0, 1, 0, 1)         # the corners of a region: (u1, v1), (u2, v1), (u1, v2), (u2, v2)
CORNER_V = (0, 0, 1, 1)


@kernel(inline=True)
def next_random(state):
    """(the next state, a number in [0, 1)) of a linear congruential generator."""
    state = (state * 1103515245 + 12345) % 2147483648
    return state, state / 2147483648.0


@kernel(inline=True)
def differ(gval, i, j):
    """Whether two samples differ by more than SPLIT_DIFFERENCE."""
    return (abs(gval[i, 0] - gval[j, 0]) + abs(gval[i, 1] - gval[j, 1]) + abs(gval[i, 2] - gval[j, 2])
            > SPLIT_DIFFERENCE)


@kernel
def area_tasks(task_point, task_light, count, point, light_position, light_spec, start, known, random, regions,
               task_axes):
    """Set up ``count`` tasks (point ``task_point[a]`` lit by area light ``task_light[a]``): where
    each one's samples start in the grid store (``start``, count + 1 entries), none known yet, its
    random generator, its first region (the whole grid) and its axes (turned to face the point for
    an oriented light)."""
    start[0] = 0
    for a in range(count):
        k, i = task_light[a], task_point[a]
        start[a + 1] = start[a] + np.int64(light_spec[k, LIGHT.SIZE1]) * np.int64(light_spec[k, LIGHT.SIZE2])
        regions[a, 0], regions[a, 1], regions[a, 2] = a, 0, 0
        regions[a, 3] = np.int64(light_spec[k, LIGHT.SIZE1]) - 1
        regions[a, 4] = np.int64(light_spec[k, LIGHT.SIZE2]) - 1
        regions[a, 5] = 0
        random[a] = np.int64(abs(point[i, 0] * 73856093.0 + point[i, 1] * 19349663.0 + point[i, 2] * 83492791.0)
                             % 2147483648.0)
        for q in range(3):
            task_axes[a, q] = light_spec[k, LIGHT.AXIS1 + q]
            task_axes[a, 3 + q] = light_spec[k, LIGHT.AXIS2 + q]
        if light_spec[k, LIGHT.ORIENT] != 0:
            dx = light_position[k, 0] - point[i, 0]
            dy = light_position[k, 1] - point[i, 1]
            dz = light_position[k, 2] - point[i, 2]
            length = math.sqrt(dx * dx + dy * dy + dz * dz)
            (task_axes[a, 0], task_axes[a, 1], task_axes[a, 2], task_axes[a, 3], task_axes[a, 4],
             task_axes[a, 5]) = oriented_axes(light_spec, k, dx / length, dy / length, dz / length)
    for g in range(known.shape[0]):
        known[g] = -1


@kernel
def area_requests(regions, live, known, start, task_point, task_light, task_axes, random, point, light_position,
                  light_spec, tolerance, s_o, s_d, s_left, s_sample, s_task, asked):
    """The shadow rays (origins ``s_o``, unit directions ``s_d``, distances ``s_left``) to the corners
    of the ``live`` regions that are not sampled yet, each sample and task noted; asked[0] := how many."""
    n = 0
    for r in range(live):
        a = regions[r, 0]
        k, i = task_light[a], task_point[a]
        n2 = np.int64(light_spec[k, LIGHT.SIZE2])
        for c in range(4):
            u = regions[r, 3] if CORNER_U[c] else regions[r, 1]
            v = regions[r, 4] if CORNER_V[c] else regions[r, 2]
            g = start[a] + u * n2 + v
            if known[g] != -1:
                continue
            known[g] = 0            # asked for in this round
            fu, fv = float(u), float(v)
            if light_spec[k, LIGHT.JITTER] != 0:
                state, ju = next_random(random[a])
                state, jv = next_random(state)
                random[a] = state
                fu, fv = fu + ju - 0.5, fv + jv - 0.5
            ox, oy, oz = grid_point(light_spec, k, fu, fv, task_axes, a)
            lx = light_position[k, 0] + ox - point[i, 0]
            ly = light_position[k, 1] + oy - point[i, 1]
            lz = light_position[k, 2] + oz - point[i, 2]
            depth = math.sqrt(lx * lx + ly * ly + lz * lz)
            for q in range(3):
                s_o[n, q] = point[i, q]
            s_d[n, 0], s_d[n, 1], s_d[n, 2] = lx / depth, ly / depth, lz / depth
            s_left[n] = depth if depth > 2.0 * tolerance else 0.0      # nothing blocks a light that near
            s_sample[n], s_task[n] = g, a
            n += 1
    asked[0] = n


@kernel
def area_regions(regions, live, known, start, task_light, task_color, light_spec, count, s_sample, s_task, s_passed,
                 gval, out, split, parts):
    """Keep the round's samples (its task's light times what got through), then split each live
    region that needs it into ``split`` (parts[0] := how many) and add the others' light to ``out``."""
    for j in range(count):
        g, a = s_sample[j], s_task[j]
        for q in range(3):
            gval[g, q] = task_color[a, q] * s_passed[j, q]
        known[g] = 1
    n = 0
    for r in range(live):
        a, u1, v1, u2, v2, level = (regions[r, 0], regions[r, 1], regions[r, 2], regions[r, 3], regions[r, 4],
                                    regions[r, 5])
        k = task_light[a]
        n2 = np.int64(light_spec[k, LIGHT.SIZE2])
        g0, g1 = start[a] + u1 * n2 + v1, start[a] + u2 * n2 + v1
        g2, g3 = start[a] + u1 * n2 + v2, start[a] + u2 * n2 + v2
        if (u2 - u1 > 1 or v2 - v1 > 1) and (level < light_spec[k, LIGHT.ADAPTIVE] or differ(gval, g0, g1)
                                             or differ(gval, g1, g3) or differ(gval, g3, g2)
                                             or differ(gval, g2, g0)):
            low_u, high_u = (u1 + u2) // 2, (u1 + u2 + 1) // 2
            low_v, high_v = (v1 + v2) // 2, (v1 + v2 + 1) // 2
            for q in range(4):
                split[n, 0], split[n, 5] = a, level + 1
                split[n, 1] = high_u if CORNER_U[q] else u1
                split[n, 3] = u2 if CORNER_U[q] else low_u
                split[n, 2] = high_v if CORNER_V[q] else v1
                split[n, 4] = v2 if CORNER_V[q] else low_v
                n += 1
        else:
            w = 0.25 ** (level + 1)
            for q in range(3):
                out[a, q] += w * (gval[g0, q] + gval[g1, q] + gval[g2, q] + gval[g3, q])
    parts[0] = n


@kernel
def area_shadows(task_point, task_light, task_color, count, point, medium, light_position, light_spec,
                 tolerance, shadow_mode, transparency, bailout, kind, inv, par, casts, unbounded, node_lo, node_hi,
                 node_left, node_right, node_first, node_count, node_axis, order, prog_first, prog_count, prog_op,
                 prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient, hf, hf_data,
                 row_texture, row_frame, row_framed, constant, constant_color, checker_color, pigment_frame,
                 pigment_framed, texture_interior, interiors, out):
    """out[a] := the light of area task a (its light's colour and attenuation, ``task_color``) that
    reaches ``point[task_point[a]]`` through the shadows of its light's grid, each round's shadow
    rays traced by ``shadows.pass_through``.  Returns the number traced.  (The numpy stages run
    the same rounds with their own shadow rays: ``shadow_rays.area_shadow_filter``.)"""
    total = 0
    for a in range(count):
        k = task_light[a]
        total += np.int64(light_spec[k, LIGHT.SIZE1]) * np.int64(light_spec[k, LIGHT.SIZE2])
    start, gval, known = np.empty(count + 1, np.int64), np.zeros((total, 3)), np.empty(total, np.int64)
    random, regions, task_axes = np.empty(count, np.int64), np.empty((count, 6), np.int64), np.empty((count, 6))
    area_tasks(task_point, task_light, count, point, light_position, light_spec, start, known, random, regions,
               task_axes)
    for a in range(count):
        out[a, 0] = out[a, 1] = out[a, 2] = 0.0
    asked, parts = np.zeros(1, np.int64), np.zeros(1, np.int64)
    rays, live = 0, count
    while live > 0:
        s_o, s_d, s_left = np.empty((4 * live, 3)), np.empty((4 * live, 3)), np.empty(4 * live)
        s_sample, s_task = np.empty(4 * live, np.int64), np.empty(4 * live, np.int64)
        area_requests(regions, live, known, start, task_point, task_light, task_axes, random, point, light_position,
                      light_spec, tolerance, s_o, s_d, s_left, s_sample, s_task, asked)
        m = asked[0]
        s_inside, s_passed = np.empty(m, np.int64), np.ones((m, 3))
        for j in range(m):
            s_inside[j] = medium[task_point[s_task[j]]]
        rays += pass_through(s_o, s_d, s_left, s_inside, s_passed, m, shadow_mode, tolerance, transparency,
                             bailout, kind, inv, par, casts, unbounded, node_lo, node_hi, node_left, node_right,
                             node_first, node_count, node_axis, order, prog_first, prog_count, prog_op, prog_arg,
                             prog_tol, iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient, hf,
                             hf_data, row_texture, row_frame, row_framed, constant, constant_color, checker_color,
                             pigment_frame, pigment_framed, texture_interior, interiors)
        split = np.empty((4 * live, 6), np.int64)
        area_regions(regions, live, known, start, task_light, task_color, light_spec, m, s_sample, s_task, s_passed,
                     gval, out, split, parts)
        regions, live = split[:parts[0]].copy(), parts[0]
    return rays
