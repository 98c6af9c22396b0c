"""The ambient light of a batch of hits under radiosity: reused from the cache, else gathered.

POV-Ray 3.7 looks each hit up in the cache of its bounce depth; where the samples found weigh too
little (four times their weight under ``nearest_count``, or none at all in the final image unless
``always_sample``) it shoots new sample rays over the hemisphere, traces them as ordinary rays one
bounce deeper (without highlights, with radiosity's adc_bailout), averages what they see and files
the result as a new sample. POV-Ray takes samples one pixel after another, each new one reused by
the next pixels, and so does this: a batch's hits are looked up at once, then each new sample is
looked up for the hits after the one it was taken for.
"""
from __future__ import annotations

import numpy as np

from ..grey import GREY
from . import directions, octree
from .cache import SampleCache
from .settings import RadiositySettings

SMALL_WEIGHT = 0.25            # lighter rays' error bounds are widened by the difference
NEAREST_FLOOR = 0.0001         # samples whose nearest hit is closer (x the largest radius) are not kept
SIMILAR = 1e-10                # normals whose coordinates differ by less in all are the same (POV-Ray's EPSILON)
FAR = 2e10                     # the nearest distance of a sample whose rays met nothing (POV-Ray's BOUND_HUGE)


class Radiosity:
    """A render's radiosity: its settings, caches (one per bounce depth) and where the tracing is."""

    def __init__(self, settings: RadiositySettings, camera_location, trace=None):
        self.settings = settings
        self.camera = np.asarray(camera_location, np.float64)
        self.root = octree.Root()                           # one octree holds the samples of all depths
        self.caches = [SampleCache(self.root) for _ in range(settings.recursion_limit)]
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
        ``weight`` the share of the image each stands for), brightness and gray_threshold applied.

        The hits are taken in the order given, as POV-Ray takes them one after another: each looks
        the cache up as the samples taken for the hits before it left it."""
        s = self.settings
        depth = self.depth
        bounce = s.bounce(depth)
        normal = layer if s.normal else raw
        bound = s.error_bound * (1.0 if self.final else s.low_error_factor)
        bound = (bound + np.maximum(0.0, SMALL_WEIGHT - weight)) * bounce.error_factor
        smooth = self.final and depth == 0
        cache = self.caches[depth]
        light, reuse = cache.lookup(p, normal, bound, smooth)

        def enough(total):
            return (4.0 * total >= bounce.reuse_count) | (self.final and not s.always_sample and (total > 0))

        done = enough(reuse)
        i = 0
        while True:
            waiting = np.nonzero(~done[i:])[0]
            if not len(waiting):
                break
            i += int(waiting[0])
            known = len(cache)
            got = self._gather(ps, p[i], raw[i], normal[i], bounce)
            light[i] = (light[i] * reuse[i] + got) / (reuse[i] + 1.0)
            reuse[i] += 1.0
            done[i] = True
            if len(cache) > known and i + 1 < len(p):
                # the new sample, as the hits after this one find it
                rest = np.arange(i + 1, len(p))
                more, w = cache.lookup(p[rest], normal[rest], bound[rest], smooth, start=known)
                seen = np.nonzero(w > 0)[0]
                if len(seen):
                    r = rest[seen]
                    total = reuse[r] + w[seen]
                    light[r] = (light[r] * reuse[r, None] + more[seen] * w[seen, None]) / total[:, None]
                    reuse[r] = total
                    done[r] = enough(total)
            i += 1
        grey = light @ GREY
        light = light * (1.0 - s.gray_threshold) + s.gray_threshold * grey[:, None]
        return light * s.brightness

    def _directions(self, raw, normal, rays):
        """The sample directions (K, 3) POV-Ray draws for one new sample at a point with unit ``raw``
        and ``normal``, and whether it files the sample under the raw normal. Drawn round ``normal``,
        those below the surface are skipped (at most five times the count are tried, then the rest
        are drawn round the raw normal); round the raw normal every direction counts."""
        pool = directions.pool(self.settings.pool)
        size = len(pool)
        k = min(rays, size)
        cursor = self.cursor[self.depth]
        raw_mode = bool(np.sum(np.abs(raw - normal)) < SIMILAR)
        out, on_layer = [], 0
        if not raw_mode:
            tries = min(5 * k, size)
            index = (cursor + np.arange(tries)) % size
            d = directions.oriented(pool[index][None], normal[None])[0]
            ok = np.nonzero(d @ raw > 0.0)[0][:k]
            out.append(d[ok])
            on_layer = len(ok)
            cursor += int(ok[-1]) + 1 if len(ok) == k else tries
            raw_mode = len(ok) < k
        if raw_mode:
            left = k - sum(len(o) for o in out)
            index = (cursor + np.arange(left)) % size
            out.append(directions.oriented(pool[index][None], raw[None])[0])
            cursor += left
        self.cursor[self.depth] = int(cursor % size)
        on_raw = k - on_layer > on_layer
        return np.concatenate(out), on_raw

    def _gather(self, ps, p, raw, normal, bounce) -> np.ndarray:
        """A new sample at hit ``p`` (3,): the mean light (3,) its rays see, filed in the cache."""
        s = self.settings
        dirs, on_raw = self._directions(raw, normal, bounce.rays)
        count = len(dirs)
        o = np.tile(p, (count, 1))
        depth = np.full(count, np.inf)
        saved = ps.settings.adc_bailout
        self.depth += 1
        ps.settings.adc_bailout = s.adc_bailout
        try:
            seen = self.trace(ps, o, dirs, bounce.trace_level, np.full(count, max(s.adc_bailout + 1e-10, bounce.weight)),
                              distance=depth)
        finally:
            self.depth -= 1
            ps.settings.adc_bailout = saved
        seen = np.asarray(seen[:, :3], np.float64)
        if s.max_sample > 0:
            top = seen.max(axis=1)
            over = top > s.max_sample
            seen[over] *= (s.max_sample / top[over])[:, None]
        light = seen.mean(axis=0) if count else np.zeros(3)
        near = int(np.argmin(depth)) if count else 0
        nearest = float(depth[near]) if count and np.isfinite(depth[near]) else FAR
        to_nearest = dirs[near] if count and np.isfinite(depth[near]) else np.zeros(3)
        to_eye = float(np.linalg.norm(self.camera - p))
        smallest, largest = to_eye * bounce.min_reuse, to_eye * bounce.max_reuse
        inverse = float(np.sum(1.0 / depth))
        harmonic = count / inverse if inverse > 0 else np.inf
        harmonic = min(max(harmonic, smallest), largest)
        if count and nearest > largest * NEAREST_FLOOR:
            filed = raw if on_raw else normal
            radius = harmonic * s.error_bound * bounce.error_factor / octree.overfill(self.depth)
            node = octree.node_of(p, radius)
            self.root.grow(node)
            self.caches[self.depth].add(p[None], filed[None], to_nearest[None], np.array([nearest]), np.array([harmonic]),
                                        light[None], np.ones(1), np.array([node], np.int64))
        return light
