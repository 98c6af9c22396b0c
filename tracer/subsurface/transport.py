"""The light a batch of hits on subsurface-scattering surfaces sends back to the eye: POV-Ray 3.7's
``Trace::ComputeSubsurfaceScattering`` (trace.cpp), on numpy arrays.

Per hit, three terms:

* diffuse (the dipole): ``samples_diffuse`` rays from a point below the surface (the mean free path
  deep, or halfway to the back side) in Halton directions; each surface point they reach on the same
  object is lit by every light (with shadows) and weighted by the area it stands for;
* single scattering: per colour channel, ``samples_single`` random depths along the refracted eye
  ray, each lit through the surface point toward each light;
* unscattered: the eye ray refracted through the object and out of it, traced on, dimmed by the
  extinction over the path inside.

The hit's own diffuse light is left out (POV-Ray's rule: the BSSRDF stands for all of it).  POV-Ray
keeps one sequence of each kind of number per render thread and recursion depth, handed out in the
order hits are shaded: a tile's shadings take theirs where its ``ShadingPlan`` says (``plan.py``),
else in the batch's order from where the last batch left off (``samples.Draws``, per process).
"""
from __future__ import annotations

import numpy as np

from .. import lighting as L
from ..grey import GREY
from ..interior_optics import relative_ior
from ..light_reaching import light_reaching
from . import dipole
from .samples import TABLE_SIZE, directions, doubles

# POV-Ray's EPSILON (the back side's distance, almost total reflection)
EPSILON = 1e-10
# the smallest cosine a diffuse sample's area is divided by (POV-Ray's "rather arbitrary limit")
MIN_SAMPLE_COSINE = 0.01
# rays traced in one go by the diffuse samples (memory)
CHUNK_RAYS = 200_000


def scattered_light(ps, closest_hit, trace, p, d, raw, tex, pigment, medium, inside, level, order=None) -> np.ndarray:
    """The light (N, 3) hits at ``p`` (seen along unit ``d``, raw normals ``raw`` facing the rays)
    of subsurface textures ``tex`` with layer colours ``pigment`` (N, 3) send back; ``closest_hit``
    and ``trace`` are the integrator's (for the rays below the surface and the unscattered ray).
    ``order``: (the hits' places in POV-Ray's order of ray trees, the layer shaded), or None."""
    st = ps.subsurface
    n = len(p)
    out = np.zeros((n, 3))
    depth = st.depth
    if n == 0 or depth >= 2:
        return out
    diffuse_count, single_count = st.settings.samples_diffuse, st.settings.samples_single
    if depth == 1:
        diffuse_count = single_count = 1        # (POV-Ray's fixed choice one level down)
    eta = relative_ior(ps, st.owner[tex], medium, inside)
    if depth == 0 and st.plan is not None and st.plan.counting:
        # the tile's first trace: only where these shadings stand (plan.py)
        keys = np.full(n, np.iinfo(np.int64).max) if order is None else order[0]
        st.plan.record(keys, 0 if order is None else order[1], _refracted(d, raw, eta)[0])
        return out
    if depth == 0 and st.plan is not None:
        direction_starts, double_starts = st.plan.take(n)
    else:
        refracts = _refracted(d, raw, eta)[0]
        # in the order of the batch, from where the last batch left off
        direction_starts = (st.draws.peek("direction", depth) + diffuse_count * np.arange(n)) % TABLE_SIZE
        before = np.cumsum(refracts) - refracts
        double_starts = (st.draws.peek("double", depth) + 3 * single_count * before) % TABLE_SIZE
        st.draws.advance("direction", depth, n * diffuse_count)
        st.draws.advance("double", depth, 3 * single_count * int(refracts.sum()))
    st.depth += 1
    try:
        iors = ps.table.iors[st.interior[tex]]
        albedo = np.empty((n, 3))
        reflectance = pigment * st.raw_diffuse[tex][:, None]
        for ior in np.unique(iors):
            rows = iors == ior
            albedo[rows] = dipole.reduced_albedo(float(ior), reflectance[rows])
        sigma_s, sigma_t, sigma_a, _ = dipole.coefficients(albedo, st.translucency[tex])
        v_out = -d
        cos_out = L.dot(v_out, raw)
        out += _diffuse(ps, closest_hit, p, raw, tex, sigma_s, sigma_a, eta, cos_out, diffuse_count, direction_starts)
        out += _single_and_through(ps, closest_hit, trace, p, d, raw, tex, sigma_s, sigma_t, eta, cos_out,
                                   single_count, level, double_starts)
    finally:
        st.depth -= 1
    return out


