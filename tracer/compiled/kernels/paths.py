"""Whole ray trees in one kernel: camera rays, hits, lights, shadows, fog, mirrors and refraction level by level."""

import math

import numpy as np

from ..layout import (ANY_CASTER, BOUND_HUGE, FINISH, LIGHT, NEAREST, NEAREST_CASTER, NEAREST_IMAGE,
                      NEAREST_REFLECTED, NO_IMAGE, NO_REFLECTION, SETTINGS)
from ..jit import kernel
from .area_lights import area_shadows
from .cameras import camera_ray, image_point
from .closest import _closest
from .finish import crand_random, irid_tint, metallic_reflection, reflectivity
from .fog import fog_along
from .lights import toward_light
from .shading import GREY_B, GREY_G, GREY_R, HORIZON, _tilted, fade, layer_opacity, lit_by, mirror, pigment_at, texture_point
from .shadows import pass_through
from .vector import norm2


def camera_rays(camera, width, height, x0, y0, columns, rows, o, d, traced):
    """Primary rays (unit directions) through the centres of a tile's pixels, row by row
    (``cameras.camera_ray``); ``traced``: whether POV-Ray makes each ray."""
    i = 0
    for y in range(y0, y0 + rows):
        for x in range(x0, x0 + columns):
            u, v = image_point(width, height, float(x), float(y))
            t, o[i, 0], o[i, 1], o[i, 2], d[i, 0], d[i, 1], d[i, 2] = camera_ray(camera, u, v)
            traced[i] = 1 if t else 0
            i += 1


