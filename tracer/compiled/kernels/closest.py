"""The closest-hit and shadow queries: the bounding hierarchy walked with a stack, nearer child first,
into an instance's own tree (two-level instancing) with the ray carried into its space."""


import numpy as np

from ..layout import (ANY_CASTER, CASTS_SHADOW, CSG, INF, INSTANCE, INSTANCE_ROW, ISOSURFACE, MAX_CROSSINGS,
                      MAX_DEPTH, NEAREST_CASTER, NEAREST_IMAGE, NEAREST_REFLECTED, NO_IMAGE, NO_REFLECTION, SCRATCH,
                      SHADE_SHIFT, WALK_STACK)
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
            inst = -1                   # the INSTANCE row the hit lies in (-1: the top level)
            if not done and node_lo.shape[0] > 0:
                # the ray the walk tests: the world ray, or inside an instance the ray in its space
                cx, cy, cz, cdx, cdy, cdz, within = ox, oy, oz, dx, dy, dz, -1
                ix, iy, iz = inverse_direction(dx), inverse_direction(dy), inverse_direction(dz)
                stack[0] = 0
                top = 1
                while top > 0 and not done:
                    top -= 1
                    j = stack[top]
                    if j < 0:           # the instance's tree is done: back to the world ray
                        cx, cy, cz, cdx, cdy, cdz, within = ox, oy, oz, dx, dy, dz, -1
                        ix, iy, iz = inverse_direction(dx), inverse_direction(dy), inverse_direction(dz)
                        continue
                    enter, leave = _slab(cx, cy, cz, ix, iy, iz, node_lo, node_hi, j)
                    if not (enter <= leave and leave > near and enter < best):
                        continue
                    if node_count[j] > 0:
                        entering = -1
                        for q in range(node_first[j], node_first[j] + node_count[j]):
                            i = order[q]
                            if (casts[i] & shows) != shows or (casts[i] & hides) != 0:
                                continue
                            if kind[i] == INSTANCE:     # (a leaf of its own: entered below)
                                entering = i
                                continue
                            if kind[i] == CSG:
                                t, hit, p = csg(kind, inv, par, prog_first[i], prog_count[i], prog_op, prog_arg,
                                                 prog_tol, cx, cy, cz, cdx, cdy, cdz, near, best, st, sp, spart, sn,
                                                 sstart, tt, tp, tpart, scratch_t, scratch_part, functions)
                            elif with_isosurfaces and kind[i] >= ISOSURFACE:
                                t, p = special_row(kind, inv, par, i, cx, cy, cz, cdx, cdy, cdz, near, best,
                                                    functions)
                                hit = i
                            else:
                                t, p = first_crossing(kind, inv, par, i, cx, cy, cz, cdx, cdy, cdz, near, best, roots)
                                hit = i
                            if t < best:
                                best, prim, part, inst = t, hit, p, within
                                if first:
                                    done = True
                                    break
                        if entering >= 0 and not done:
                            # into the instance's space: its tree, then a mark to come back
                            cx, cy, cz, cdx, cdy, cdz = local_ray(inv, entering, ox, oy, oz, dx, dy, dz)
                            ix, iy, iz = inverse_direction(cdx), inverse_direction(cdy), inverse_direction(cdz)
                            within = entering
                            stack[top] = -1
                            stack[top + 1] = np.int64(par[entering, INSTANCE_ROW.ROOT])
                            top += 2
                        continue
                    # push the farther child first, so the nearer one is visited next
                    ax = node_axis[j]
                    dir_ax = cdx if ax == 0 else (cdy if ax == 1 else cdz)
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
            # a hit inside an instance reports the shading row of its placement and class
            out_prim[r] = prim if inst < 0 else np.int64(par[inst, INSTANCE_ROW.SHADING]) + (casts[prim] >> SHADE_SHIFT)
            if not normals:
                continue
            if with_isosurfaces and kind[prim] >= ISOSURFACE:
                iso_parts[r] = part            # its normal comes below, out of this loop
                continue
            if inst >= 0:
                ox, oy, oz, dx, dy, dz = local_ray(inv, inst, ox, oy, oz, dx, dy, dz)
            lox, loy, loz, ldx, ldy, ldz = local_ray(inv, prim, ox, oy, oz, dx, dy, dz)
            nx, ny, nz = local_normal(kind[prim], par, prim, lox + best * ldx, loy + best * ldy, loz + best * ldz, part)
            # object normal to world: the inverse transpose (the instance's too, for a hit inside one)
            wx = inv[prim, 0, 0] * nx + inv[prim, 1, 0] * ny + inv[prim, 2, 0] * nz
            wy = inv[prim, 0, 1] * nx + inv[prim, 1, 1] * ny + inv[prim, 2, 1] * nz
            wz = inv[prim, 0, 2] * nx + inv[prim, 1, 2] * ny + inv[prim, 2, 2] * nz
            if inst >= 0:
                wx, wy, wz = (inv[inst, 0, 0] * wx + inv[inst, 1, 0] * wy + inv[inst, 2, 0] * wz,
                              inv[inst, 0, 1] * wx + inv[inst, 1, 1] * wy + inv[inst, 2, 1] * wz,
                              inv[inst, 0, 2] * wx + inv[inst, 1, 2] * wy + inv[inst, 2, 2] * wz)
            out_normal[r, 0], out_normal[r, 1], out_normal[r, 2] = wx, wy, wz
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
    if iso.shape[0] > 0 or hf.shape[0] > 0 or fn_code.shape[0] > 0:      # (parametrics have programs)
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
