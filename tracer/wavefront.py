"""The wavefront renderer: every stage runs on a whole batch of rays.

    primary rays -> closest hit -> shading (ambient, lights with shadow rays)
                 -> reflected rays (recursively, on the rays that still matter)

Misses are inf; each stage works on the compacted subset of rays it concerns.
"""
from __future__ import annotations

import os
import time
from dataclasses import dataclass

import numpy as np

from . import compiled
from . import lighting as L
from . import fog
from .csg import Union
from .flat import FlatPrimitives, split_flat
from .hit import Hit
from .memory import keep_freed_memory
from .node import Node
from .pigments import pigment_colors, sky, texture_ids, transmitted_filter
from .scene import Scene
from .solids import camera_solids, solid_textures
from .tolerances import MAX_DISTANCE, MIN_HIT_DISTANCE, SHADOW_TOLERANCE, scene_scale
# Pixels per side of the square batches of primary rays: big batches spend
# less time per numpy call, small ones cull a crowded scene's hierarchy better.
TILE_SIZE = 128
CROWDED_TILE_SIZE = 64
CROWDED = 100          # top-level objects


@dataclass
class TextureTable:
    """Texture parameters as arrays indexed by texture id, for gathering per hit."""
    textures: list
    ambient: np.ndarray
    emission: np.ndarray
    diffuse: np.ndarray
    brilliance: np.ndarray
    phong: np.ndarray
    phong_size: np.ndarray
    specular: np.ndarray
    roughness: np.ndarray
    metallic: np.ndarray
    reflection: np.ndarray
    interior: np.ndarray       # index into ``interiors``, -1 for none
    interiors: list

    @classmethod
    def build(cls, textures):
        f = [t.finish for t in textures]
        col = lambda name: np.array([getattr(x, name) for x in f], dtype=np.float64)
        interiors, index = [], []
        for t in textures:
            if t.interior is None:
                index.append(-1)
                continue
            if not any(t.interior is i for i in interiors):
                interiors.append(t.interior)
            index.append(next(k for k, i in enumerate(interiors) if i is t.interior))
        return cls(textures, col("ambient"), col("emission"), col("diffuse"), col("brilliance"),
                   col("phong"), col("phong_size"), col("specular"), col("roughness"),
                   col("metallic"), col("reflection"), np.array(index, dtype=np.int64), interiors)


class PreparedScene:
    """A scene made ready to trace: texture ids assigned, the object tree bounded."""

    def __init__(self, scene: Scene):
        self.scene = scene
        textures = [scene.default_texture]
        seen = set()
        nodes = []

        def visit(node: Node):
            if id(node) in seen:
                return
            seen.add(id(node))
            nodes.append(node)
            if node.texture is not None:
                node.texture_id = len(textures)
                textures.append(node.texture)
            for child in node.children():
                visit(child)

        for obj in scene.objects:
            visit(obj)
        self.nodes = nodes
        self.table = TextureTable.build(textures)
        self.root = Union(scene.objects)
        # plain primitives go to the compiled kernel (when built); the rest stay numpy nodes
        from . import noise
        noise.settings.generator = int(scene.settings.noise_generator)
        self.flat, general = None, scene.objects
        kernels = compiled.load()
        if kernels is not None:
            rows, rest = split_flat(scene.objects)
            if rows:
                self.flat, general = FlatPrimitives(rows, kernels), rest
        self.general_root = Union(general)
        self.shadow_root = Union([o for o in general if not o.no_shadow])
        self.scale = scene_scale([o.bounds() for o in scene.objects])
        self.min_hit = MIN_HIT_DISTANCE * self.scale
        self.shadow_tolerance = SHADOW_TOLERANCE * self.scale
        self.lights = scene.lights
        # plain point lights over opaque pigments: shaded all at once (``_plain_lights_reaching``);
        # highlights from every light but the shadowless
        self.light_positions = np.array([li.location for li in self.lights], dtype=np.float64).reshape(-1, 3)
        self.light_colors = np.array([li.color for li in self.lights], dtype=np.float64).reshape(-1, 3)
        self.light_casts_shadows = np.array([not li.shadowless for li in self.lights], dtype=bool)
        self.light_highlights = self.light_casts_shadows.astype(np.int64)
        self.settings = scene.settings
        self.fogs = [f for f in getattr(scene, "fogs", []) if abs(f.distance) > 1e-10]
        if self.fogs:
            self.solid, self.solid_objects = solid_textures(scene.objects, len(textures))
        bg = np.asarray(scene.background, dtype=np.float64).ravel()
        # without an alpha channel, a background's transmit only darkens it
        self.background_transmit = bg[4] if bg.size >= 5 else 0.0
        self.background = bg[:3] * (1.0 - self.background_transmit)
        self.any_reflection = bool(np.any(self.table.reflection > 0))
        self.any_transparency = any(t.pigment.may_be_transparent for t in textures)
        self.plain_opaque_lights = not self.any_transparency and all(li.plain for li in self.lights)
        # normal patterns: texture id -> transform from the frame of its points to world space
        self.normal_frames = {}
        if any(t.normal is not None for t in textures):
            from .normals import normal_frames
            frames = normal_frames(scene.objects)
            for node in nodes:
                if node.texture_id >= 0 and node.texture is not None and node.texture.normal is not None:
                    self.normal_frames[node.texture_id] = frames[id(node)]
            if scene.default_texture.normal is not None:
                from .transform import IDENTITY
                self.normal_frames[0] = IDENTITY
        self.rays = 0
        self.isosurfaces = [n for n in self.nodes if type(n).__name__ == "Isosurface"]
        for iso in self.isosurfaces:
            iso.gradient_found = 0.0
        # scenes the kernel can trace whole (``tracer/paths.py``)
        from . import paths
        self.path_tables = paths.PathTables(self) if paths.supports(self) else None

    def report_slopes(self):
        """Hand the steepest slopes the kernel's isosurface searches met to the isosurfaces."""
        if self.flat is not None:
            self.flat.report_slopes()