def trace_paths(o, d, kind, inv, par, casts, unbounded,
                node_lo, node_hi, node_left, node_right, node_first, node_count, node_axis, order,
                prog_first, prog_count, prog_op, prog_arg, prog_tol, iso, fn_code, fn_constants, noise_values,
                noise_hash, iso_gradient, hf, hf_data, row_texture, row_frame, row_framed,
                constant, constant_color, checker_color, pigment_frame, pigment_framed, base, diffuse, brilliance,
                phong, phong_size, specular, roughness, metallic, reflection, finish, texture_interior, interiors,
                light_position, light_color, light_casts, light_spec, settings, background,
                fogs, solid_texture, solid, normal_kind, normal_amount, normal_generator, normal_point,
                normal_linear, normal_inverse,
                color, found, transmit, rec_ray, rec_texture, rec_point, rec_factor, counts):
    """Colours of rays ``o`` + t ``d`` (unit) through scenes of flat primitives.

    A wavefront inside the kernel: the nearest hits of every live ray, the
    shadow rays of all their lights in one query (continued through
    transparent blockers, filtered and faded: ``shadows.py``; an area light's
    grid sampled level by level: ``area_lights.py``), the lighting, and the mirrored
    and transmitted rays that carry enough weight on to the next level, until
    none is left or ``max_trace_level`` is reached (a ray going straight on through a
    surface that does not change the index stays at its parent's trace level, as in POV-Ray).  Lighting is linear in the
    pigment, so a hit whose pigment is a pattern (always opaque here) leaves
    a record (ray, texture, texture point, the factor its pigment multiplies)
    for numpy to finish; so does a ray that escapes to a sky sphere (its
    direction).  ``constant_color`` is the rgbft of constant pigments.
    ``settings``: min hit distance, shadow tolerance, max distance, adc
    bailout, max trace level, whether a sky sphere takes the escaped rays,
    whether any pigment lets light through, the noise generator.

    Fog (``fogs``, FOG_FIELDS per fog) is linear too: a ray outside every
    solid object adds the fog colour it gains and passes on what it keeps to
    all it sees; ``solid`` counts the solid objects each ray starts in,
    ``solid_texture`` says which textures' objects are solid.  Normal
    patterns (``normal_kind`` per texture, 0: none) tilt the shading normal.
    ``transmit`` receives what each ray keeps (grey) through the fog, for
    antialiasing.  ``counts`` receives the records written (or needed, if
    more than ``rec_ray`` holds) and the rays traced.
    """
    min_hit, tolerance = settings[SETTINGS.MIN_HIT], settings[SETTINGS.SHADOW_TOLERANCE]
    max_distance, bailout = settings[SETTINGS.MAX_DISTANCE], settings[SETTINGS.ADC_BAILOUT]
    max_level, has_sky = int(settings[SETTINGS.MAX_TRACE_LEVEL]), settings[SETTINGS.SKY] != 0
    transparency = settings[SETTINGS.ANY_TRANSPARENCY] != 0
    generator = int(settings[SETTINGS.NOISE_GENERATOR])
    wavelength = settings[SETTINGS.IRID_WAVELENGTH:SETTINGS.IRID_WAVELENGTH + 3]
    legacy = settings[SETTINGS.LEGACY_OPACITY] != 0
    n_fogs = fogs.shape[0]
    tilts = False
    for k in range(normal_kind.shape[0]):
        tilts = tilts or normal_kind[k] != 0
    shadow_mode = NEAREST_CASTER if transparency else ANY_CASTER   # the nearest caster (to filter by), or any
    hidden = False          # whether some rows hide from image or reflected rays
    for k in range(casts.shape[0]):
        hidden = hidden or (casts[k] & (NO_IMAGE | NO_REFLECTION)) != 0
    n_lights = light_position.shape[0]
    n_areas = 0
    for k in range(n_lights):
        if light_spec[k, LIGHT.AREA] != 0:
            n_areas += 1
    lights = max(n_lights, 1)
    capacity = rec_ray.shape[0]
    n = o.shape[0]
    ro, rd = o.copy(), d.copy()
    owner = np.arange(n)
    medium = np.full(n, -1, np.int64)
    within = solid.copy()              # how many solid objects each ray is in (fog stays outside them)
    weight, tint = np.ones(n), np.ones((n, 3))
    reflected = np.zeros(n, np.int64)  # 1 for rays mirrored somewhere on the way (no longer image rays)
    ray_level = np.ones(n, np.int64)   # each ray's trace level (a ray going straight on keeps its parent's)
    records, rays, level = 0, 0, 1
    for i in range(n):
        color[i, 0] = color[i, 1] = color[i, 2] = 0.0
        transmit[i] = 1.0
    while n > 0:
        rays += n
        t, prim, normal = np.empty(n), np.empty(n, np.int64), np.empty((n, 3))
        for group in range(2 if hidden else 1):
            # image rays and reflected rays see different rows when some hide from either
            mode, rows = NEAREST, np.arange(n)
            if hidden:
                mode = NEAREST_REFLECTED if group == 1 else NEAREST_IMAGE
                rows = np.nonzero(reflected == group)[0]
            m = rows.shape[0]
            if m == 0:
                continue
            g_t, g_prim, g_normal = np.empty(m), np.empty(m, np.int64), np.empty((m, 3))
            _closest(ro[rows], rd[rows], np.full(m, min_hit), np.full(m, max_distance), mode, kind, inv, par,
                     casts, unbounded, node_lo, node_hi, node_left, node_right, node_first, node_count, node_axis,
                     order, prog_first, prog_count, prog_op, prog_arg, prog_tol, iso, fn_code, fn_constants,
                     noise_values, noise_hash, iso_gradient, hf, hf_data, g_t, g_prim, g_normal)
            for j in range(m):
                t[rows[j]], prim[rows[j]] = g_t[j], g_prim[j]
                normal[rows[j], 0], normal[rows[j], 1], normal[rows[j], 2] = g_normal[j, 0], g_normal[j, 1], g_normal[j, 2]
        # the points, their normals facing the ray, and a shadow ray per light that may reach them
        point = np.empty((n, 3))
        to_light = np.empty((n, lights, 3))
        state = np.zeros((n, lights), np.int64)     # 0 unlit, 1 lit, 2 + k: shadow ray k
        strength = np.ones((n, lights))
        raw = np.empty((n, 3))                        # the surface's own normal, facing the ray
        entering = np.empty(n, np.int64)              # 1 where the surface faced the ray, else -1
        s_o, s_d = np.empty((n * n_lights, 3)), np.empty((n * n_lights, 3))
        s_left = np.empty(n * n_lights)               # the distance still to go to the light
        s_inside = np.empty(n * n_lights, np.int64)   # the interior the shadow ray is in
        s_passed = np.ones((n * n_lights, 3))         # the light that gets through
        shadows = 0
        # an area light's shadow at a point is a task of its own (state -2 - task)
        task_point, task_light = np.empty(n * n_areas, np.int64), np.empty(n * n_areas, np.int64)
        task_color = np.empty((n * n_areas, 3))
        areas = 0
        for i in range(n):
            if level == 1:
                found[i] = 1 if prim[i] >= 0 else 0
            if prim[i] < 0:
                continue
            for a in range(3):
                point[i, a] = ro[i, a] + t[i] * rd[i, a]
            nx, ny, nz = normal[i, 0], normal[i, 1], normal[i, 2]
            length = math.sqrt(norm2(nx, ny, nz))
            if length > 0:
                nx, ny, nz = nx / length, ny / length, nz / length
            facing = nx * rd[i, 0] + ny * rd[i, 1] + nz * rd[i, 2]
            entering[i] = 1 if facing < 0 else -1
            if facing > 0:
                nx, ny, nz = -nx, -ny, -nz
            raw[i, 0], raw[i, 1], raw[i, 2] = nx, ny, nz
            if tilts:
                tex = row_texture[prim[i]]
                if tex < 0:
                    tex = 0
                if normal_kind[tex] != 0:
                    px, py, pz = texture_point(prim[i], point[i, 0], point[i, 1], point[i, 2], row_texture,
                                                row_frame, row_framed)
                    nx, ny, nz = _tilted(tex, px, py, pz, nx, ny, nz, normal_kind, normal_amount,
                                         normal_generator, normal_point, normal_linear, normal_inverse,
                                         noise_values, noise_hash)
            normal[i, 0], normal[i, 1], normal[i, 2] = nx, ny, nz
            for k in range(n_lights):
                lx, ly, lz, dist, att = toward_light(light_position, light_spec, k, point[i, 0], point[i, 1],
                                                      point[i, 2])
                to_light[i, k, 0], to_light[i, k, 1], to_light[i, k, 2] = lx, ly, lz
                strength[i, k] = att
                if nx * lx + ny * ly + nz * lz < HORIZON:
                    continue
                if light_spec[k, LIGHT.ATTENUATES] != 0:
                    # attenuated lights: points they leave dark are skipped
                    if not (abs(att * light_color[k, 0]) >= HORIZON or abs(att * light_color[k, 1]) >= HORIZON
                            or abs(att * light_color[k, 2]) >= HORIZON):
                        continue
                if light_casts[k] == 0 or dist <= 2.0 * tolerance:
                    state[i, k] = 1
                    continue
                if light_spec[k, LIGHT.AREA] != 0:
                    task_point[areas], task_light[areas] = i, k
                    for a in range(3):
                        task_color[areas, a] = light_color[k, a] * att
                    state[i, k] = -2 - areas
                    areas += 1
                    continue
                for a in range(3):
                    s_o[shadows, a] = point[i, a]
                s_d[shadows, 0], s_d[shadows, 1], s_d[shadows, 2] = lx, ly, lz
                s_left[shadows] = dist
                s_inside[shadows] = medium[i]
                state[i, k] = 2 + shadows
                shadows += 1
        # shadow rays: the first blocker stops an opaque scene's; a transparent blocker filters the
        # light and the ray goes on from it
        rays += pass_through(s_o, s_d, s_left, s_inside, s_passed, shadows, shadow_mode, tolerance, transparency,
                             bailout, kind, inv, par, casts, unbounded, node_lo, node_hi, node_left, node_right,
                             node_first, node_count, node_axis, order, prog_first, prog_count, prog_op, prog_arg,
                             prog_tol, iso, fn_code, fn_constants, noise_values, noise_hash, iso_gradient, hf,
                             hf_data, row_texture, row_frame, row_framed, constant, constant_color, checker_color,
                             pigment_frame, pigment_framed, texture_interior, interiors)
        # area lights: their grids' shadows, sampled level by level
        area_light = np.empty((areas, 3))
        if areas > 0:
            rays += area_shadows(task_point, task_light, task_color, areas, point, medium, light_position,
                                 light_spec, tolerance, shadow_mode, transparency, bailout, kind, inv, par, casts,
                                 unbounded, node_lo, node_hi, node_left, node_right, node_first, node_count,
                                 node_axis, order, prog_first, prog_count, prog_op, prog_arg, prog_tol, iso, fn_code,
                                 fn_constants, noise_values, noise_hash, iso_gradient, hf, hf_data, row_texture,
                                 row_frame, row_framed, constant, constant_color, checker_color, pigment_frame,
                                 pigment_framed, texture_interior, interiors, area_light)
        # lighting, and the rays going on (each may mirror and pass through)
        live = 0
        nro, nrd, ntint = np.empty((2 * n, 3)), np.empty((2 * n, 3)), np.empty((2 * n, 3))
        nweight, nowner, nmedium = np.empty(2 * n), np.empty(2 * n, np.int64), np.empty(2 * n, np.int64)
        nwithin = np.empty(2 * n, np.int64)
        nreflected = np.empty(2 * n, np.int64)
        nlevel = np.empty(2 * n, np.int64)
        for i in range(n):
            r = owner[i]
            if n_fogs > 0 and within[i] == 0:
                # the fog between the ray's origin and what it meets (or the far distance)
                depth = t[i] if prim[i] >= 0 else BOUND_HUGE
                k0, k1, k2, a0, a1, a2 = fog_along(fogs, ro[i, 0], ro[i, 1], ro[i, 2], rd[i, 0], rd[i, 1],
                                                    rd[i, 2], depth, generator, noise_values, noise_hash)
                color[r, 0] += tint[i, 0] * a0
                color[r, 1] += tint[i, 1] * a1
                color[r, 2] += tint[i, 2] * a2
                tint[i, 0], tint[i, 1], tint[i, 2] = tint[i, 0] * k0, tint[i, 1] * k1, tint[i, 2] * k2
                if level == 1:
                    transmit[i] = k0 * GREY_R + k1 * GREY_G + k2 * GREY_B
            if prim[i] < 0:
                if has_sky:
                    if records < capacity:
                        rec_ray[records], rec_texture[records] = r, -1
                        for a in range(3):
                            rec_point[records, a] = rd[i, a]
                            rec_factor[records, a] = tint[i, a]
                    records += 1
                else:
                    for a in range(3):
                        color[r, a] += tint[i, a] * background[a]
                continue
            tex = row_texture[prim[i]]
            if tex < 0:
                tex = 0
            nx, ny, nz = normal[i, 0], normal[i, 1], normal[i, 2]
            dx, dy, dz = rd[i, 0], rd[i, 1], rd[i, 2]
            # light on the body (scaled by its opacity), on metallic highlights (by the pigment), on the rest
            f0, f1, f2 = base[tex, 0], base[tex, 1], base[tex, 2]
            p0, p1, p2 = 0.0, 0.0, 0.0
            h0, h1, h2 = 0.0, 0.0, 0.0
            q0, q1, q2 = 0.0, 0.0, 0.0            # crand's darkening, by the pigment alone
            crand = finish[tex, FINISH.CRAND] if diffuse[tex] > 0 else 0.0
            for k in range(n_lights):
                s = state[i, k]
                if s == 0:
                    continue
                att = strength[i, k]
                r0, r1, r2 = light_color[k, 0] * att, light_color[k, 1] * att, light_color[k, 2] * att
                if s >= 2:
                    g = s - 2
                    if s_passed[g, 0] == 0 and s_passed[g, 1] == 0 and s_passed[g, 2] == 0:
                        continue
                    r0, r1, r2 = r0 * s_passed[g, 0], r1 * s_passed[g, 1], r2 * s_passed[g, 2]
                elif s <= -2:
                    g = -2 - s
                    r0, r1, r2 = area_light[g, 0], area_light[g, 1], area_light[g, 2]
                    if r0 == 0 and r1 == 0 and r2 == 0:
                        continue
                l0, l1, l2 = to_light[i, k, 0], to_light[i, k, 1], to_light[i, k, 2]
                if finish[tex, FINISH.IRID] > 0:
                    g0, g1, g2 = irid_tint(finish, tex, wavelength, l0, l1, l2, dx, dy, dz, nx, ny, nz, point[i, 0],
                                           point[i, 1], point[i, 2], generator, noise_values, noise_hash)
                    r0, r1, r2 = r0 * g0, r1 * g1, r2 * g2
                if crand > 0:
                    q = crand * crand_random(point[i, 0], point[i, 1], point[i, 2], k)
                    q0, q1, q2 = q0 + r0 * q, q1 + r1 * q, q2 + r2 * q
                kd, kp, kw = lit_by(l0, l1, l2, nx * l0 + ny * l1 + nz * l2, dx, dy, dz, nx, ny, nz,
                                     diffuse[tex], brilliance[tex], phong[tex], phong_size[tex], specular[tex],
                                     roughness[tex], metallic[tex], light_casts[k] != 0)
                f0, f1, f2 = f0 + r0 * kd, f1 + r1 * kd, f2 + r2 * kd
                p0, p1, p2 = p0 + r0 * kp, p1 + r1 * kp, p2 + r2 * kp
                h0, h1, h2 = h0 + r0 * kw, h1 + r1 * kw, h2 + r2 * kw
            color[r, 0] += tint[i, 0] * h0
            color[r, 1] += tint[i, 1] * h1
            color[r, 2] += tint[i, 2] * h2
            c0, c1, c2, fl, tr = 0.0, 0.0, 0.0, 0.0, 0.0
            if constant[tex] != 0:
                c0, c1, c2, fl, tr = pigment_at(tex, prim[i], point[i, 0], point[i, 1], point[i, 2], constant,
                                                 constant_color, checker_color, pigment_frame, pigment_framed,
                                                 row_texture, row_frame, row_framed)
                opacity = layer_opacity(c0, c1, c2, fl, tr, legacy)
                color[r, 0] += tint[i, 0] * (c0 * opacity * f0 + c0 * (p0 - q0))
                color[r, 1] += tint[i, 1] * (c1 * opacity * f1 + c1 * (p1 - q1))
                color[r, 2] += tint[i, 2] * (c2 * opacity * f2 + c2 * (p2 - q2))
            else:
                if records < capacity:
                    rec_ray[records], rec_texture[records] = r, tex
                    rec_point[records, 0], rec_point[records, 1], rec_point[records, 2] = texture_point(
                        prim[i], point[i, 0], point[i, 1], point[i, 2], row_texture, row_frame, row_framed)
                    rec_factor[records, 0] = tint[i, 0] * (f0 + p0 - q0)
                    rec_factor[records, 1] = tint[i, 1] * (f1 + p1 - q1)
                    rec_factor[records, 2] = tint[i, 2] * (f2 + p2 - q2)
                records += 1
            if ray_level[i] >= max_level:
                continue
            dn = dx * nx + dy * ny + dz * nz
            # what the surface reflects at this angle (``finish.py``), tinted by a metallic one's pigment
            hit_interior = texture_interior[tex]
            leaving = medium[i] >= 0 and medium[i] == hit_interior
            ior_here = interiors[medium[i], 0] if medium[i] >= 0 else 1.0
            ior_hit = interiors[hit_interior, 0] if hit_interior >= 0 else 1.0
            m0, m1, m2, m_factor = reflectivity(finish, reflection, tex, -dn,
                                                1.0 / ior_hit if leaving else ior_hit / ior_here)
            m0, m1, m2 = metallic_reflection(finish, tex, -dn, c0, c1, c2, m0, m1, m2)
            # light passing through: filtered by the pigment, bent by the interior, faded inside it
            total = False
            if transparency and constant[tex] != 0:
                t0, t1, t2 = c0 * fl + tr, c1 * fl + tr, c2 * fl + tr
                if finish[tex, FINISH.CONSERVE_ENERGY] != 0:
                    t0, t1, t2 = t0 * min(1.0, 1.0 - m0), t1 * min(1.0, 1.0 - m1), t2 * min(1.0, 1.0 - m2)
                w = weight[i] * max(abs(t0), abs(t1), abs(t2))
                if min(1.0, abs(t0 * GREY_R + t1 * GREY_G + t2 * GREY_B)) > bailout and w >= bailout:
                    ratio = ior_hit if leaving else ior_here / ior_hit
                    # a tilted normal may face away from the ray: refracted about it turned to face
                    # the ray, as POV-Ray refracts (the numpy stages' interior_optics.refraction too)
                    turn = -1.0 if dn > 0 else 1.0
                    cos = -dn * turn
                    kk = 1.0 + ratio * ratio * (cos * cos - 1.0)
                    bends = abs(ratio - 1.0) >= 1e-10
                    total = bends and kk < 0
                    e0, e1, e2 = 1.0, 1.0, 1.0
                    if interiors.shape[0] > 0:
                        e0, e1, e2 = fade(interiors, medium[i] if leaving else -1, t[i], False)
                    beyond = within[i]
                    if total:             # total internal reflection: mirrored, unfiltered
                        vx, vy, vz = mirror(dx, dy, dz, nx, ny, nz, raw[i, 0], raw[i, 1], raw[i, 2], tilts)
                        k0, k1, k2, into = e0, e1, e2, medium[i]
                    else:
                        if solid_texture[tex] != 0:
                            beyond = max(beyond + entering[i], 0)
                        vx, vy, vz = dx, dy, dz
                        if bends:
                            b = ratio * cos - math.sqrt(kk)
                            b *= turn
                            vx, vy, vz = ratio * dx + b * nx, ratio * dy + b * ny, ratio * dz + b * nz
                        k0, k1, k2 = t0 * e0, t1 * e1, t2 * e2
                        into = -1 if leaving else hit_interior
                    if total or bends:
                        length = math.sqrt(norm2(vx, vy, vz))
                        if length > 0:
                            vx, vy, vz = vx / length, vy / length, vz / length
                    for a in range(3):
                        nro[live, a] = point[i, a]
                    nrd[live, 0], nrd[live, 1], nrd[live, 2] = vx, vy, vz
                    ntint[live, 0], ntint[live, 1], ntint[live, 2] = tint[i, 0] * k0, tint[i, 1] * k1, tint[i, 2] * k2
                    nweight[live], nowner[live], nmedium[live] = w, r, into
                    nwithin[live] = beyond
                    nreflected[live] = 1 if total else reflected[i]     # POV-Ray mirrors it as a reflection
                    # POV-Ray traces a ray that goes straight on (no change of index) at its parent's level
                    nlevel[live] = ray_level[i] + 1 if (total or bends) else ray_level[i]
                    live += 1
            # the mirrored ray, when it still matters (not after a total internal reflection, which
            # POV-Ray traces instead of the surface's own mirror)
            w = weight[i] * m_factor
            if total or not w >= bailout or (m0 == 0 and m1 == 0 and m2 == 0):
                continue
            mx, my, mz = mirror(dx, dy, dz, nx, ny, nz, raw[i, 0], raw[i, 1], raw[i, 2], tilts)
            length = math.sqrt(norm2(mx, my, mz))
            if length > 0:
                mx, my, mz = mx / length, my / length, mz / length
            for a in range(3):
                nro[live, a] = point[i, a]
            ntint[live, 0], ntint[live, 1], ntint[live, 2] = tint[i, 0] * m0, tint[i, 1] * m1, tint[i, 2] * m2
            nrd[live, 0], nrd[live, 1], nrd[live, 2] = mx, my, mz
            nweight[live], nowner[live], nmedium[live] = w, r, medium[i]
            nwithin[live] = within[i]
            nreflected[live] = 1
            nlevel[live] = ray_level[i] + 1
            live += 1
        n = live
        ro, rd, tint = nro[:n].copy(), nrd[:n].copy(), ntint[:n].copy()
        weight, owner, medium = nweight[:n].copy(), nowner[:n].copy(), nmedium[:n].copy()
        within, reflected, ray_level = nwithin[:n].copy(), nreflected[:n].copy(), nlevel[:n].copy()
        level += 1
    counts[0], counts[1] = records, rays
