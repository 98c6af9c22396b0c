"""The integrator: every stage of a ray tree runs on a whole batch of rays.

    primary rays -> closest hit -> shading (ambient, lights with shadow rays)
                 -> reflected and transmitted rays (recursively, on the rays that still matter)

Misses are inf; each stage works on the compacted subset of rays it concerns.
Scenes the compiled kernel traces whole go to ``tracer/paths.py`` instead,
tile by tile (``render_tile``).
"""
from __future__ import annotations

import numpy as np

from . import camera_samples
from .backside import back_finish
from .vertex_textures import hit_corners
from . import compiled
from . import lighting as L
from . import fog
from . import rainbow
from . import area_illumination
from . import media as M
from . import alpha
from . import noise
from . import quality
from .compiled.layout import FINISH, LIGHT, NEAREST, NEAREST_IMAGE, NEAREST_REFLECTED
from .hit import Hit
from .normals import perturb
from .paths import trace_rays, trace_tile, untraced_black
from .layers import blocker_filters, entries, scatter
from .patterns.surface import Surface
from .pigments import pigment_colors, sky, texture_ids, transmitted_filter
from .prepared_scene import PreparedScene, TextureTable
from .solids import camera_media, camera_solids
from .fog import BOUND_HUGE
from .grey import GREY
from .tolerances import MAX_DISTANCE
from .uv_coords import hit_uv
from .uv_mapping import UVMappedNormal, NO_SURFACE, uv_points

# a layer's normal is the top layer's (for skipping its mirror after a total internal reflection)
# when no component differs by more than this (POV-Ray's EPSILON)
TIR_NORMAL_EPSILON = 1e-10


def sees_volume(ps: PreparedScene) -> bool:
    """Whether the rays traced now see media, the atmosphere and fog (not radiosity's sample rays
    under ``media off``, POV-Ray's default)."""
    return ps.radiosity is None or ps.radiosity.sees_volume


