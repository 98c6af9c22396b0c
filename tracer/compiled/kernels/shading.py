"""Local illumination, pigments the kernel colours itself, normal patterns and mirrors."""

import math

import numpy as np

from ..layout import BUMPS, DENTS, FINISH, SOLID
from ..jit import kernel
from .finish import crand_random, irid_tint, metallic_fresnel
from .noise import dnoise_point, noise
from .vector import unit

HORIZON = 1e-10         # lights this close to a surface's horizon do not light it


@kernel(inline=True)
def lit_by(l0, l1, l2, cos, dx, dy, dz, nx, ny, nz, diffuse, brilliance, phong, phong_size, specular,
            roughness, metallic, highlights):
    """(diffuse part, highlight part scaled by the pigment, highlight part not) of one light's
    contribution at a hit, per unit of its colour (``illuminate``'s terms)."""
    c = cos if cos > 0 else 0.0
    k_diffuse = diffuse * (c ** brilliance if c > 0 else 0.0)
    if not highlights:
        return k_diffuse, 0.0, 0.0
    dn = dx * nx + dy * ny + dz * nz
    rx, ry, rz = dx - 2.0 * dn * nx, dy - 2.0 * dn * ny, dz - 2.0 * dn * nz
    cr = rx * l0 + ry * l1 + rz * l2
    k_phong = phong * (max(cr, 0.0) ** phong_size) if (cr > 0 and phong > 0) else 0.0
    hx, hy, hz = l0 - dx, l1 - dy, l2 - dz
    length = math.sqrt(hx * hx + hy * hy + hz * hz)
    if length > 0:
        hx, hy, hz = hx / length, hy / length, hz / length
    ch = nx * hx + ny * hy + nz * hz
    k_specular = specular * (max(ch, 0.0) ** (1.0 / roughness)) if (ch > 0 and specular > 0) else 0.0
    k_high = k_phong + k_specular
    m = metallic * (1.0 - metallic_fresnel(cos)) if metallic != 0 else 0.0
    return k_diffuse, k_high * m, k_high * (1.0 - m)


@kernel(inline=True)
def layer_opacity(red, green, blue, filter_, transmit, legacy):
    """How much of a layer's own colour shows: what scales its ambient, emission and diffuse
    light.  1 - filter - transmit; in a scene written for POV-Ray before 3.7 (``legacy``) its
    older rule, 1 - (filter * the largest of red, green and blue + transmit), which POV-Ray
    keeps for those scenes."""
    if legacy:
        return 1.0 - (filter_ * max(red, green, blue) + transmit)
    return 1.0 - filter_ - transmit


# POV-Ray's weights for the brightness of a colour (tracer/integrator.py's GREY).
GREY_R, GREY_G, GREY_B = 0.297, 0.589, 0.114


@kernel(inline=True)
def fade(interiors, k, depth, shadow):
    """(r, g, b) left of light that went ``depth`` through interior ``k`` (-1: the air), as
    ``interior_optics.fade`` computes it; shadow rays fade only with a positive fade_power."""
    if k < 0 or not abs(interiors[k, 1]) > 1e-10 or (shadow and not interiors[k, 2] > 0):
        return 1.0, 1.0, 1.0
    x = depth / interiors[k, 1]
    power = interiors[k, 2]
    if power >= 1000:
        return (math.exp(-(1.0 - interiors[k, 3]) * x), math.exp(-(1.0 - interiors[k, 4]) * x),
                math.exp(-(1.0 - interiors[k, 5]) * x))
    a = 1.0 + x ** power
    return (interiors[k, 3] + (1.0 - interiors[k, 3]) / a, interiors[k, 4] + (1.0 - interiors[k, 4]) / a,
            interiors[k, 5] + (1.0 - interiors[k, 5]) / a)


