"""The quaternion julia fractal's distance-estimated march."""

import math

from ..jit import kernel


@kernel(inline=True)
def _julia_iterate(px, py, pz, c, s, slice_distance, iterations, exit_value, cube, hist):
    """Iterate one point, writing its history into ``hist`` (4, N+1): (inside, escape step, norm)."""
    x, y, z = px, py, pz
    w = (slice_distance - s[0] * px - s[1] * py - s[2] * pz) / s[3]
    hist[0, 0], hist[1, 0], hist[2, 0], hist[3, 0] = x, y, z, w
    for i in range(1, iterations + 1):
        d = y * y + z * z + w * w
        x2 = x * x
        total = d + x2
        if total > exit_value:
            return False, i, total
        if cube:
            tmp = 3.0 * x2 - d
            nx = x * (x2 - 3.0 * d) + c[0]
            ny = y * tmp + c[1]
            nz = z * tmp + c[2]
            nw = w * tmp + c[3]
        else:
            x2x = x * 2.0
            ny = x2x * y + c[1]
            nz = x2x * z + c[2]
            nw = x2x * w + c[3]
            nx = x2 - d + c[0]
        hist[0, i], hist[1, i], hist[2, i], hist[3, i] = nx, ny, nz, nw
        x, y, z, w = nx, ny, nz, nw
    return True, iterations + 1, 0.0


@kernel(inline=True)
def _julia_distance(px, py, pz, c, s, slice_distance, iterations, exit_value, cube, precision, hist):
    """(inside, a distance the surface is at least as far as) from one point's iteration."""
    inside, k, norm = _julia_iterate(px, py, pz, c, s, slice_distance, iterations, exit_value, cube, hist)
    if inside:
        return True, precision
    base = 3.0 if cube else 2.0
    x, y, z, w = hist[0, 0], hist[1, 0], hist[2, 0], hist[3, 0]
    pw = 1.0 / base
    for j in range(1, k):
        X, Y, Z, W = hist[0, j], hist[1, j], hist[2, j], hist[3, j]
        if cube:
            xx = x * X - y * Y - z * Z - w * W
            yy = x * Y + y * X - z * W + w * Z
            zz = x * Z + y * W + z * X - w * Y
            ww = x * W - y * Z + z * Y + w * X
        else:
            xx = x * X - y * Y - z * Z - w * W
            yy = x * Y + y * X + w * Z - z * W
            zz = x * Z + z * X + y * W - w * Y
            ww = x * W + w * X + z * Y - y * Z
        x, y, z, w = xx, yy, zz, ww
        pw = pw / base
    return False, pw * math.sqrt(norm / (x * x + y * y + z * z + w * w)) * math.log(norm)


def julia_search(o, D, depth, dmax, c, s, slice_distance, iterations, precision, exit_value, cube,
                 tolerance, start_inside, crossed, stack):
    """March each ray by distance estimates, then halve the last step (julia.py's ``_search``).

    ``depth`` comes in as each ray's entry into the bounding sphere and goes out
    as the crossing's depth where ``crossed``; ``stack`` (M, 4, N+1) ends with
    the history the normal is computed from.
    """
    for r in range(o.shape[0]):
        hist = stack[r]
        dx, dy, dz = D[r, 0], D[r, 1], D[r, 2]
        px, py, pz = o[r, 0] + dx * depth[r], o[r, 1] + dy * depth[r], o[r, 2] + dz * depth[r]
        cur, dist = _julia_distance(px, py, pz, c, s, slice_distance, iterations, exit_value, cube,
                                    precision, hist)
        start_inside[r] = cur
        crossed[r] = 0
        if cur:
            px, py, pz = px + 2.0 * tolerance * dx, py + 2.0 * tolerance * dy, pz + 2.0 * tolerance * dz
            depth[r] += 2.0 * tolerance
            if depth[r] > dmax[r]:
                continue
            cur, dist = _julia_distance(px, py, pz, c, s, slice_distance, iterations, exit_value, cube,
                                        precision, hist)
        ix, iy, iz = px, py, pz
        hit = False
        while True:
            dist = max(dist, precision)
            depth[r] += dist
            if depth[r] > dmax[r]:
                break
            ix, iy, iz = px, py, pz
            px, py, pz = px + dist * dx, py + dist * dy, pz + dist * dz
            nxt, dnext = _julia_distance(px, py, pz, c, s, slice_distance, iterations, exit_value, cube,
                                         precision, hist)
            if nxt != cur:
                depth[r] -= dist
                hit = True
                break
            dist = dnext
        if not hit:
            continue
        last = False
        while dist > tolerance:
            dist *= 0.5
            mx, my, mz = ix + dist * dx, iy + dist * dy, iz + dist * dz
            res, _, _ = _julia_iterate(mx, my, mz, c, s, slice_distance, iterations, exit_value, cube, hist)
            last = res
            if res == cur:
                ix, iy, iz = mx, my, mz
                depth[r] += dist
                if depth[r] > dmax[r]:
                    hit = False
                    break
        if not hit:
            continue
        if not cur:
            ix, iy, iz = ix + dist * dx, iy + dist * dy, iz + dist * dz
            depth[r] += dist
        if (not cur) or last != cur:
            _julia_iterate(ix, iy, iz, c, s, slice_distance, iterations, exit_value, cube, hist)
        crossed[r] = 1
