"""Height fields: the walk down the min/max pyramid of cells, ray by ray, and their normals (the
flat table's rows here; ``batch.hf_crossings``/``hf_normals`` run the same for the batch path)."""

import math

import numpy as np

from ..layout import HF, INF
from ..jit import kernel
from ...shapes.base import first_of_two


@kernel(inline=True)
def _hf_triangle(ox, oy, oz, dx, dy, dz, px, py, pz, nx, nz, fx, fz, upper, tmin, tmax):
    dot = nx * dx + dy + nz * dz
    if not abs(dot) > 1e-10:      # EPS: almost parallel rays miss
        return INF
    depth = (nx * (px - ox) + (py - oy) + nz * (pz - oz)) / dot
    if not (depth >= tmin and depth <= tmax):
        return INF
    s = ox + depth * dx - fx
    t = oz + depth * dz - fz
    if upper:
        ok = s <= 1.0001 and t <= 1.0001 and s + t >= 0.9999
    else:
        ok = s >= -0.0001 and t >= -0.0001 and s + t <= 1.0001
    return depth if ok else INF


@kernel(inline=True)
def _hf_walk_ray(ox, oy, oz, dx, dy, dz, tstart, tend, h, h0, nx, nz, lo_all, lo0, hi_all, hi0, offsets, o0,
                 widths, w0, top, record, trail):
    """The two triangle hits (inf if missed) of the first cell along one ray that has any (grid space).

    The heights are ``h[h0 + z * nx + x]``; level ``k`` of the min/max pyramid is
    ``widths[w0 + k]`` nodes wide and starts ``offsets[o0 + k]`` after ``lo0`` in ``lo_all``
    (``hi0`` in ``hi_all``).  ``record``: the cells tested are written to ``trail`` (their count,
    then column and row of each, as many as it holds), for the explain tools.
    """
    nz_cells, nx_cells = nz - 1, nx - 1
    adx, adz = abs(dx), abs(dz)
    step = 1e-7 / max(max(adx, adz), 1e-300)
    invx = 1.0 / dx if adx > 0 else INF
    invz = 1.0 / dz if adz > 0 else INF
    vertical = adx < 1e-10 and adz < 1e-10
    level = top
    t = tstart
    for _ in range(100000):
        cx = min(max(np.int64(math.floor(ox + t * dx)), 0), nx_cells - 1)
        cz = min(max(np.int64(math.floor(oz + t * dz)), 0), nz_cells - 1)
        size = np.int64(1) << level
        nxi, nzi = cx >> level, cz >> level
        x0, z0 = float(nxi * size), float(nzi * size)
        x1, z1 = min(x0 + size, nx_cells), min(z0 + size, nz_cells)
        tx = (x1 - ox) * invx if dx > 0 else ((x0 - ox) * invx if dx < 0 else INF)
        tz = (z1 - oz) * invz if dz > 0 else ((z0 - oz) * invz if dz < 0 else INF)
        texit = tend if vertical else min(min(tx, tz), tend)
        ya, yb = oy + t * dy, oy + texit * dy
        ylo, yhi = min(ya, yb), max(ya, yb)
        k = np.int64(offsets[o0 + level]) + nzi * np.int64(widths[w0 + level]) + nxi
        if yhi >= lo_all[lo0 + k] - 1e-9 and ylo <= hi_all[hi0 + k] + 1e-9:
            if level > 0:
                level -= 1
                continue
            if record and 2 * trail[0] + 3 <= trail.shape[0]:
                trail[np.int64(2 * trail[0] + 1)], trail[np.int64(2 * trail[0] + 2)] = cx, cz
                trail[0] += 1
            row, up = h0 + cz * nx, h0 + (cz + 1) * nx
            y1, y2, y3, y4 = h[row + cx], h[row + cx + 1], h[up + cx], h[up + cx + 1]
            fx, fz = float(cx), float(cz)
            a = _hf_triangle(ox, oy, oz, dx, dy, dz, fx, y1, fz, y1 - y2, y1 - y3, fx, fz, False, tstart, tend)
            b = _hf_triangle(ox, oy, oz, dx, dy, dz, fx + 1, y4, fz + 1, y3 - y4, y2 - y4, fx, fz, True,
                             tstart, tend)
            if a < INF or b < INF:
                return a, b
        t = texit + step
        level = min(level + 1, top)
        if t > tend or vertical:
            break
    return INF, INF


HF_TOLERANCE = 1e-6


@kernel(inline=True)
def _hf_slab(o, d, lo, hi):
    """One axis of the height field's box test, as ``HeightField._box`` takes it: (near, far)."""
    inv = 1.0 / d if d != 0 else (INF if math.copysign(1.0, d) > 0 else -INF)
    if not math.isfinite(inv) or abs(d) < 1e-300:
        inside = o >= lo and o <= hi
        ta, tb = (-INF, INF) if inside else (INF, -INF)
    else:
        ta, tb = (lo - o) * inv, (hi - o) * inv
    if ta != ta or tb != tb:
        return -INF, INF
    return min(ta, tb), max(ta, tb)


@kernel(inline=True)
def hf_span(ox, oy, oz, dx, dy, dz, nx, nz, ymin, ymax, h, h0, lo_all, lo0, hi_all, hi0, offsets, o0, widths, w0, top,
            record, trail):
    """Both triangle hits (sorted, inf if missed) of the first cell along the ray (grid space) that
    has any, within the field's box (its floor the water level), as ``_hf_walk_ray`` takes its tables."""
    a0, b0 = _hf_slab(ox, dx, 0.0, nx - 1.0)
    a1, b1 = _hf_slab(oy, dy, ymin, ymax)
    a2, b2 = _hf_slab(oz, dz, 0.0, nz - 1.0)
    near = max(max(max(a0, a1), a2), HF_TOLERANCE)
    far = min(min(b0, b1), b2)
    if not far > near:
        return INF, INF
    a, b = _hf_walk_ray(ox, oy, oz, dx, dy, dz, near, far, h, h0, nx, nz, lo_all, lo0, hi_all, hi0, offsets, o0,
                        widths, w0, top, record, trail)
    return min(a, b), max(a, b)


