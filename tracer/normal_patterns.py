"""How each normal pattern changes a pattern-space normal (POV-Ray 3.7's normal.cpp functions).

Every function takes the Normal (``tracer/normals.py``), the normals ``m``
(N, 3) already in pattern space and the warped pattern-space points ``q``
(N, 3), and returns the changed normals (not unit length: the caller
normalises).

    bumps:     m += amount * DNoise(q)
    dents:     m += amount * Noise(q)^3 * DNoise(q)
    wrinkles:  m += amount * sum_{i<10} |DNoise(2^i q)| / 2^i
    ripples:   m += sum over wave sources of amount sin(2 pi (f d + phase)) (q - s) / (d count)
    waves:     as ripples, the source's frequency f_i times f, the term over f_i
    quilted:   m += amount * o * quilt_cubic(|o|), o the offset from the unit cube's centre
    facets:    the nearest of random points around the normal (or the point) / size
    bump_map:  the slope of the image's heights (amount * grey) around the point's pixel

Every other pattern takes POV-Ray's general method (:func:`sloped`): its
value v, through the ``slope_map`` when given, at the four corners of a
tetrahedron of radius ``accuracy`` around q, each pushes the normal
along its corner: m += sum_i v_i * amount * -5 * (0.02 / accuracy) * corner_i.
"""
from __future__ import annotations

import numpy as np

from . import noise as _noise
from .patterns.cellular import CRACKLE_NEIGHBOURS, nuclei
from .patterns.geometric import povray_floor, quilt_cubic
from .patterns.maps import blend_entries
from .grey import GREY
from .patterns.pigments import single
from .patterns.ripples import source_offsets
from .patterns.waves import cycloidal

# the corners of the tetrahedron the general method samples (POV-Ray's Pyramid_Vect): data
PYRAMID = np.array([[0.942809041, -0.333333333, 0.0],
                    [-0.471404521, -0.333333333, 0.816496581],
                    [-0.471404521, -0.333333333, -0.816496581],
                    [0.0, 1.0, 0.0]])
SLOPE_FUDGE = -5.0          # POV-Ray's factor on bump_size in the general method
DEFAULT_ACCURACY = 0.02     # the spacing the fudge factor was made for
EPSILON = 1e-10             # facets' cube of a point is floor(v - EPSILON)
FACETS_CHUNK = 8192         # points searched at once by facets (work arrays CHUNK x 81 x 3)


def _generator(pattern, generator):
    return generator if pattern.noise_generator is None else pattern.noise_generator


def bumps(pattern, m, q, generator):
    return m + pattern.amount * _noise.dnoise(q[:, 0], q[:, 1], q[:, 2])


def dents(pattern, m, q, generator):
    x, y, z = q[:, 0], q[:, 1], q[:, 2]
    n = _noise.noise(x, y, z, _generator(pattern, generator))
    return m + (n * n * n * pattern.amount)[:, None] * _noise.dnoise(x, y, z)


def wrinkles(pattern, m, q, generator):
    total = np.zeros_like(q)
    scale = 1.0
    for _ in range(10):
        total += np.abs(_noise.dnoise(q[:, 0] * scale, q[:, 1] * scale, q[:, 2] * scale) / scale)
        scale *= 2.0
    return m + pattern.amount * total


def ripples(pattern, m, q, generator):
    offsets, length, _ = source_offsets(q)
    src = pattern.source
    scalar = cycloidal(length * single(src.frequency) + single(src.phase)) * pattern.amount
    return m + np.einsum("kn,knj->nj", scalar / (length * len(length)), offsets)


def waves(pattern, m, q, generator):
    offsets, length, freq = source_offsets(q)
    src = pattern.source
    index = length * single(src.frequency) * freq[:, None] + single(src.phase)
    scalar = cycloidal(index) * pattern.amount / freq[:, None]
    return m + np.einsum("kn,knj->nj", scalar / (length * len(length)), offsets)


def quilted(pattern, m, q, generator):
    offset = q - povray_floor(q) - 0.5
    t = quilt_cubic(np.linalg.norm(offset, axis=1), pattern.source.control0, pattern.source.control1)
    return m + pattern.amount * offset * t[:, None]


def _metric_sum(dv, metric):
    """POV-Ray's facets distance (its metric 1 sums the offsets without their signs removed)."""
    if metric == 2.0:
        return np.einsum("...i,...i->...", dv, dv)
    if metric == 1.0:
        return dv.sum(axis=-1)
    return (np.abs(dv) ** metric).sum(axis=-1)


