"""Test oracle: POV-Ray's local illumination and light sources in numpy, a batch of points at a time.

Once tracer/lighting.py's terms, light rays and attenuation and tracer/integrator.py's numpy
shading loop; the tracer now always shades with the kernels' ``illuminate`` and
``toward_light``, and tests/test_lighting.py and tests/test_lights_extra.py check them against
this reading.
"""
import numpy as np

from tracer.lighting import HORIZON, dot, normalize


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


def smooth_step(low, high, x):
    """0 below ``low``, 1 from ``high`` on, the cubic 3t^2 - 2t^3 between."""
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (x - low) / (high - low)
    return np.where(x < low, 0.0, np.where(x >= high, 1.0, (3.0 - 2.0 * t) * t * t))


def light_rays(light, p):
    """Unit directions (N, 3) from points ``p`` to ``light`` and the distance along them."""
    if light.kind == "cylinder":
        axis = light.location - light.point_at
        length = float(np.sqrt(axis @ axis))
        axis = axis / length if length > 0 else axis
        depth = (light.location - p) @ axis
        l = np.broadcast_to(axis, p.shape).copy()
    else:
        to_light = light.location - p
        depth = np.sqrt(dot(to_light, to_light))
        l = to_light / np.where(depth > 0, depth, 1.0)[:, None]
    if light.parallel:
        axis = light.direction
        depth = depth * -(l @ axis)
        l = np.broadcast_to(-axis, p.shape).copy()
    return l, depth


def light_attenuation(light, p, l, depth):
    """The fraction (N,) of ``light``'s colour reaching points ``p`` along ``l`` over ``depth``."""
    att = np.ones(len(p))
    if light.kind == "spot":
        cos = l @ light.direction
        cos = np.where(depth > 0, -cos, cos)
        with np.errstate(invalid="ignore", divide="ignore"):
            att = np.where(cos > 0, np.power(np.where(cos > 0, cos, 1.0), light.tightness), 0.0)
        inner = np.cos(np.radians(light.radius))
        if inner > 0:
            outer = np.cos(np.radians(light.falloff))
            att = np.where((cos > 0) & (cos < inner), att * smooth_step(outer, inner, cos), att)
    elif light.kind == "cylinder":
        axis = light.direction
        v = p - light.location
        k = v @ axis
        r = np.sqrt(dot(v - k[:, None] * axis, v - k[:, None] * axis))
        inside = (k > 0) & (r < light.falloff)
        with np.errstate(invalid="ignore", divide="ignore"):
            x = 1.0 - r / light.falloff
            att = np.where(inside, np.power(np.where(inside, x, 1.0), light.tightness), 0.0)
            if light.radius > 0:
                edge = smooth_step(0.0, 1.0 - light.radius / light.falloff, x)
                att = np.where(inside & (r > light.radius), att * edge, att)
    if light.fade_power > 0 and abs(light.fade_distance) > HORIZON:
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            fade = 2.0 / (1.0 + np.power(depth / light.fade_distance, light.fade_power))
        att = np.where(att > 0, att * fade, att)
    return att