def trace(ps: PreparedScene, o, d, level: int, weight, transmit=None, medium=None, solid=None,
          reflected=False, media_in=None, distance=None) -> np.ndarray:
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
    """
    n = len(o)
    medium = np.full(n, -1, np.int64) if medium is None else medium
    media_in = np.zeros(n, np.int64) if media_in is None else media_in
    ps.rays += n
    hit = closest_hit(ps, o, d, ps.min_hit, MAX_DISTANCE, reflected)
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
        fogged = _through_atmosphere(ps, o, d, np.where(hit.found, hit.t, BOUND_HUGE), medium, media_in, solid,
                                     transmit if ps.settings.output_alpha else None)
    if fogs:
        # every ray outside solid objects is fogged over the distance it went, after
        # all it saw was added up
        fog_only = _fogger(ps, o, d, np.where(hit.found, hit.t, np.inf), transmit, solid == 0)
    else:
        fog_only = lambda c: c
    fogged = fogged(fog_only) if atmosphere else fog_only
    if ps.rainbows and volume:
        # rainbows change what rays outside solid objects saw, before the atmosphere and the fog
        fogged = rainbow.wrapped(ps.rainbows, d, np.where(hit.found, hit.t, np.inf), solid == 0, fogged)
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
    tex = ps.facing_textures(np.where(hit.texture[rows] < 0, 0, hit.texture[rows]), hit.normal[rows], d)
    ppoint = np.where((hit.texture[rows] < 0)[:, None], p, hit.ppoint[rows])
    uv = hit_uv(ps, hit.leaf[rows], o, d, p, tex)       # (uv_mapping's; None without)
    e = entries(ps, tex, ppoint, Surface(p, raw, d, uv, hit_corners(ps, hit.leaf[rows], o, d, p)),
                _left_normal(ps, raw, uv) if ps.surface_patterns and ps.normal_frames else None)
    r = e.row
    passing = np.zeros(len(r)) if transmit is not None and ps.settings.output_alpha else None
    seen = shade_entries(ps, e, p[r], d[r], raw[r], t[r], medium[rows][r], level, weight[rows][r],
                         solid[rows][r], beyond[r], reflected, media_in[rows][r], None if uv is None else uv[r],
                         transmit=passing)
    color[rows] = scatter(e, seen, len(rows))
    if passing is not None:
        transmit[rows] = scatter(e, passing[:, None], len(rows))[:, 0]
    if ps.table.any_media and volume:
        # rays inside a solid (not hollow) object see no media, as in POV-Ray
        seen = np.where(solid[rows] == 0, media_in[rows], 0)
        kept = transmit[rows] if transmit is not None and ps.settings.output_alpha else None
        color[rows] = seen_through_media(ps, o, d, t, seen, medium[rows], color[rows], kept)
        if kept is not None:
            transmit[rows] = kept
    return fogged(color)


def _through_atmosphere(ps: PreparedScene, o, d, depth, medium, media_in, solid, transmit=None):
    """A function wrapping the fog step ``then`` so that rays' colours (N, 3) are first changed by
    the atmosphere's media over ``depth`` (where rays are outside solid objects); ``transmit``, when
    given, is dimmed by them too (the alpha channel, as POV-Ray's media dim it: by their grey)."""
    rows = np.nonzero(solid == 0)[0]
    lights = [i for i, light in enumerate(ps.lights) if light.media_interaction and not light.shadowless]

    def light_at(j, points, rays):
        return _light_for_media(ps, lights[j], points, medium[rows][rays], media_in[rows][rays])

    def wrap(then):
        def apply(color):
            if len(rows):
                through, added = M.integrate(ps.atmosphere, [ps.lights[i] for i in lights], o[rows], d[rows],
                                             depth[rows], light_at)
                color[rows] = color[rows] * through + added
                if transmit is not None:
                    transmit[rows] *= through @ GREY
            return then(color)
        return apply
    return wrap


def seen_through_media(ps: PreparedScene, o, d, depth, media_in, medium, color, transmit=None) -> np.ndarray:
    """Colours (N, 3) of rays that crossed media (from ``o`` along ``d`` for ``depth``, in the
    interiors whose bits ``media_in`` holds, ``medium`` their refracting interior) before seeing
    ``color``: dimmed by them and lit by what they emit and scatter.  ``transmit`` (N,), when
    given, is dimmed in place by the media's grey (the alpha channel)."""
    out = color.copy()
    lights = [i for i, light in enumerate(ps.lights) if light.media_interaction and not light.shadowless]
    for held in np.unique(media_in[media_in != 0]):
        sel = np.nonzero(media_in == held)[0]

        def light_at(j, points, rays, sel=sel, held=held):
            return _light_for_media(ps, lights[j], points, medium[sel][rays], np.full(len(points), held))
        through, added = M.integrate(ps.table.media_within(held), [ps.lights[i] for i in lights], o[sel], d[sel],
                                     depth[sel], light_at)
        out[sel] = color[sel] * through + added
        if transmit is not None:
            transmit[sel] *= through @ GREY
    return out


def _light_for_media(ps: PreparedScene, k, p, medium, media_in):
    """(unit directions to light k (N, 3), the light reaching points ``p`` in ``medium`` and the
    media ``media_in`` (N, 3), its shadows and the media on the way included), for scattering."""
    towards, dist, attenuation = L.lights_toward(ps.light_positions[k:k + 1], ps.light_spec[k:k + 1], p)
    l, reach, lit = _light_reaching(ps, k, ps.lights[k], p, towards[0], medium, towards[0], dist[0], attenuation[0],
                                    media_in)
    return l, np.where(lit[:, None], reach, 0.0)


def shade_entries(ps: PreparedScene, e, p, d, raw, depth, medium, level, weight, solid, beyond,
                  reflected=False, media_in=None, uv=None, transmit=None) -> np.ndarray:
    """Colours (E, 3) of surface entries (``tracer/layers.py``): their layers lit and composited top
    first, each layer's reflection, and the light through all of them, as POV-Ray 3.7 does.

    Per entry: the point ``p`` hit along unit ``d``, the raw normal facing the ray, the distance
    ``depth`` travelled, the ray's medium, level and weight, the solids it is in and beyond the surface,
    the media it is in, the shape's uv there (uv_mapping's, or None).  ``transmit`` (E,), when
    given, receives the entries' transmittance for the alpha channel (``tracer/alpha.py``): what
    passes through them of what lies beyond.
    """
    media_in = np.zeros(len(p), np.int64) if media_in is None else media_in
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
        lit = shade(ps, p[a], normal, d[a], tex, pigment[:, :3], opacity, medium[a], media_in[a], solid[a])
        if ps.radiosity is not None and ps.radiosity.active:
            lit += radiosity_light(ps, p[a], raw[a], normal, tex, pigment[:, :3], opacity, through[a], weight[a])
        if ps.photon_map is not None:
            # the caustics' light (``tracer/photons/gathering.py``)
            lit += ps.photon_map.light(ps, p[a], normal, raw[a], d[a], tex, pigment[:, :3], opacity)
        color[a] = lit if k == 0 else color[a] + lit * through[a]
        if ps.any_reflection:
            refl, factor = reflectivity(ps, tex, L.dot(normal, -d[a]), medium[a], pigment)
            if ps.table.finish[tex, FINISH.CONSERVE_ENERGY].any():
                conserve = ps.table.finish[tex, FINISH.CONSERVE_ENERGY] != 0
                through[a[conserve]] *= np.minimum(1.0, 1.0 - refl[conserve])
            if deeper and quality.reflects(ps.settings):
                w = weight[a] * trans[a] * factor
                go = np.nonzero((w >= bailout) & refl.any(axis=1))[0]
                if len(go):
                    mirrors.append((a[go], refl[go], normal[go], w[go], tex[go]))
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
                transmit=beyond_t)
            color[g] += light
            if transmit is not None:
                transmit[g] = beyond_t * trans[g]
    for g, refl, normal, w, tex in mirrors:
        # where the light through was totally reflected, POV-Ray skips the layers' own mirrors at the
        # top layer's normal (that reflection is the one already traced)
        keep = ~(totally_reflected[g] & np.all(np.abs(normal - top[g]) <= TIR_NORMAL_EPSILON, axis=1))
        if not keep.all():
            g, refl, normal, w, tex = g[keep], refl[keep], normal[keep], w[keep], tex[keep]
            if not len(g):
                continue
        r = reflect(d[g], normal, raw[g] if ps.normal_frames else None)
        seen = trace(ps, p[g], L.normalize(r), level + 1, w, medium=medium[g], solid=solid[g], reflected=True,
                     media_in=media_in[g])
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