def facets(pattern, m, q, generator):
    length = np.linalg.norm(m, axis=1)
    normal = m / np.where(length > 0, length, 1.0)[:, None]
    scale = 1e6 if pattern.size < 1e-6 else 1.0 / pattern.size
    tv = (q if pattern.coords else normal) * scale
    nearest = np.empty_like(tv)
    for lo in range(0, len(tv), FACETS_CHUNK):
        t = tv[lo:lo + FACETS_CHUNK]
        cube = np.floor(t - EPSILON).astype(np.int64)
        points = nuclei(cube[:, None, :] + CRACKLE_NEIGHBOURS[None, :, :])
        best = np.argmin(_metric_sum(points - t[:, None, :], float(pattern.metric)), axis=1)
        nearest[lo:lo + FACETS_CHUNK] = points[np.arange(len(t)), best]
    if not pattern.coords:
        return nearest
    pert = _noise.dnoise(nearest[:, 0], nearest[:, 1], nearest[:, 2])
    pert = pert - normal * np.einsum("ij,ij->i", pert, normal)[:, None]
    return normal + pattern.coords * pert


def _wrapped(v, limit):
    """One step of POV-Ray's wrap of a pixel coordinate moved by at most one image."""
    return np.where(v < 0.0, v + limit, np.where(v >= limit, v - limit, v))


def _bump_heights(pattern, u, v):
    """The bump map's heights at pixel coordinates: the colour's grey, or with ``use_index`` the
    palette index (interpolated, then truncated, as POV-Ray does) of a palette image."""
    if pattern.bump_indices is not None:
        return np.trunc(pattern.bump_indices.sample(u, v)[:, 0])
    return pattern.image.sample(u, v)[:, :3] @ GREY


def bump_map(pattern, m, q, generator):
    """The normal of the triangle through three heights of the image around the point (there,
    one pixel left and up, one pixel right and up), turned into the frame of ``m``."""
    image = pattern.image
    width, height = image.size
    u, v, inside = image.image_coordinates(q)
    out = m.copy()
    rows = np.nonzero(inside)[0]
    if not len(rows):
        return out
    u, v = u[rows], v[rows]
    h1 = _bump_heights(pattern, u, v)
    u, v = _wrapped(u - 1.0, width), _wrapped(v + 1.0, height)
    h2 = _bump_heights(pattern, u, v)
    u = _wrapped(u + 2.0, width)
    h3 = _bump_heights(pattern, u, v)
    a = pattern.amount
    zero, one = np.zeros(len(rows)), np.ones(len(rows))
    side1 = np.stack([one, a * (h1 - h2), -one], axis=1)           # p1 - p2
    side2 = np.stack([2.0 * one, a * (h3 - h2), zero], axis=1)      # p3 - p2
    bump = np.cross(side2, side1)
    bump /= np.linalg.norm(bump, axis=1)[:, None]
    y_axis = m[rows].copy()
    x_axis = np.cross(y_axis, np.array([0.0, 1.0, 0.0]))
    length = np.linalg.norm(x_axis, axis=1)
    flat = length < EPSILON
    if flat.any():
        up = np.abs(y_axis[flat, 1] - 1.0) < EPSILON
        y_axis[flat] = np.where(up[:, None], [0.0, 1.0, 0.0], [0.0, -1.0, 0.0])
        x_axis[flat] = [1.0, 0.0, 0.0]
        length[flat] = 1.0
    x_axis /= length[:, None]
    z_axis = np.cross(x_axis, y_axis)
    z_axis /= np.linalg.norm(z_axis, axis=1)[:, None]
    out[rows] = x_axis * bump[:, :1] + y_axis * bump[:, 1:2] - z_axis * bump[:, 2:]
    return out


# name -> the normal function of a pattern that has its own
OWN = {"bumps": bumps, "dents": dents, "wrinkles": wrinkles, "ripples": ripples, "waves": waves,
       "quilted": quilted, "facets": facets, "bump_map": bump_map}


def hermite(t, a, b):
    """POV-Ray's Hermite_Cubic between slope_map points a = (height, slope) and b at t in [0, 1]."""
    (h1, s1), (h2, s2) = a, b
    tt = t * t
    return tt * t * (s1 + s2 + 2.0 * (h1 - h2)) - tt * (2.0 * s1 + s2 + 3.0 * (h1 - h2)) + t * s1 + h1


def slope_values(slope_map, value):
    """``value`` (N,) through a slope_map ((value, height, slope), ...): the Hermite curve of the
    entries around it, the height of the last entry beyond it."""
    keys = np.float32([e[0] for e in slope_map]).astype(np.float64)
    points = np.array([(e[1], e[2]) for e in slope_map], dtype=np.float64)
    prev, cur, frac = blend_entries(keys, value)
    a, b = points[prev], points[cur]
    curve = hermite(frac, (a[:, 0], a[:, 1]), (b[:, 0], b[:, 1]))
    return np.where(prev == cur, b[:, 0], curve)


def sloped(pattern, m, q):
    """POV-Ray's general method: the pattern's (sloped) values around ``q`` push ``m`` down the slope."""
    delta = single(pattern.accuracy)
    amount = pattern.amount * SLOPE_FUDGE * (DEFAULT_ACCURACY / delta)
    out = m.copy()
    for corner in PYRAMID:
        value = pattern.values(q + delta * corner)
        if pattern.slope_map is not None:
            value = slope_values(pattern.slope_map, value)
        out += (value * amount)[:, None] * corner
    return out
