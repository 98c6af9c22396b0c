"""Gathering photons at shading time: the light caustics bring to a surface (POV-Ray's
ComputePhotonDiffuseLight and gatherPhotonsAdaptive).

Around a hit, up to ``max_gather`` photons are gathered within the map's radius, by a distance
flattened onto the surface (a photon off the tangent plane counts as farther: d^2 (1 + 16 |n.v|)
with v the offset, unnormalised).  With fewer than ``min_gather`` the radius grows once by its
step, kept where the density changed by less than ``expand_tolerance`` (or where fewer than
``expand_min`` but some were found).  Each photon lights the point like a light from the
direction it came, its colour divided by the cosine with the raw normal (at most 10x), and the
sum is divided by the gathered disc's area, pi r^2; diffuse, phong and specular alike (the
kernels' ``illuminate``, with one "light" per photon).
"""
from __future__ import annotations

import numpy as np

from .. import compiled
from .. import noise

EPSILON = 1e-10
CHUNK = 2048


def gather(pmap, points, normals, size):
    """(indices (N, K) of gathered photons, -1 padding; count (N,); radius (N,)) around ``points``
    within ``size`` (scalar or (N,)), by POV-Ray's flattened distance."""
    k = pmap.settings.max_gather
    want = min(2 * k, len(pmap))
    size = np.broadcast_to(np.asarray(size, dtype=np.float64), (len(points),))
    dist, idx = pmap.tree.query(points, k=want, distance_upper_bound=float(size.max()), workers=2)
    dist, idx = dist.reshape(len(points), want), idx.reshape(len(points), want)
    found = np.isfinite(dist)
    safe = np.where(found, idx, 0)
    offset = pmap.point[safe] - points[:, None, :]
    flat = dist * dist * (1.0 + 16.0 * np.abs(np.einsum("nkj,nj->nk", offset, normals)))
    flat = np.where(found & (flat < (size * size)[:, None]), flat, np.inf)
    order = np.argsort(flat, axis=1, kind="stable")[:, :k]
    nearest = np.take_along_axis(flat, order, axis=1)
    kept = np.isfinite(nearest)
    count = kept.sum(axis=1)
    inside = np.isfinite(flat).sum(axis=1)
    radius = np.where(inside > k, np.sqrt(np.where(kept, nearest, 0.0).max(axis=1)), size)
    chosen = np.where(kept, np.take_along_axis(idx, order, axis=1), -1)
    return chosen, count, radius


def adaptive(pmap, points, normals):
    """POV-Ray's adaptive gather: (indices (N, K), radius (N,))."""
    s = pmap.settings
    size = pmap.min_radius
    idx, count, radius = gather(pmap, points, normals, size)
    previous = count / (radius * radius)
    previous = np.where(previous == 0, 1e-16, previous)
    grow = np.nonzero(count < s.min_gather)[0]
    if pmap.steps > 1 and len(grow):
        wide, n2, r2 = gather(pmap, points[grow], normals[grow], size + pmap.radius_step)
        density = n2 / (r2 * r2)
        take = ((density - previous[grow]) / previous[grow] < s.expand_tolerance) | ((n2 < s.expand_min) & (n2 > 0))
        g = grow[take]
        # the wider gather's photons replace the first ones where it is taken
        width = max(idx.shape[1], wide.shape[1])
        idx = _widen(idx, width)
        idx[g] = _widen(wide[take], width)
        radius = radius.copy()
        radius[g] = r2[take]
    return idx, radius


def _widen(idx, width):
    if idx.shape[1] == width:
        return idx.copy()
    out = np.full((len(idx), width), -1, idx.dtype)
    out[:, :idx.shape[1]] = idx
    return out


def photon_light(ps, pmap, p, n, raw, d, tex, pigment, opacity) -> np.ndarray:
    """The light (N, 3) the photons bring to hits at ``p`` (layer normals ``n``, raw normals ``raw``,
    both facing the rays ``d``) of layer textures ``tex`` with ``pigment`` (N, 3) and ``opacity``."""
    out = np.zeros((len(p), 3))
    tb = ps.table
    lit_finish = (tb.diffuse[tex] != 0) | (tb.specular[tex] != 0) | (tb.phong[tex] != 0)
    rows = np.nonzero(lit_finish & ps.photon_collect[tex])[0]
    for start in range(0, len(rows), CHUNK):
        r = rows[start:start + CHUNK]
        out[r] = _chunk(ps, pmap, p[r], n[r], raw[r], d[r], tex[r], pigment[r], opacity[r])
    return out


def _chunk(ps, pmap, p, n, raw, d, tex, pigment, opacity):
    idx, radius = adaptive(pmap, p, n)
    has = idx >= 0
    safe = np.where(has, idx, 0)
    toward = pmap.toward[safe]                                   # (N, K, 3)
    cos_raw = np.einsum("nkj,nj->nk", toward, raw)
    att = 1.0 / np.abs(np.clip(cos_raw, 0.1, 1.0))              # lambertian compensation, at most 10x
    reach = pmap.color[safe] * att[..., None]
    lit = has & (np.einsum("nkj,nj->nk", toward, n) >= EPSILON)
    tb = ps.table
    color = np.zeros((len(p), 3))
    c = np.ascontiguousarray
    body = c(pigment * opacity[:, None])
    values, h = noise.tables()
    l = c(np.transpose(toward, (1, 0, 2)))
    highlights = np.ones(l.shape[0], np.int64)
    compiled.get().illuminate(c(n), c(d), c(p), body, c(pigment), c(tb.finish[tex]), tb.diffuse[tex],
                              tb.brilliance[tex], tb.phong[tex], tb.phong_size[tex], tb.specular[tex],
                              tb.roughness[tex], tb.metallic[tex], l, c(np.transpose(reach, (1, 0, 2))),
                              c(lit.T, dtype=np.int64), highlights, c(ps.settings.irid_wavelength, dtype=float),
                              int(ps.settings.noise_generator) & 3, values, h, color)
    area = np.pi * radius * radius
    return np.where((area > 0)[:, None], color / np.where(area > 0, area, 1.0)[:, None], 0.0)
