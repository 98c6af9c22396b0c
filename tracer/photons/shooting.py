"""Shooting photons, as POV-Ray 3.7 does (its PhotonShootingTask and PhotonTrace).

Each light shoots at each target on POV-Ray's rings (``emission.py``: from a point light's place,
a parallel light's plane or every point of an area light's grid); a ring none of whose photons
reached the target, past ``autostop`` of the sphere's angular radius (its radius for parallel
lights), ends the shooting.  A light ``projected_through`` an object shoots only the photons that
meet it, each from where it leaves the object.  Photons are ordinary rays traced through the
scene (the integrator's hits, pigments, reflectivity and refraction): they go on only from the
target (and pass-through objects on the way to it), by reflection and refraction as the object's
and the light's photons flags allow, and each is stored wherever it lands after its first bounce,
with its colour times spread^2 and, but for parallel lights, the distance travelled squared
(``photon_map.py``).  Media on the way dim photons (``through_media.py``) or take deposits of them
(``media_deposit.py``).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import integrator as I
from .. import lighting as L
from ..layers import entries
from ..patterns.surface import Surface
from ..pigments import pigment_colors, transmitted_filter
from ..compiled.layout import FINISH, LIGHT
from ..tolerances import MAX_DISTANCE
from ..uv_coords import hit_uv
from ..vertex_textures import hit_corners
from ..grey import GREY
from ..interior_optics import fade, passing_share
from ..shading_normals import perturbed_normals, reflect
from ..solids import camera_media, camera_solids
from .random import ShootingRandom
from .settings import NO_FLAGS
from .targets import Target, TextureFlags
from .leg_paths import child_path, path_order, reflected_branch, refracted_branch
from .photon_bands import WHITE, refracted_bands
from .media_deposit import MediaDeposit
from .emission import emitted, projected_start
from .band_filters import BandFilters

EPSILON = 1e-10
AUTOSTOP_NONE = -1


@dataclass
class Stored:
    """Photons as stored: where they landed (N, 3), their colour (N, 3), the unit direction back to
    where their last leg began (N, 3)."""
    point: np.ndarray
    color: np.ndarray
    toward: np.ndarray

    @classmethod
    def empty(cls):
        return cls(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 3)))


@dataclass
class Legs:
    """Photon rays in flight: origins, unit directions, colours, the trace level reached, weights, the
    distance already travelled, interiors (-1 the air), whether the last hit let them pass through,
    the ring each left on, the media each is in (bits, ``TextureTable.media_bits``), how many
    solid (not hollow) objects it is inside, the photon it is (in shooting order), its path
    (``child_path``: which leg it is of the photon's tree, for POV-Ray's depth-first order) and the
    band of the spectrum it carries of how many (``photon_bands.py``; WHITE: not split)."""
    o: np.ndarray
    d: np.ndarray
    color: np.ndarray
    level: np.ndarray
    weight: np.ndarray
    depth: np.ndarray
    medium: np.ndarray
    passed: np.ndarray
    ring: np.ndarray
    media_in: np.ndarray
    solid: np.ndarray
    photon: np.ndarray
    path: np.ndarray
    band: np.ndarray
    bands: np.ndarray

    def rows(self, r):
        return Legs(*(getattr(self, f)[r] for f in self.__dataclass_fields__))

    @classmethod
    def join(cls, parts):
        return cls(*(np.concatenate([getattr(p, f) for p in parts]) for f in cls.__dataclass_fields__))


def _switch(values, light_value):
    """Per hit: whether photons reflect (or refract) there, from the texture's flags (1 on, 0 off,
    -1 unset) and the light's (True, False, None): POV-Ray's merged rule."""
    light_on, light_off = light_value is True, light_value is False
    return ((values == 1) & (not light_off)) | (light_on & (values != 0))


def trace_photons(ps, legs: Legs, target: int, flags: TextureFlags, light_flags, max_level, bailout, spread,
                  rings_hit, deposit: MediaDeposit, filters: BandFilters):
    """Follow photon ``legs`` shot at target ``target`` through the scene; returns the photons stored
    (``Stored``, before their spread and distance are applied), the distance each travelled and the
    ring each left on, in the order POV-Ray stores them.
    ``rings_hit`` (R,) is set where a ring's photon reached the target first (for autostop);
    ``deposit`` records the photons deposited in media on the way, ``filters`` the surfaces split
    photons' later bands take their tint from (``band_filters.py``)."""
    stored_p, stored_c, stored_t, stored_depth, stored_ring, stored_key = [], [], [], [], [], []
    while len(legs.o):
        live = (legs.level < max_level) & (legs.weight >= bailout)
        legs = legs.rows(np.nonzero(live)[0])
        if not len(legs.o):
            break
        ps.rays += len(legs.o)
        legs.level = legs.level + 1
        hit = I.closest_hit(ps, legs.o, legs.d, ps.min_hit, MAX_DISTANCE)
        legs = legs.rows(np.nonzero(hit.found)[0])
        hit_rows = np.nonzero(hit.found)[0]
        if not len(hit_rows):
            break
        t = hit.t[hit_rows]
        texture = hit.texture[hit_rows]
        tex = np.where(texture < 0, 0, texture)
        p = legs.o + t[:, None] * legs.d
        # the first leg (and each after a pass-through object) goes on only from the target itself
        checked = (legs.level == 1) | legs.passed
        ours = flags.on_target(tex, hit.leaf[hit_rows], target)
        through = checked & ~ours & flags.pass_through[tex]
        stopped = checked & ~ours & ~flags.pass_through[tex]
        reached = checked & ours
        if reached.any():
            rings_hit[legs.ring[reached]] = True
        keep = np.nonzero(~stopped)[0]
        legs, t, tex, p, through = legs.rows(keep), t[keep], tex[keep], p[keep], through[keep]
        normal = hit.normal[hit_rows][keep]
        ppoint = np.where((texture[keep] < 0)[:, None], p, hit.ppoint[hit_rows][keep])
        if not len(keep):
            break
        uv = hit_uv(ps, hit.leaf[hit_rows][keep], legs.o, legs.d, p, tex)      # (uv_mapping's; None without)
        corners = hit_corners(ps, hit.leaf[hit_rows][keep], legs.o, legs.d, p)  # (vertex textures'; None without)
        table = ps.table
        hit_interior = table.interior[tex]
        # the media on the way dim the photon (and add what they emit, or take its deposits), before
        # the interior's fading
        color = deposit.through(legs, t)
        # crossing the surface: into or out of its interior's media, and of a solid object
        crossed_media = legs.media_in ^ table.media_bits[hit_interior]
        crossed_solid = _solid_beyond(ps, legs.solid, tex, _entering(legs.medium, hit_interior, normal, legs.d))
        if table.interiors:
            # light fading inside the interior the photon leaves (only with a fade_power, as for shadows)
            leaving = (legs.medium >= 0) & (legs.medium == hit_interior)
            color *= fade(table, np.where(leaving, legs.medium, -1), t, shadow=True)
            share = passing_share(table, hit_interior)      # (a finish's old refraction amount)
            if share is not None:
                color *= share[:, None]
        depth = legs.depth + t
        store = (legs.level > 1) & ~legs.passed & flags.collect[tex]
        if store.any():
            stored_p.append(p[store])
            stored_c.append(color[store])
            stored_t.append(L.normalize(legs.o[store] - p[store]))
            stored_depth.append(depth[store])
            stored_ring.append(legs.ring[store])
            stored_key.append(np.stack([legs.photon[store], path_order(legs.path[store], legs.level[store])], axis=1))
        children = []
        # pass-through objects: straight on, into or out of their interior
        if through.any():
            r = np.nonzero(through)[0]
            inside = legs.medium[r] == hit_interior[r]
            medium = np.where(hit_interior[r] < 0, legs.medium[r], np.where(inside, -1, hit_interior[r]))
            children.append(Legs(p[r], legs.d[r], color[r], legs.level[r], legs.weight[r], depth[r], medium,
                                 np.ones(len(r), bool), legs.ring[r], crossed_media[r], crossed_solid[r],
                                 legs.photon[r], child_path(legs.path[r], 0), legs.band[r], legs.bands[r]))
        rest = np.nonzero(~through)[0]
        if len(rest):
            children += _scatter(ps, legs.rows(rest), color[rest], depth[rest], p[rest], normal[rest], tex[rest],
                                 ppoint[rest], flags, light_flags, bailout, filters, None if uv is None else uv[rest],
                                 None if corners is None else corners[rest])
        legs = Legs.join(children) if children else legs.rows(np.zeros(0, np.int64))
    if not stored_p:
        return Stored.empty(), np.zeros(0), np.zeros(0, np.int64)
    # POV-Ray stores photon after photon, each where its legs land depth first (the order its
    # kd-tree is built from, and so the photons its radius estimate picks)
    key = np.concatenate(stored_key)
    order = np.lexsort((key[:, 1], key[:, 0]))
    return Stored(np.concatenate(stored_p)[order], np.concatenate(stored_c)[order], np.concatenate(stored_t)[order]), \
        np.concatenate(stored_depth)[order], np.concatenate(stored_ring)[order]