@kernel
def hf_first(hf, data, k, ox, oy, oz, dx, dy, dz, tmin, tmax):
    """(t, 0) of height field ``k``'s first crossing in (tmin, tmax), the ray in its object space."""
    sx, sy, sz = hf[k, HF.SCALE], hf[k, HF.SCALE + 1], hf[k, HF.SCALE + 2]
    ox, oy, oz, dx, dy, dz = ox * sx, oy * sy, oz * sz, dx * sx, dy * sy, dz * sz        # into grid space
    a, b = hf_span(ox, oy, oz, dx, dy, dz, np.int64(hf[k, HF.NX]), np.int64(hf[k, HF.NZ]), hf[k, HF.YMIN],
                   hf[k, HF.YMAX], data, np.int64(hf[k, HF.HEIGHTS]), data, np.int64(hf[k, HF.LO_ALL]), data,
                   np.int64(hf[k, HF.HI_ALL]), data, np.int64(hf[k, HF.OFFSETS]), data, np.int64(hf[k, HF.WIDTHS]),
                   np.int64(hf[k, HF.TOP]), False, data)
    return first_of_two(a, 0, b, 0, tmin, tmax)


@kernel
def hf_normal(hf, data, k, px, py, pz):
    """Height field ``k``'s object-space normal at object point p (``HeightField.local_normal``)."""
    return hf_normal_at(hf[k, HF.SCALE], hf[k, HF.SCALE + 1], hf[k, HF.SCALE + 2], np.int64(hf[k, HF.NX]),
                        np.int64(hf[k, HF.NZ]), hf[k, HF.SMOOTH] != 0, data, np.int64(hf[k, HF.HEIGHTS]), data,
                        np.int64(hf[k, HF.NORMALS]), hf[k], HF.INVERSE, HF.LINEAR, px, py, pz)


@kernel(inline=True)
def hf_normal_at(sx, sy, sz, nx, nz, smooth, h, h0, normals, n0, frame, inverse0, linear0, px, py, pz):
    """The object-space normal at object point p of the field of grid scale s, heights ``h`` from
    ``h0`` (and smooth normals from ``n0`` in ``normals``); ``frame`` holds the shape's own
    transform's inverse (from ``inverse0``) and linear part (from ``linear0``), 3 x 3 row by row."""
    gx, gz = px * sx, pz * sz
    cx = max(min(np.int64(math.trunc(gx)), nx - 2), 0)
    cz = max(min(np.int64(math.trunc(gz)), nz - 2), 0)
    x, z = gx - cx, gz - cz
    if not smooth:
        row, up = h0 + cz * nx, h0 + (cz + 1) * nx
        if x + z <= 1.0:
            y1, y2, y3 = h[row + cx], h[row + cx + 1], h[up + cx]
            return (y1 - y2) * sx, 1.0 * sy, (y1 - y3) * sz
        y1, y2, y3 = h[up + cx + 1], h[up + cx], h[row + cx + 1]
        return (y2 - y1) * sx, 1.0 * sy, (y3 - y1) * sz
    # smooth: the corner normals into the parent's frame, normalised, blended, and back
    a0, a1, a2 = _hf_corner(frame, inverse0, normals, n0 + 3 * (cz * nx + cx), sx, sy, sz)
    b0, b1, b2 = _hf_corner(frame, inverse0, normals, n0 + 3 * (cz * nx + cx + 1), sx, sy, sz)
    c0, c1, c2 = _hf_corner(frame, inverse0, normals, n0 + 3 * ((cz + 1) * nx + cx), sx, sy, sz)
    d0, d1, d2 = _hf_corner(frame, inverse0, normals, n0 + 3 * ((cz + 1) * nx + cx + 1), sx, sy, sz)
    u, v = 1.0 - x, 1.0 - z
    wx = v * (u * a0 + x * b0) + z * (u * c0 + x * d0)
    wy = v * (u * a1 + x * b1) + z * (u * c1 + x * d1)
    wz = v * (u * a2 + x * b2) + z * (u * c2 + x * d2)
    m = linear0
    return (wx * frame[m] + wy * frame[m + 3] + wz * frame[m + 6],
            wx * frame[m + 1] + wy * frame[m + 4] + wz * frame[m + 7],
            wx * frame[m + 2] + wy * frame[m + 5] + wz * frame[m + 8])


@kernel(inline=True)
def _hf_corner(frame, m, normals, q, sx, sy, sz):
    """A smooth height field's stored normal at ``normals[q:q + 3]``, scaled out of grid space, carried by
    the inverse transpose of the shape's own transform (``frame`` from ``m``) and normalised."""
    ax, ay, az = normals[q] * sx, normals[q + 1] * sy, normals[q + 2] * sz
    mx = ax * frame[m] + ay * frame[m + 3] + az * frame[m + 6]
    my = ax * frame[m + 1] + ay * frame[m + 4] + az * frame[m + 7]
    mz = ax * frame[m + 2] + ay * frame[m + 5] + az * frame[m + 8]
    length = math.sqrt(mx * mx + my * my + mz * mz)
    if length > 0:
        return mx / length, my / length, mz / length
    return mx, my, mz
