"""Local illumination in the numpy stages: the light each light source brings to a batch of hits
(its cone and fading, the shadow rays toward it, ``tracer/shadow_rays.py``), then the kernels'
``illuminate`` adding its diffuse light and highlights; ambient and emission first, and the lights
behind the surface for backside illumination.
"""
from __future__ import annotations

import numpy as np

from . import area_illumination
from . import compiled
from . import lighting as L
from . import noise
from .backside import back_finish
from .double_illuminate import diffuse_only
from .compiled.layout import LIGHT
from .prepared_scene import PreparedScene
from .shadow_rays import area_shadow_filter, sees_volume, shadow_blocked, shadow_filter


def _plain_lights_reaching(ps: PreparedScene, p, n, l, dist, shines, both=False):
    """``light_reaching`` for every light at once, when all are plain point lights and every
    blocker is opaque (``l``, ``dist``: the directions to them and distances, L x N; ``shines``:
    which lights may light each hit, L x N; ``both``: the hits lit from both sides, N, double_illuminate's):
    (directions (L, N, 3), light arriving (L, N, 3), lit (L, N))."""
    lit = ((np.einsum("ij,lij->li", n, l) >= L.HORIZON) | both) & shines
    casting = lit & ps.light_casts_shadows[:, None] & (dist > 2.0 * ps.shadow_tolerance)
    k, rows = np.nonzero(casting)
    if len(rows):
        # one batch of shadow rays for all the lights
        ps.rays += len(rows)
        tol = ps.shadow_tolerance
        blocked = shadow_blocked(ps, p[rows], l[k, rows], tol, dist[k, rows] - tol)
        lit[k[blocked], rows[blocked]] = False
    return l, np.broadcast_to(ps.light_colors[:, None, :], l.shape), lit


def light_reaching(ps: PreparedScene, k, light, p, n, medium, l, dist, attenuation, media_in=None, solid=None,
                   collects=None, shines=True, both=False):
    """(unit directions to ``light`` (the scene's light k), the light arriving (N, 3), where it
    arrives at all), given the directions ``l`` to it, the distances and its attenuation
    (``lighting.lights_toward``); ``collects`` (N,): whether the lit surfaces collect photons
    (``shadow_filter``), None without photons; ``shines`` (N,): whether the light may light each
    hit at all (a light group's), so that no shadow ray is traced for the others; ``both`` (N,): the hits
    lit from either side (double_illuminate's)."""
    # full area lighting needs the point to face one of the grid's points, not the centre, and
    # attenuates by each of those points (``area_illumination.spread``), not here
    full = area_illumination.full_area(ps, k)
    lit = ((L.dot(n, l) >= L.HORIZON) | full | both) & shines
    reach = np.broadcast_to(light.color, (len(p), 3))
    if not light.plain and not full:
        # spotlights' cones, cylinder lights' beams, fading: points they leave dark are skipped
        reach = reach * attenuation[:, None]
        lit &= (np.abs(reach) >= L.HORIZON).any(axis=1)
    reach = np.array(reach, dtype=np.float64)          # a copy to write shadows into
    # radiosity's sample rays see area lights as point lights, as POV-Ray's do
    area = ps.light_spec[k, LIGHT.AREA] != 0 and not (ps.radiosity is not None and ps.radiosity.sampling)
    if light.projected_through is not None and lit.any() and not area:
        # the light passes through its projector only; shadows are sought short of it (POV-Ray's rule;
        # an area light's grid points each, in ``area_shadow_filter``)
        rows = np.nonzero(lit)[0]
        passes, reach_dist = L.through_projector(light.projected_through, p[rows], l[rows], dist[rows], ps.min_hit)
        lit[rows[~passes]] = False
        dist = dist.copy()
        dist[rows] = np.where(passes, reach_dist + ps.shadow_tolerance, dist[rows])
    projected_area = area and light.projected_through is not None
    if (not light.shadowless or projected_area) and lit.any():
        # nothing can block a light closer than twice the tolerance (or behind a parallel light)
        rows = np.nonzero(lit & (dist > 2.0 * ps.shadow_tolerance))[0]
        inside = None if medium is None else medium[rows]
        held = None if media_in is None else media_in[rows]
        within = None if solid is None else solid[rows]
        volume = sees_volume(ps)
        dims = bool(ps.atmosphere) and light.media_attenuation and volume
        fogs = bool(ps.fogs) and light.media_attenuation and volume          # and the fog
        if area:
            reach[rows] = area_shadow_filter(ps, k, p[rows], reach[rows], inside, held, dims, fogs, within,
                                             None if collects is None else collects[rows], light.projected_through,
                                             not light.shadowless)
            lit[rows[~reach[rows].any(axis=1)]] = False
        else:
            passed = shadow_filter(ps, p[rows], l[rows], dist[rows], inside, held, dims, fogs, within,
                                   None if collects is None else (ps.photon_shadows[k], collects[rows]))
            reach[rows] = reach[rows] * passed
            lit[rows[~passed.any(axis=1)]] = False
    return l, reach, lit


