"""The filter colour POV-Ray 3.7 gives the bands of a photon split by dispersion.

A photon refracted through a surface is tinted by the surface's filter colour, which POV-Ray keeps
in one variable of the thread (GFilCol), set at every surface a photon refracts through.  The bands
of a split photon are traced one after another, each to its end: band 0 takes the splitting
surface's filter, but each later band takes whatever the variable holds by then, the filter of the
last surface refracted through in the bands before it (in POV-Ray's depth-first order), or the
splitting surface's where none was.  povc traces photons breadth first, so it records every
refracting surface and every split on a first pass (``BandFilters.factors``) and, where that
changes a band's tint, traces the photons again with each later band's colour scaled by the
filter it gets over the one it was given.
"""
from __future__ import annotations

import numpy as np

from .leg_paths import PATH_BASE, PATH_DIGITS


class BandFilters:
    """The refracting surfaces and splits of one light's photons at one target (first pass), or the
    known scaling of split bands' colours (``known``, the second pass)."""

    def __init__(self, known=None):
        self.known = known
        self.surfaces = []      # (photon (K,), leg key (K,), filter colour (K, 3))
        self.splits = []        # (photon (S,), the bands' leg keys (S, B), their level, filter (S, 3))

    def refracting(self, photon, key, filt) -> None:
        """Photons ``photon`` refracting through surfaces of filter colours ``filt`` (K, 3) on their
        legs ``key`` (``path_order``)."""
        if self.known is None and len(photon):
            self.surfaces.append((np.asarray(photon), np.asarray(key), np.asarray(filt, float)))

    def split(self, photon, keys, level, filt) -> None:
        """Photons ``photon`` split into bands on legs ``keys`` (S, B), in band order, at trace level
        ``level`` (their legs'), through surfaces of filter colours ``filt`` (S, 3)."""
        if self.known is None and len(photon):
            self.splits.append((np.asarray(photon), np.asarray(keys), int(level), np.asarray(filt, float)))

    def scale(self, photon, key) -> np.ndarray:
        """What the colours (N, 3) of the band legs ``key`` of photons ``photon`` are multiplied by."""
        if not self.known:
            return np.ones((len(photon), 3))
        return np.array([self.known.get((int(p), int(k)), (1.0, 1.0, 1.0)) for p, k in zip(photon, key)],
                        float).reshape(-1, 3)

    def factors(self) -> dict:
        """(photon, band leg key) -> the scaling (3,) of that band's colour, where it is not 1."""
        if not self.splits:
            return {}
        photon = np.concatenate([s[0] for s in self.surfaces]) if self.surfaces else np.zeros(0, np.int64)
        key = np.concatenate([s[1] for s in self.surfaces]) if self.surfaces else np.zeros(0, np.int64)
        filt = np.concatenate([s[2] for s in self.surfaces]) if self.surfaces else np.zeros((0, 3))
        order = np.lexsort((key, photon))
        photon, key, filt = photon[order], key[order], filt[order]
        out = {}
        for owners, keys, level, split_filt in self.splits:
            # a band leg's descendants have keys up to its own plus one step of its digit
            span = PATH_BASE ** (PATH_DIGITS - min(level - 1, PATH_DIGITS))
            for row in range(len(owners)):
                p = owners[row]
                lo, hi = np.searchsorted(photon, p, "left"), np.searchsorted(photon, p, "right")
                held = split_filt[row]
                for b in range(1, keys.shape[1]):
                    # the last refraction in the bands before b (their trees: keys from band 0's
                    # leg to the end of band b-1's)
                    first, last = keys[row, 0], keys[row, b - 1] + span
                    at = lo + np.searchsorted(key[lo:hi], last, "left") - 1
                    if at >= lo and key[at] >= first:
                        held = filt[at]
                    given = split_filt[row]
                    with np.errstate(divide="ignore", invalid="ignore"):
                        ratio = np.where(given != 0, held / np.where(given != 0, given, 1.0), 1.0)
                    if not np.allclose(ratio, 1.0):
                        out[(int(p), int(keys[row, b]))] = ratio
        return out