def trace(ps: PreparedScene, o, d, level: int, weight, transmit=None, medium=None, solid=None) -> np.ndarray:
    """Colours (N, 3) seen along rays with unit directions ``d``.

    ``transmit``, when given, receives each ray's transmittance (the
    background's where the ray escapes): antialiasing compares it too.
    ``medium`` is the interior each ray travels through (-1: the air).
    ``solid`` counts the solid (not hollow) objects each ray is inside: fog
    acts only on rays outside them all, as in POV-Ray.
    """
    n = len(o)
    medium = np.full(n, -1, np.int64) if medium is None else medium
    ps.rays += n
    hit = closest_hit(ps, o, d, ps.min_hit, MAX_DISTANCE)
    color = sky(ps, d, ~hit.found)
    if transmit is not None:
        transmit[:] = np.where(hit.found, 0.0, ps.background_transmit)
    rows = np.nonzero(hit.found)[0]
    solid = np.zeros(n, np.int64) if solid is None else solid
    if ps.fogs:
        # every ray outside solid objects is fogged over the distance it went, after
        # all it saw was added up
        fogged = _fogger(ps, o, d, np.where(hit.found, hit.t, np.inf), transmit, solid == 0)
    else:
        fogged = lambda c: c
    if len(rows) == 0:
        return fogged(color)
    o, d = o[rows], d[rows]
    t = hit.t[rows]
    p = o + t[:, None] * d
    if ps.fogs:
        # crossing a solid object's surface: into it where the surface faces the ray
        into = np.where(L.dot(hit.normal[rows], d) < 0, 1, -1)
        tex_solid = ps.solid[np.where(hit.texture[rows] < 0, 0, hit.texture[rows])]
        beyond = np.maximum(solid[rows] + np.where(tex_solid, into, 0), 0)
    else:
        beyond = solid[rows]
    normal = L.face_forward(L.normalize(hit.normal[rows]), d)
    tex = np.where(hit.texture[rows] < 0, 0, hit.texture[rows])
    ppoint = np.where((hit.texture[rows] < 0)[:, None], p, hit.ppoint[rows])
    pigment = pigment_colors(ps, tex, ppoint)
    # the raw normal (facing the ray) and the one normal patterns tilt, used for shading
    raw = normal
    if ps.normal_frames:
        normal = perturbed_normals(ps, tex, ppoint, raw)
    color[rows] = shade(ps, p, normal, d, tex, pigment[:, :3], 1.0 - pigment[:, 3] - pigment[:, 4],
                        medium[rows])
    if ps.any_transparency and level < ps.settings.max_trace_level:
        # light passing through: filtered by the pigment, refracted by the interior
        filt = transmitted_filter(pigment)
        w = weight[rows] * np.abs(filt).max(axis=1)
        go = (np.minimum(1.0, np.abs(filt @ GREY)) > ps.settings.adc_bailout) & (w >= ps.settings.adc_bailout)
        if go.any():
            g = np.nonzero(go)[0]
            color[rows[g]] += transmitted(ps, p[g], d[g], normal[g], t[g], tex[g], filt[g],
                                          medium[rows[g]], level, w[g], solid[rows[g]], beyond[g],
                                          raw=raw[g] if ps.normal_frames else None)
    if ps.any_reflection and level < ps.settings.max_trace_level:
        refl = ps.table.reflection[tex]
        w = weight[rows] * refl.max(axis=1)
        go = w >= ps.settings.adc_bailout
        if go.any():
            g = np.nonzero(go)[0]
            r = reflect(d[g], normal[g], raw[g] if ps.normal_frames else None)
            seen = trace(ps, p[g], L.normalize(r), level + 1, w[g], medium=medium[rows[g]],
                         solid=solid[rows[g]])
            color[rows[g]] += refl[g] * seen
    return fogged(color)