def shade(ps: PreparedScene, p, n, d, tex, pigment, opacity, medium=None, media_in=None, solid=None) -> np.ndarray:
    """Local illumination of hits at ``p`` with unit normals ``n`` facing the rays ``d``."""
    tb = ps.table
    # ambient, emission and diffuse scale with opacity (1 - filter - transmit); highlights do not
    body = pigment * opacity[:, None]
    # with radiosity, POV-Ray 3.7 keeps ambient for legacy scenes only (emission stays)
    ambient_light = 0.0 if ps.radiosity is not None and ps.settings.language_version >= 3.7 else ps.settings.ambient_light
    color = body * (tb.ambient[tex] * ambient_light + tb.emission[tex])
    diffuse, brilliance = tb.diffuse[tex], tb.brilliance[tex]
    # subsurface light transport stands for all of a subsurface finish's diffuse light (POV-Ray's rule)
    scattering = None if ps.subsurface is None else ps.subsurface.textures[tex]
    if scattering is not None:
        diffuse = np.where(scattering, 0.0, diffuse)
    phong, phong_size = tb.phong[tex], tb.phong_size[tex]
    specular, roughness = tb.specular[tex], tb.roughness[tex]
    if ps.radiosity is not None and ps.radiosity.sampling:
        phong, specular = np.zeros_like(phong), np.zeros_like(specular)     # radiosity's rays see no highlights
    if not ps.lights:
        return color
    _add_lights(ps, p, n, d, tex, body, pigment, tb.finish[tex], (diffuse, brilliance, phong, phong_size, specular,
                roughness), medium, media_in, solid, color)
    part = lambda a, rows: None if a is None else a[rows]
    two = np.nonzero(ps.both_sides[tex] & (True if scattering is None else ~scattering))[0] if (
        ps.both_sides is not None) else ()
    if len(two):
        # double_illuminate: the lights behind (lit above for their highlights) add their diffuse light by
        # |cos|, lit with the normal turned and nothing else (tracer/double_illuminate.py)
        none, seen = np.zeros(len(two)), np.zeros((len(two), 3))
        _add_lights(ps, p[two], -n[two], d[two], tex[two], np.ascontiguousarray(body[two]), pigment[two],
                    diffuse_only(tb, tex[two]), (diffuse[two], brilliance[two], none, phong_size[two], none,
                    roughness[two]), part(medium, two), part(media_in, two), part(solid, two), seen, both=False)
        color[two] += seen
    backside = tb.diffuse_back[tex] != 0
    if ps.both_sides is not None:
        backside &= ~ps.both_sides[tex]         # double_illuminate lights them already (POV-Ray's rule)
    if scattering is not None:
        backside &= ~scattering
    back = np.nonzero(backside)[0]
    if len(back):
        # backside illumination: the lights behind the surface, with the normal turned (tracer/backside.py)
        back_diffuse, rows = back_finish(tb, tex[back])
        none = np.zeros(len(back))
        seen = np.zeros((len(back), 3))
        part = lambda a: None if a is None else a[back]
        _add_lights(ps, p[back], -n[back], d[back], tex[back], np.ascontiguousarray(body[back]), pigment[back], rows,
                    (back_diffuse, brilliance[back], none, phong_size[back], none, roughness[back]), part(medium),
                    part(media_in), part(solid), seen)
        color[back] += seen
    return color


def _add_lights(ps: PreparedScene, p, n, d, tex, body, pigment, finish, terms, medium, media_in, solid, color,
                both=None):
    """Add to ``color`` (N, 3) the light sources' light diffused and reflected by hits at ``p`` with unit
    normals ``n`` (the lights the normals face, unshadowed), with ``finish`` rows and ``terms`` (diffuse,
    brilliance, phong, phong_size, specular, roughness per hit); ``both`` (N,): the hits the lights behind
    them light too (double_illuminate's; None: as the prepared scene says)."""
    tb = ps.table
    towards, dist, attenuation = L.lights_toward(ps.light_positions, ps.light_spec, p)
    # light_group: the lights that shine on each texture (all of them without groups)
    shines = np.ones((len(ps.lights), len(p)), bool) if ps.light_mask is None else ps.light_mask[tex].T
    if both is None:
        both = False if ps.both_sides is None else ps.both_sides[tex]
    if ps.plain_opaque_lights:
        l, reach, lit = _plain_lights_reaching(ps, p, n, towards, dist, shines, both)
    else:
        l, reach, lit = (np.stack(x) for x in zip(*(
            light_reaching(ps, k, light, p, n, medium, towards[k], dist[k], attenuation[k], media_in, solid,
                            None if ps.photon_shadows is None else ps.photon_collect[tex], shines[k], both)
            for k, light in enumerate(ps.lights))))
    highlights = ps.light_highlights
    if any(area_illumination.full_area(ps, k) for k in range(len(ps.lights))):
        # area_illumination: those lights light by each of their grid's points
        l, reach, lit, highlights = area_illumination.spread(ps, p, n, l, reach, lit, highlights)
    c = np.ascontiguousarray        # the kernels read their arrays in C order, unchecked
    values, h = noise.tables()
    compiled.get().illuminate(c(n), c(d), c(p), body, c(pigment), c(finish), *terms, tb.metallic[tex], c(l), c(reach),
                              c(lit, dtype=np.int64), c(highlights), c(ps.settings.irid_wavelength, dtype=float),
                              int(ps.settings.noise_generator) & 3, values, h, color)
