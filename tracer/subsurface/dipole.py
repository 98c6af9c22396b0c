"""The math of POV-Ray 3.7's subsurface light transport (Jensen et al. 2001, as POV-Ray reads it).

Lengths are in millimetres (scene units times ``mm_per_unit``); scattering coefficients per
millimetre.  POV-Ray leaves out the 1/pi of the BSSRDF (its light intensities hold it already),
and so do these functions.  Everything works on numpy arrays of any shape.
"""
from __future__ import annotations

import functools

import numpy as np

# POV-Ray's EPSILON: the reduced albedo's search stops this close to the reflectance sought
EPSILON = 1e-10
# the reduced albedo is tabulated at diffuse reflectances 0, 1/100, ..., 1 (POV-Ray's ReducedAlbedoSamples)
ALBEDO_SAMPLES = 100


def fresnel_diffuse_reflectance(eta):
    """POV-Ray's approximation of the Fresnel diffuse reflectance F_dr for relative index ``eta``
    (its own, stable for any eta, not the paper's polynomial)."""
    eta = np.asarray(eta, dtype=float)
    below = eta ** 2 - eta ** 2.25
    inv = 1.0 - 1.0 / np.where(eta < 1.0, 1.0, eta)
    return np.where(eta < 1.0, below, (inv + 3.0 * inv ** 4.5) / 4.0)


def transmittance(cos_angle, eta):
    """Fresnel transmittance 1 - F of unpolarised light meeting the surface at the angle with
    cosine ``cos_angle`` (POV-Ray's ComputeFt, which takes the angle and its cosine again)."""
    c = np.asarray(cos_angle, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        g = np.sqrt(eta ** 2 + c ** 2 - 1.0)
        f = 0.5 * (g - c) ** 2 / (g + c) ** 2
        f = f * (1.0 + (c * (g + c) - 1.0) ** 2 / (c * (g - c) + 1.0) ** 2)
    # (where the root has no real value POV-Ray's clamp turns F's NaN into 0: all is let through)
    return 1.0 - np.clip(np.nan_to_num(f, nan=0.0), 0.0, 1.0)


def _uniform_reflectance(a, alpha):
    """The diffuse reflectance under uniform light of a medium of reduced albedo ``alpha``, with
    ``a`` = (1 + F_dr) / (1 - F_dr) (the paper's BRDF approximation)."""
    root = np.sqrt(3.0 * (1.0 - alpha))
    return (alpha / 2.0) * (1.0 + np.exp(-(4.0 / 3.0) * a * root)) * np.exp(-root)


@functools.lru_cache(maxsize=None)
def albedo_table(ior: float) -> np.ndarray:
    """The reduced albedo (ALBEDO_SAMPLES + 1,) giving each tabulated diffuse reflectance, for an
    interior of index ``ior``: POV-Ray's search (regula falsi from the top reflectance down, each
    search starting from the last one's bracket), stored in single precision as POV-Ray stores it."""
    out = np.zeros(ALBEDO_SAMPLES + 1, dtype=np.float32)
    out[ALBEDO_SAMPLES] = 1.0
    f_dr = float(fresnel_diffuse_reflectance(ior))
    a = (1.0 + f_dr) / (1.0 - f_dr)
    alpha, rd = 1.0, 1.0
    for i in range(ALBEDO_SAMPLES - 1, 0, -1):
        rd0, rd1 = 0.0, rd
        target = i / ALBEDO_SAMPLES
        alpha0, alpha1 = 0.0, alpha
        while abs(rd - target) >= EPSILON:
            p = (target - rd0) / (rd1 - rd0)
            alpha = alpha0 + p * (alpha1 - alpha0)
            rd = float(_uniform_reflectance(a, alpha))
            if rd < target:
                alpha0, rd0 = alpha, rd
            else:
                alpha1, rd1 = alpha, rd
        out[i] = alpha
    return out


def reduced_albedo(ior: float, reflectance):
    """The reduced albedo alpha' (same shape as ``reflectance``) of a surface whose diffuse
    reflectance is ``reflectance`` (pigment times diffuse), linear between the table's entries.
    (POV-Ray reads past its table for a reflectance above 1; povc clips it to [0, 1].)"""
    table = albedo_table(float(ior)).astype(np.float64)
    x = np.clip(np.asarray(reflectance, dtype=float), 0.0, 1.0) * ALBEDO_SAMPLES
    lo, hi = np.floor(x).astype(np.int64), np.ceil(x).astype(np.int64)
    return (1.0 - (x - lo)) * table[lo] + (x - lo) * table[hi]


def coefficients(albedo, translucency):
    """(sigma'_s, sigma'_t, sigma_a, sigma_tr) per millimetre from the reduced albedo and the
    finish's translucency (the mean free path in millimetres: sigma'_s = 1 / translucency)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        s = 1.0 / np.asarray(translucency, dtype=float)
        t = s / albedo
        a = t - s
        tr = np.sqrt(3.0 * a * t)
    return s, t, a, tr


def diffuse_term(dist_sqr, cos_in, cos_out, sigma_s, sigma_a, eta):
    """F * Rd: the dipole's diffuse reflectance between points ``dist_sqr`` square millimetres
    apart, times the Fresnel transmittances where light enters (cosine ``cos_in`` with the normal
    there) and leaves (``cos_out``)."""
    sigma_t = sigma_s + sigma_a
    alpha = sigma_s / sigma_t
    f_dr = fresnel_diffuse_reflectance(eta)
    a = (1.0 + f_dr) / (1.0 - f_dr)
    f = transmittance(np.clip(cos_in, -1.0, 1.0), eta) * transmittance(np.clip(cos_out, -1.0, 1.0), eta)
    sigma_tr = np.sqrt(3.0 * sigma_a * sigma_t)
    z_r = 1.0 / sigma_t
    d_r_sqr = z_r ** 2 + dist_sqr
    d_r = np.sqrt(d_r_sqr)
    z_v = z_r * (1.0 + a * 4.0 / 3.0)
    d_v_sqr = z_v ** 2 + dist_sqr
    d_v = np.sqrt(d_v_sqr)
    real = z_r * (sigma_tr + 1.0 / d_r) * np.exp(-sigma_tr * d_r) / d_r_sqr
    virtual = z_v * (sigma_tr + 1.0 / d_v) * np.exp(-sigma_tr * d_v) / d_v_sqr
    return f * alpha / (4.0 * np.pi) * (real + virtual)


def single_term(s_in, s_out, cos_in, cos_in_inside, cos_out, cos_out_inside, sigma_t, sigma_s, eta):
    """The single-scattering factor of light entering at cosine ``cos_in`` (refracted: ``cos_in_inside``),
    travelling ``s_in`` mm (already the refracted path) to a point ``s_out`` mm below where the eye's ray
    entered (at ``cos_out``, refracted ``cos_out_inside``): isotropic phase 1/4, both transmittances,
    both attenuations over the combined extinction."""
    f = transmittance(cos_in, eta) * transmittance(cos_out, eta)
    g = np.abs(cos_out_inside / cos_in_inside)
    sigma_tc = sigma_t + g * sigma_t
    factor = (sigma_s * f * 0.25 / sigma_tc) * (np.exp(-s_in * sigma_t) * np.exp(-s_out * sigma_t))
    return np.minimum(factor, np.finfo(float).max)