def closest_hit(ps: PreparedScene, o, d, tmin, tmax) -> Hit:
    """The nearest surface along each ray: the compiled primitives' and the numpy nodes'."""
    if ps.flat is None:
        return ps.general_root.hit(o, d, tmin, tmax)
    h = ps.flat.hit(o, d, tmin, tmax)
    if ps.general_root.items:
        # the numpy nodes need only look nearer than what the kernel found
        h.update(np.arange(len(o)), ps.general_root.hit(o, d, tmin, np.minimum(tmax, h.t)))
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


def perturbed_normals(ps: PreparedScene, tex, ppoint, normal) -> np.ndarray:
    """Unit normals (N, 3) tilted by the textures' normal patterns (the others as they are)."""
    from .normals import perturb
    out = normal.copy()
    for tid in texture_ids(tex):
        frame = ps.normal_frames.get(int(tid))
        if frame is None:
            continue
        sel = tex == tid
        texture = ps.table.textures[tid]
        pattern = texture.normal
        to_texture = pattern.transform.then(texture.transform)
        q = to_texture.inverse_point(ppoint[sel])
        out[sel] = perturb(pattern, to_texture.then(frame), normal[sel], q, ps.settings.noise_generator)
    return out


def transmitted(ps: PreparedScene, p, d, n, depth, tex, filt, medium, level, weight, solid=None, beyond=None,
                raw=None):
    """Light arriving through the surface at ``p``: refracted (Heckbert's method) or straight on.

    The ray's medium changes as POV-Ray tracks it: from the air into the hit
    object's interior, back out when it hits the interior it is in, or from
    one interior into another.  Total internal reflection sends it back
    unfiltered.  Light that crossed a fading interior is attenuated by the
    distance it travelled inside.
    """
    table = ps.table
    hit_interior = table.interior[tex]
    leaving = (medium >= 0) & (medium == hit_interior)
    new_medium = np.where(leaving, -1, hit_interior)
    iors = np.array([i.ior for i in table.interiors] + [1.0])     # index -1 is the air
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
    out = np.zeros((len(p), 3))
    through = ~total
    if through.any():
        r = np.nonzero(through)[0]
        out[r] = filt[r] * trace(ps, p[r], direction[r], level + 1, weight[r], medium=new_medium[r],
                                 solid=None if beyond is None else beyond[r])
    if total.any():
        r = np.nonzero(total)[0]
        mirror = reflect(d[r], n[r], None if raw is None else raw[r])
        out[r] = trace(ps, p[r], L.normalize(mirror), level + 1, weight[r], medium=medium[r],
                       solid=None if solid is None else solid[r])
    if table.interiors:
        out *= fade(table, np.where(leaving, medium, -1), depth)
    return out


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


# POV-Ray's weights for the brightness of a colour.
GREY = np.array([0.297, 0.589, 0.114])


