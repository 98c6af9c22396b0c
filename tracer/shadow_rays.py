"""Shadow rays: whether anything blocks a light, and the light transparent blockers let through.

Each shadow ray goes on from blocker to blocker toward its light, filtered by
each one's layers (and faked caustics), faded by the interiors it crosses and
dimmed by their media, by the atmosphere and by the fog where the light says so;
an area light's grid is sampled in the kernels' rounds, each round's shadow rays
traced here.  ``sees_volume`` says whether the rays traced now see media at all.
"""
from __future__ import annotations

import numpy as np

from . import compiled
from . import fog
from . import lighting as L
from . import media as M
from .area_tasks import area_tasks
from .compiled.layout import LIGHT
from .hit import Hit
from .interior_optics import fade
from .layers import blocker_filters
from .patterns.surface import Surface
from .prepared_scene import PreparedScene
from .shading_normals import perturbed_normals
from .uv_coords import hit_uv
from .vertex_textures import hit_corners


def sees_volume(ps: PreparedScene) -> bool:
    """Whether the rays traced now see media, the atmosphere and fog (not radiosity's sample rays
    under ``media off``, POV-Ray's default)."""
    return ps.radiosity is None or ps.radiosity.sees_volume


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
    # a shadow ray starts in the interiors its eye ray was in: its list of them (``medium`` holds
    # their codes where the scene keeps lists, tracer/interior_list.py), else its one medium
    lists = ps.interior_lists
    inside = np.full(n, -1 if lists is None else 0, np.int64) if medium is None else medium.copy()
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
            tex = ps.facing_textures(tex, raw, l[rows], block.leaf[hit])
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
            if lists is not None:
                beyond, leaving = lists.shadow_crossing(inside[rows], tex)
            else:
                leaving = (inside[rows] >= 0) & (inside[rows] == hit_interior)
                beyond = np.where(leaving, -1, hit_interior)
            light[rows] *= fade(ps.table, np.where(leaving, hit_interior, -1), block_t, shadow=True)
            if ps.table.any_media and sees_volume(ps):
                light[rows] *= _media_on_shadow_rays(ps, origin[rows], l[rows], block_t, held[rows])
                held[rows] ^= ps.table.media_bits[hit_interior]
            inside[rows] = beyond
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
    tasks = area_tasks(ps, k, points)
    task_point, task_light, start, known = tasks.point, tasks.light, tasks.start, tasks.known
    random, regions, axes, gval = tasks.random, tasks.regions, tasks.axes, np.zeros((n * size, 3))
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
