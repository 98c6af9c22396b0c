"""Rows of the flat table: a ray carried into a row's space, and the rows that need tables of their own (isosurfaces, height fields)."""

import numpy as np

from ..layout import INF, ISOSURFACE, ISO_CROSSINGS, PARAMETRIC
from ..jit import kernel
from .height_field import hf_first, hf_normal
from .isosurface import iso_first, iso_normal, iso_search
from .parametric import parametric_normal, parametric_search
from ...shapes.base import insert_sorted, thin_crossing
from .vector import local_ray


@kernel
def _iso_row(inv, par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, functions):
    """(t, part) of isosurface row ``i``'s first crossing in (tmin, tmax), the ray carried into its space.

    ``functions`` holds the isosurfaces' table, their programs, the noise tables,
    the steepest slopes and a scratch array: one argument, so that the loops over
    rays pass it around for nothing (numba counts references per argument per call).
    """
    iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient, scratch, hf, hf_data = functions
    lox, loy, loz, ldx, ldy, ldz = local_ray(inv, i, ox, oy, oz, dx, dy, dz)
    return iso_first(iso, np.int64(par[i, 0]), fn_code, fn_constants, lox, loy, loz, ldx, ldy, ldz, tmin, tmax,
                      scratch, noise_values, noise_hash, iso_gradient)


@kernel
def _parametric_row(inv, par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, functions):
    """(t, path) of parametric row ``i``'s one crossing if it lies in (tmin, tmax): POV-Ray reports only
    the nearest beyond its container's entry, so a nearer one outside the range hides the rest."""
    iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient, scratch, hf, hf_data = functions
    lox, loy, loz, ldx, ldy, ldz = local_ray(inv, i, ox, oy, oz, dx, dy, dz)
    t, path = parametric_search(par, i, fn_code, fn_constants, lox, loy, loz, ldx, ldy, ldz, scratch, noise_values,
                                noise_hash)
    if t > tmin and t < tmax:
        return t, path
    return INF, 0


@kernel
def special_row(kind, inv, par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, functions):
    """(t, part) of an isosurface's or a height field's first crossing in (tmin, tmax)."""
    if kind[i] == ISOSURFACE:
        return _iso_row(inv, par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, functions)
    if kind[i] == PARAMETRIC:
        return _parametric_row(inv, par, i, ox, oy, oz, dx, dy, dz, tmin, tmax, functions)
    hf, hf_data = functions[7], functions[8]
    lox, loy, loz, ldx, ldy, ldz = local_ray(inv, i, ox, oy, oz, dx, dy, dz)
    return hf_first(hf, hf_data, np.int64(par[i, 0]), lox, loy, loz, ldx, ldy, ldz, tmin, tmax)


@kernel
def special_normals(o, d, inv, par, kind, out_t, out_prim, iso_parts, functions, out_normal):
    """World normals of the rays that hit isosurfaces or height fields (a loop of its own: a call in
    the loop over every ray would slow all of them)."""
    iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient, scratch, hf, hf_data = functions
    for r in range(o.shape[0]):
        prim = out_prim[r]
        if prim < 0 or kind[prim] < ISOSURFACE:
            continue
        lox, loy, loz, ldx, ldy, ldz = local_ray(inv, prim, o[r, 0], o[r, 1], o[r, 2], d[r, 0], d[r, 1], d[r, 2])
        t = out_t[r]
        if kind[prim] == PARAMETRIC:
            nx, ny, nz = parametric_normal(par, prim, fn_code, fn_constants, iso_parts[r], scratch, noise_values,
                                           noise_hash)
        elif kind[prim] == ISOSURFACE:
            nx, ny, nz = iso_normal(iso, np.int64(par[prim, 0]), fn_code, fn_constants, lox + t * ldx,
                                     loy + t * ldy, loz + t * ldz, iso_parts[r], scratch, noise_values, noise_hash)
        else:
            nx, ny, nz = hf_normal(hf, hf_data, np.int64(par[prim, 0]), lox + t * ldx, loy + t * ldy, loz + t * ldz)
        for k in range(3):
            out_normal[r, k] = inv[prim, 0, k] * nx + inv[prim, 1, k] * ny + inv[prim, 2, k] * nz


@kernel
def iso_crossings(kind, inv, par, i, ox, oy, oz, dx, dy, dz, ts, parts, functions):
    """Isosurface leaf ``i``'s crossings of a CSG ray, sorted into ``ts``/``parts``: (count, inside at -inf)."""
    iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient, scratch, hf, hf_data = functions
    lox, loy, loz, ldx, ldy, ldz = local_ray(inv, i, ox, oy, oz, dx, dy, dz)
    m, start = iso_search(iso, np.int64(par[i, 0]), fn_code, fn_constants, lox, loy, loz, ldx, ldy, ldz,
                           True, scratch, noise_values, noise_hash, iso_gradient)
    n = 0
    for k in range(m):
        n = insert_sorted(ts, parts, n, scratch[ISO_CROSSINGS + 2 * k], np.int64(scratch[ISO_CROSSINGS + 2 * k + 1]))
    return n, start


@kernel
def parametric_crossings(inv, par, i, ox, oy, oz, dx, dy, dz, ts, parts, functions):
    """Parametric leaf ``i``'s crossing of a CSG ray into ``ts``/``parts``, as a surface with no inside
    (entered and left at once): (count, False)."""
    iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient, scratch, hf, hf_data = functions
    lox, loy, loz, ldx, ldy, ldz = local_ray(inv, i, ox, oy, oz, dx, dy, dz)
    t, path = parametric_search(par, i, fn_code, fn_constants, lox, loy, loz, ldx, ldy, ldz, scratch, noise_values,
                                noise_hash)
    if t < INF:
        return thin_crossing(ts, parts, 0, t, path), False
    return 0, False