def shadow_filter(ps: PreparedScene, p, l, dist, medium=None):
    """Light (N, 3) reaching points ``p`` from a light along unit ``l`` at ``dist``.

    Opaque blockers stop it; transparent ones filter it, and the shadow ray
    goes on from each blocker to the light (fading through the interiors it
    crosses, as the light does).
    """
    n = len(p)
    light = np.ones((n, 3))
    origin = p.copy()
    remaining = dist.copy()
    # a shadow ray starts in the interiors its eye ray was in
    inside = np.full(n, -1, np.int64) if medium is None else medium.copy()
    rows = np.arange(n)
    while len(rows):
        ps.rays += len(rows)
        tol = ps.shadow_tolerance
        if not ps.any_transparency:
            light[rows[shadow_blocked(ps, origin[rows], l[rows], tol, remaining[rows] - tol)]] = 0.0
            break
        block = shadow_hit(ps, origin[rows], l[rows], tol, remaining[rows] - tol)
        hit = block.found
        rows, block_t = rows[hit], block.t[hit]
        if not len(rows) or not ps.any_transparency:
            light[rows] = 0.0
            break
        tex = np.where(block.texture[hit] < 0, 0, block.texture[hit])
        q = origin[rows] + block_t[:, None] * l[rows]
        ppoint = np.where((block.texture[hit] < 0)[:, None], q, block.ppoint[hit])
        pig = pigment_colors(ps, tex, ppoint)
        opaque = np.abs(pig[:, 3]) + np.abs(pig[:, 4]) < ps.settings.adc_bailout
        light[rows] *= np.where(opaque[:, None], 0.0, transmitted_filter(pig))
        if ps.table.interiors:
            hit_interior = ps.table.interior[tex]
            leaving = (inside[rows] >= 0) & (inside[rows] == hit_interior)
            light[rows] *= fade(ps.table, np.where(leaving, inside[rows], -1), block_t, shadow=True)
            inside[rows] = np.where(leaving, -1, hit_interior)
        rows = rows[~opaque]
        origin[rows] = q[~opaque]
        remaining[rows] -= block_t[~opaque]
    return light


def _plain_lights_reaching(ps: PreparedScene, p, n):
    """``_light_reaching`` for every light at once, when all are plain point lights and
    every blocker is opaque: (directions (L, N, 3), light arriving (L, N, 3), lit (L, N))."""
    to_light = ps.light_positions[:, None, :] - p[None, :, :]
    dist = np.sqrt(np.einsum("lij,lij->li", to_light, to_light))
    l = to_light / np.where(dist > 0, dist, 1.0)[..., None]
    lit = np.einsum("ij,lij->li", n, l) >= L.HORIZON
    casting = lit & ps.light_casts_shadows[:, None] & (dist > 2.0 * ps.shadow_tolerance)
    k, rows = np.nonzero(casting)
    if len(rows):
        # one batch of shadow rays for all the lights
        ps.rays += len(rows)
        tol = ps.shadow_tolerance
        blocked = shadow_blocked(ps, p[rows], l[k, rows], tol, dist[k, rows] - tol)
        lit[k[blocked], rows[blocked]] = False
    return l, np.broadcast_to(ps.light_colors[:, None, :], l.shape), lit


def _light_reaching(ps: PreparedScene, light, p, n, medium):
    """(unit directions to ``light``, the light arriving (N, 3), where it arrives at all)."""
    l, dist = L.light_rays(light, p)
    lit = L.dot(n, l) >= L.HORIZON
    reach = np.broadcast_to(light.color, (len(p), 3))
    if not light.plain:
        # spotlights' cones, cylinder lights' beams, fading: points they leave dark are skipped
        reach = reach * L.light_attenuation(light, p, l, dist)[:, None]
        lit &= (np.abs(reach) >= L.HORIZON).any(axis=1)
    reach = np.array(reach, dtype=np.float64)          # a copy to write shadows into
    if not light.shadowless and lit.any():
        # nothing can block a light closer than twice the tolerance (or behind a parallel light)
        rows = np.nonzero(lit & (dist > 2.0 * ps.shadow_tolerance))[0]
        passed = shadow_filter(ps, p[rows], l[rows], dist[rows], None if medium is None else medium[rows])
        reach[rows] = reach[rows] * passed
        lit[rows[~passed.any(axis=1)]] = False
    return l, reach, lit


