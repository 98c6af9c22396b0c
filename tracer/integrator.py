"""The integrator: every stage of a ray tree runs on a whole batch of rays.

    primary rays -> closest hit -> shading (ambient, lights with shadow rays)
                 -> reflected and transmitted rays (recursively, on the rays that still matter)

Misses are inf; each stage works on the compacted subset of rays it concerns.
Scenes the compiled kernel traces whole go to ``tracer/paths.py`` instead,
tile by tile (``render_tile``).  The stages' parts live beside it: the lights'
light at hits (``light_reaching``), shadow rays (``shadow_rays``), refraction and
fading (``interior_optics``), tilted normals and mirror directions (``shading_normals``).
"""
from __future__ import annotations

import numpy as np

from . import camera_samples
from . import dispersion
from .vertex_textures import hit_corners
from . import compiled
from . import lighting as L
from . import fog
from . import rainbow
from . import ray_order
from . import media as M
from . import alpha
from . import quality
from .compiled.layout import FINISH, NEAREST, NEAREST_IMAGE, NEAREST_REFLECTED
from .hit import Hit
from .paths import trace_rays, trace_tile, untraced_black
from .interior_optics import fade, passing_share, refraction, relative_ior
from .layers import entries, scatter
from .light_group import media_shines
from .light_reaching import light_reaching, shade
from .patterns.surface import Surface
from .pigments import pigment_colors, sky, transmitted_filter
from .prepared_scene import PreparedScene
from .shading_normals import perturbed_normals, reflect
from .shadow_rays import sees_volume
from .solids import camera_media, camera_solids
from .subsurface.transport import scattered_light
from .fog import BOUND_HUGE
from .grey import GREY
from .tolerances import MAX_DISTANCE
from .uv_coords import hit_uv

# a layer's normal is the top layer's (for skipping its mirror after a total internal reflection)
# when no component differs by more than this (POV-Ray's EPSILON)
TIR_NORMAL_EPSILON = 1e-10


