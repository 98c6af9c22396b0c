"""Participating media inside hollow objects, integrated along a batch of ray segments as
POV-Ray 3.7 does (``media { }`` in an ``interior``).

A ray crossing an interior from its entry (distance 0) to where it next hits a surface
(``depth``) has its colour changed to ``colour * exp(-Od) + Te``: ``Od`` is the optical
depth (extinction = absorption + extinction factor * scattering, times any densities) and
``Te`` what the medium emits and scatters towards the viewer on the way.

The segment is cut into intervals (those lit by each light and those not, divided by
``ratio``, at least ``intervals`` of them) and each interval is sampled:

- method 3 (adaptive, the default): ``sampleCount + 1`` evenly spaced points at
  ``k / (sampleCount + 1)`` of the interval (the last point falls short of its end, as
  in POV-Ray), each pair of neighbours refined by midpoints while their colours differ by
  more than ``aa_threshold``, at most ``aa_level - 1`` times;
- methods 1 and 2: ``samples`` random (1) or stratified and jittered (2) points, then more
  random ones until the variance is below what ``confidence`` and ``variance`` allow.

Shadow rays through a medium see only its extinction: a constant medium attenuates exactly
by Beer-Lambert.  Scattering adds each light reaching the sample point (its shadow ray
attenuated by the media in turn) weighted by the phase function of ``scattering { type }``.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from .confidence import sample_thresholds
from .lights import BY_NAME
from .transform import IDENTITY, Transform

# POV-Ray's scattering types (``scattering { type, colour }``).
ISOTROPIC, MIE_HAZY, MIE_MURKY, RAYLEIGH, HENYEY_GREENSTEIN = 1, 2, 3, 4, 5
# POV-Ray's EPSILON and SMALL_TOLERANCE, as the light intervals use them.
_EPSILON, _SMALL_TOLERANCE = 1e-10, 1e-3


@dataclass
class Media:
    """One ``media { }``: its coefficients, sampling settings and density patterns.

    ``densities`` (pigments whose red, green and blue scale the coefficients) multiply;
    none means a constant density of 1.  ``transform`` takes density space to world
    space: the object's transforms given after the interior.
    """
    absorption: np.ndarray = field(default_factory=lambda: np.zeros(3))
    emission: np.ndarray = field(default_factory=lambda: np.zeros(3))
    scattering: np.ndarray = field(default_factory=lambda: np.zeros(3))
    scattering_type: int = ISOTROPIC
    eccentricity: float = 0.0
    extinction: float = 1.0
    # POV-Ray 3.5+'s defaults (parstxtr.cpp, Parse_Media)
    intervals: int = 1
    min_samples: int = 10
    max_samples: int = 10
    method: int = 3
    aa_level: int = 3
    aa_threshold: float = 0.1
    jitter: float = 0.0
    ratio: float = 0.9
    confidence: float = 0.9
    variance: float = 1.0 / 128.0
    densities: tuple = ()
    transform: Transform = IDENTITY
    collect: bool = True        # POV-Ray's collect: off, its light samples ignore photons (ignore_photons)
    origin: object = field(default=None, compare=False)     # where the scene gives it (for messages)

    @property
    def extinction_color(self) -> np.ndarray:
        return np.asarray(self.absorption, float) + self.extinction * np.asarray(self.scattering, float)

    @property
    def scatters(self) -> bool:
        return bool(np.any(np.asarray(self.scattering) != 0))

    @property
    def is_constant(self) -> bool:
        return not self.densities

    def transformed(self, t: Transform) -> "Media":
        return replace(self, transform=self.transform.then(t))

    def density(self, world) -> np.ndarray:
        """The density (K, 3) at world points (K, 3): the product of the density patterns."""
        out = np.ones((len(world), 3))
        if not self.densities:
            return out
        q = self.transform.inverse_point(world)
        for pigment in self.densities:
            out *= pigment.colors(q)[:, :3]
        return out

    def sample_thresholds(self) -> np.ndarray:
        """The variance each sample count must get below (methods 1 and 2): POV-Ray's
        chi-square confidence test."""
        return sample_thresholds(self.max_samples, self.confidence, self.variance)


def phase(media, alpha) -> np.ndarray:
    """The scattering phase (K,) averaged over ``media``, ``alpha`` the cosine between the
    direction to the light and the ray's direction."""
    k = np.zeros_like(alpha)
    for m in media:
        if m.scattering_type == RAYLEIGH:
            k += 0.799372013 * (1.0 + alpha * alpha)
        elif m.scattering_type == MIE_HAZY:
            k += 0.576655375 * (1.0 + 9.0 * (0.5 * (1.0 + alpha)) ** 8)
        elif m.scattering_type == MIE_MURKY:
            k += 0.495714547 * (1.0 + 50.0 * (0.5 * (1.0 + alpha)) ** 32)
        elif m.scattering_type == HENYEY_GREENSTEIN:
            g = m.eccentricity
            k += (1.0 - g * g) / (1.0 + g * g - 2.0 * g * alpha) ** 1.5
        else:
            k += 1.0
    return k / len(media)


