"""Gathering photons at shading time: the light caustics bring to a surface (POV-Ray's
ComputePhotonDiffuseLight and gatherPhotonsAdaptive).

Around a hit, up to ``max_gather`` photons are gathered within the map's radius, by a distance
flattened onto the surface (a photon off the tangent plane counts as farther: d^2 (1 + 16 |n.v|)
with v the offset, unnormalised), through POV-Ray's tree as its search walks it (``kd_search.py``:
not quite the nearest photons).  With fewer than ``min_gather`` the radius grows once by its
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
from ..backside import back_finish

EPSILON = 1e-10
CHUNK = 2048


def gather(pmap, points, normals, size):
    """(indices (N, K) of gathered photons, -1 padding; count (N,); radius (N,)) around ``points``
    within ``size`` (scalar or (N,)).  On surfaces POV-Ray's gather through its tree
    (``kd_search.py``), flattened onto the surfaces of ``normals``; in media (``normals`` None, a
    ball) the exact nearest photons, which POV-Ray's walk keeps but for its quirks (walked in
    numpy, the media's many gathers would cost 5-8x the render)."""
    if normals is None:
        return _nearest_in_ball(pmap, points, size)
    return pmap.layout.gather(points, size, pmap.settings.max_gather, normals)


def _nearest_in_ball(pmap, points, size):
    """The ``max_gather`` nearest photons to each point within ``size``, by the map's scipy tree."""
    k = pmap.settings.max_gather
    size = np.broadcast_to(np.asarray(size, dtype=np.float64), (len(points),))
    want = min(k + 1, len(pmap))
    dist, idx = pmap.tree.query(points, k=want, distance_upper_bound=float(size.max()), workers=2)
    dist, idx = dist.reshape(len(points), want), idx.reshape(len(points), want)
    found = np.isfinite(dist) & (dist < size[:, None])
    inside = found.sum(axis=1)
    chosen = np.where(found, idx, -1)
    chosen = chosen[:, :k] if want >= k else np.concatenate(
        [chosen, np.full((len(points), k - want), -1, chosen.dtype)], axis=1)
    radius = np.where(inside > k, dist[:, min(k, want) - 1], size).astype(np.float64)
    return chosen, np.minimum(inside, k), radius


def adaptive(pmap, points, normals):
    """POV-Ray's adaptive gather: (indices (N, K), radius (N,)); ``normals`` None in media."""
    s = pmap.settings
    size = pmap.min_radius
    idx, count, radius = gather(pmap, points, normals, size)
    previous = count / (radius * radius)
    previous = np.where(previous == 0, 1e-16, previous)
    grow = np.nonzero(count < s.min_gather)[0]
    if pmap.steps > 1 and len(grow):
        wide, n2, r2 = gather(pmap, points[grow], None if normals is None else normals[grow], size + pmap.radius_step)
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
    lit_finish = (tb.diffuse[tex] != 0) | (tb.diffuse_back[tex] != 0) | (tb.specular[tex] != 0) | (tb.phong[tex] != 0)
    rows = np.nonzero(lit_finish & ps.photon_collect[tex])[0]
    # one gather for all (its walk's steps are paid once), the lighting by chunks
    idx, radius = adaptive(pmap, p[rows], n[rows])
    for start in range(0, len(rows), CHUNK):
        c = slice(start, start + CHUNK)
        r = rows[c]
        out[r] = _chunk(ps, pmap, idx[c], radius[c], p[r], n[r], raw[r], d[r], tex[r], pigment[r], opacity[r])
    return out


def _chunk(ps, pmap, idx, radius, p, n, raw, d, tex, pigment, opacity):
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
    back = np.nonzero(tb.diffuse_back[tex])[0]
    if len(back):
        # backside illumination: the photons arriving from behind, lit as the front with the normal turned
        # (tracer/backside.py)
        back_diffuse, rows = back_finish(tb, tex[back])
        none = np.zeros(len(back))
        seen = np.zeros((len(back), 3))
        behind = has[back] & (np.einsum("nkj,nj->nk", toward[back], n[back]) < EPSILON)
        compiled.get().illuminate(c(-n[back]), c(d[back]), c(p[back]), c(body[back]), c(pigment[back]), c(rows),
                                  back_diffuse, tb.brilliance[tex[back]], none, tb.phong_size[tex[back]], none,
                                  tb.roughness[tex[back]], tb.metallic[tex[back]], c(l[:, back]),
                                  c(np.transpose(reach[back], (1, 0, 2))), c(behind.T, dtype=np.int64), highlights,
                                  c(ps.settings.irid_wavelength, dtype=float), int(ps.settings.noise_generator) & 3,
                                  values, h, seen)
        color[back] += seen
    area = np.pi * radius * radius
    return np.where((area > 0)[:, None], color / np.where(area > 0, area, 1.0)[:, None], 0.0)