def trace(ps: PreparedScene, o, d, level: int, weight, transmit=None, medium=None, solid=None,
          reflected=False, media_in=None, distance=None, inside=None, reach=None, order=None) -> np.ndarray:
    """Colours (N, 3) seen along rays with unit directions ``d``.

    ``transmit``, when given, receives each ray's transmittance (the
    background's where the ray escapes): antialiasing compares it too.
    ``medium`` is the interior each ray travels through (-1: the air).
    ``solid`` counts the solid (not hollow) objects each ray is inside: fog
    acts only on rays outside them all, as in POV-Ray.  ``reflected``: the rays were
    mirrored on the way (``tracer/visibility.py``: they no longer see no_reflection objects).
    ``media_in`` holds, as bits (``TextureTable.media_bits``), the interiors with media each
    ray is in: several at once where such objects overlap, as POV-Ray keeps them.
    ``distance``, when given, receives how far each ray went to its hit (inf: none), for radiosity.
    ``inside``: where light passes through surfaces, each ray's list of interiors
    (``ps.interior_lists``' codes; none: the air), whose innermost is its medium.
    ``reach``: the farthest a surface is looked for (a mesh camera's maximum distance; None: as far
    as any ray), which is then how far an escaping ray went for the fog, media and rainbows, as in POV-Ray.
    ``order``: where the rays stand in POV-Ray's order of the pixels' ray trees (``tracer/ray_order.py``), or None.
    """
    n = len(o)
    if ps.interior_lists is not None:
        inside = np.zeros(n, np.int64) if inside is None else inside
        medium = ps.interior_lists.innermost(inside)
    medium = np.full(n, -1, np.int64) if medium is None else medium
    # what shadow rays start in: the rays' lists of interiors, else their one medium (``shadow_filter``)
    shadow_start = medium if inside is None else inside
    media_in = np.zeros(n, np.int64) if media_in is None else media_in
    ps.rays += n
    hit = closest_hit(ps, o, d, ps.min_hit, MAX_DISTANCE if reach is None else reach, reflected)
    escaped = np.inf if reach is None else reach          # how far a ray that hits nothing went
    if distance is not None:
        distance[:] = np.where(hit.found, hit.t, np.inf)
    if ps.settings.output_alpha:
        color, behind = alpha.escaped(ps, d, ~hit.found, reflected)
        if transmit is not None:
            transmit[:] = np.where(hit.found, 0.0, behind)
    else:
        color = sky(ps, d, ~hit.found)
        if transmit is not None:
            transmit[:] = np.where(hit.found, 0.0, ps.background_transmit)
    rows = np.nonzero(hit.found)[0]
    solid = np.zeros(n, np.int64) if solid is None else solid
    volume = sees_volume(ps)
    atmosphere, fogs = ps.atmosphere and volume, ps.fogs and volume
    if atmosphere:
        # the atmosphere's media act on every ray outside solid objects (before any fog), as in POV-Ray
        fogged = _through_atmosphere(ps, o, d, np.where(hit.found, hit.t, min(escaped, BOUND_HUGE)), shadow_start,
                                     media_in, solid, transmit if ps.settings.output_alpha else None,
                                     ends=np.where(hit.found, np.maximum(hit.texture, 0), -1))
    if fogs:
        # every ray outside solid objects is fogged over the distance it went, after
        # all it saw was added up
        fog_only = _fogger(ps, o, d, np.where(hit.found, hit.t, escaped), transmit, solid == 0)
    else:
        fog_only = lambda c: c
    fogged = fogged(fog_only) if atmosphere else fog_only
    if ps.rainbows and volume:
        # rainbows change what rays outside solid objects saw, before the atmosphere and the fog
        fogged = rainbow.wrapped(ps.rainbows, d, np.where(hit.found, hit.t, escaped), solid == 0, fogged)
    if len(rows) == 0:
        return fogged(color)
    o, d = o[rows], d[rows]
    t = hit.t[rows]
    p = o + t[:, None] * d
    if ps.fogs or ps.any_media or ps.rainbows:
        # crossing a solid object's surface: into it where the surface faces the ray
        into = np.where(L.dot(hit.normal[rows], d) < 0, 1, -1)
        tex_solid = ps.solid[np.where(hit.texture[rows] < 0, 0, hit.texture[rows])]
        beyond = np.maximum(solid[rows] + np.where(tex_solid, into, 0), 0)
    else:
        beyond = solid[rows]
    # the raw normal, facing the ray (normal patterns tilt it layer by layer)
    raw = L.face_forward(L.normalize(hit.normal[rows]), d)
    tex = ps.facing_textures(np.where(hit.texture[rows] < 0, 0, hit.texture[rows]), hit.normal[rows], d,
                              hit.leaf[rows])
    ppoint = np.where((hit.texture[rows] < 0)[:, None], p, hit.ppoint[rows])
    uv = hit_uv(ps, hit.leaf[rows], o, d, p, tex)       # (uv_mapping's; None without)
    e = entries(ps, tex, ppoint, Surface(p, raw, d, uv, hit_corners(ps, hit.leaf[rows], o, d, p)),
                _left_normal(ps, raw, uv) if ps.surface_patterns and ps.normal_frames else None)
    r = e.row
    passing = np.zeros(len(r)) if transmit is not None and ps.settings.output_alpha else None
    seen = shade_entries(ps, e, p[r], d[r], raw[r], t[r], medium[rows][r], level, weight[rows][r],
                         solid[rows][r], beyond[r], reflected, media_in[rows][r], None if uv is None else uv[r],
                         transmit=passing, inside=None if inside is None else inside[rows][r],
                         order=ray_order.rows(ray_order.rows(order, rows), r))
    color[rows] = scatter(e, seen, len(rows))
    if passing is not None:
        transmit[rows] = scatter(e, passing[:, None], len(rows))[:, 0]
    if ps.table.any_media and volume:
        # rays inside a solid (not hollow) object see no media, as in POV-Ray
        seen = np.where(solid[rows] == 0, media_in[rows], 0)
        kept = transmit[rows] if transmit is not None and ps.settings.output_alpha else None
        color[rows] = seen_through_media(ps, o, d, t, seen, shadow_start[rows], color[rows], kept,
                                         ends=np.maximum(hit.texture[rows], 0))
        if kept is not None:
            transmit[rows] = kept
    return fogged(color)