def collect_photons(media) -> bool:
    """Whether light samples in ``media`` heed photons: unless every medium has ``collect off``
    (POV-Ray's litObjectIgnoresPhotons), shadow rays through refracting photon targets are dark."""
    return any(m.collect for m in media)


def interacting(lights) -> list:
    """The indices of the lights that light media: those with media_interaction, not the
    shadowless ones (POV-Ray's fill lights have no span in media)."""
    return [i for i, light in enumerate(lights) if light.media_interaction and not light.shadowless]


# ------------------------------------------------------------ lit stretches of the rays

def light_span(light, o, d, depth):
    """Where along each ray (N,) a light shines, as POV-Ray bounds it for media: (whether
    it does, from, to); its type's ``media_span`` (``tracer/lights``: point lights everywhere,
    spotlights in their cone, cylinder lights in their cylinder), within the ray's ``depth``."""
    n = len(o)
    span = BY_NAME[light.kind].media_span(light, o, d)
    if span is None:
        return np.ones(n, bool), np.zeros(n), depth.copy()
    ok, t1, t2 = span
    ok &= (t1 < depth) & (t2 > _SMALL_TOLERANCE)
    return ok, np.maximum(t1, 0.0), np.minimum(t2, depth)


def _lit_intervals(starts, ends, depth):
    """POV-Ray's lit intervals of one ray, (lit, s0, s1) in order, from the lights' spans
    (their starts and ends sorted apart, as its workaround does)."""
    if not len(starts):
        return [(False, 0.0, depth)]
    s0, s1 = sorted(starts), sorted(ends)
    out = [(False, 0.0, s0[0])] if s0[0] > 0.0 else []
    out.append([True, s0[0], s1[0]])
    last = out[-1]
    for a, b in zip(s0[1:], s1[1:]):
        if a > last[2]:
            out.append((False, last[2], a))
            last = [True, a, b]
            out.append(last)
        elif b > last[2]:
            last[2] = b
    if last[2] < depth:
        out.append((False, last[2], depth))
    return [tuple(x) for x in out]


def _sample_intervals(lit, lead: Media):
    """The sampling intervals (lit, s0, ds) POV-Ray makes of one ray's lit intervals."""
    count = max(lead.intervals, len(lit))
    if len(lit) == 1:
        on, s0, s1 = lit[0]
        if not on and lead.is_constant:
            return [(on, s0, s1 - s0)]
        delta = (s1 - s0) / count
        return [(on, s0 + delta * i, delta) for i in range(count)]
    weights = [lead.ratio if on else 1.0 - lead.ratio for on, _, _ in lit]
    total, remaining, out = sum(weights), count, []
    for i, ((on, s0, s1), w) in enumerate(zip(lit, weights)):
        n = min(int(w / total * count) + 1, remaining - len(lit) + i + 1)
        delta = (s1 - s0) / n
        out.extend((on, s0 + delta * j, delta) for j in range(n))
        remaining -= n
    return out


@dataclass
class _Tasks:
    """The sampling intervals of a batch of rays, flattened in ray order."""
    ray: np.ndarray       # (T,) the ray each interval belongs to
    s0: np.ndarray        # (T,) its start along the ray
    ds: np.ndarray        # (T,) its length
    lit: np.ndarray       # (T,) whether a light shines in it


def lead_media(media) -> Media:
    """The medium whose sampling settings the others follow: the first with the most intervals."""
    lead = media[0]
    for m in media:
        if m.intervals > lead.intervals:
            lead = m
    return lead


def sampling_intervals(media, lights, o, d, depth) -> _Tasks:
    """The sampling intervals POV-Ray lays along rays (N,) through ``media`` lit by ``lights``:
    ``.ray``, ``.s0``, ``.ds`` (T,) in order along each ray (photons deposited in media use them)."""
    spans = [light_span(light, o, d, depth) for light in lights]
    return _tasks(lead_media(media), depth, spans)