def reflectivity(ps: PreparedScene, tex, cos, medium, pigment):
    """(the colour reflected (N, 3), the reflected ray's weight factor (N,)) at hits of textures
    ``tex`` whose normals make cosine ``cos`` with the reversed rays (``kernels/finish.py``)."""
    tb = ps.table
    hit = tb.interior[tex]
    leaving = (medium >= 0) & (medium == hit)
    ratio = np.where(leaving, 1.0 / tb.iors[hit], tb.iors[hit] / tb.iors[medium])     # index -1: the air
    out = np.empty((len(tex), 4))
    c = np.ascontiguousarray
    compiled.get().reflectivities(c(tb.finish), c(np.broadcast_to(tb.reflection, (len(tb.textures), 3))),
                                  c(tex, dtype=np.int64), c(cos, dtype=float), c(ratio, dtype=float),
                                  c(pigment[:, :3], dtype=float), out)
    return out[:, :3], out[:, 3]


def closest_hit(ps: PreparedScene, o, d, tmin, tmax, reflected=False) -> Hit:
    """The nearest surface along each ray that image rays (or ``reflected`` rays) see: the
    compiled primitives' and the numpy nodes'."""
    general = ps.general_seen[reflected] if ps.hidden else ps.general_root
    if ps.flat is None:
        return general.hit(o, d, tmin, tmax)
    mode = (NEAREST_REFLECTED if reflected else NEAREST_IMAGE) if ps.hidden else NEAREST
    h = ps.flat.hit(o, d, tmin, tmax, mode=mode)
    if general.items:
        # the numpy nodes need only look nearer than what the kernel found
        h.update(np.arange(len(o)), general.hit(o, d, tmin, np.minimum(tmax, h.t)))
    return h


def shadow_hit(ps: PreparedScene, o, d, tmin, tmax) -> Hit:
    """The nearest shadow caster along each ray (for filtering by transparent blockers)."""
    if ps.flat is None:
        return ps.shadow_root.hit(o, d, tmin, tmax)
    h = ps.flat.hit(o, d, tmin, tmax, casters=True)
    if ps.shadow_root.items:
        h.update(np.arange(len(o)), ps.shadow_root.hit(o, d, tmin, np.minimum(tmax, h.t)))
    return h


def shadow_blocked(ps: PreparedScene, o, d, tmin, tmax) -> np.ndarray:
    """Whether any shadow caster lies along each ray in (tmin, tmax)."""
    if ps.flat is None:
        return ps.shadow_root.hit(o, d, tmin, tmax).found
    blocked = ps.flat.blocked(o, d, tmin, tmax)
    if ps.shadow_root.items and not blocked.all():
        rows = np.nonzero(~blocked)[0]
        tmax = np.broadcast_to(np.asarray(tmax, np.float64), (len(o),))
        blocked[rows] = ps.shadow_root.hit(o[rows], d[rows], tmin, tmax[rows]).found
    return blocked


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


