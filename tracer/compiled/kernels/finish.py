"""What a finish does beyond the plain terms: variable and Fresnel reflection, metallic tints,
thin-film iridescence and crand's random darkening, as POV-Ray 3.7 computes them.

Each is a function of one hit (the cosine between the ray and the normal, the light's
direction, the texture's row of ``finish``: ``layout.FINISH``), used by the whole-path
kernel and, through the batch kernels at the end, by the numpy integrator.
"""

import math

from ..jit import kernel
from ..layout import FINISH
from .noise import turbulence_point

EPSILON = 1e-10          # POV-Ray's: a blend this close to 0 or 1 is the end colour itself
IRID_OCTAVES, IRID_OMEGA, IRID_LAMBDA = 5, 0.5, 2.0     # the film's turbulence (fixed in POV-Ray)


@kernel(inline=True)
def metallic_fresnel(cos):
    """POV-Ray's empirical Fresnel term of metallic highlights and reflection, at the cosine of
    the angle of incidence: 0 facing the light, 1 at grazing angles."""
    x = abs(math.acos(min(max(cos, -1.0), 1.0))) / (math.pi / 2)
    return min(max(0.014567225 / (x - 1.12) ** 2 - 0.011612903, 0.0), 1.0)


@kernel(inline=True)
def reflectivity(finish, reflection, tex, cos, ior):
    """(red, green, blue, the ray's weight factor) reflected at a hit of texture ``tex`` whose
    normal makes cosine ``cos`` with the reversed ray; ``ior`` the index ratio across the
    surface (Fresnel).  Between ``reflection_min`` (facing) and ``reflection`` (grazing)."""
    lo0, lo1, lo2 = finish[tex, FINISH.REFLECTION_MIN], finish[tex, FINISH.REFLECTION_MIN + 1], \
        finish[tex, FINISH.REFLECTION_MIN + 2]
    hi0, hi1, hi2 = reflection[tex, 0], reflection[tex, 1], reflection[tex, 2]
    if finish[tex, FINISH.FRESNEL] == 0:
        factor = max(max(hi0, hi1, hi2), max(lo0, lo1, lo2))
        falloff = finish[tex, FINISH.FALLOFF]
        frac = max(1.0 - cos, 0.0)
        if abs(falloff - 1.0) > EPSILON:
            frac = frac ** falloff
        if abs(frac) < EPSILON:
            return lo0, lo1, lo2, factor
        if abs(frac - 1.0) < EPSILON:
            return hi0, hi1, hi2, factor
        return (frac * hi0 + (1.0 - frac) * lo0, frac * hi1 + (1.0 - frac) * lo1, frac * hi2 + (1.0 - frac) * lo2,
                factor)
    # unpolarised Fresnel reflectance; past the critical angle, all of the max
    sqx = ior * ior + cos * cos - 1.0
    f = 1.0
    if sqx > 0.0:
        g = math.sqrt(sqx)
        f = 0.5 * (g - cos) ** 2 / (g + cos) ** 2
        f = f * (1.0 + (cos * (g + cos) - 1.0) ** 2 / (cos * (g - cos) + 1.0) ** 2)
        f = min(1.0, max(0.0, f))
    r0, r1, r2 = f * hi0 + (1.0 - f) * lo0, f * hi1 + (1.0 - f) * lo1, f * hi2 + (1.0 - f) * lo2
    return r0, r1, r2, max(r0, r1, r2)


@kernel(inline=True)
def metallic_reflection(finish, tex, cos, c0, c1, c2, r0, r1, r2):
    """The reflected colour ``r`` tinted by the pigment ``c`` as ``reflection { metallic }`` does."""
    m = finish[tex, FINISH.METALLIC_REFLECTION]
    if m == 0:
        return r0, r1, r2
    k = m * (1.0 - metallic_fresnel(cos))
    return r0 * (1.0 + k * (c0 - 1.0)), r1 * (1.0 + k * (c1 - 1.0)), r2 * (1.0 + k * (c2 - 1.0))


@kernel(inline=True)
def irid_tint(finish, tex, wavelength, lx, ly, lz, dx, dy, dz, nx, ny, nz, px, py, pz, generator, values, h):
    """The factors (red, green, blue) by which a thin film tints one light's contribution:
    interference of the film's thickness (turbulent at world point p) for the light's and the
    eye's angles, at POV-Ray's wavelengths ``wavelength`` (``irid_wavelength``)."""
    amount = finish[tex, FINISH.IRID]
    thickness = finish[tex, FINISH.IRID_THICKNESS]
    turbulence = finish[tex, FINISH.IRID_TURBULENCE]
    if turbulence != 0:
        noise = turbulence_point(px, py, pz, IRID_OCTAVES, IRID_OMEGA, IRID_LAMBDA, generator, values, h)
        thickness *= 1.0 + (2.0 * noise - 1.0) * turbulence
    cos_light = abs(nx * lx + ny * ly + nz * lz)
    cos_eye = abs(nx * dx + ny * dy + nz * dz)
    interference = 2.0 * math.pi * thickness * (cos_light + cos_eye)
    return (1.0 + amount * math.cos(interference / wavelength[0]), 1.0 + amount * math.cos(interference / wavelength[1]),
            1.0 + amount * math.cos(interference / wavelength[2]))


@kernel(inline=True)
def crand_random(px, py, pz, k):
    """A number in [0, 1) for crand at world point p and light k: white noise, not POV-Ray's
    sequence (which depends on the order its threads shade pixels in)."""
    s = math.sin(px * 12.9898 + py * 78.233 + pz * 37.719 + k * 4.7291) * 43758.5453
    return s - math.floor(s)


@kernel
def reflectivities(finish, reflection, tex, cos, ior, pigment, out):
    """``reflectivity`` and ``metallic_reflection`` for hits of textures ``tex`` (N,): the
    reflected colours into ``out`` (N, 4; the fourth column the weight factor)."""
    for i in range(tex.shape[0]):
        t = tex[i]
        r0, r1, r2, factor = reflectivity(finish, reflection, t, cos[i], ior[i])
        r0, r1, r2 = metallic_reflection(finish, t, cos[i], pigment[i, 0], pigment[i, 1], pigment[i, 2], r0, r1, r2)
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = r0, r1, r2, factor