def shade(ps: PreparedScene, p, n, d, tex, pigment, opacity, medium=None) -> np.ndarray:
    """Local illumination of hits at ``p`` with unit normals ``n`` facing the rays ``d``."""
    tb = ps.table
    # ambient, emission and diffuse scale with opacity (1 - filter - transmit); highlights do not
    body = pigment * opacity[:, None]
    color = body * (tb.ambient[tex] * ps.settings.ambient_light + tb.emission[tex])
    diffuse, brilliance = tb.diffuse[tex], tb.brilliance[tex]
    phong, phong_size = tb.phong[tex], tb.phong_size[tex]
    specular, roughness = tb.specular[tex], tb.roughness[tex]
    kernels = compiled.load()
    if kernels is not None and ps.lights:
        if ps.plain_opaque_lights:
            l, reach, lit = _plain_lights_reaching(ps, p, n)
        else:
            l, reach, lit = (np.stack(x) for x in zip(*(_light_reaching(ps, light, p, n, medium)
                                                       for light in ps.lights)))
        c = np.ascontiguousarray        # the kernels read their arrays in C order, unchecked
        kernels.illuminate(c(n), c(d), body, c(pigment), diffuse, brilliance, phong, phong_size, specular,
                           roughness, tb.metallic[tex], c(l), c(reach), c(lit, dtype=np.int64),
                           ps.light_highlights, color)
        return color
    seen = [(light, *_light_reaching(ps, light, p, n, medium)) for light in ps.lights]
    view = -d
    reflected = d - 2.0 * L.dot(d, n)[:, None] * n
    for light, l, reach, lit in seen:
        if not lit.any():
            continue
        r = np.nonzero(lit)[0]
        nl, ll = n[r], l[r]
        k_diffuse = L.diffuse_term(nl, ll, diffuse[r], brilliance[r])
        color[r] += reach[r] * body[r] * k_diffuse[:, None]
        if light.shadowless:
            continue
        k_high = (L.phong_term(reflected[r], ll, phong[r], phong_size[r])
                  + L.specular_term(nl, ll, view[r], specular[r], roughness[r]))
        tint = L.highlight_tint(nl, ll, pigment[r], tb.metallic[tex[r]])
        color[r] += reach[r] * tint * k_high[:, None]
    return color


def trace_pixels(ps: PreparedScene, width: int, height: int, px, py) -> np.ndarray:
    """Colour and transmittance (N, 4) through image points (px, py) in pixel units."""
    o, d = ps.scene.camera.rays_through(width, height, px, py)
    d = L.normalize(d)
    if ps.path_tables is not None:
        from .paths import trace_rays
        return trace_rays(ps, o, d)
    out = np.empty((len(o), 4))
    solid = camera_solids(ps, o, d) if ps.fogs else None
    out[:, :3] = trace(ps, o, d, 1, np.ones(len(o)), out[:, 3], solid=solid)
    return out


def _render_tile(ps: PreparedScene, width: int, height: int, tile) -> np.ndarray:
    rows, cols = tile
    if ps.path_tables is not None:
        from .paths import trace_tile
        return trace_tile(ps, width, height, tile)
    px, py = np.meshgrid(cols.astype(float), rows.astype(float))
    c = trace_pixels(ps, width, height, px.ravel(), py.ravel())
    return c.reshape(len(rows), len(cols), 4)


def _place(image, tile, block) -> int:
    rows, cols = tile
    image[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1] = block
    return block.shape[0] * block.shape[1]


class TileQueue:
    """Tile numbers in a pipe, each claimed by whichever process reads it first.

    Reads of a few bytes from a pipe are atomic, so forked workers share the
    queue without a lock, and a worker that drew cheap tiles simply takes more.
    """
    SIZE = 4

    def __init__(self, count: int):
        self.read_fd, write_fd = os.pipe()
        data = b"".join(k.to_bytes(self.SIZE, "little") for k in range(count))
        if len(data) > 65536:                  # more than a pipe holds by default
            import fcntl
            fcntl.fcntl(write_fd, fcntl.F_SETPIPE_SZ, len(data))
        os.write(write_fd, data)               # all of it at once: no reader is waiting yet
        os.close(write_fd)

    def claimed(self):
        """The tile numbers this process claims, until none is left."""
        while True:
            data = os.read(self.read_fd, self.SIZE)
            if len(data) < self.SIZE:
                return
            yield int.from_bytes(data, "little")

    def close(self):
        os.close(self.read_fd)


