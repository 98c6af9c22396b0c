"""Shadow rays in one batch: what light gets through from each point to its light.

Every shadow ray is traced to its first shadow caster; an opaque one stops
it, a transparent one (a pigment the kernel colours, with filter or transmit
at or above the adc bailout) filters its light by the pigment, fades it by
the interior it leaves, and the ray goes on from there, until nothing is left
in the way.  Point lights send one ray per lit point, an area light one per
sample of its grid (``area_lights.py``); both come through here.
"""

import numpy as np

from ..jit import kernel
from .closest import _closest
from .shading import fade, pigment_at


@kernel
def pass_through(s_o, s_d, s_left, s_inside, s_passed, count, shadow_mode, tolerance, transparency, bailout,
                 kind, inv, par, casts, unbounded, node_lo, node_hi, node_left, node_right, node_first, node_count,
                 node_axis, order, prog_first, prog_count, prog_op, prog_arg, prog_tol, iso, fn_code, fn_constants,
                 noise_values, noise_hash, iso_gradient, hf, hf_data, row_texture, row_frame, row_framed, constant,
                 constant_color, checker_color, pigment_frame, pigment_framed, texture_interior, interiors):
    """Trace shadow rays 0..count-1 (origins ``s_o``, unit directions ``s_d``, distances ``s_left`` to
    their lights, the interiors ``s_inside`` they start in) and multiply ``s_passed`` (rgb, 1 to
    start) by what gets through.  Returns the number of rays traced (continuations included)."""
    rays = 0
    going = np.arange(count)
    while going.shape[0] > 0:
        m = going.shape[0]
        rays += m
        q_o, q_d, q_max = np.empty((m, 3)), np.empty((m, 3)), np.empty(m)
        for j in range(m):
            g = going[j]
            for a in range(3):
                q_o[j, a], q_d[j, a] = s_o[g, a], s_d[g, a]
            q_max[j] = s_left[g] - tolerance
        q_t, blocker = np.empty(m), np.empty(m, np.int64)
        _closest(q_o, q_d, np.full(m, tolerance), q_max, shadow_mode, kind, inv, par, casts,
                 unbounded, node_lo, node_hi, node_left, node_right, node_first, node_count, node_axis, order,
                 prog_first, prog_count, prog_op, prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values,
                 noise_hash, iso_gradient, hf, hf_data, q_t, blocker, np.empty((m, 3)))
        on = 0
        for j in range(m):
            g = going[j]
            if blocker[j] < 0:
                continue
            tb = row_texture[blocker[j]]
            if tb < 0:
                tb = 0
            # patterns left to numpy are opaque here: only the kernel's own pigments let light through
            clear = transparency and constant[tb] != 0
            if clear:
                b0, b1, b2, bf, bt = pigment_at(tb, blocker[j], q_o[j, 0] + q_t[j] * q_d[j, 0],
                                                 q_o[j, 1] + q_t[j] * q_d[j, 1], q_o[j, 2] + q_t[j] * q_d[j, 2],
                                                 constant, constant_color, checker_color, pigment_frame,
                                                 pigment_framed, row_texture, row_frame, row_framed)
                clear = abs(bf) + abs(bt) >= bailout
            if not clear:
                s_passed[g, 0] = s_passed[g, 1] = s_passed[g, 2] = 0.0
                continue
            s_passed[g, 0] *= b0 * bf + bt
            s_passed[g, 1] *= b1 * bf + bt
            s_passed[g, 2] *= b2 * bf + bt
            if interiors.shape[0] > 0:
                hit_interior = texture_interior[tb]
                leaving = s_inside[g] >= 0 and s_inside[g] == hit_interior
                e0, e1, e2 = fade(interiors, s_inside[g] if leaving else -1, q_t[j], True)
                s_passed[g, 0] *= e0
                s_passed[g, 1] *= e1
                s_passed[g, 2] *= e2
                s_inside[g] = -1 if leaving else hit_interior
            for a in range(3):
                s_o[g, a] = q_o[j, a] + q_t[j] * q_d[j, a]
            s_left[g] -= q_t[j]
            going[on] = g
            on += 1
        going = going[:on].copy()
    return rays