@kernel(inline=True)
def texture_point(prim, px, py, pz, row_texture, row_frame, row_framed):
    """World point p on row ``prim`` in the frame its texture is resolved in (its owner's)."""
    if row_texture[prim] >= 0 and row_framed[prim]:
        m = row_frame
        return (m[prim, 0, 0] * px + m[prim, 0, 1] * py + m[prim, 0, 2] * pz + m[prim, 0, 3],
                m[prim, 1, 0] * px + m[prim, 1, 1] * py + m[prim, 1, 2] * pz + m[prim, 1, 3],
                m[prim, 2, 0] * px + m[prim, 2, 1] * py + m[prim, 2, 2] * pz + m[prim, 2, 3])
    return px, py, pz


@kernel(inline=True)
def pigment_at(tex, prim, px, py, pz, constant, constant_color, checker_color, pigment_frame, pigment_framed,
                row_texture, row_frame, row_framed):
    """The rgbft of a solid or checker pigment at world point p on row ``prim`` (tracer/patterns.py).

    The point goes to the texture owner's frame, then by the texture's and the
    pigment's inverse transforms, each as ``Transform.inverse_point`` applies it.
    """
    if constant[tex] == SOLID:
        return (constant_color[tex, 0], constant_color[tex, 1], constant_color[tex, 2], constant_color[tex, 3],
                constant_color[tex, 4])
    px, py, pz = texture_point(prim, px, py, pz, row_texture, row_frame, row_framed)
    for k in range(2 if pigment_framed[tex] else 1):
        f = pigment_frame
        px, py, pz = (f[tex, k, 0, 0] * px + f[tex, k, 0, 1] * py + f[tex, k, 0, 2] * pz + f[tex, k, 0, 3],
                      f[tex, k, 1, 0] * px + f[tex, k, 1, 1] * py + f[tex, k, 1, 2] * pz + f[tex, k, 1, 3],
                      f[tex, k, 2, 0] * px + f[tex, k, 2, 1] * py + f[tex, k, 2, 2] * pz + f[tex, k, 2, 3])
    # POV-Ray nudges the point a little so faces lying on integers are stable
    cell = (np.int64(np.floor(px + 1e-10)) + np.int64(np.floor(py + 1e-10)) + np.int64(np.floor(pz + 1e-10))) & 1
    return (checker_color[tex, cell, 0], checker_color[tex, cell, 1], checker_color[tex, cell, 2],
            checker_color[tex, cell, 3], checker_color[tex, cell, 4])


@kernel
def _tilted(tex, px, py, pz, nx, ny, nz, kind, amount, generator, point, linear, inverse, values, h):
    """The unit normal n (facing the ray) tilted by texture ``tex``'s normal pattern at texture point p."""
    f = point
    qx = f[tex, 0, 0] * px + f[tex, 0, 1] * py + f[tex, 0, 2] * pz + f[tex, 0, 3]
    qy = f[tex, 1, 0] * px + f[tex, 1, 1] * py + f[tex, 1, 2] * pz + f[tex, 1, 3]
    qz = f[tex, 2, 0] * px + f[tex, 2, 1] * py + f[tex, 2, 2] * pz + f[tex, 2, 3]
    # into pattern space by the chain's transpose
    nx, ny, nz = unit(nx, ny, nz)
    m = linear
    mx, my, mz = unit(nx * m[tex, 0, 0] + ny * m[tex, 1, 0] + nz * m[tex, 2, 0],
                       nx * m[tex, 0, 1] + ny * m[tex, 1, 1] + nz * m[tex, 2, 1],
                       nx * m[tex, 0, 2] + ny * m[tex, 1, 2] + nz * m[tex, 2, 2])
    a = amount[tex]
    if kind[tex] == BUMPS:
        v0, v1, v2 = dnoise_point(qx, qy, qz, values, h)
        v0, v1, v2 = a * v0, a * v1, a * v2
    elif kind[tex] == DENTS:
        s = noise(qx, qy, qz, generator[tex], values, h)
        w = s * s * s * a
        v0, v1, v2 = dnoise_point(qx, qy, qz, values, h)
        v0, v1, v2 = w * v0, w * v1, w * v2
    else:
        v0, v1, v2 = 0.0, 0.0, 0.0
        scale = 1.0
        for _ in range(10):
            u0, u1, u2 = dnoise_point(qx * scale, qy * scale, qz * scale, values, h)
            v0, v1, v2 = v0 + abs(u0 / scale), v1 + abs(u1 / scale), v2 + abs(u2 / scale)
            scale *= 2.0
        v0, v1, v2 = a * v0, a * v1, a * v2
    mx, my, mz = unit(mx + v0, my + v1, mz + v2)
    m = inverse
    return unit(mx * m[tex, 0, 0] + my * m[tex, 1, 0] + mz * m[tex, 2, 0],
                 mx * m[tex, 0, 1] + my * m[tex, 1, 1] + mz * m[tex, 2, 1],
                 mx * m[tex, 0, 2] + my * m[tex, 1, 2] + mz * m[tex, 2, 2])