def _through_atmosphere(ps: PreparedScene, o, d, depth, medium, media_in, solid, transmit=None, ends=None):
    """A function wrapping the fog step ``then`` so that rays' colours (N, 3) are first changed by
    the atmosphere's media over ``depth`` (where rays are outside solid objects); ``transmit``, when
    given, is dimmed by them too (the alpha channel, as POV-Ray's media dim it: by their grey).
    ``ends``: the texture id each ray ends on (-1: none), for light groups' lights."""
    rows = np.nonzero(solid == 0)[0]
    lights = M.interacting(ps.lights)

    collects = M.collect_photons(ps.atmosphere)

    def light_at(j, points, rays):
        return _light_for_media(ps, lights[j], points, medium[rows][rays], media_in[rows][rays], collects)

    def wrap(then):
        def apply(color):
            if len(rows):
                shines = None if ends is None else media_shines(ps, lights, ends[rows])
                through, added = M.integrate(ps.atmosphere, [ps.lights[i] for i in lights], o[rows], d[rows],
                                             depth[rows], light_at, shines=shines, gather=ps.media_photon_map)
                color[rows] = color[rows] * through + added
                if transmit is not None:
                    transmit[rows] *= through @ GREY
            return then(color)
        return apply
    return wrap


def seen_through_media(ps: PreparedScene, o, d, depth, media_in, medium, color, transmit=None,
                       ends=None) -> np.ndarray:
    """Colours (N, 3) of rays that crossed media (from ``o`` along ``d`` for ``depth``, in the
    interiors whose bits ``media_in`` holds, ``medium`` their refracting interior) before seeing
    ``color``: dimmed by them and lit by what they emit and scatter.  ``transmit`` (N,), when
    given, is dimmed in place by the media's grey (the alpha channel).  ``ends``: the texture id
    each ray ends on, for light groups' lights."""
    out = color.copy()
    lights = M.interacting(ps.lights)
    for held in np.unique(media_in[media_in != 0]):
        sel = np.nonzero(media_in == held)[0]

        def light_at(j, points, rays, sel=sel, held=held):
            return _light_for_media(ps, lights[j], points, medium[sel][rays], np.full(len(points), held),
                                    M.collect_photons(ps.table.media_within(held)))
        shines = None if ends is None else media_shines(ps, lights, ends[sel])
        through, added = M.integrate(ps.table.media_within(held), [ps.lights[i] for i in lights], o[sel], d[sel],
                                     depth[sel], light_at, shines=shines, gather=ps.media_photon_map)
        out[sel] = color[sel] * through + added
        if transmit is not None:
            transmit[sel] *= through @ GREY
    return out


def _light_for_media(ps: PreparedScene, k, p, medium, media_in, collects=False):
    """(unit directions to light k (N, 3), the light reaching points ``p`` in ``medium`` and the
    media ``media_in`` (N, 3), its shadows and the media on the way included), for scattering;
    ``collects``: whether the media collect photons (then, as on surfaces, photon targets
    refracting the light's photons shadow it fully)."""
    towards, dist, attenuation = L.lights_toward(ps.light_positions[k:k + 1], ps.light_spec[k:k + 1], p)
    held = None if ps.photon_shadows is None else np.full(len(p), collects)
    l, reach, lit = light_reaching(ps, k, ps.lights[k], p, towards[0], medium, towards[0], dist[0], attenuation[0],
                                   media_in, collects=held)
    return l, np.where(lit[:, None], reach, 0.0)