# -- the diffuse dipole ------------------------------------------------------------------
def _diffuse(ps, closest_hit, p, raw, tex, sigma_s, sigma_a, eta, cos_out, count, starts) -> np.ndarray:
    st = ps.subsurface
    n = len(p)
    mean_t = (sigma_a @ GREY) + (sigma_s @ GREY)
    with np.errstate(divide="ignore"):
        free = 1.0 / (mean_t * st.mm)           # the mean free path, in scene units
    free = np.nan_to_num(free, nan=0.0, posinf=0.0)
    base = _sample_base(ps, closest_hit, p, raw, tex, free)
    index = (starts[:, None] + np.arange(count)) % TABLE_SIZE
    total = np.zeros((n, 3))
    counted = np.zeros(n)
    per_chunk = max(1, CHUNK_RAYS // count)
    table = directions()
    for start in range(0, n, per_chunk):
        h = np.arange(start, min(n, start + per_chunk))
        rows = np.repeat(h, count)
        dirs = table[index[h].ravel()]
        o = base[rows]
        hit = _subsurface_hit(ps, closest_hit, o, dirs)
        found = hit.found
        np.add.at(counted, rows[found], 1.0)
        same = st.same_object(tex[rows], hit.texture, found)
        k = np.nonzero(same)[0]
        if not len(k):
            continue
        r = rows[k]
        t = hit.t[k]
        q = o[k] + t[:, None] * dirs[k]
        normal = L.normalize(hit.normal[k])
        cos_phi = np.maximum(np.abs(L.dot(dirs[k], normal)), MIN_SAMPLE_COSINE)
        area = 4.0 * np.pi * (t * st.mm) ** 2 / cos_phi
        dist_sqr = np.sum((q - p[r]) ** 2, axis=1) * st.mm ** 2
        for reach, cos_in in _lights_at(ps, q, normal, tex[r]):
            for j in range(3):
                sd = dipole.diffuse_term(dist_sqr, cos_in, cos_out[r], sigma_s[r, j], sigma_a[r, j], eta[r]) * area
                np.add.at(total[:, j], r, reach[:, j] * cos_in * sd)
    return np.where(counted[:, None] > 0, total / np.maximum(counted, 1.0)[:, None], 0.0)


def _subsurface_hit(ps, closest_hit, o, d):
    """The nearest surfaces along subsurface rays (POV-Ray's SubsurfaceRay): any crossing ahead counts,
    searched from 0 (where blobs drop none of theirs, ``tracer/shapes/blob.py``)."""
    return closest_hit(ps, o, d, 0.0, np.inf)


def _sample_base(ps, closest_hit, p, raw, tex, free) -> np.ndarray:
    """The points the diffuse samples' rays start from: ``free`` below the surface, or halfway to
    the object's back side where that is nearer than twice as deep (short of another object)."""
    st = ps.subsurface
    inward = -raw
    hit = closest_hit(ps, p, inward, ps.min_hit, np.maximum(2.0 * free, ps.min_hit * 2.0))
    found = hit.found & (hit.t <= 2.0 * free)
    same = st.same_object(tex, hit.texture, found)
    depth = np.where(same, hit.t / 2.0, np.where(found, np.minimum(free, hit.t - EPSILON), free))
    return p + inward * depth[:, None]


def _lights_at(ps, q, normal, tex):
    """For each light: (the light reaching points ``q`` with its shadows (N, 3) where it does,
    else 0, the cosines of its direction with the normals).
    The points lie on the surfaces of objects with textures ``tex`` (their light groups' lights)."""
    towards, dist, attenuation = L.lights_toward(ps.light_positions, ps.light_spec, q)
    shines = np.ones((len(ps.lights), len(q)), bool) if ps.light_mask is None else ps.light_mask[tex].T
    for k, light in enumerate(ps.lights):
        along = L.dot(normal, towards[k])
        facing = np.where((along < 0)[:, None], -normal, normal)
        _, reach, lit = light_reaching(ps, k, light, q, facing, None, towards[k], dist[k], attenuation[k],
                                       shines=shines[k])
        yield np.where(lit[:, None], reach, 0.0), np.abs(along)


# -- single scattering and the unscattered ray ---------------------------------------------
def _refracted(d, raw, eta):
    """(whether the eye's rays along unit ``d`` refract into the surfaces (N,), the directions they
    refract to (those rows)): POV-Ray's SSLTComputeRefractedDirection with ratio 1 / ``eta``."""
    inv = 1.0 / eta
    cos_phi = -L.dot(d, raw)
    cos_theta_sqr = 1.0 + inv ** 2 * (cos_phi ** 2 - 1.0)
    ok = cos_theta_sqr >= 0.0
    cos_theta = np.sqrt(cos_theta_sqr[ok])
    return ok, L.normalize(d[ok] * inv[ok, None] + raw[ok] * (inv[ok] * cos_phi[ok] - cos_theta)[:, None])


def _single_and_through(ps, closest_hit, trace, p, d, raw, tex, sigma_s, sigma_t, eta, cos_out, count,
                        level, starts) -> np.ndarray:
    st = ps.subsurface
    n = len(p)
    out = np.zeros((n, 3))
    refracts, refracted = _refracted(d, raw, eta)
    ok = np.nonzero(refracts)[0]
    if not len(ok):
        return out
    exit_hit = closest_hit(ps, p[ok], refracted, ps.min_hit, np.inf)
    dist = np.where(exit_hit.found, exit_hit.t * st.mm, np.inf)
    m = len(ok)
    # the random depths, hit by hit, sample by sample, channel by channel
    eps = doubles()[(starts[ok][:, None] + np.arange(count * 3)) % TABLE_SIZE].reshape(m, count, 3)
    with np.errstate(divide="ignore"):
        s_out = np.abs(np.log(eps)) / sigma_t[ok][:, None, :]
    within = s_out < dist[:, None, None]
    hit_k, sample_k, channel = np.nonzero(within)
    if len(hit_k):
        cos_o = cos_out[ok][hit_k]
        e = eta[ok][hit_k]
        cos_out_inside = np.sqrt(1.0 - (1.0 / e) ** 2 * (1.0 - cos_o ** 2))
        s = s_out[hit_k, sample_k, channel]
        bend = p[ok][hit_k] + refracted[hit_k] * (s / st.mm)[:, None]
        lo = _single(ps, closest_hit, bend, tex[ok][hit_k], channel, s, cos_o, cos_out_inside,
                          sigma_t[ok][hit_k, channel], sigma_s[ok][hit_k, channel], e)
        np.add.at(out, (ok[hit_k], channel), lo / count)
    # the unscattered light, through the object and out
    att = np.exp(-sigma_t[ok] * dist[:, None])
    w = att.max(axis=1)
    through = np.nonzero((w > ps.settings.adc_bailout) & st.same_object(tex[ok], exit_hit.texture, exit_hit.found)
                         & (level < ps.settings.max_trace_level))[0]
    if len(through):
        q = p[ok][through] + exit_hit.t[through, None] * refracted[through]
        normal = L.normalize(exit_hit.normal[through])
        normal = np.where((L.dot(refracted[through], normal) > 0)[:, None], -normal, normal)
        e = eta[ok][through]
        c = -L.dot(refracted[through], normal)
        cos_sqr = 1.0 + e ** 2 * (c ** 2 - 1.0)
        out_k = np.nonzero(cos_sqr >= 0.0)[0]
        if len(out_k):
            g = through[out_k]
            leaving = L.normalize(refracted[g] * e[out_k, None]
                                  + normal[out_k] * (e[out_k] * c[out_k] - np.sqrt(cos_sqr[out_k]))[:, None])
            seen = trace(ps, q[out_k], leaving, level + 1, w[g])     # (weighed by the dimming alone, as POV-Ray's)
            out[ok[g]] += seen * att[g]
    return out

def _single(ps, closest_hit, bend, tex, channel, s_out, cos_out, cos_out_inside, sigma_t, sigma_s, eta):
    """The single-scattering light (N,) of one colour channel each reaching points ``bend`` below
    the surface ``s_out`` mm along the refracted eye rays, from every light through the surface."""
    st = ps.subsurface
    total = np.zeros(len(bend))
    towards, _, _ = L.lights_toward(ps.light_positions, ps.light_spec, bend)
    for k in range(len(ps.lights)):
        # where the light's ray toward the point would enter the object (refraction left out)
        hit = _subsurface_hit(ps, closest_hit, bend, towards[k])
        same = np.nonzero(st.same_object(tex, hit.texture, hit.found))[0]
        if not len(same):
            continue
        xi = bend[same] + hit.t[same, None] * towards[k][same]
        normal = L.normalize(hit.normal[same])
        reach, cos_in = _one_light(ps, k, xi, normal, tex[same])
        cos_in_inside_sqr = 1.0 - (1.0 - cos_in ** 2) / eta[same] ** 2
        lit = (reach[np.arange(len(same)), channel[same]] != 0) & (cos_in_inside_sqr >= 0.0)
        cos_in_inside = np.sqrt(np.maximum(cos_in_inside_sqr, 0.0))
        lit &= cos_in_inside > EPSILON
        if not lit.any():
            continue
        u = np.nonzero(lit)[0]
        i = same[u]
        s_in = np.linalg.norm(bend[i] - xi[u], axis=1) * st.mm * cos_in[u] / cos_in_inside[u]
        factor = dipole.single_term(s_in, s_out[i], cos_in[u], cos_in_inside[u], cos_out[i], cos_out_inside[i],
                                    sigma_t[i], sigma_s[i], eta[i])
        total[i] += reach[u, channel[i]] * cos_in[u] * factor
    return total

def _one_light(ps, k, q, normal, tex):
    """Light k at surface points ``q`` (normals turned toward it): (the light with its shadows
    (N, 3), 0 where none, the cosines of its direction with the normals)."""
    towards, dist, attenuation = L.lights_toward(ps.light_positions[k:k + 1], ps.light_spec[k:k + 1], q)
    shines = True if ps.light_mask is None else ps.light_mask[tex, k]
    along = L.dot(normal, towards[0])
    facing = np.where((along < 0)[:, None], -normal, normal)
    _, reach, lit = light_reaching(ps, k, ps.lights[k], q, facing, None, towards[0], dist[0], attenuation[0],
                                   shines=shines)
    return np.where(lit[:, None], reach, 0.0), np.abs(along)
