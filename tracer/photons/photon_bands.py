"""Photons through dispersive interiors, as POV-Ray 3.7 refracts them (ComputeRefractionForPhotons).

A white photon refracted where the dispersions of the two sides differ is split into the bands
of the spectrum (the entered interior's dispersion_samples), each tinted by its band's hue over
the number of bands and refracted with its own ratio of indices (``tracer/dispersion.py``); a
photon split already keeps its band, and later dispersive surfaces bend it by that band's ratio.
A split photon's bands are not a total internal reflection of the photon, even where some are
reflected so (POV-Ray's split reports none).
"""
from __future__ import annotations

import numpy as np

from ..dispersion import (NONE_EPSILON, band_hue, crossing_dispersion, interior_dispersions,
                          monochromatic)
from ..interior_optics import refraction

WHITE = -1      # the band of a photon not split


def refracted_bands(ps, d, n, owner, medium, band, bands):
    """Refraction of photons along unit ``d`` through surfaces of textures ``owner`` (``n`` facing
    them) from interiors ``medium``, carrying bands ``band`` of ``bands`` (WHITE: not split): per
    photon going on, (the row of its incoming photon, its direction, its interior beyond, whether it
    was totally reflected, whether that counts as the photon's total reflection, its tint (K, 3),
    its band, its bands), the bands of one photon in order."""
    dispersions = interior_dispersions(ps.table.interiors)
    rows = np.arange(len(d))
    if dispersions is None:
        direction, beyond, _, _, tir = refraction(ps.table, d, n, owner, medium, unit=False)
        return rows, direction, beyond, tir, tir, np.ones((len(d), 3)), band, bands
    interior = ps.table.interior[owner]
    ratio, samples = crossing_dispersion(dispersions, interior, medium)
    dispersive = (np.abs(ratio - 1.0) >= NONE_EPSILON) & (interior >= 0)
    parts = []

    def refract(r, b, count, tint, split):
        if not len(r):
            return
        if b == WHITE:
            direction, beyond, _, _, tir = refraction(ps.table, d[r], n[r], owner[r], medium[r], unit=False)
        else:
            with monochromatic(b, count):
                direction, beyond, _, _, tir = refraction(ps.table, d[r], n[r], owner[r], medium[r],
                                                          dispersion_ratio=ratio[r], unit=False)
        parts.append((r, np.full(len(r), max(b, 0)), direction, beyond, tir, tir & ~split,
                      np.broadcast_to(tint, (len(r), 3)), np.full(len(r), b), np.full(len(r), count)))

    plain = ~dispersive | (band != WHITE)
    white_plain = np.nonzero(plain & (band == WHITE))[0]
    refract(white_plain, WHITE, 0, np.ones(3), False)
    banded = np.nonzero(plain & (band != WHITE))[0]
    for b, count in {(int(x), int(y)) for x, y in zip(band[banded], bands[banded])}:
        r = banded[(band[banded] == b) & (bands[banded] == count)]
        refract(r, b, count, np.ones(3), False)
    split = np.nonzero(~plain)[0]
    for count in np.unique(samples[split]):
        r = split[samples[split] == count]
        for b in range(int(count)):
            refract(r, b, int(count), band_hue(b, int(count)) / count, True)
    r, order_band, direction, beyond, tir, total, tint, out_band, out_bands = (
        np.concatenate([p[k] for p in parts]) for k in range(9))
    order = np.lexsort((order_band, r))          # each photon's bands in order, the photons in theirs
    return (r[order], direction[order], beyond[order], tir[order], total[order], tint[order],
            out_band[order], out_bands[order])
