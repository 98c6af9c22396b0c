"""The closest-hit and shadow queries: the bounding hierarchy walked with a stack, nearer child first."""


import numpy as np

from ..layout import (ANY_CASTER, CASTS_SHADOW, CSG, INF, ISOSURFACE, MAX_CROSSINGS, MAX_DEPTH, NEAREST_CASTER,
                      NEAREST_IMAGE, NEAREST_REFLECTED, NO_IMAGE, NO_REFLECTION, SCRATCH, WALK_STACK)
from ..jit import kernel
from .csg import csg
from .primitives import first_crossing, local_normal
from .rows import special_normals, special_row
from ...shapes.base import box_entry, inverse_direction
from .vector import local_ray


@kernel(inline=True)
def _slab(ox, oy, oz, ix, iy, iz, lo, hi, j):
    """Entry and exit of a ray against node ``j``'s box."""
    return box_entry(ox, oy, oz, ix, iy, iz, lo[j, 0], lo[j, 1], lo[j, 2], hi[j, 0], hi[j, 1], hi[j, 2])


def _closest_kernel(with_isosurfaces):
    """The closest-hit loop, with or without isosurface rows: a call to their search anywhere in
    the loop over rays slows every ray (numba keeps its arguments' references), so scenes
    without isosurfaces get a loop without it."""

    @kernel
    def _closest(o, d, tmin, tmax, mode, kind, inv, par, casts, unbounded,
                 node_lo, node_hi, node_left, node_right, node_first, node_count, node_axis, order,
                 prog_first, prog_count, prog_op, prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient,
                 hf, hf_data, out_t, out_prim, out_normal):
        """Fill ``out_t`` (inf: no hit), ``out_prim`` (-1) and world ``out_normal`` per ray.

        ``mode`` (``layout``): NEAREST, every primitive, the nearest hit with its normal;
        ANY_CASTER, shadow casters only, the first blocker found (any hit); NEAREST_CASTER,
        shadow casters only, the nearest (for transparent blockers), no normal;
        NEAREST_IMAGE and NEAREST_REFLECTED, NEAREST among the rows image rays or
        reflected rays see (the bits of ``casts``).  The hierarchy is
        walked with a stack, nearer child first; a CSG row runs its program.
        Every array is passed once, here: the loop over rays calls only small
        inlined helpers, so no array changes hands (and reference counts) per ray.
        """
        casters, first = mode == ANY_CASTER or mode == NEAREST_CASTER, mode == ANY_CASTER
        shows = CASTS_SHADOW if casters else 0        # the bits a row needs, and those it must not have
        hides = NO_IMAGE if mode == NEAREST_IMAGE else (NO_REFLECTION if mode == NEAREST_REFLECTED else 0)
        normals = not casters
        stack = np.empty(WALK_STACK, np.int64)
        roots = np.empty(MAX_CROSSINGS)         # a primitive's first() may list all its crossings here
        st, sp = np.empty((MAX_DEPTH, MAX_CROSSINGS)), np.empty((MAX_DEPTH, MAX_CROSSINGS), np.int64)
        spart, sn = np.empty((MAX_DEPTH, MAX_CROSSINGS), np.int64), np.zeros(MAX_DEPTH, np.int64)
        sstart = np.zeros(MAX_DEPTH, np.bool_)
        tt, tp, tpart = np.empty(2 * MAX_CROSSINGS), np.empty(2 * MAX_CROSSINGS, np.int64), np.empty(2 * MAX_CROSSINGS, np.int64)
        scratch_t, scratch_part = np.empty(MAX_CROSSINGS), np.empty(MAX_CROSSINGS, np.int64)
        scratch = np.empty(SCRATCH)
        iso_parts = np.zeros(o.shape[0] if with_isosurfaces else 0, np.int64)
        functions = (iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient, scratch, hf, hf_data)
        for r in range(o.shape[0]):
            ox, oy, oz = o[r, 0], o[r, 1], o[r, 2]
            dx, dy, dz = d[r, 0], d[r, 1], d[r, 2]
            near = tmin[r]
            best, prim, part = tmax[r], -1, 0
            done = False
            for u in range(unbounded.shape[0]):
                i = unbounded[u]
                if (casts[i] & shows) != shows or (casts[i] & hides) != 0:
                    continue
                if kind[i] == CSG:
                    t, hit, p = csg(kind, inv, par, prog_first[i], prog_count[i], prog_op, prog_arg, prog_tol,
                                     ox, oy, oz, dx, dy, dz, near, best, st, sp, spart, sn, sstart, tt, tp, tpart,
                                     scratch_t, scratch_part, functions)
                elif with_isosurfaces and kind[i] >= ISOSURFACE:
                    t, p = special_row(kind, inv, par, i, ox, oy, oz, dx, dy, dz, near, best, functions)
                    hit = i
                else:
                    t, p = first_crossing(kind, inv, par, i, ox, oy, oz, dx, dy, dz, near, best, roots)
                    hit = i
                if t < best:
                    best, prim, part = t, hit, p
                    if first:
                        done = True
                        break
            if not done and node_lo.shape[0] > 0:
                ix, iy, iz = inverse_direction(dx), inverse_direction(dy), inverse_direction(dz)
                stack[0] = 0
                top = 1
                while top > 0 and not done:
                    top -= 1
                    j = stack[top]
                    enter, leave = _slab(ox, oy, oz, ix, iy, iz, node_lo, node_hi, j)
                    if not (enter <= leave and leave > near and enter < best):
                        continue
                    if node_count[j] > 0:
                        for q in range(node_first[j], node_first[j] + node_count[j]):
                            i = order[q]
                            if (casts[i] & shows) != shows or (casts[i] & hides) != 0:
                                continue
                            if kind[i] == CSG:
                                t, hit, p = csg(kind, inv, par, prog_first[i], prog_count[i], prog_op, prog_arg,
                                                 prog_tol, ox, oy, oz, dx, dy, dz, near, best, st, sp, spart, sn,
                                                 sstart, tt, tp, tpart, scratch_t, scratch_part, functions)
                            elif with_isosurfaces and kind[i] >= ISOSURFACE:
                                t, p = special_row(kind, inv, par, i, ox, oy, oz, dx, dy, dz, near, best,
                                                    functions)
                                hit = i
                            else:
                                t, p = first_crossing(kind, inv, par, i, ox, oy, oz, dx, dy, dz, near, best, roots)
                                hit = i
                            if t < best:
                                best, prim, part = t, hit, p
                                if first:
                                    done = True
                                    break
                        continue
                    # push the farther child first, so the nearer one is visited next
                    ax = node_axis[j]
                    dir_ax = dx if ax == 0 else (dy if ax == 1 else dz)
                    if dir_ax < 0:
                        stack[top] = node_left[j]
                        stack[top + 1] = node_right[j]
                    else:
                        stack[top] = node_right[j]
                        stack[top + 1] = node_left[j]
                    top += 2
            if prim < 0:
                out_t[r] = INF
                out_prim[r] = -1
                continue
            out_t[r] = best
            out_prim[r] = prim
            if not normals:
                continue
            if with_isosurfaces and kind[prim] >= ISOSURFACE:
                iso_parts[r] = part            # its normal comes below, out of this loop
                continue
            lox, loy, loz, ldx, ldy, ldz = local_ray(inv, prim, ox, oy, oz, dx, dy, dz)
            nx, ny, nz = local_normal(kind[prim], par, prim, lox + best * ldx, loy + best * ldy, loz + best * ldz, part)
            # object normal to world: the inverse transpose
            for k in range(3):
                out_normal[r, k] = inv[prim, 0, k] * nx + inv[prim, 1, k] * ny + inv[prim, 2, k] * nz
        if with_isosurfaces and normals:
            special_normals(o, d, inv, par, kind, out_t, out_prim, iso_parts, functions, out_normal)

    return _closest


