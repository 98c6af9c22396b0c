"""The photon map: the stored photons in a kd-tree, as POV-Ray keeps them, and its gather radius.

POV-Ray packs each photon's colour into four bytes (RGBE with the exponent offset by 250) and the
direction it came from into two signed bytes (theta, phi in steps of pi / 127); povc stores the
same, so that gathered light agrees.  Without ``radius`` in the scene the smallest gather radius
is estimated as POV-Ray does: from the density around randomly sampled photons (enough to gather
``max_gather`` of them at the average density), widened where many samples lie below 70% of it.
"""
from __future__ import annotations

import numpy as np

from ..kd_tree import kd_tree
from . import gathering
from .kd_search import KdLayout
from .random import CRandom
from .shooting import Stored

RGBE_OFFSET = 250
ANGLE_STEPS = 127.0


def rgbe_bytes(color) -> np.ndarray:
    """Colours (N, 3) packed as POV-Ray's photons keep them (N, 4 unsigned bytes): 8-bit mantissas
    r, g, b over a shared exponent byte (0: black)."""
    color = np.asarray(color, dtype=np.float32)
    v = color.max(axis=1)
    out = np.zeros((len(color), 4), np.uint8)
    ok = v >= 1e-32
    mantissa, e = np.frexp(v[ok])
    scale = (mantissa * np.float32(256.0) / v[ok]).astype(np.float32)
    out[ok, :3] = np.floor(color[ok] * scale[:, None]).astype(np.int64) & 0xFF
    out[ok, 3] = (e.astype(np.int64) + RGBE_OFFSET) & 0xFF       # an unsigned byte, as in POV-Ray
    return out


def rgbe_colors(rgbe) -> np.ndarray:
    """The colours (N, 3) of packed RGBE photons (N, 4 bytes)."""
    rgbe = np.asarray(rgbe, np.int64)
    f = np.ldexp(np.float32(1.0), (rgbe[:, 3] - (RGBE_OFFSET + 8)).astype(np.int32)).astype(np.float32)
    return np.where(rgbe[:, 3:4] != 0, rgbe[:, :3] * f[:, None], 0.0).astype(np.float64)


def packed_colors(color) -> np.ndarray:
    """Colours (N, 3) as POV-Ray's photons keep them: 8-bit mantissas over a shared exponent."""
    return rgbe_colors(rgbe_bytes(color))


def angle_bytes(toward) -> np.ndarray:
    """Unit directions (N, 3) packed as POV-Ray's photons keep them: theta and phi (N, 2) as signed
    bytes, in steps of pi / 127."""
    d = np.asarray(toward, dtype=np.float64)
    horizontal = np.sqrt(d[:, 0] ** 2 + d[:, 2] ** 2)
    with np.errstate(invalid="ignore", divide="ignore"):
        phi = np.arccos(np.clip(d[:, 0] / horizontal, -1.0, 1.0))
    phi = np.where(horizontal > 0, phi, 0.0)
    phi = np.where(d[:, 2] < 0, -phi, phi)
    theta = np.arccos(np.clip(horizontal, -1.0, 1.0))
    theta = np.where(d[:, 1] < 0, -theta, theta)
    # C's conversion to signed char truncates toward zero
    return np.stack([np.trunc(theta * ANGLE_STEPS / np.pi), np.trunc(phi * ANGLE_STEPS / np.pi)], axis=1).astype(np.int8)


def angle_directions(angles) -> np.ndarray:
    """The unit directions (N, 3) of packed theta and phi bytes (N, 2)."""
    t, p = (np.asarray(angles, np.float64).T * np.pi / ANGLE_STEPS)
    return np.stack([np.cos(t) * np.cos(p), np.sin(t), np.cos(t) * np.sin(p)], axis=1)


def packed_directions(toward) -> np.ndarray:
    """Unit directions (N, 3) as POV-Ray's photons keep them: theta and phi in signed bytes."""
    return angle_directions(angle_bytes(toward))