@kernel(inline=True)
def mirror(dx, dy, dz, nx, ny, nz, wx, wy, wz, tilted):
    """d mirrored about n (not normalised); about a ``tilted`` normal, kept above the surface's
    own normal w as tracer/integrator.py's ``reflect`` does."""
    dn = dx * nx + dy * ny + dz * nz
    rx, ry, rz = dx - 2.0 * dn * nx, dy - 2.0 * dn * ny, dz - 2.0 * dn * nz
    if tilted:
        below = rx * wx + ry * wy + rz * wz
        if below < 0.0:
            if rx * nx + ry * ny + rz * nz < 0.0:
                dw = dx * wx + dy * wy + dz * wz
                return dx - 2.0 * dw * wx, dy - 2.0 * dw * wy, dz - 2.0 * dw * wz
            return rx - 2.0 * below * wx, ry - 2.0 * below * wy, rz - 2.0 * below * wz
    return rx, ry, rz


def illuminate(n, d, p, body, pigment, finish, diffuse, brilliance, phong, phong_size, specular, roughness,
               metallic, l, reach, lit, highlights, wavelength, generator, values, h, color):
    """Add each light's diffuse light and highlights to ``color`` at the hits (world points ``p``)
    it reaches.

    ``l`` (lights, N, 3) are unit directions to the lights, ``reach`` the light
    arriving (colour, attenuation and shadows already applied), ``lit`` where
    it arrives at all; ``highlights`` is 0 for shadowless lights (no highlights).
    ``finish`` holds each hit's row of ``layout.FINISH`` (iridescence, crand).
    """
    for k in range(l.shape[0]):
        for i in range(n.shape[0]):
            if lit[k, i] == 0:
                continue
            nx, ny, nz = n[i, 0], n[i, 1], n[i, 2]
            lx, ly, lz = l[k, i, 0], l[k, i, 1], l[k, i, 2]
            dx, dy, dz = d[i, 0], d[i, 1], d[i, 2]
            r0, r1, r2 = reach[k, i, 0], reach[k, i, 1], reach[k, i, 2]
            if finish[i, FINISH.IRID] > 0:
                g0, g1, g2 = irid_tint(finish, i, wavelength, lx, ly, lz, dx, dy, dz, nx, ny, nz, p[i, 0], p[i, 1],
                                       p[i, 2], generator, values, h)
                r0, r1, r2 = r0 * g0, r1 * g1, r2 * g2
            kd, kp, kw = lit_by(lx, ly, lz, nx * lx + ny * ly + nz * lz, dx, dy, dz, nx, ny, nz, diffuse[i],
                                brilliance[i], phong[i], phong_size[i], specular[i], roughness[i], metallic[i],
                                highlights[k] != 0)
            q = 0.0
            if finish[i, FINISH.CRAND] > 0 and diffuse[i] > 0:
                q = finish[i, FINISH.CRAND] * crand_random(p[i, 0], p[i, 1], p[i, 2], k)
            color[i, 0] += r0 * (body[i, 0] * kd + pigment[i, 0] * (kp - q) + kw)
            color[i, 1] += r1 * (body[i, 1] * kd + pigment[i, 1] * (kp - q) + kw)
            color[i, 2] += r2 * (body[i, 2] * kd + pigment[i, 2] * (kp - q) + kw)