def reflect(d, n, raw=None):
    """Mirror directions of ``d`` about normals ``n`` (not normalised).

    With a tilted normal ``n`` and the surface's own ``raw`` normal (both
    facing the ray), a reflection that would go below the surface is fixed
    as POV-Ray does: mirrored about the raw normal instead when the tilted
    normal faces away from the ray, else mirrored once more about the raw normal.
    """
    r = d - 2.0 * L.dot(d, n)[:, None] * n
    if raw is None:
        return r
    below = L.dot(r, raw)
    bad = below < 0.0
    if bad.any():
        b = np.nonzero(bad)[0]
        rb, nb, db, wb = r[b], n[b], d[b], raw[b]
        inside = L.dot(rb, nb) < 0.0
        again = rb - 2.0 * below[b][:, None] * wb
        plain = db - 2.0 * L.dot(db, wb)[:, None] * wb
        r[b] = np.where(inside[:, None], plain, again)
    return r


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


def perturbed_normals(ps: PreparedScene, tex, ppoint, normal, uv=None) -> np.ndarray:
    """Unit normals (N, 3) tilted by the textures' normal patterns (the others as they are); ``uv``
    (N, 2) the shapes' uv there, for uv-mapped normals."""
    out = normal.copy()
    for tid in texture_ids(tex):
        frame = ps.normal_frames.get(int(tid))
        if frame is None:
            continue
        sel = tex == tid
        texture = ps.table.textures[tid]
        pattern = texture.normal
        if isinstance(pattern, UVMappedNormal):
            # at <u, v, 0>, through its own transforms only, uv space standing for world space
            if uv is None:
                raise ValueError(NO_SURFACE)
            inner = pattern.inner
            q = inner.transform.inverse_point(uv_points(uv[sel]))
            chain = inner.transform.then(texture.transform).then(frame) if pattern.framed else inner.transform
            out[sel] = perturb(inner, chain, normal[sel], q, ps.settings.noise_generator)
            continue
        to_texture = pattern.transform.then(texture.transform)
        q = to_texture.inverse_point(ppoint[sel])
        out[sel] = perturb(pattern, to_texture.then(frame), normal[sel], q, ps.settings.noise_generator,
                           None if uv is None else uv[sel])
    return out


def transmitted(ps: PreparedScene, p, d, n, depth, tex, filt, medium, level, weight, solid=None, beyond=None,
                raw=None, reflected=False, media_in=None, transmit=None):
    """Light arriving through the surface at ``p``: refracted (Heckbert's method) or straight on,
    and whether it was totally reflected instead.

    The ray's medium changes as POV-Ray tracks it: from the air into the hit
    object's interior, back out when it hits the interior it is in, or from
    one interior into another.  Total internal reflection sends it back
    unfiltered.  Light that crossed a fading interior is attenuated by the
    distance it travelled inside.  ``transmit`` (N,), when given, receives the transmittance
    the rays carry back (none after total internal reflection) for the alpha channel.
    """
    table = ps.table
    direction, new_medium, leaving, bends, total = refraction(table, d, n, tex, medium)
    ok = bends & ~total
    hit_interior = table.interior[tex]
    # crossing a surface takes the ray into its interior's media, or out of them
    media_in = np.zeros(len(p), np.int64) if media_in is None else media_in
    new_media_in = media_in ^ table.media_bits[hit_interior]
    out = np.zeros((len(p), 3))
    # POV-Ray traces a ray going straight on (no change of index) at its parent's trace level
    for through, next_level in ((ok, level + 1), (~bends, level)):
        if not through.any():
            continue
        r = np.nonzero(through)[0]
        behind = None if transmit is None else np.zeros(len(r))
        out[r] = filt[r] * trace(ps, p[r], direction[r], next_level, weight[r], behind, medium=new_medium[r],
                                 solid=None if beyond is None else beyond[r], reflected=reflected,
                                 media_in=new_media_in[r])
        if transmit is not None:
            transmit[r] = behind
    if total.any():
        r = np.nonzero(total)[0]
        mirror = reflect(d[r], n[r], None if raw is None else raw[r])
        out[r] = trace(ps, p[r], L.normalize(mirror), level + 1, weight[r], medium=medium[r],
                       solid=None if solid is None else solid[r], reflected=True,
                       media_in=media_in[r])
    if table.interiors:
        faded = fade(table, np.where(leaving, medium, -1), depth)
        out *= faded
        if transmit is not None:
            transmit *= np.broadcast_to(faded, out.shape) @ GREY
    return out, total


