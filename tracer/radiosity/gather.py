"""The ambient light of a batch of hits under radiosity: reused from the cache, else gathered.

POV-Ray 3.7 looks each hit up in the cache of its bounce depth; where the samples found weigh too
little (four times their weight under ``nearest_count``, or none at all in the final image unless
``always_sample``) it shoots new sample rays over the hemisphere, traces them as ordinary rays one
bounce deeper (without highlights, with radiosity's adc_bailout), averages what they see and files
the result as a new sample. POV-Ray takes samples one pixel after another, each new one reused by
the next pixels; here the hits that need one are gathered in rounds, a spread-out few first, the
rest looked up again after each round.
"""
from __future__ import annotations

import numpy as np

from ..grey import GREY
from . import directions
from .cache import SampleCache
from .settings import RadiositySettings

SMALL_WEIGHT = 0.25            # lighter rays' error bounds are widened by the difference
FIRST_ROUND = 16               # hits gathered in the first round; each round doubles
NEAREST_FLOOR = 0.0001         # samples whose nearest hit is closer (x the largest radius) are not kept


class Radiosity:
    """A render's radiosity: its settings, caches (one per bounce depth) and where the tracing is."""

    def __init__(self, settings: RadiositySettings, camera_location, trace=None):
        self.settings = settings
        self.camera = np.asarray(camera_location, np.float64)
        self.caches = [SampleCache() for _ in range(settings.recursion_limit)]
        self.cursor = [0] * settings.recursion_limit      # the next pool direction, per depth
        self.depth = 0                                      # bounces below the image of the rays traced now
        self.final = True                                   # False while pretracing
        self.trace = trace                                  # integrator.trace, set by the renderer

    @property
    def active(self) -> bool:
        """Whether hits of the rays traced now get radiosity (below recursion_limit)."""
        return self.depth < self.settings.recursion_limit

    @property
    def sampling(self) -> bool:
        """Whether the rays traced now are sample rays (they see no highlights)."""
        return self.depth > 0

    @property
    def sees_volume(self) -> bool:
        """Whether the rays traced now see media, the atmosphere and fog: sample rays only with
        ``media on`` (POV-Ray traces them without its Q_VOLUME quality flag otherwise)."""
        return not self.sampling or self.settings.media

    def ambient(self, ps, p, raw, layer, weight) -> np.ndarray:
        """The light (N, 3) arriving by radiosity at hits ``p`` (raw and layer normals facing the rays,
        ``weight`` the share of the image each stands for), brightness and gray_threshold applied."""
        s = self.settings
        depth = self.depth
        bounce = s.bounce(depth)
        normal = layer if s.normal else raw
        bound = s.error_bound * (1.0 if self.final else s.low_error_factor)
        bound = (bound + np.maximum(0.0, SMALL_WEIGHT - weight)) * bounce.error_factor
        smooth = self.final and depth == 0
        cache = self.caches[depth]
        light, reuse = cache.lookup(p, normal, bound, smooth)
        enough = (4.0 * reuse >= bounce.reuse_count) | (self.final and not s.always_sample and (reuse > 0))
        need = np.nonzero(~enough)[0]
        size = FIRST_ROUND
        while len(need):
            pick = np.unique(need[np.linspace(0, len(need) - 1, min(size, len(need))).astype(np.int64)])
            known = len(cache)
            got = self._gather(ps, p[pick], raw[pick], normal[pick], bounce)
            light[pick] = (light[pick] * reuse[pick, None] + got) / (reuse[pick, None] + 1.0)
            reuse[pick] += 1.0
            rest = np.setdiff1d(need, pick)
            if len(rest):
                # the new samples, as the pixels after them would have found them
                more, w = cache.lookup(p[rest], normal[rest], bound[rest], smooth, start=known)
                total = reuse[rest] + w
                some = total > 0
                light[rest[some]] = (light[rest[some]] * reuse[rest[some], None]
                                     + more[some] * w[some, None]) / total[some, None]
                reuse[rest] = total
                enough = (4.0 * total >= bounce.reuse_count) | (self.final and not s.always_sample and (total > 0))
                rest = rest[~enough]
            need = rest
            size *= 2
        grey = light @ GREY
        light = light * (1.0 - s.gray_threshold) + s.gray_threshold * grey[:, None]
        return light * s.brightness

    def _gather(self, ps, p, raw, normal, bounce) -> np.ndarray:
        """New samples at hits ``p``: the mean light (N, 3) their rays see, filed in the cache."""
        s = self.settings
        n, pool = len(p), directions.pool(s.pool)
        k = min(bounce.rays, len(pool))
        first = self.cursor[self.depth]
        index = (first + np.arange(n * k)) % len(pool)
        self.cursor[self.depth] = int((first + n * k) % len(pool))
        d = directions.oriented(pool[index].reshape(n, k, 3), normal)
        ok = np.einsum("nkj,nj->nk", d, raw) > 0.0           # never below the surface itself
        rows, cols = np.nonzero(ok)
        o, dirs = p[rows], d[rows, cols]
        depth = np.full(len(o), np.inf)
        saved = ps.settings.adc_bailout
        self.depth += 1
        ps.settings.adc_bailout = s.adc_bailout
        try:
            seen = self.trace(ps, o, dirs, bounce.trace_level, np.full(len(o), max(s.adc_bailout + 1e-10, bounce.weight)),
                              distance=depth)
        finally:
            self.depth -= 1
            ps.settings.adc_bailout = saved
        if s.max_sample > 0:
            top = seen.max(axis=1)
            over = top > s.max_sample
            seen[over] *= (s.max_sample / top[over])[:, None]
        count = np.bincount(rows, minlength=n).astype(np.float64)
        light = np.zeros((n, 3))
        np.add.at(light, rows, seen)
        light /= np.maximum(count, 1.0)[:, None]
        inverse = np.zeros(n)
        np.add.at(inverse, rows, 1.0 / depth)
        nearest = np.full(n, np.inf)
        np.minimum.at(nearest, rows, depth)
        order = np.lexsort((depth, rows))                    # each point's nearest ray first
        firsts = order[np.searchsorted(rows[order], np.arange(n))] if len(rows) else np.zeros(0, np.int64)
        to_nearest = np.zeros((n, 3))
        has = count > 0
        to_nearest[has] = dirs[firsts[has]] if len(rows) else 0.0
        to_eye = np.linalg.norm(self.camera - p, axis=1)
        smallest, largest = to_eye * bounce.min_reuse, to_eye * bounce.max_reuse
        with np.errstate(divide="ignore"):
            harmonic = np.where(inverse > 0, count / np.where(inverse > 0, inverse, 1.0), np.inf)
        harmonic = np.clip(harmonic, smallest, largest)
        keep = has & (nearest > largest * NEAREST_FLOOR)
        self.caches[self.depth].add(p[keep], normal[keep], to_nearest[keep], nearest[keep], harmonic[keep],
                                    light[keep], np.ones(int(keep.sum())))
        return light