def _tasks(lead: Media, depth, spans) -> _Tasks:
    """The intervals of every ray: ``spans`` are (whether, from, to) (N,) per light."""
    n = len(depth)
    simple = all(sp[0].all() and not sp[1].any() and np.array_equal(sp[2], depth) for sp in spans)
    if simple:
        # no lights, or every light shining along the whole ray: the same layout for all
        count = 1 if (not spans and lead.is_constant) else max(lead.intervals, 1)
        ray = np.repeat(np.arange(n), count)
        delta = depth[ray] / count
        return _Tasks(ray, delta * np.tile(np.arange(count), n), delta, np.full(len(ray), bool(spans)))
    ray, s0, ds, lit = [], [], [], []
    for r in range(n):
        on = [k for k, sp in enumerate(spans) if sp[0][r]]
        runs = _lit_intervals([spans[k][1][r] for k in on], [spans[k][2][r] for k in on], depth[r])
        chosen = _sample_intervals(runs, lead)
        if chosen[0][1] > 0.0:
            chosen.insert(0, (False, 0.0, chosen[0][1]))
        end = chosen[-1][1] + chosen[-1][2]
        if end < depth[r]:
            chosen.append((False, end, depth[r] - end))
        for on_, a, b in chosen:
            ray.append(r), s0.append(a), ds.append(b), lit.append(on_)
    return _Tasks(np.array(ray, np.int64), np.array(s0), np.array(ds), np.array(lit, bool))


# ------------------------------------------------------------ integration

class _Sampler:
    """Samples of the media along the rays' intervals: emitted and scattered light (C) and
    optical depth (od), both times the interval's length."""

    def __init__(self, media, o, d, tasks, spans, light_at, shadow, gather=None):
        self.media, self.o, self.d, self.tasks = media, o, d, tasks
        self.spans, self.light_at, self.shadow, self.gather = spans, light_at, shadow, gather
        self.scatters = not shadow and any(m.scatters for m in media)
        self.emits = not shadow and any(np.any(np.asarray(m.emission) != 0) for m in media)

    def __call__(self, rows, frac):
        """(C, od, the offset into the interval) at fractions ``frac`` of intervals ``rows``."""
        t = self.tasks
        ray, ds = t.ray[rows], t.ds[rows]
        offset = frac * ds
        along = t.s0[rows] + offset
        world = self.o[ray] + along[:, None] * self.d[ray]
        ext, emit, scat = np.zeros((len(rows), 3)), np.zeros((len(rows), 3)), np.zeros((len(rows), 3))
        for m in self.media:
            rho = m.density(world)
            ext += rho * m.extinction_color
            if not self.shadow:
                emit += rho * np.asarray(m.emission, float)
                scat += rho * np.asarray(m.scattering, float)
        if self.scatters:
            lit = t.lit[rows]
            for k, (on, lo, hi) in enumerate(self.spans):
                g = np.nonzero(lit & on[ray] & (along >= lo[ray]) & (along <= hi[ray]))[0]
                if not len(g):
                    continue
                towards, colour = self.light_at(k, world[g], ray[g])
                bright = (np.abs(colour) >= _EPSILON).any(axis=1)
                g, towards, colour = g[bright], towards[bright], colour[bright]
                alpha = np.einsum("ij,ij->i", towards, self.d[ray[g]])
                emit[g] += phase(self.media, alpha)[:, None] * scat[g] * colour
            if self.gather is not None:
                # photons deposited in media light every sample, lit by the lights or not
                emit += self.gather.light(self.media, world, self.d[ray], scat)
        return emit * ds[:, None], ext * ds[:, None], ext, offset


def _distance(a, b):
    return np.abs(a - b).sum(axis=1)


def _refine(sample, rows, d1, d3, c1, c3, od1, od3, depth, jitter, threshold, rng):
    """POV-Ray's recursive midpoint refinement of sub-intervals (d1, d3) of ``rows``:
    their averaged colour and optical depth."""
    d2 = 0.5 * (d1 + d3)
    c2, od2, _, _ = sample(rows, d2 + jitter * (d3 - d1) * (rng.random(len(rows)) - 0.5) if jitter else d2)
    if depth <= 0:
        return (c1 + c2 + c3) / 3.0, (od1 + od2 + od3) / 3.0
    result, optical = np.empty_like(c1), np.empty_like(od1)
    for side, (a, b, ca, cb, oa, ob) in enumerate(((d1, d2, c1, c2, od1, od2), (d2, d3, c2, c3, od2, od3))):
        split = _distance(ca, cb) > threshold
        near, far = (ca, cb) if side == 0 else (cb, ca)
        plain_c = near / 3.0 + far / 6.0 if side == 0 else ca / 6.0 + cb / 3.0
        plain_o = (oa / 3.0 + ob / 6.0) if side == 0 else (oa / 6.0 + ob / 3.0)
        part_c, part_o = plain_c, plain_o
        if split.any():
            s = np.nonzero(split)[0]
            rc, ro = _refine(sample, rows[s], a[s], b[s], ca[s], cb[s], oa[s], ob[s], depth - 1, jitter,
                             threshold, rng)
            part_c, part_o = plain_c.copy(), plain_o.copy()
            part_c[s], part_o[s] = rc / 2.0, ro / 2.0
        if side == 0:
            result[:], optical[:] = part_c, part_o
        else:
            result += part_c
            optical += part_o
    return result, optical