def refraction(table: TextureTable, d, n, tex, medium):
    """Where rays along unit ``d`` go on through surfaces of textures ``tex`` (``n`` facing them),
    from interior ``medium`` (-1 the air): (directions (N, 3), the interiors beyond, whether the
    rays leave their interior, whether they bend, whether they are totally reflected instead).

    The medium changes as POV-Ray tracks it: from the air into the hit object's interior, back out
    when it hits the interior it is in, or from one interior into another; directions by Heckbert's
    method (rays that do not bend, or are totally reflected, keep ``d``).
    """
    hit_interior = table.interior[tex]
    leaving = (medium >= 0) & (medium == hit_interior)
    new_medium = np.where(leaving, -1, hit_interior)
    iors = table.iors                                            # index -1 is the air
    ratio = iors[medium] / iors[hit_interior]
    ratio = np.where(leaving, iors[hit_interior], ratio)
    direction = d.copy()
    cos = -L.dot(d, n)                       # n faces the incoming ray
    k = 1.0 + ratio * ratio * (cos * cos - 1.0)
    bends = np.abs(ratio - 1.0) >= 1e-10
    total = bends & (k < 0)
    ok = bends & ~total
    direction[ok] = L.normalize(ratio[ok, None] * d[ok]
                                + (ratio[ok] * cos[ok] - np.sqrt(k[ok]))[:, None] * n[ok])
    return direction, new_medium, leaving, bends, total


def fade(table: TextureTable, medium, depth, *, shadow=False):
    """Attenuation (N, 3) of light that travelled ``depth`` through each ray's medium.

    POV-Ray fades seen light whenever fade_distance is set (fade_power 0 still
    halves the fading part), shadow rays only when fade_power is positive; a
    fade_power of 1000 or more means exponential absorption.
    """
    att = np.ones((len(medium), 3))
    for k, interior in enumerate(table.interiors):
        sel = (medium == k)
        if abs(interior.fade_distance) <= 1e-10 or not sel.any():
            continue
        if shadow and interior.fade_power <= 0:
            continue
        x = depth[sel] / interior.fade_distance
        if interior.fade_power >= 1000:
            att[sel] = np.exp(-(1.0 - interior.fade_color) * x[:, None])
        else:
            a = 1.0 + np.power(x, interior.fade_power)
            att[sel] = interior.fade_color + (1.0 - interior.fade_color) / a[:, None]
    return att


def shadow_filter(ps: PreparedScene, p, l, dist, medium=None, media_in=None, atmosphere=False, fogged=False,
                  solid=None, photons=None):
    """Light (N, 3) reaching points ``p`` from a light along unit ``l`` at ``dist``.

    Opaque blockers stop it; transparent ones filter it, and the shadow ray
    goes on from each blocker to the light (fading through the interiors it
    crosses, as the light does, and dimmed by their media; by the atmosphere's
    too where ``atmosphere``, and by the fog where ``fogged``: the light's media_attenuation).
    ``photons``: (per texture id, whether a blocker stops the light because photons bring it instead,
    per ray, whether its lit surface collects photons), as POV-Ray (targets refracting the light's
    photons), or None.
    """
    n = len(p)
    light = np.ones((n, 3))

    # how many solid objects the shadow ray is in, starting in its eye ray's: no fog or atmosphere there.
    # Shadow hits carry no normals: a solid surface met again (a bit per texture, modulo 62) is left;
    # met first, it is left while the ray is in some solid, else entered (as POV-Ray's list of interiors)
    solid = np.zeros(n, np.int64) if solid is None else solid.copy()
    entered = np.zeros(n, np.int64)

    def dim(sel, depth):
        # the atmosphere's media, then the fog, over a stretch of the shadow rays (POV-Ray's ComputeShadowMedia)
        outside = solid[sel] == 0
        sel, depth = sel[outside], depth[outside]
        if atmosphere and len(sel):
            light[sel] *= _atmosphere_on_shadow_rays(ps, origin[sel], l[sel], depth)
        if fogged and len(sel):
            light[sel] *= fog.kept_and_added(ps.fogs, origin[sel], l[sel], depth, ps.settings.noise_generator)[0]

    origin = p.copy()
    remaining = dist.copy()
    # a shadow ray starts in the interiors its eye ray was in
    inside = np.full(n, -1, np.int64) if medium is None else medium.copy()
    held = np.zeros(n, np.int64) if media_in is None else media_in.copy()      # and its media
    rows = np.arange(n)
    while len(rows):
        ps.rays += len(rows)
        tol = ps.shadow_tolerance
        if not ps.any_transparency:
            blocked = shadow_blocked(ps, origin[rows], l[rows], tol, remaining[rows] - tol)
            light[rows[blocked]] = 0.0
            free = rows[~blocked]
            dim(free, remaining[free])
            break
        block = shadow_hit(ps, origin[rows], l[rows], tol, remaining[rows] - tol)
        hit = block.found
        free = rows[~hit]
        dim(free, remaining[free])          # the stretch to the light (and to each blocker below)
        rows, block_t = rows[hit], block.t[hit]
        if not len(rows) or not ps.any_transparency:
            light[rows] = 0.0
            break
        tex = np.where(block.texture[hit] < 0, 0, block.texture[hit])
        q = origin[rows] + block_t[:, None] * l[rows]
        ppoint = np.where((block.texture[hit] < 0)[:, None], q, block.ppoint[hit])
        surface = None
        if ps.surface_patterns or ps.any_caustics or ps.any_interior_texture:
            raw = blocker_normals(ps, origin[rows], l[rows], block_t, block.normal[hit])
            tex = ps.facing_textures(tex, raw, l[rows])
            # POV-Ray turns the blocker's normal to face the shadow ray, as an eye ray's
            surface = Surface(q, L.face_forward(L.normalize(raw), l[rows]), l[rows],
                              hit_uv(ps, block.leaf[hit], origin[rows], l[rows], q, tex),
                              hit_corners(ps, block.leaf[hit], origin[rows], l[rows], q))
        caustics = _caustics(ps, tex, surface) if ps.any_caustics else None
        kept, opaque = blocker_filters(ps, tex, ppoint, surface if ps.surface_patterns else None, caustics)
        if photons is not None:
            stop = photons[0][tex] & photons[1][rows]
            kept, opaque = np.where(stop[:, None], 0.0, kept), opaque | stop
        light[rows] *= kept
        if ps.table.interiors:
            hit_interior = ps.table.interior[tex]
            leaving = (inside[rows] >= 0) & (inside[rows] == hit_interior)
            light[rows] *= fade(ps.table, np.where(leaving, inside[rows], -1), block_t, shadow=True)
            if ps.table.any_media and sees_volume(ps):
                light[rows] *= _media_on_shadow_rays(ps, origin[rows], l[rows], block_t, held[rows])
                held[rows] ^= ps.table.media_bits[hit_interior]
            inside[rows] = np.where(leaving, -1, hit_interior)
        dim(rows[~opaque], block_t[~opaque])         # POV-Ray leaves a shadow alone
        if atmosphere or fogged:
            bit = np.where(ps.solid[tex], np.left_shift(1, tex % 62), 0)
            again = (entered[rows] & bit) != 0
            leave = (bit != 0) & (again | (solid[rows] > 0))
            solid[rows] += np.where(leave, -1, np.where(bit != 0, 1, 0))
            entered[rows] = np.where(leave, entered[rows] & ~bit, entered[rows] | bit)
        rows = rows[~opaque]
        origin[rows] = q[~opaque]
        remaining[rows] -= block_t[~opaque]
    return light