def shade_entries(ps: PreparedScene, e, p, d, raw, depth, medium, level, weight, solid, beyond,
                  reflected=False, media_in=None, uv=None, transmit=None, inside=None, order=None) -> np.ndarray:
    """Colours (E, 3) of surface entries (``tracer/layers.py``): their layers lit and composited top
    first, each layer's reflection, and the light through all of them, as POV-Ray 3.7 does.

    Per entry: the point ``p`` hit along unit ``d``, the raw normal facing the ray, the distance
    ``depth`` travelled, the ray's medium, level and weight, the solids it is in and beyond the surface,
    the media it is in, the shape's uv there (uv_mapping's, or None).  ``transmit`` (E,), when
    given, receives the entries' transmittance for the alpha channel (``tracer/alpha.py``): what
    passes through them of what lies beyond.  ``inside``: the rays' lists of interiors, ``order`` their
    place in POV-Ray's order of ray trees (``trace``).
    """
    media_in = np.zeros(len(p), np.int64) if media_in is None else media_in
    part = lambda rows: None if inside is None else inside[rows]
    count, bailout = len(p), ps.settings.adc_bailout
    color = np.zeros((count, 3))
    through = np.ones((count, 3))           # what the layers so far let through
    trans = np.ones(count)                  # its brightness, at most 1
    top = raw
    mirrors = []
    deeper = level < ps.settings.max_trace_level
    plain_colour = quality.full_ambient(ps.settings)
    # the normal POV-Ray's intersection holds (layers.Entries.normal): a layer without a normal
    # pattern shows its pigment the one the layers and textures shaded before it left
    held = None if e.normal is None else e.normal.copy()
    tilting = np.array(sorted(ps.normal_frames), np.int64)
    for k in range(e.layers.shape[1]):
        a = np.nonzero((e.layers[:, k] >= 0) & (trans > bailout))[0]
        if not len(a):
            break
        tex = e.layers[a, k]
        layer_uv = None if uv is None else uv[a]
        normal = perturbed_normals(ps, tex, e.point[a], raw[a], layer_uv) if ps.normal_frames else raw[a]
        # the layer's pigment sees its own normal (POV-Ray tilts it first)
        seen = normal
        if held is not None:
            seen = np.where(np.isin(tex, tilting)[:, None], normal, held[a])
            held[a] = seen
        pigment = pigment_colors(ps, tex, e.point[a], Surface(p[a], seen, d[a], layer_uv))
        if k == 0:
            top = normal
        if plain_colour:
            # +Q0, +Q1: the layer's own colour, unlit and opaque, replaces what the layers above gave
            color[a] = pigment[:, :3]
            through[a] *= transmitted_filter(pigment)
            trans[a] = np.minimum(1.0, np.abs(through[a] @ GREY))
            continue
        opacity = layer_opacities(ps, pigment)
        lit = shade(ps, p[a], normal, d[a], tex, pigment[:, :3], opacity, medium[a] if inside is None else inside[a],
                    media_in[a], solid[a])
        if ps.subsurface is not None and not (ps.radiosity is not None and ps.radiosity.sampling):
            # light scattered below the surface (tracer/subsurface; radiosity's rays see none, as POV-Ray's)
            s = np.nonzero(ps.subsurface.textures[tex])[0]
            if len(s):
                rows = a[s]
                lit[s] += scattered_light(ps, closest_hit, trace, p[rows], d[rows], raw[rows], tex[s], pigment[s, :3],
                                          medium[rows], part(rows), level,
                                          None if order is None else (order[0][rows], k))
        if ps.radiosity is not None and ps.radiosity.active:
            lit += radiosity_light(ps, p[a], raw[a], normal, tex, pigment[:, :3], opacity, through[a], weight[a])
        if ps.photon_map is not None:
            # the caustics' light (``tracer/photons/gathering.py``)
            lit += ps.photon_map.light(ps, p[a], normal, raw[a], d[a], tex, pigment[:, :3], opacity)
        color[a] = lit if k == 0 else color[a] + lit * through[a]
        if ps.any_reflection:
            refl, factor = reflectivity(ps, tex, L.dot(normal, -d[a]), medium[a], pigment, part(a))
            if ps.table.finish[tex, FINISH.CONSERVE_ENERGY].any():
                conserve = ps.table.finish[tex, FINISH.CONSERVE_ENERGY] != 0
                through[a[conserve]] *= np.minimum(1.0, 1.0 - refl[conserve])
            if deeper and quality.reflects(ps.settings):
                w = weight[a] * trans[a] * factor
                go = np.nonzero((w >= bailout) & refl.any(axis=1))[0]
                if len(go):
                    mirrors.append((a[go], refl[go], normal[go], w[go], tex[go], k))
        through[a] *= transmitted_filter(pigment)
        trans[a] = np.minimum(1.0, np.abs(through[a] @ GREY))
    totally_reflected = np.zeros(count, dtype=bool)
    if ps.any_transparency and deeper and quality.refracts(ps.settings):
        # light passing through: filtered by every layer, refracted by the interior at the top layer's normal
        w = weight * np.abs(through).max(axis=1)
        go = (trans > bailout) & (w >= bailout)
        if go.any():
            g = np.nonzero(go)[0]
            beyond_t = None if transmit is None else np.zeros(len(g))
            light, totally_reflected[g] = transmitted(
                ps, p[g], d[g], top[g], depth[g], e.owner[g], through[g], medium[g], level, w[g], solid[g],
                beyond[g], raw=raw[g] if ps.normal_frames else None, reflected=reflected, media_in=media_in[g],
                transmit=beyond_t, inside=part(g), order=ray_order.child(order, g, ray_order.THROUGH))
            color[g] += light
            if transmit is not None:
                transmit[g] = beyond_t * trans[g]
    for g, refl, normal, w, tex, k in mirrors:
        # where the light through was totally reflected, POV-Ray skips the layers' own mirrors at the
        # top layer's normal (that reflection is the one already traced)
        keep = ~(totally_reflected[g] & np.all(np.abs(normal - top[g]) <= TIR_NORMAL_EPSILON, axis=1))
        if not keep.all():
            g, refl, normal, w, tex = g[keep], refl[keep], normal[keep], w[keep], tex[keep]
            if not len(g):
                continue
        r = reflect(d[g], normal, raw[g] if ps.normal_frames else None)
        seen = trace(ps, p[g], L.normalize(r), level + 1, w, medium=medium[g], solid=solid[g], reflected=True,
                     media_in=media_in[g], inside=part(g), order=ray_order.child(order, g, ray_order.MIRROR + k))
        exponent = ps.table.finish[tex, FINISH.EXPONENT]
        if np.any(exponent != 1.0):
            seen = np.power(seen, exponent[:, None])       # POV-Ray's reflection exponent
        color[g] += refl * seen
    return color