def _adaptive(sample, count, lead: Media, threshold, rng):
    """Method 3 over all intervals: (summed colour, summed optical depth, samples) (T, 3)."""
    n_sub = max(int(lead.min_samples / 2.0) + 1, 2)
    dd = 1.0 / (n_sub + 1)
    rows = np.arange(count)
    jit = lambda f: f + dd * lead.jitter * (rng.random(count) - 0.5) if lead.jitter else np.full(count, f)
    c0, od0, _, _ = sample(rows, jit(0.0))
    te, od = np.zeros((count, 3)), np.zeros((count, 3))
    for j in range(1, n_sub + 1):
        c1, od1, _, _ = sample(rows, jit(j * dd))
        lo, hi = np.full(count, (j - 1) * dd), np.full(count, j * dd)
        result, optical = _refine(sample, rows, lo, hi, c0, c1, od0, od1, lead.aa_level - 1, lead.jitter,
                                  threshold, rng)
        te += result * np.exp(-od / n_sub)
        od += optical
        c0, od0 = c1, od1
    return te, od, np.full(count, float(n_sub))


def _regular(sample, count, lead: Media, shadow, single, rng):
    """Methods 1 and 2 (and constant media on shadow rays: one sample): (summed colour,
    summed optical depth, samples) (T, 3)."""
    rows = np.arange(count)
    te, te2, od = np.zeros((count, 3)), np.zeros((count, 3)), np.zeros((count, 3))
    samples = np.zeros(count)

    def take(r, frac):
        c, o, ext, offset = sample(r, frac)
        c = c * np.exp(-ext * offset[:, None])
        te[r] += c
        te2[r] += c * c
        od[r] += o
        samples[r] += 1

    m = lead.min_samples
    for j in range(1 if single else m):
        if lead.method == 2:
            take(rows, (j + 0.5) / m + rng.random(count) * lead.jitter / m)
        else:
            take(rows, rng.random(count))
    if not shadow and lead.max_samples > m:
        thresholds = lead.sample_thresholds()
        while True:
            n = samples
            var = (te2 / n[:, None] - (te / n[:, None]) ** 2) / n[:, None]
            more = (samples <= lead.max_samples) & (var >= thresholds[np.minimum(samples, lead.max_samples)
                                                                        .astype(int) - 1][:, None]).any(axis=1)
            if not more.any():
                break
            take(np.nonzero(more)[0], rng.random(int(more.sum())))
    return te, od, samples


def integrate(media, lights, o, d, depth, light_at, *, shadow=False, rng=None, shines=None, gather=None):
    """What media do to rays from ``o`` along unit ``d`` over ``depth`` (N,): (the fraction
    of the light from beyond that gets through (N, 3), the light added on the way (N, 3)).

    ``lights`` are the scene's lights that interact with media; ``light_at(k, points, rays)``
    gives (unit directions to light k (K, 3), the light reaching the points (K, 3)).
    Shadow rays (``shadow``) see only the extinction.  ``shines`` (N, lights), when given, says
    which lights count for each ray (light_group's: POV-Ray takes them from the object the ray
    ends on).  ``gather``, when given, is the media photon map: ``gather.light(media, points,
    directions, scattering)`` the light its photons scatter towards the rays at the samples.
    """
    n = len(o)
    if not n:
        return np.ones((0, 3)), np.zeros((0, 3))
    rng = np.random.default_rng(0) if rng is None else rng
    lead = lead_media(media)
    threshold = min(m.aa_threshold for m in media)
    spans = [] if shadow else [light_span(light, o, d, depth) for light in lights]
    if shines is not None:
        spans = [(on & shines[:, k], lo, hi) for k, (on, lo, hi) in enumerate(spans)]
    tasks = _tasks(lead, depth, spans)
    sample = _Sampler(media, o, d, tasks, spans, light_at, shadow, gather)
    count = len(tasks.ray)
    constant_shadow = shadow and all(m.is_constant for m in media)
    if lead.method == 3 and not constant_shadow:
        te, od, samples = _adaptive(sample, count, lead, threshold, rng)
    else:
        te, od, samples = _regular(sample, count, lead, shadow, constant_shadow, rng)
    te, od = te / samples[:, None], od / samples[:, None]
    # the intervals in order along each ray: each one's light dimmed by the depth before it
    before = np.cumsum(od, axis=0) - od
    first = np.searchsorted(tasks.ray, np.arange(n))
    start = np.where(first < count, first, 0)
    before -= (np.cumsum(od, axis=0) - od)[start][tasks.ray]
    added = np.zeros((n, 3))
    total = np.zeros((n, 3))
    for a in range(3):
        added[:, a] = np.bincount(tasks.ray, weights=te[:, a] * np.exp(-before[:, a]), minlength=n)
        total[:, a] = np.bincount(tasks.ray, weights=od[:, a], minlength=n)
    return np.exp(-total), added