def _caustics(ps: PreparedScene, tex, surface: Surface):
    """POV-Ray's faked caustics of blockers of textures ``tex`` met as ``surface`` says: each layer
    multiplies the light passing by 1 + |cos| ** caustics between its normal (tilted by its normal
    pattern) and the shadow ray, where the object's interior has caustics."""
    power = ps.caustics[tex]

    def factor(layer_tex, points, hits):
        normal = perturbed_normals(ps, layer_tex, points, surface.normal[hits],
                                   None if surface.uv is None else surface.uv[hits]) if ps.normal_frames \
            else surface.normal[hits]
        c = power[hits]
        return np.where(c != 0, 1.0 + np.abs(L.dot(normal, surface.direction[hits])) ** c, 1.0)
    return factor


def blocker_normals(ps: PreparedScene, o, d, t, normal) -> np.ndarray:
    """The raw normals (N, 3) of the blockers shadow rays (unit ``d``) meet at ``t`` (for slope, aoi,
    caustics and interior_texture): the kernel finds shadow casters without their normals, so those
    are found again, by the nearest hit around ``t``."""
    normal = normal.copy()
    missing = np.nonzero(~normal.any(axis=1))[0]
    if len(missing) and ps.flat is not None:
        tol = ps.shadow_tolerance
        again = ps.flat.hit(o[missing], d[missing], t[missing] - tol, t[missing] + tol)
        normal[missing[again.found]] = again.normal[again.found]
    return normal


def _atmosphere_on_shadow_rays(ps: PreparedScene, o, d, depth) -> np.ndarray:
    """What (N, 3) the atmosphere's media let through along shadow rays over ``depth``."""
    if not len(o):
        return np.ones((0, 3))
    return M.integrate(ps.atmosphere, [], o, d, depth, None, shadow=True)[0]


def _media_on_shadow_rays(ps: PreparedScene, o, d, depth, media_in) -> np.ndarray:
    """What (N, 3) the media shadow rays are in (bits ``media_in``) let through over ``depth``."""
    out = np.ones((len(o), 3))
    for held in np.unique(media_in[media_in != 0]):
        sel = np.nonzero(media_in == held)[0]
        out[sel] = M.integrate(ps.table.media_within(held), [], o[sel], d[sel], depth[sel], None, shadow=True)[0]
    return out


