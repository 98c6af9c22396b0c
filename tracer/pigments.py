"""The colours pigments give batches of points: each hit's texture pigment, and the sky
sphere's for rays that escape.

The integrator shades with them; the whole-tree kernel (``tracer/paths.py``)
leaves a record for each pattern it does not colour itself and for each ray
that escapes to a sky sphere, and those records are coloured here in one batch.
"""
from __future__ import annotations

import numpy as np

from .patterns.surface import rows_of


def transmitted_filter(pigment):
    """The colour light keeps passing through a surface: filter * rgb + transmit."""
    return pigment[:, :3] * pigment[:, 3:4] + pigment[:, 4:5]


def texture_ids(tex) -> np.ndarray:
    """The distinct texture ids in ``tex`` (small non-negative ints), sorted."""
    return np.flatnonzero(np.bincount(tex)) if len(tex) else np.zeros(0, np.int64)


def pigment_colors(ps, tex, ppoint, surface=None) -> np.ndarray:
    """Pigment colour (N, 5) of each hit, evaluated per texture in texture space (``surface``: the
    hits, for the patterns that need them: tracer/patterns/surface.py)."""
    out = np.empty((len(tex), 5))
    for tid in texture_ids(tex):
        sel = tex == tid
        texture = ps.table.textures[tid]
        q = ppoint[sel]
        if texture.pigment.is_constant:
            out[sel] = texture.pigment.color
            continue
        q = texture.transform.inverse_point(q)
        out[sel] = texture.pigment.colors(q, rows_of(surface, sel))
    return out


def sky(ps, d, escaped, passed_out=None, background=None) -> np.ndarray:
    """What rays that hit nothing see: the sky sphere's pigments over the background (``ps``'s, or
    the colour ``background``).  ``passed_out`` (N, 3), when given, receives what the sky sphere
    lets through of the background (ones without one), for the alpha channel (``tracer/alpha.py``)."""
    n = len(d)
    color = np.broadcast_to(ps.background if background is None else background, (n, 3)).copy()
    if passed_out is not None:
        passed_out[:] = 1.0
    sphere = ps.scene.sky_sphere
    if sphere is None or not sphere.pigments or not escaped.any():
        return color
    rows = np.nonzero(escaped)[0]
    p = sphere.transform.inverse_point(d[rows])
    total = np.zeros((len(rows), 3))
    if ps.settings.language_version < 3.7:
        # 3.6's layering: each layer's opacity is scaled by what the layers above let through
        filt = np.ones((len(rows), 5))
        through = np.ones(len(rows))
        for pigment in reversed(sphere.pigments):
            c = pigment.colors(p)
            total += c[:, :3] * (through * (1.0 - c[:, 3] - c[:, 4]))[:, None]
            filt *= c
            through = np.abs(filt[:, 3]) + np.abs(filt[:, 4])
        color[rows] = total * sphere.emission + color[rows] * transmitted_filter(filt)
        return color
    passed = np.ones((len(rows), 3))
    for pigment in reversed(sphere.pigments):
        c = pigment.colors(p)
        opacity = 1.0 - c[:, 3] - c[:, 4]
        total += c[:, :3] * opacity[:, None] * passed * sphere.emission
        passed *= transmitted_filter(c)
    color[rows] = total + color[rows] * passed
    if passed_out is not None:
        passed_out[rows] = passed
    return color
