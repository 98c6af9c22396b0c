"""Test oracle: POV-Ray's local illumination in numpy, a batch of points at a time.

Once tracer/lighting.py's terms and tracer/integrator.py's numpy shading loop; the tracer
now always shades with the kernels' ``illuminate``, and tests/test_lighting.py checks it
against this reading.
"""
import numpy as np

from tracer.lighting import dot, normalize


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


def shade(n, d, body, pigment, diffuse, brilliance, phong, phong_size, specular, roughness, metallic,
          l, reach, lit, highlights, color):
    """``illuminate``'s sum over the lights, added to ``color`` (its arguments, in numpy)."""
    view = -d
    reflected = d - 2.0 * dot(d, n)[:, None] * n
    for k in range(len(l)):
        r = np.nonzero(lit[k])[0]
        if not len(r):
            continue
        nl, ll = n[r], l[k][r]
        color[r] += reach[k][r] * body[r] * diffuse_term(nl, ll, diffuse[r], brilliance[r])[:, None]
        if not highlights[k]:
            continue
        k_high = (phong_term(reflected[r], ll, phong[r], phong_size[r])
                  + specular_term(nl, ll, view[r], specular[r], roughness[r]))
        color[r] += reach[k][r] * highlight_tint(nl, ll, pigment[r], metallic[r]) * k_high[:, None]
    return color
