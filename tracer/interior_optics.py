"""What an object's interior does to light crossing its surface: the direction it goes on in and
the interior beyond (refraction, total internal reflection), and the fading over the distance
it travelled inside.  Pure functions of the texture table (``TextureTable``), for eye rays,
shadow rays and photons alike.
"""
from __future__ import annotations

import numpy as np

from . import lighting as L
from .dispersion import banded_ratio
from .prepared_scene import TextureTable


def relative_ior(ps, tex, medium, inside=None) -> np.ndarray:
    """The ratio of indices (N,) POV-Ray's ComputeRelativeIOR gives rays meeting surfaces of textures
    ``tex``: the surface's interior's over the ray's (its inverse where the ray leaves its only
    interior), from the rays' lists of interiors ``inside`` (``InteriorLists``), else their one ``medium``."""
    if inside is not None:
        return ps.interior_lists.reflection_ratio(inside, tex)
    tb = ps.table
    hit = tb.interior[tex]
    leaving = (medium >= 0) & (medium == hit)
    return np.where(leaving, 1.0 / tb.iors[hit], tb.iors[hit] / tb.iors[medium])     # index -1: the air


def refraction(table: TextureTable, d, n, tex, medium, crossing=None, dispersion_ratio=None, unit=True):
    """Where rays along unit ``d`` go on through surfaces of textures ``tex`` (``n`` their shading normals),
    from interior ``medium`` (-1 the air): (directions (N, 3), the interiors beyond, whether the
    rays leave the surface's interior, whether they bend, whether they are totally reflected instead).

    ``crossing``: (the ratio of indices, whether the surface's interior is left, the innermost
    interior beyond), as the rays' lists of interiors decide (``InteriorLists.crossing``).  Without,
    the medium changes one at a time: from the air into the hit object's interior, back out
    when it hits the interior it is in, or from one interior into another.  Directions by Heckbert's
    method (rays that do not bend, or are totally reflected, keep ``d``).  ``dispersion_ratio``: the
    ratio of the two sides' dispersions, which bends the rays of one band of the spectrum by their
    own ratio of indices (``tracer/dispersion.py``).  ``unit`` False: the directions as Heckbert's
    formula gives them, not renormalised (POV-Ray's photons: their last bits, and so where they
    land to the bit).
    """
    if crossing is not None:
        ratio, leaving, new_medium = crossing
    else:
        hit_interior = table.interior[tex]
        leaving = (medium >= 0) & (medium == hit_interior)
        new_medium = np.where(leaving, -1, hit_interior)
        iors = table.iors                                            # index -1 is the air
        ratio = iors[medium] / iors[hit_interior]
        ratio = np.where(leaving, iors[hit_interior], ratio)
    direction = d.copy()
    # a tilted normal may face away from the ray: POV-Ray refracts about it turned to face the ray
    along = L.dot(d, n)
    n = np.where((along <= 0.0)[:, None], n, -n)
    cos = np.abs(along)
    bends = np.abs(ratio - 1.0) >= 1e-10
    if dispersion_ratio is not None:
        ratio, dispersive = banded_ratio(ratio, dispersion_ratio)
        bends |= dispersive
    k = 1.0 + ratio * ratio * (cos * cos - 1.0)
    total = bends & (k < 0)
    ok = bends & ~total
    bent = ratio[ok, None] * d[ok] + (ratio[ok] * cos[ok] - np.sqrt(k[ok]))[:, None] * n[ok]
    direction[ok] = L.normalize(bent) if unit else bent
    return direction, new_medium, leaving, bends, total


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


def passing_share(table: TextureTable, interior_ids) -> np.ndarray | None:
    """The share (N,) of the light reaching surfaces of interiors ``interior_ids`` (-1: none) that goes
    on through them: POV-Ray's old refraction amount (a finish's ``refraction``, 1 unless given),
    which dims eye rays' refracted light and photons, not shadows; None where every share is 1."""
    shares = np.array([interior.refraction for interior in table.interiors] + [1.0])
    if np.all(shares == 1.0):
        return None
    return shares[interior_ids]
