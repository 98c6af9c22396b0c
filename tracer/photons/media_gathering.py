"""Gathering the photons deposited in media at the media's samples (POV-Ray 3.7's
ComputeMediaPhotons): around each sample point the photons within the media map's radius are
gathered as on surfaces (adaptively, in a ball: no normal flattens it), each scattering its
colour towards the ray by the media's phase function of the angle between where it came from
and the ray, and the sum is times the scattering there over the ball's volume, 4/3 pi r^3.
"""
from __future__ import annotations

import numpy as np

from ..media import phase
from .gathering import adaptive

CHUNK = 4096


class MediaPhotons:
    """The media photon map as the media integration asks it (``media.integrate``'s ``gather``)."""

    def __init__(self, pmap):
        self.map = pmap

    def __len__(self):
        return len(self.map)

    def light(self, media, points, d, scattering) -> np.ndarray:
        """The light (K, 3) the photons scatter along rays ``d`` (K, 3) at ``points`` in ``media``
        whose scattering there (density included) is ``scattering`` (K, 3)."""
        out = np.zeros((len(points), 3))
        for start in range(0, len(points), CHUNK):
            r = slice(start, start + CHUNK)
            out[r] = self._chunk(media, points[r], d[r]) * scattering[r]
        return out

    def _chunk(self, media, points, d):
        pmap = self.map
        idx, radius = adaptive(pmap, points, None)
        has = idx >= 0
        safe = np.where(has, idx, 0)
        alpha = np.einsum("nkj,nj->nk", pmap.toward[safe], d)
        k = np.where(has, phase(media, alpha.ravel()).reshape(alpha.shape), 0.0)
        total = np.einsum("nk,nkj->nj", k, pmap.color[safe])
        volume = 4.0 * np.pi * radius ** 3 / 3.0
        return np.where((volume > 0)[:, None], total / np.where(volume > 0, volume, 1.0)[:, None], 0.0)
