"""What media do to photons on their way, as POV-Ray 3.7's photon rays meet them (its
PhotonTrace::ComputeLightedTexture): where a photon reaches a surface after travelling inside
hollow interiors holding media, its colour is dimmed by them and gains what they emit, the
integration of ``tracer/media.py`` with no scattering (photon rays scatter no light); the
atmosphere's media leave photons alone.  Where photons are deposited in media
(``photons { media }``), ``media_deposit.py`` takes those legs instead."""
from __future__ import annotations

import numpy as np

from .. import media as M
from ..shadow_rays import sees_volume


def _unlit(k, points, rays):
    """No light reaches a photon ray's media samples (scattering is skipped on photon rays)."""
    return np.zeros((len(points), 3)), np.zeros((len(points), 3))


def through_media(ps, color, o, d, t, media_in, solid) -> np.ndarray:
    """Colours (N, 3) of photons of ``color`` that went from ``o`` along unit ``d`` for ``t`` (N,)
    inside the media whose bits ``media_in`` holds; rays inside a solid (not hollow) object
    (``solid`` > 0) see none, as POV-Ray's hollow rays alone do."""
    out = color
    if not ps.table.any_media or not sees_volume(ps):
        return out
    held_rows = (media_in != 0) & (solid == 0)
    if not held_rows.any():
        return out
    out = color.copy()
    # the lights' spans still lay out the sampling intervals, as on every ray that is not a shadow ray
    lights = [ps.lights[i] for i in M.interacting(ps.lights)]
    for held in np.unique(media_in[held_rows]):
        sel = np.nonzero(held_rows & (media_in == held))[0]
        through, added = M.integrate(ps.table.media_within(held), lights, o[sel], d[sel], t[sel], _unlit)
        out[sel] = color[sel] * through + added
    return out