class PhotonMap:
    """Stored photons: where (N, 3), their colour (N, 3) and the unit direction they came from
    (N, 3), as POV-Ray packs them, laid out in POV-Ray's kd-tree; the gather radius and its step."""

    def __init__(self, stored: Stored, settings, packed=None, media=False, rand=None, info=None):
        """``packed``: (RGBE bytes (N, 4), theta and phi bytes (N, 2), split bytes (N,)) of photons
        read from a file, whose ``stored`` colour and direction are then not used; ``info``: the
        split axes (N,) of photons in POV-Ray's kd-tree order (``kd_order``).  ``media``: the photons deposited
        in media (gathered in a ball, their radius settings the third and fourth of ``radius``);
        ``rand``: the C library's rand() the radius estimates share (the surface map's first)."""
        self.point = np.ascontiguousarray(stored.point, dtype=np.float64)
        if packed is None:
            self.color = packed_colors(stored.color)
            self.toward = packed_directions(stored.toward)
        else:
            self.color, self.toward = rgbe_colors(packed[0]), angle_directions(packed[1])
            info = packed[2]
        self.info = info
        # POV-Ray's tree, as its gathers walk it (surfaces; media maps where laid out in it); the
        # media's gathers search a scipy tree
        self.layout = None if info is None else KdLayout(self.point, info)
        self.tree = kd_tree(self.point) if media else None
        self.settings = settings
        radius, multiplier = ((settings.media_radius, settings.media_radius_multiplier) if media
                              else (settings.radius, settings.radius_multiplier))
        self.min_radius = radius if radius > 0 else self.estimated_radius(media, rand)
        self.min_radius *= multiplier
        if media:
            self.min_radius *= 2.0          # POV-Ray doubles a media map's radius
        self.radius_step = 2.0 * self.min_radius
        self.steps = 2

    def light(self, ps, p, n, raw, d, tex, pigment, opacity):
        """The light (N, 3) photons bring to shaded hits (``gathering.photon_light``)."""
        return gathering.photon_light(ps, self, p, n, raw, d, tex, pigment, opacity)

    def __len__(self):
        return len(self.point)

    def nearest(self, points, size):
        """(count (N,), radius (N,)) of plain gathers of up to ``max_gather`` photons around ``points``
        within ``size``: the radius is ``size`` unless more photons were there than gathered.  In
        POV-Ray's tree, as POV-Ray's gather finds them (``kd_search.py``); else the nearest."""
        if self.layout is not None:
            _, count, radius = self.layout.gather(points, size, self.settings.max_gather)
        else:
            _, count, radius = gathering.gather(self, points, None, size)
        return count, radius

    def estimated_radius(self, media=False, rand=None) -> float:
        """POV-Ray's estimate of the smallest gather radius (its setGatherOptions): from the
        photons' density around ones picked by rand(), per area on surfaces, per volume in media."""
        n = len(self.point)
        samples = int(min(max(n // 20, 100), 1000))
        rand = CRandom(1) if rand is None else rand
        per = (lambda c, r: 3.0 * c / (4.0 * np.pi * r * r * r)) if media else (lambda c, r: c / (np.pi * r * r))
        pick = np.array([rand.next() % n for _ in range(samples)])
        count, r = self.nearest(self.point[pick], 10000000.0)
        density = np.zeros(samples)
        total = 0.0
        for i in range(samples):
            # a sample gathering all its photons at one point counts as the average so far
            density[i] = per(count[i], r[i]) if r[i] > 0 else (total / i if i else 0.0)
            total += density[i]
        average = total / samples
        if media:
            radius = float((3.0 * self.settings.max_gather / (average * np.pi * 4.0)) ** 0.3333)
        else:
            radius = float(np.sqrt(self.settings.max_gather / (average * np.pi)))
        pick = np.array([rand.next() % n for _ in range(samples)])
        count, r = self.nearest(self.point[pick], radius)
        ok = r > 0
        dens = np.where(ok, per(count, np.where(ok, r, 1.0)), 0.0)
        sparse = int(np.sum(ok & (dens < average * 0.7) & (dens > average * 0.05)))
        return radius * (1.0 + 20.0 * sparse / samples)
