"""POV-Ray's classic local illumination, for a batch of surface points.

    colour = pigment * (ambient * ambient_light + emission)
           + sum over lights that see the point of
                 light * ( pigment * diffuse * (N.L)^brilliance
                         + phong * (R.L)^phong_size
                         + specular * (N.H)^(1/roughness) )

N faces the viewer, L points to the light, R is the view ray reflected about
N, H is the half vector between L and the direction back to the viewer.
A light with N.L below 1e-10 adds nothing.  Highlights take the pigment's
colour in proportion to ``metallic``, less so at grazing light (a
Fresnel-like falloff); ``shadowless`` lights give no highlights.
"""
from __future__ import annotations

import numpy as np

# Lights this close to the horizon of a surface do not light it.
HORIZON = 1e-10


def dot(a, b):
    return np.einsum("ij,ij->i", a, b)


def normalize(v):
    length = np.sqrt(dot(v, v))
    return v / np.where(length > 0, length, 1.0)[:, None]


def face_forward(n, d):
    """Flip normals that face away from the viewer (POV-Ray shades both sides)."""
    return np.where((dot(n, d) > 0)[:, None], -n, n)


def highlight_tint(n, l, pigment, metallic):
    """Colour of highlights: the light's, moved towards the pigment's by ``metallic``."""
    if not np.any(metallic):
        return np.ones_like(pigment)
    x = np.arccos(np.clip(dot(n, l), -1.0, 1.0)) / (np.pi / 2)
    fresnel = np.clip(0.014567225 / (x - 1.12) ** 2 - 0.011612903, 0.0, 1.0)
    return 1.0 + (metallic * (1.0 - fresnel))[:, None] * (pigment - 1.0)


def diffuse_term(n, l, diffuse, brilliance):
    cos = np.clip(dot(n, l), 0.0, None)
    with np.errstate(divide="ignore", invalid="ignore"):
        return diffuse * np.where(cos > 0, np.power(cos, brilliance), 0.0)


def phong_term(reflected, l, phong, phong_size):
    cos = dot(reflected, l)
    with np.errstate(invalid="ignore"):
        return np.where((cos > 0) & (phong > 0), phong * np.power(np.clip(cos, 0, None), phong_size), 0.0)


def specular_term(n, l, view, specular, roughness):
    h = normalize(l + view)
    cos = dot(n, h)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where((cos > 0) & (specular > 0),
                        specular * np.power(np.clip(cos, 0, None), 1.0 / roughness), 0.0)