def layer_opacities(ps: PreparedScene, pigment) -> np.ndarray:
    """How much of each layer's own colour shows (the kernels' ``layer_opacity``; (N, 5) pigments)."""
    out = np.empty(len(pigment))
    compiled.get().layer_opacities(np.ascontiguousarray(pigment[:, :5], dtype=np.float64),
                                   int(ps.settings.language_version < 3.7), out)
    return out


def reflectivity(ps: PreparedScene, tex, cos, medium, pigment, inside=None):
    """(the colour reflected (N, 3), the reflected ray's weight factor (N,)) at hits of textures
    ``tex`` whose normals make cosine ``cos`` with the reversed rays (``kernels/finish.py``), from
    the rays' lists of interiors ``inside`` (else from their one ``medium``)."""
    tb = ps.table
    ratio = relative_ior(ps, tex, medium, inside)
    out = np.empty((len(tex), 4))
    c = np.ascontiguousarray
    compiled.get().reflectivities(c(tb.finish), c(np.broadcast_to(tb.reflection, (len(tb.textures), 3))),
                                  c(tex, dtype=np.int64), c(cos, dtype=float), c(ratio, dtype=float),
                                  c(pigment[:, :3], dtype=float), out)
    return out[:, :3], out[:, 3]


def closest_hit(ps: PreparedScene, o, d, tmin, tmax, reflected=False) -> Hit:
    """The nearest surface along each ray that image rays (or ``reflected`` rays) see: the
    compiled primitives' and the numpy nodes'."""
    # radiosity's sample rays do not see no_radiosity objects (tracer/no_radiosity.py)
    seen = ps.radiosity_seen if ps.radiosity_seen is not None and ps.radiosity.sampling else ps
    general = seen.general_seen[reflected] if ps.hidden else seen.general_root
    if seen.flat is None:
        return general.hit(o, d, tmin, tmax)
    mode = (NEAREST_REFLECTED if reflected else NEAREST_IMAGE) if ps.hidden else NEAREST
    h = seen.flat.hit(o, d, tmin, tmax, mode=mode)
    if general.items:
        # the numpy nodes need only look nearer than what the kernel found
        h.update(np.arange(len(o)), general.hit(o, d, tmin, np.minimum(tmax, h.t)))
    return h