class TileStream:
    """A forked worker's finished tiles, coming back through a pipe while the parent renders.

    Each tile is a record: its number and size (two int64), then its pixels
    (rows, columns, 4 float64); a last record numbered -1 carries the
    worker's statistics (pickled).  A pipe costs a copy of the pixels, but
    memory shared with children is mapped in 4 KiB pages one fault at a time
    (shared memory gets no huge pages here), which costs more.
    """
    HEADER = 16

    def __init__(self, read_fd: int, pid: int):
        self.fd, self.pid = read_fd, pid
        os.set_blocking(read_fd, False)
        self.pending = bytearray()
        self.result = None

    def drain(self, image, jobs, block: bool = False) -> int:
        """Place the tiles that have arrived (all of them, to the end, when ``block``); pixels placed."""
        placed = 0
        if self.fd is None:                    # the stream has ended already
            return placed
        os.set_blocking(self.fd, not block)
        while True:
            try:
                data = os.read(self.fd, 1 << 20)
            except BlockingIOError:            # nothing more for now
                return placed
            if not data:                       # the end of the stream
                os.close(self.fd)
                self.fd = None
                if self.result is None:
                    os.waitpid(self.pid, 0)
                    raise RuntimeError("a render worker died")
                return placed
            self.pending += data
            placed += self._place_complete(image, jobs)

    def _place_complete(self, image, jobs) -> int:
        placed, at = 0, 0
        with memoryview(self.pending) as view:
            while len(view) - at >= self.HEADER:
                k, size = (int(v) for v in np.frombuffer(view, dtype=np.int64, count=2, offset=at))
                if len(view) - at - self.HEADER < size:
                    break
                with view[at + self.HEADER:at + self.HEADER + size] as body:
                    if k < 0:
                        import pickle
                        self.result = pickle.loads(body)
                    else:
                        rows, cols = jobs[k]
                        tile = np.frombuffer(body, dtype=np.float64).reshape(len(rows), len(cols), 4)
                        placed += _place(image, jobs[k], tile)
                        del tile
                at += self.HEADER + size
        del self.pending[:at]
        return placed


def _widen(fd: int):
    """Let the pipe hold as much as the system allows (a few tiles), so a worker rarely waits for
    the parent to take them."""
    import fcntl
    try:
        with open("/proc/sys/fs/pipe-max-size") as f:
            most = int(f.read())
        fcntl.fcntl(fd, fcntl.F_SETPIPE_SZ, most)
    except (OSError, ValueError):
        pass


def _send(fd: int, number: int, payload: bytes):
    record = memoryview(np.array([number, len(payload)], dtype=np.int64).tobytes() + payload)
    while len(record):
        record = record[os.write(fd, record):]


def _forked(ps: PreparedScene, width: int, height: int, jobs, queue: TileQueue) -> TileStream:
    """Render tiles claimed from ``queue`` in a forked child; returns the stream its tiles,
    ray count and isosurface statistics come back by.

    The child inherits the prepared scene: nothing is pickled on the way in.
    """
    import pickle
    read_fd, write_fd = os.pipe()
    _widen(write_fd)
    pid = os.fork()
    if pid == 0:                                   # the child
        try:
            os.close(read_fd)
            ps.rays = 0
            for k in queue.claimed():
                _send(write_fd, k, np.ascontiguousarray(_render_tile(ps, width, height, jobs[k])).tobytes())
            ps.report_slopes()
            result = (ps.rays, [iso.gradient_found for iso in ps.isosurfaces])
            _send(write_fd, -1, pickle.dumps(result, protocol=pickle.HIGHEST_PROTOCOL))
            os.close(write_fd)
        finally:
            os._exit(0)
    os.close(write_fd)
    return TileStream(read_fd, pid)