def area_shadow_filter(ps: PreparedScene, k, p, light, medium=None, media_in=None, atmosphere=False, fogged=False,
                       solid=None, collects=None, projector=None, shadows=True):
    """The light (N, 3) of area light ``k`` reaching points ``p`` through the shadows of its grid,
    ``light`` (N, 3) being what arrives unshadowed: the kernels' rounds (``area_lights.py``: the
    regions' new corners, then which regions split), each round's shadow rays traced by
    ``shadow_filter``.  ``projector``: the light's projected_through object, which each grid
    point's ray must pass through (shadows sought short of it, as for a point light); ``shadows``
    False (a shadowless light): that test alone."""
    kernels = compiled.get()
    spec, positions = ps.light_spec, np.ascontiguousarray(ps.light_positions, np.float64)
    n = len(p)
    size = int(spec[k, LIGHT.SIZE1]) * int(spec[k, LIGHT.SIZE2])
    points, light = np.ascontiguousarray(p, np.float64), np.ascontiguousarray(light, np.float64)
    task_point, task_light = np.arange(n, dtype=np.int64), np.full(n, k, np.int64)
    start, known, gval = np.empty(n + 1, np.int64), np.empty(n * size, np.int64), np.zeros((n * size, 3))
    random, regions, axes = np.empty(n, np.int64), np.empty((n, 6), np.int64), np.empty((n, 6))
    kernels.area_tasks(task_point, task_light, n, points, positions, spec, start, known, random, regions, axes)
    out, asked, parts, live = np.zeros((n, 3)), np.zeros(1, np.int64), np.zeros(1, np.int64), n
    while live:
        s_o, s_d, s_left = np.empty((4 * live, 3)), np.empty((4 * live, 3)), np.empty(4 * live)
        s_sample, s_task = np.empty(4 * live, np.int64), np.empty(4 * live, np.int64)
        kernels.area_requests(regions, live, known, start, task_point, task_light, axes, random, points, positions,
                              spec, float(ps.shadow_tolerance), s_o, s_d, s_left, s_sample, s_task, asked)
        m = int(asked[0])
        if ps.lights[k].parallel:
            # parallel and cylinder lights: each grid point's rays are parallel to its own axis
            s_d[:m], s_left[:m] = L.parallel_grid_rays(s_o[:m], s_d[:m], s_left[:m], ps.lights[k].point_at)
        go, left = np.arange(m), s_left[:m]
        if projector is not None:
            passes, reach = L.through_projector(projector, s_o[:m], s_d[:m], left, ps.min_hit)
            go, left = np.nonzero(passes)[0], reach + ps.shadow_tolerance
        tasks = s_task[:m][go]
        passed = np.zeros((m, 3))
        passed[go] = 1.0 if not shadows else shadow_filter(
            ps, s_o[go], s_d[go], left[go], None if medium is None else medium[tasks],
            None if media_in is None else media_in[tasks], atmosphere, fogged, None if solid is None else solid[tasks],
            None if collects is None else (ps.photon_shadows[k], collects[tasks]))
        split = np.empty((4 * live, 6), np.int64)
        kernels.area_regions(regions, live, known, start, task_light, light, spec, m, s_sample, s_task,
                             np.ascontiguousarray(passed), gval, out, split, parts)
        regions, live = split[:parts[0]].copy(), int(parts[0])
    return out


def _plain_lights_reaching(ps: PreparedScene, p, n, l, dist, shines):
    """``_light_reaching`` for every light at once, when all are plain point lights and every
    blocker is opaque (``l``, ``dist``: the directions to them and distances, L x N; ``shines``:
    which lights may light each hit, L x N): (directions (L, N, 3), light arriving (L, N, 3), lit (L, N))."""
    lit = (np.einsum("ij,lij->li", n, l) >= L.HORIZON) & shines
    casting = lit & ps.light_casts_shadows[:, None] & (dist > 2.0 * ps.shadow_tolerance)
    k, rows = np.nonzero(casting)
    if len(rows):
        # one batch of shadow rays for all the lights
        ps.rays += len(rows)
        tol = ps.shadow_tolerance
        blocked = shadow_blocked(ps, p[rows], l[k, rows], tol, dist[k, rows] - tol)
        lit[k[blocked], rows[blocked]] = False
    return l, np.broadcast_to(ps.light_colors[:, None, :], l.shape), lit