def _fogger(ps: PreparedScene, o, d, depth, transmit, outside):
    """A function fogging rays' colours (N, 3) over ``depth``, where ``outside`` solids."""
    if outside.all():
        return lambda c: fog.apply(ps.fogs, o, d, depth, c, transmit, ps.settings.noise_generator)
    rows = np.nonzero(outside)[0]

    def fogged(c):
        if len(rows):
            part = None if transmit is None else transmit[rows]
            c[rows] = fog.apply(ps.fogs, o[rows], d[rows], depth[rows], c[rows], part,
                                ps.settings.noise_generator)
            if transmit is not None:
                transmit[rows] = part
        return c
    return fogged


def _left_normal(ps: PreparedScene, raw, uv):
    """``layers.entries``' ``left_normal`` for hits with raw normals ``raw`` (and ``uv``): the normal
    a stack of layers leaves on POV-Ray's intersection, its last layer's with a normal pattern
    (Perturb_Normal keeps each result there), None when none has one."""
    def left(ids, rows, points):
        tilted = [tid for tid in ids if tid in ps.normal_frames]       # (a stack's layer ids, top first)
        if not tilted:
            return None
        return perturbed_normals(ps, np.full(len(rows), tilted[-1]), points, raw[rows],
                                 None if uv is None else uv[rows])
    return left