def _split(filters: BandFilters, photon, key, level, band, bands, new, filt) -> None:
    """Record the photons newly split into bands (rows ``new`` of the refracted legs, each photon's
    bands in order: their ``key``s, ``band`` of ``bands``) for ``filters``."""
    rows = np.nonzero(new)[0]
    for count in np.unique(bands[rows]):
        r = rows[bands[rows] == count]
        # the bands of one photon come together, band 0 first
        first = r[band[r] == 0]
        keys = np.stack([key[first + b] for b in range(int(count))], axis=1)
        for lv in np.unique(level[first]):
            at = level[first] == lv
            filters.split(photon[first][at], keys[at], int(lv), filt[first][at])


def _entering(medium, interior, normal, d):
    """Whether photons in ``medium`` cross into the object whose surface they hit (its
    ``interior``, raw ``normal``): where it has an interior, unless it is the one they are in
    (POV-Ray's rule, which no normal of a CSG's surface misleads); else where it faces them."""
    return np.where(interior >= 0, medium != interior, L.dot(normal, d) < 0)


def _solid_beyond(ps, solid, tex, entering):
    """How many solid objects photons are inside after crossing surfaces of textures ``tex``: one
    more where they enter a solid object's interior (``entering``: it is not the one they are in,
    POV-Ray's rule, which no normal of a CSG's surface misleads), one fewer where they leave it;
    counted only where interiors hold media."""
    if not ps.table.any_media:
        return solid
    into = np.where(entering, 1, -1)
    return np.maximum(solid + np.where(ps.solid[tex], into, 0), 0)


