"""The ambient light of a batch of hits under radiosity: reused from the cache, else gathered.

POV-Ray 3.7 looks each hit up in the cache of its bounce depth; where the samples found weigh too
little (four times their weight under ``nearest_count``, or none at all in the final image unless
``always_sample``) it shoots new sample rays over the hemisphere, traces them as ordinary rays one
bounce deeper (without highlights, with radiosity's adc_bailout), averages what they see and files
the result as a new sample. POV-Ray takes samples one pixel after another, each new one reused by
the next pixels, and so does this: a batch's hits are looked up at once, then each new sample is
looked up for the hits after the one it was taken for. Samples are taken several at once where
none could be reused by the others (their rays traced in order, so that the samples of the next
bounce are taken in POV-Ray's order too).
"""
from __future__ import annotations

import numpy as np

from ..grey import GREY
from ..tolerances import MAX_DISTANCE
from . import directions, importance, octree
from .cache import SampleCache
from .settings import RadiositySettings

SMALL_WEIGHT = 0.25            # lighter rays' error bounds are widened by the difference
NEAREST_FLOOR = 0.0001         # samples whose nearest hit is closer (x the largest radius) are not kept
SIMILAR = 1e-10                # normals whose coordinates differ by less in all are the same (POV-Ray's EPSILON)
TOGETHER = 256                 # at most this many samples taken at once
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
        self.closest_hit = None                             # and integrator.closest_hit (importance's)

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
            waiting = np.nonzero(~done[i:])[0] + i
            if not len(waiting):
                break
            chosen = self._independent(p, bound, waiting, bounce)
            got, filed, quality = self._gather(ps, p[chosen], raw[chosen], normal[chosen], bounce)
            light[chosen] = (light[chosen] * reuse[chosen, None] + got * quality[:, None]) / (
                reuse[chosen, None] + quality[:, None])
            reuse[chosen] += quality
            done[chosen] = True
            for j, number in zip(chosen, filed):
                if number < 0 or j + 1 >= len(p):
                    continue
                # the new sample, as the hits after its own find it
                rest = np.arange(j + 1, len(p))
                more, w = cache.lookup(p[rest], normal[rest], bound[rest], smooth, start=number, stop=number + 1)
                seen = np.nonzero(w > 0)[0]
                if len(seen):
                    r = rest[seen]
                    total = reuse[r] + w[seen]
                    light[r] = (light[r] * reuse[r, None] + more[seen] * w[seen, None]) / total[:, None]
                    reuse[r] = total
                    done[r] = enough(total)
            i = int(chosen[-1]) + 1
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

    def _independent(self, p, bound, waiting, bounce) -> np.ndarray:
        """The first hits of ``waiting`` (in order) whose samples can be taken at once: none within
        reach of a sample taken for one before it (a sample reaches at most its largest radius x
        the error bound), so that taking them together is taking them one after another."""
        first = waiting[0]
        largest = np.linalg.norm(self.camera - p[waiting[:TOGETHER]], axis=1) * bounce.max_reuse
        chosen = [0]
        for k in range(1, len(largest)):
            j = waiting[k]
            gap = np.linalg.norm(p[waiting[chosen]] - p[j], axis=1)
            if np.any(gap < largest[chosen] * bound[j]):
                break
            chosen.append(k)
        return waiting[np.array(chosen)] if len(chosen) > 1 else np.array([first])

    def _gather(self, ps, p, raw, normal, bounce):
        """New samples at hits ``p`` (N, 3), taken in order: the mean light (N, 3) their rays see,
        the number each is filed under in the cache (-1: not kept) and each one's quality (N,: the
        mean weight of its rays, 1 without importance; it weighs the sample wherever it is reused)."""
        s = self.settings
        drawn = [self._directions(raw[k], normal[k], bounce.rays) for k in range(len(p))]
        counts = np.array([len(d) for d, _ in drawn])
        dirs = np.concatenate([d for d, _ in drawn])
        rows = np.repeat(np.arange(len(p)), counts)
        o = p[rows]
        depth = np.full(len(o), np.inf)
        saved = ps.settings.adc_bailout
        self.depth += 1
        ps.settings.adc_bailout = s.adc_bailout
        weight = None           # each ray's weight in its sample's mean (importance's; None: all alike)
        try:
            traced = np.arange(len(o))
            if getattr(ps, "radiosity_importance", None) is not None:      # (a stand-in scene may have none)
                traced, weight = self._important(ps, o, dirs, counts, bounce, depth)
            reach = np.full(len(traced), np.inf)
            seen = np.zeros((len(o), 3))
            if len(traced):
                seen[traced] = np.asarray(self.trace(
                    ps, o[traced], dirs[traced], bounce.trace_level,
                    np.full(len(traced), max(s.adc_bailout + 1e-10, bounce.weight)), distance=reach)[:, :3], np.float64)
            depth[traced] = reach
        finally:
            self.depth -= 1
            ps.settings.adc_bailout = saved
        if s.max_sample > 0:
            top = seen.max(axis=1)
            over = top > s.max_sample
            seen[over] *= (s.max_sample / top[over])[:, None]
        light, quality = np.zeros((len(p), 3)), np.ones(len(p))
        filed = np.full(len(p), -1, np.int64)
        ends = np.cumsum(counts)
        for k, (d, on_raw) in enumerate(drawn):
            part = slice(ends[k] - counts[k], ends[k])
            if weight is not None and counts[k]:
                quality[k] = weight[part].sum() / counts[k]       # POV-Ray's qualitySum / okCount
            light[k] = self._file(p[k], raw[k], normal[k], on_raw, d, seen[part], depth[part],
                                  None if weight is None else weight[part], quality[k], bounce, filed, k)
        return light, filed, quality

    def _important(self, ps, o, dirs, counts, bounce, depth):
        """(the sample rays that count, by importance (``importance.py``), and every ray's weight),
        ``depth`` given the distances of the others, which are not traced on."""
        hit = self.closest_hit(ps, o, dirs, ps.min_hit, MAX_DISTANCE)
        found = np.where(hit.texture >= 0, ps.radiosity_importance[np.maximum(hit.texture, 0)],
                         np.float32(self.settings.default_importance))
        keep, weight = np.zeros(len(o), bool), np.zeros(len(o))
        start = 0
        for count in counts:
            part = slice(start, start + count)
            keep[part], weight[part] = importance.counted(found[part], bounce.rays)
            start += count
        weight[~keep] = 0.0
        depth[~keep] = np.where(hit.found[~keep], hit.t[~keep], np.inf)
        return np.nonzero(keep)[0], weight

    def _file(self, p, raw, normal, on_raw, dirs, seen, depth, weight, quality, bounce, filed, k) -> np.ndarray:
        """The light (3,) of one new sample at ``p`` from its rays (directions, what they saw, how
        far, their weights: None for all alike), filed in the cache as POV-Ray files it, with its
        ``quality`` (its number into ``filed[k]``)."""
        s = self.settings
        count = len(dirs)
        if not count:
            return np.zeros(3)
        if weight is None:
            light = seen.mean(axis=0)
        else:
            total = weight.sum()
            light = (seen * weight[:, None]).sum(axis=0) / total if total > 0 else np.zeros(3)
        near = int(np.argmin(depth))
        met = bool(np.isfinite(depth[near]))
        nearest = float(depth[near]) if met else FAR
        to_nearest = dirs[near] if met else np.zeros(3)
        to_eye = float(np.linalg.norm(self.camera - p))
        smallest, largest = to_eye * bounce.min_reuse, to_eye * bounce.max_reuse
        inverse = float(np.sum(1.0 / depth))
        harmonic = count / inverse if inverse > 0 else np.inf
        harmonic = min(max(harmonic, smallest), largest)
        if nearest > largest * NEAREST_FLOOR:
            radius = harmonic * s.error_bound * bounce.error_factor / octree.overfill(self.depth)
            node = octree.node_of(p, radius)
            self.root.grow(node)
            cache = self.caches[self.depth]
            filed[k] = len(cache)
            cache.add(p[None], (raw if on_raw else normal)[None], to_nearest[None], np.array([nearest]),
                      np.array([harmonic]), light[None], np.array([quality]), np.array([node], np.int64))
        return light