def transmitted(ps: PreparedScene, p, d, n, depth, tex, filt, medium, level, weight, solid=None, beyond=None,
                raw=None, reflected=False, media_in=None, transmit=None, inside=None, order=None):
    """Light arriving through the surface at ``p``: refracted (Heckbert's method) or straight on,
    and whether it was totally reflected instead.

    The ray's medium changes as POV-Ray tracks it: from the air into the hit
    object's interior, back out when it hits the interior it is in, or from
    one interior into another.  Total internal reflection sends it back
    unfiltered.  Light that crossed a fading interior is attenuated by the
    distance it travelled inside.  ``transmit`` (N,), when given, receives the transmittance
    the rays carry back (none after total internal reflection) for the alpha channel.
    ``inside``: the rays' lists of interiors, POV-Ray's rules deciding what is entered and left
    (``tracer/interior_list.py``); the solids beyond are then those of the lists beyond.  ``order``:
    the place in POV-Ray's order of ray trees of the rays sent on (``tracer/ray_order.py``), or None.
    """
    table = ps.table
    crossing = new_inside = None
    if inside is not None:
        lists = ps.interior_lists
        new_inside, ratio, held = lists.crossing(inside, tex)
        crossing = (ratio, held, lists.innermost(new_inside))
        if beyond is not None:
            beyond = lists.solid_count(new_inside)
    # dispersive crossings: (the ratio of dispersions, the bands a split takes), None without
    spectral = dispersion.surface_dispersion(ps, tex, medium, inside)
    direction, new_medium, leaving, bends, total = refraction(table, d, n, tex, medium, crossing,
                                                              None if spectral is None else spectral[0])
    split = np.zeros(len(p), bool) if spectral is None else dispersion.split_rows(spectral[0])
    ok = bends & ~total & ~split
    hit_interior = table.interior[tex]
    # crossing a surface takes the ray into its interior's media, or out of them
    media_in = np.zeros(len(p), np.int64) if media_in is None else media_in
    new_media_in = media_in ^ table.media_bits[hit_interior]
    out = np.zeros((len(p), 3))
    # POV-Ray traces a ray going straight on (no change of index) at its parent's trace level
    for through, next_level in ((ok, level + 1), (~bends & ~split, level)):
        if not through.any():
            continue
        r = np.nonzero(through)[0]
        behind = None if transmit is None else np.zeros(len(r))
        out[r] = filt[r] * trace(ps, p[r], direction[r], next_level, weight[r], behind, medium=new_medium[r],
                                 solid=None if beyond is None else beyond[r], reflected=reflected,
                                 media_in=new_media_in[r], inside=None if new_inside is None else new_inside[r],
                                 order=ray_order.rows(order, r))
        if transmit is not None:
            transmit[r] = behind
    total &= ~split
    if total.any():
        r = np.nonzero(total)[0]
        mirror = reflect(d[r], n[r], None if raw is None else raw[r])
        out[r] = trace(ps, p[r], L.normalize(mirror), level + 1, weight[r], medium=medium[r],
                       solid=None if solid is None else solid[r], reflected=True,
                       media_in=media_in[r], inside=None if inside is None else inside[r], order=ray_order.rows(order, r))
    if table.interiors:
        faded = fade(table, np.where(leaving, hit_interior, -1), depth)     # through the interior left
        out *= faded
        if transmit is not None:
            transmit *= np.broadcast_to(faded, out.shape) @ GREY
    if split.any():
        r = np.nonzero(split)[0]
        out[r] = filt[r] * _dispersed(ps, r, spectral[1][r], p, d, n, depth, tex, medium, level, weight, solid,
                                      beyond, raw, reflected, media_in, inside)
        if transmit is not None:
            transmit[r] = 0.0               # (POV-Ray's sum of the bands keeps no transmittance)
    share = passing_share(table, hit_interior)          # (a finish's old refraction amount)
    if share is not None:
        out *= share[:, None]
        if transmit is not None:
            transmit *= share
    return out, total


def _dispersed(ps: PreparedScene, r, bands, p, d, n, depth, tex, medium, level, weight, solid, beyond, raw,
               reflected, media_in, inside):
    """What rays ``r`` see through a dispersive surface, unfiltered: each band of the spectrum
    refracted and traced on alone (``transmitted`` under ``dispersion.monochromatic``: a band
    totally reflected brings its mirror's light), tinted by its hue, averaged over the bands."""
    out = np.zeros((len(r), 3))
    pick = lambda a, rows: None if a is None else a[rows]
    for count in np.unique(bands):
        rows = r[bands == count]
        seen = np.zeros((len(rows), 3))
        for band in range(int(count)):
            with dispersion.monochromatic(band, int(count)):
                light, _ = transmitted(ps, p[rows], d[rows], n[rows], depth[rows], tex[rows], np.ones((len(rows), 3)),
                                       medium[rows], level, weight[rows], pick(solid, rows), pick(beyond, rows),
                                       raw=pick(raw, rows), reflected=reflected, media_in=pick(media_in, rows),
                                       inside=pick(inside, rows))
            seen += light * dispersion.band_hue(band, int(count))
        out[bands == count] = seen / count
    return out