def _scatter(ps, legs: Legs, color, depth, p, normal, tex, ppoint, flags: TextureFlags, light_flags, bailout,
             filters: BandFilters, uv=None, corners=None):
    """The legs photons go on with from surfaces (``tex``, raw ``normal``, the shapes' ``uv`` there
    for uv_mapping): refracted through the layers' filter, reflected by each layer's reflectivity,
    as the photons flags allow."""
    d = legs.d
    raw = L.face_forward(L.normalize(normal), d)
    e = entries(ps, tex, ppoint, Surface(p, raw, d, uv, corners))
    r = e.row
    n = len(r)
    share = e.weight[:, None]
    filt = np.ones((n, 3))
    trans = np.ones(n)
    top = raw[r]
    layer_normals, reflected = [], []
    for k in range(e.layers.shape[1]):
        a = np.nonzero((e.layers[:, k] >= 0) & (trans > bailout))[0]
        if not len(a):
            break
        lt = e.layers[a, k]
        layer_uv = None if uv is None else uv[r][a]
        lnormal = perturbed_normals(ps, lt, e.point[a], raw[r][a], layer_uv) if ps.normal_frames else raw[r][a]
        pigment = pigment_colors(ps, lt, e.point[a], Surface(p[r][a], lnormal, d[r][a], layer_uv))
        if k == 0:
            top = top.copy()
            top[a] = lnormal
        refl, factor = I.reflectivity(ps, lt, L.dot(lnormal, -d[r][a]), legs.medium[r][a], pigment)
        # POV-Ray's photons weigh a reflection by the reflectivity's weight factor and again by the
        # reflected colour's brightest part
        reflected.append((a, refl, lnormal, legs.weight[r][a] * trans[a] * factor, lt))
        filt[a] *= transmitted_filter(pigment)
        conserve = ps.table.finish[lt, FINISH.CONSERVE_ENERGY] != 0
        if conserve.any():
            filt[a[conserve]] *= np.minimum(1.0, 1.0 - refl[conserve])
        trans[a] = np.minimum(1.0, np.abs(filt[a] @ GREY))
    out = []
    owner = e.owner
    base = legs.rows(r)
    base_color = color[r] * share
    base_depth = depth[r]
    total = np.zeros(n, bool)
    refract = _switch(flags.refraction[owner], light_flags.refraction) & (trans > bailout)
    if refract.any():
        g = np.nonzero(refract)[0]
        # (a dispersive surface splits white photons into bands: photon_bands.py)
        filters.refracting(base.photon[g], path_order(base.path[g], base.level[g]), filt[g])
        src, direction, medium, tir, counted, tint, band, bands = refracted_bands(
            ps, d[r][g], top[g], owner[g], base.medium[g], base.band[g], base.bands[g])
        g = g[src]
        child = child_path(base.path[g], refracted_branch(band))
        new_band = (base.band[g] == WHITE) & (band != WHITE)
        if new_band.any():
            _split(filters, base.photon[g], path_order(child, base.level[g] + 1), base.level[g] + 1, band, bands,
                   new_band, filt[g])
        w = base.weight[g] * np.abs(filt[g]).max(axis=1)
        # every object of POV-Ray's has an interior: without one given, light goes straight through
        plain = ps.table.interior[owner[g]] < 0
        direction[plain], medium[plain] = d[r][g][plain], base.medium[g][plain]
        tir[plain] = counted[plain] = False
        total[g[counted]] = True
        go = ~tir
        if go.any():
            s = g[go]
            # through the surface: into or out of its interior's media and solid
            media_in = base.media_in[s] ^ ps.table.media_bits[ps.table.interior[owner[s]]]
            solid = _solid_beyond(ps, base.solid[s], owner[s],
                                  _entering(base.medium[s], ps.table.interior[owner[s]], normal[r][s], d[r][s]))
            # (a split photon's later bands: the filter POV-Ray holds by then, known on a second pass)
            tinted = filt[s] * filters.scale(base.photon[s], path_order(child[go], base.level[s] + 1))
            out.append(Legs(p[r][s], direction[go], base_color[s] * tinted * tint[go], base.level[s], w[go],
                            base_depth[s], medium[go], np.zeros(len(s), bool), base.ring[s], media_in, solid,
                            base.photon[s], child[go], band[go], bands[go]))
        if tir.any():
            s = g[tir]
            mirror = L.normalize(reflect(d[r][s], top[s], raw[r][s] if ps.normal_frames else None))
            out.append(Legs(p[r][s], mirror, base_color[s] * tint[tir], base.level[s], w[tir], base_depth[s],
                            base.medium[s], np.zeros(len(s), bool), base.ring[s], base.media_in[s], base.solid[s],
                            base.photon[s], child[tir], band[tir], bands[tir]))
    mirrors = _switch(flags.reflection[owner], light_flags.reflection)
    for layer, (a, refl, lnormal, w, lt) in enumerate(reflected):
        # after total internal reflection, layers with the top layer's normal reflect nothing more
        same = np.all(np.abs(lnormal - top[a]) <= EPSILON, axis=1)
        go = mirrors[a] & refl.any(axis=1) & ~(total[a] & same)
        if not go.any():
            continue
        s = a[go]
        exponent = ps.table.finish[lt[go], FINISH.EXPONENT]
        c = base_color[s]
        c = refl[go] * np.where(exponent[:, None] != 1.0, np.power(c, exponent[:, None]), c)
        mirror = L.normalize(reflect(d[r][s], lnormal[go], raw[r][s] if ps.normal_frames else None))
        out.append(Legs(p[r][s], mirror, c, base.level[s], w[go] * refl[go].max(axis=1), base_depth[s],
                        base.medium[s], np.zeros(len(s), bool), base.ring[s], base.media_in[s], base.solid[s],
                        base.photon[s], child_path(base.path[s], reflected_branch(layer)), base.band[s],
                        base.bands[s]))
    return out