def _render_threaded(ps: PreparedScene, width: int, height: int, jobs, workers: int, image, count):
    """Render the tiles in ``workers`` threads, each claiming the next tile when it is free.

    Each thread traces with its own view of the prepared scene (its own ray
    count and isosurface slopes), added up when all are done.
    """
    import copy
    import threading
    from concurrent.futures import ThreadPoolExecutor
    claim, done = threading.Lock(), threading.Lock()
    tickets = iter(range(len(jobs)))
    views = []
    for _ in range(workers):
        view = copy.copy(ps)
        view.rays = 0
        view.flat = copy.copy(ps.flat)
        view.flat.iso_gradient = np.zeros_like(ps.flat.iso_gradient)
        views.append(view)

    def work(view):
        while True:
            with claim:
                k = next(tickets, None)
            if k is None:
                return
            pixels = _place(image, jobs[k], _render_tile(view, width, height, jobs[k]))
            with done:
                count(pixels)

    # this thread is one of the workers (its memory is warm)
    with ThreadPoolExecutor(workers - 1) as pool:
        helpers = [pool.submit(work, view) for view in views[1:]]
        work(views[0])
        for future in helpers:
            future.result()
    for view in views:
        ps.rays += view.rays
        np.maximum(ps.flat.iso_gradient, view.flat.iso_gradient, out=ps.flat.iso_gradient)


def default_workers(pixels: int) -> int:
    """Both cores for images big enough to repay starting a second process."""
    if pixels < 40000 or not hasattr(os, "fork"):
        return 1
    return max(1, min(os.cpu_count() or 1, 8))


def tiles(width: int, height: int, size: int):
    """Square tiles of pixels, row by row: neighbouring rays find the same objects."""
    return [(np.arange(y, min(height, y + size)), np.arange(x, min(width, x + size)))
            for y in range(0, height, size) for x in range(0, width, size)]


def render_image(scene: Scene, width: int, height: int, *, progress=None, workers=None,
                 tile_size=None, antialias=None):
    """Render ``scene``; returns (linear image (H, W, 3), stats).

    The image is traced in square tiles (coherent batches of rays cull the
    bounding hierarchy well).  With ``workers`` > 1 tiles are shared among
    forked processes: each inherits the prepared scene and sends its tiles
    back through a pipe (``TileStream``).
    """
    start = time.perf_counter()
    keep_freed_memory()
    ps = PreparedScene(scene)
    if tile_size is None:
        tile_size = CROWDED_TILE_SIZE if len(scene.objects) > CROWDED else TILE_SIZE
    jobs = tiles(width, height, tile_size)
    workers = default_workers(width * height) if workers is None else workers
    forking = workers > 1 and len(jobs) > 1
    image = np.zeros((height, width, 4))
    done = 0

    def count(pixels):
        nonlocal done
        done += pixels
        if progress is not None:
            progress(done / (width * height))

    if forking and ps.path_tables is not None:
        # the kernel traces whole tiles and lets go of the GIL meanwhile: threads share the work
        # without a second process (no fork, no copy-on-write faults, no pipe)
        _render_threaded(ps, width, height, jobs, workers, image, count)
    elif forking:
        # every process claims the next tile when it is free: the costly ones spread out
        queue = TileQueue(len(jobs))
        children = [_forked(ps, width, height, jobs, queue) for _ in range(workers - 1)]
        for k in queue.claimed():
            count(_place(image, jobs[k], _render_tile(ps, width, height, jobs[k])))
            for child in children:
                count(child.drain(image, jobs))
        queue.close()
        for child in children:
            count(child.drain(image, jobs, block=True))
            os.waitpid(child.pid, 0)
            rays, gradients = child.result
            ps.rays += rays
            for iso, g in zip(ps.isosurfaces, gradients):
                iso.gradient_found = max(iso.gradient_found, g)
    else:
        for tile in jobs:
            count(_place(image, tile, _render_tile(ps, width, height, tile)))
    ps.report_slopes()
    stats = {"rays": ps.rays, "width": width, "height": height, "workers": workers,
             "compiled_primitives": 0 if ps.flat is None else ps.flat.count,
             "compiled_paths": ps.path_tables is not None}
    if antialias is not None:
        from .antialias import supersample
        stats["supersampled_pixels"] = supersample(ps, image, antialias)
        stats["rays"] = ps.rays
        ps.report_slopes()
    from .image import display_linear
    # the colour channels in memory of their own (one copy, or none when gamma made a new array)
    linear = np.ascontiguousarray(display_linear(image[..., :3], scene.settings))
    stats["seconds"] = time.perf_counter() - start
    stats["isosurfaces"] = [{"origin": iso.origin, "gradient_found": iso.gradient_found,
                             "max_gradient": iso.max_gradient} for iso in ps.isosurfaces]
    return linear, stats