# the loop for scenes with isosurfaces or height fields, and the one for scenes with neither
_closest_plain, _closest_isosurfaces = _closest_kernel(False), _closest_kernel(True)


@kernel
def _closest(o, d, tmin, tmax, mode, kind, inv, par, casts, unbounded,
             node_lo, node_hi, node_left, node_right, node_first, node_count, node_axis, order,
             prog_first, prog_count, prog_op, prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values,
             noise_hash, iso_gradient, hf, hf_data, out_t, out_prim, out_normal):
    if iso.shape[0] > 0 or hf.shape[0] > 0:
        _closest_isosurfaces(o, d, tmin, tmax, mode, kind, inv, par, casts, unbounded, node_lo, node_hi, node_left,
                             node_right, node_first, node_count, node_axis, order, prog_first, prog_count, prog_op,
                             prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient,
                             hf, hf_data, out_t, out_prim, out_normal)
    else:
        _closest_plain(o, d, tmin, tmax, mode, kind, inv, par, casts, unbounded, node_lo, node_hi, node_left,
                       node_right, node_first, node_count, node_axis, order, prog_first, prog_count, prog_op,
                       prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient,
                       hf, hf_data, out_t, out_prim, out_normal)


def closest(o, d, tmin, tmax, mode, kind, inv, par, casts, unbounded,
            node_lo, node_hi, node_left, node_right, node_first, node_count, node_axis, order,
            prog_first, prog_count, prog_op, prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient,
            hf, hf_data, out_t, out_prim, out_normal):
    """``_closest``, exported."""
    _closest(o, d, tmin, tmax, mode, kind, inv, par, casts, unbounded, node_lo, node_hi, node_left,
             node_right, node_first, node_count, node_axis, order, prog_first, prog_count, prog_op,
             prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient, hf, hf_data,
             out_t, out_prim, out_normal)