def shoot(ps, settings, targets, flags: TextureFlags, max_level, bailout, spacing) -> tuple[Stored, Stored]:
    """Every light's photons at every target, stored (colours scaled as POV-Ray stores them): (those
    on surfaces, those deposited in media).  Light groups' lights shoot none, and no target that
    takes no global lights is shot at (POV-Ray 3.7's rules: ``targets.py``).

    POV-Ray shoots each light-target combination on one of its threads, each thread drawing from
    its own copy of the random table: povc gives each combination a fresh copy, as POV-Ray does
    when it has at least as many threads as combinations (with fewer, a thread goes on to the next
    combination with its draws so far, in an order that depends on timing)."""
    parts = []
    for light_index, light in enumerate(ps.lights[:len(ps.scene.lights)]):     # the global lights alone
        light_flags = getattr(light, "photons", None) or NO_FLAGS
        for target in targets:
            if not target.global_lights:
                continue
            if not (target.flags.refracts(light_flags) or target.flags.reflects(light_flags)):
                continue
            parts.append(_shoot_at(ps, settings, light_index, light, light_flags, target, flags, max_level,
                                   bailout, spacing, ShootingRandom()))
    if not parts:
        return Stored.empty(), Stored.empty()
    join = lambda some: Stored(*(np.concatenate([getattr(s, f) for s in some]) for f in ("point", "color", "toward")))
    return join([s for s, _ in parts]), join([m for _, m in parts])