def _light_reaching(ps: PreparedScene, k, light, p, n, medium, l, dist, attenuation, media_in=None, solid=None,
                    collects=None, shines=True):
    """(unit directions to ``light`` (the scene's light k), the light arriving (N, 3), where it
    arrives at all), given the directions ``l`` to it, the distances and its attenuation
    (``lighting.lights_toward``); ``collects`` (N,): whether the lit surfaces collect photons
    (``shadow_filter``), None without photons; ``shines`` (N,): whether the light may light each
    hit at all (a light group's), so that no shadow ray is traced for the others."""
    # full area lighting needs the point to face one of the grid's points, not the centre, and
    # attenuates by each of those points (``area_illumination.spread``), not here
    full = area_illumination.full_area(ps, k)
    lit = ((L.dot(n, l) >= L.HORIZON) | full) & shines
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
    phong, phong_size = tb.phong[tex], tb.phong_size[tex]
    specular, roughness = tb.specular[tex], tb.roughness[tex]
    if ps.radiosity is not None and ps.radiosity.sampling:
        phong, specular = np.zeros_like(phong), np.zeros_like(specular)     # radiosity's rays see no highlights
    if not ps.lights:
        return color
    _add_lights(ps, p, n, d, tex, body, pigment, tb.finish[tex], (diffuse, brilliance, phong, phong_size, specular,
                roughness), medium, media_in, solid, color)
    back = np.nonzero(tb.diffuse_back[tex])[0]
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


def _add_lights(ps: PreparedScene, p, n, d, tex, body, pigment, finish, terms, medium, media_in, solid, color):
    """Add to ``color`` (N, 3) the light sources' light diffused and reflected by hits at ``p`` with unit
    normals ``n`` (the lights the normals face, unshadowed), with ``finish`` rows and ``terms`` (diffuse,
    brilliance, phong, phong_size, specular, roughness per hit)."""
    tb = ps.table
    towards, dist, attenuation = L.lights_toward(ps.light_positions, ps.light_spec, p)
    # light_group: the lights that shine on each texture (all of them without groups)
    shines = np.ones((len(ps.lights), len(p)), bool) if ps.light_mask is None else ps.light_mask[tex].T
    if ps.plain_opaque_lights:
        l, reach, lit = _plain_lights_reaching(ps, p, n, towards, dist, shines)
    else:
        l, reach, lit = (np.stack(x) for x in zip(*(
            _light_reaching(ps, k, light, p, n, medium, towards[k], dist[k], attenuation[k], media_in, solid,
                            None if ps.photon_shadows is None else ps.photon_collect[tex], shines[k])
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


def radiosity_light(ps: PreparedScene, p, raw, normal, tex, pigment, opacity, through, weight) -> np.ndarray:
    """The light (N, 3) a layer (textures ``tex``, pigments, opacities; ``through``: what the layers
    above let through) diffuses from radiosity's ambient at hits ``p`` of rays of ``weight``; none where
    that could change the ray by less than adc_bailout, as POV-Ray skips it."""
    rad = ps.radiosity
    if rad.trace is None:
        rad.trace = trace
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


def trace_pixels(ps: PreparedScene, width: int, height: int, px, py) -> np.ndarray:
    """Colour and transmittance (N, 4) through image points (px, py) in pixel units."""
    camera = ps.scene.camera
    if camera.samples_in_numpy:
        return camera_samples.pixel_colors(camera, width, height, px, py, lambda o, d: trace_camera_rays(ps, o, d),
                                           int(ps.settings.noise_generator) & 3)
    o, d, traced = camera.rays_through(width, height, px, py)
    return untraced_black(trace_camera_rays(ps, o, d), traced)


def trace_camera_rays(ps: PreparedScene, o, d) -> np.ndarray:
    """Colour and transmittance (N, 4) seen along camera rays from ``o`` with unit directions ``d``."""
    if ps.path_tables is not None:
        return trace_rays(ps, o, d)
    out = np.empty((len(o), 4))
    solid = camera_solids(ps, o, d) if ps.fogs or ps.any_media or ps.rainbows else None
    held = camera_media(ps, o, d, ps.object_textures) if ps.table.any_media else None
    out[:, :3] = trace(ps, o, d, 1, np.ones(len(o)), out[:, 3], solid=solid, media_in=held)
    return out


def render_tile(ps: PreparedScene, width: int, height: int, tile) -> np.ndarray:
    """Colour and transmittance (rows, columns, 4) of a tile: its pixels' row and column numbers."""
    rows, cols = tile
    if ps.path_tables is not None and not ps.scene.camera.samples_in_numpy:
        return trace_tile(ps, width, height, tile)
    px, py = np.meshgrid(cols.astype(float), rows.astype(float))
    c = trace_pixels(ps, width, height, px.ravel(), py.ravel())
    return c.reshape(len(rows), len(cols), 4)