def radiosity_light(ps: PreparedScene, p, raw, normal, tex, pigment, opacity, through, weight) -> np.ndarray:
    """The light (N, 3) a layer (textures ``tex``, pigments, opacities; ``through``: what the layers
    above let through) diffuses from radiosity's ambient at hits ``p`` of rays of ``weight``; none where
    that could change the ray by less than adc_bailout, as POV-Ray skips it."""
    rad = ps.radiosity
    if rad.trace is None:
        rad.trace, rad.closest_hit = trace, closest_hit
    diffuse = ps.table.diffuse[tex] * opacity
    most = ((through * pigment) @ GREY) * diffuse
    out = np.zeros((len(p), 3))
    go = np.nonzero(most > ps.settings.adc_bailout)[0]
    if len(go):
        light = rad.ambient(ps, p[go], raw[go], normal[go], weight[go] * most[go])
        out[go] = pigment[go] * light * diffuse[go, None]
    # backside illumination: the ambient behind the surface, gathered with both normals turned (POV-Ray's)
    back = ps.table.diffuse_back[tex] * opacity
    most = ((through * pigment) @ GREY) * back
    go = np.nonzero(most > ps.settings.adc_bailout)[0]
    if len(go):
        light = rad.ambient(ps, p[go], -raw[go], -normal[go], weight[go] * most[go])
        out[go] += pigment[go] * light * back[go, None]
    return out


def trace_pixels(ps: PreparedScene, width: int, height: int, px, py, ordered=False) -> np.ndarray:
    """Colour and transmittance (N, 4) through image points (px, py) in pixel units; ``ordered``: the
    points are in POV-Ray's order, their ray trees' place in it is followed (``tracer/ray_order.py``)."""
    camera = ps.scene.camera
    if camera.samples_in_numpy:
        return camera_samples.pixel_colors(camera, width, height, px, py, lambda o, d: trace_camera_rays(ps, o, d),
                                           int(ps.settings.noise_generator) & 3)
    o, d, traced = camera.rays_through(width, height, px, py)
    return untraced_black(trace_camera_rays(ps, o, d, ray_order.camera(len(o)) if ordered else None), traced)


def trace_camera_rays(ps: PreparedScene, o, d, order=None) -> np.ndarray:
    """Colour and transmittance (N, 4) seen along camera rays from ``o`` with unit directions ``d``
    (``order``: their place in POV-Ray's order, ``trace``'s)."""
    if ps.path_tables is not None:
        return trace_rays(ps, o, d)
    out = np.empty((len(o), 4))
    solid = camera_solids(ps, o, d) if ps.fogs or ps.any_media or ps.rainbows else None
    held = camera_media(ps, o, d, ps.object_textures) if ps.table.any_media else None
    # camera rays start in the interiors of the objects holding the camera, as POV-Ray's do
    inside = None if ps.interior_lists is None else ps.interior_lists.starting(ps.scene, o, d)
    reach = ps.scene.camera.mesh.reach if ps.scene.camera.mesh is not None else None
    out[:, :3] = trace(ps, o, d, 1, np.ones(len(o)), out[:, 3], solid=solid, media_in=held, inside=inside,
                       reach=reach, order=order)
    return out


def render_tile(ps: PreparedScene, width: int, height: int, tile) -> np.ndarray:
    """Colour and transmittance (rows, columns, 4) of a tile: its pixels' row and column numbers."""
    rows, cols = tile
    if ps.path_tables is not None and not ps.scene.camera.samples_in_numpy:
        return trace_tile(ps, width, height, tile)
    px, py = np.meshgrid(cols.astype(float), rows.astype(float))
    px, py = px.ravel(), py.ravel()
    st = ps.subsurface
    if st is not None and st.plans_tiles(ps):
        # subsurface light draws its numbers in POV-Ray's order of the pixels' ray trees: the tile is
        # traced once to learn where its shadings stand in it, then again to shade them
        rays = ps.rays
        st.count_tile()
        trace_pixels(ps, width, height, px, py, ordered=True)
        ps.rays = rays
        st.replay_tile()
        try:
            c = trace_pixels(ps, width, height, px, py, ordered=True)
        finally:
            st.end_tile()
    else:
        c = trace_pixels(ps, width, height, px, py)
    return c.reshape(len(rows), len(cols), 4)