def _shoot_at(ps, settings, k, light, light_flags, target: Target, flags, max_level, bailout, spacing, rand):
    """The photons of light ``k`` shot at ``target``, stored: (on surfaces, in media)."""
    start = rand.index
    shot = emitted(light, target, spacing, settings.jitter, rand)
    if not len(shot.d):
        return Stored.empty(), Stored.empty()
    # spotlights' cones and cylinder lights' radii (fading goes by the distance photons travel, when
    # they are stored): a spotlight's by the photon's direction, a cylinder's by where it starts
    spec = ps.light_spec[k:k + 1].copy()
    spec[0, LIGHT.FADES] = 0.0
    from_point = shot.origin if light.parallel else np.broadcast_to(light.location, shot.d.shape)
    att = L.lights_toward(ps.light_positions[k:k + 1], spec, from_point + shot.d)[2][0] * shot.share
    color = np.asarray(light.color, dtype=np.float64)[None, :] * att[:, None]
    rows = np.nonzero(att >= 0.00001)[0]
    start_at, d = shot.origin[rows], shot.d[rows]
    travelled = np.zeros(len(rows))
    if light.projected_through is not None:
        # only photons through the object, each from where it leaves it
        meets, travelled = projected_start(light.projected_through, start_at, d, ps.min_hit)
        rows, travelled = rows[meets], travelled[meets]
        start_at, d = start_at[meets] + travelled[:, None] * d[meets], d[meets]
    n = len(rows)
    # POV-Ray starts each photon in the interiors of the objects holding its start
    media_in = camera_media(ps, start_at, d, ps.object_textures) if ps.table.any_media else np.zeros(n, np.int64)
    solid = camera_solids(ps, start_at, d) if ps.table.any_media else np.zeros(n, np.int64)
    legs = Legs(start_at, d, color[rows], np.zeros(n, np.int64), np.ones(n),
                travelled, np.full(n, -1, np.int64), np.zeros(n, bool), shot.ring[rows], media_in, solid, rows,
                np.zeros(n, np.int64), np.full(n, WHITE, np.int64), np.zeros(n, np.int64))
    thetas, draws, spread = shot.thetas, shot.draws, shot.spread
    rings_hit = np.zeros(len(thetas), bool)
    deposit, filters = MediaDeposit(ps, settings, light, spread), BandFilters()
    stored, depth, photon_ring = trace_photons(ps, legs, target.index, flags, light_flags, max_level, bailout, spread,
                                               rings_hit, deposit, filters)
    scaled = filters.factors()
    if deposit.varying or scaled:
        # what depends on POV-Ray's depth-first order is known now: media whose density varies dim
        # each leg by what its samples find, where the draws put them; split photons' later bands
        # take the filter POV-Ray holds by then.  The same photons are traced again
        rays = ps.rays
        deposit = MediaDeposit(ps, settings, light, spread, known=deposit.dimming() if deposit.varying else None)
        stored, depth, photon_ring = trace_photons(ps, legs, target.index, flags, light_flags, max_level, bailout,
                                                   spread, rings_hit, deposit, BandFilters(known=scaled))
        ps.rays = rays
    # autostop: the first ring past the autostop angle that reached nothing, once some ring did, ends it
    ever = np.cumsum(rings_hit) > 0
    stop = np.nonzero(ever & ~rings_hit & (thetas > settings.autostop * shot.maxtheta))[0]
    last = None
    if len(stop):
        last = stop[0]
        rand.index = (start + int(draws[:last + 1].sum())) % len(rand.table)
        keep = photon_ring <= last
        stored = Stored(stored.point[keep], stored.color[keep], stored.toward[keep])
        depth = depth[keep]
    scale = np.full(len(depth), spread * spread) if light.parallel else spread * spread * (depth * depth)
    if light.fade_power > 0 and abs(light.fade_distance) > EPSILON:
        scale = scale * 2.0 / (1.0 + np.power(depth / light.fade_distance, light.fade_power))
    return Stored(stored.point, stored.color * scale[:, None], stored.toward), Stored(*deposit.stored(last))
