"""Focal blur (aperture, blur_samples, focal_point, confidence, variance, bokeh) as POV-Ray 3.7 does it.

Each pixel's samples move the eye over the aperture, perpendicular to the
view, and turn the ray back so that it still passes through the point it
would have reached at the focal distance: things at that distance stay
sharp.  The aperture points are a fixed pattern (``sample_grid``: a
4-point square, or hexagonal grids of 7, 19 or 37 points, POV-Ray's tables,
then points of a Halton sequence on the disc spread over free cells of a
coarse grid; or, through a ``bokeh`` pigment, Halton points of the square
kept by a Mersenne twister draw against the pigment's grey), each moved by
the deterministic jitter of the sample's image point.  Each sample also
lands on a sub-pixel chosen by the pixel's hash.

Samples are taken in rounds (the hexagonal grids' rings, then 4 at a time);
after each round a pixel stops once it has ``min_samples`` and the variance
of its mean colour is below the confidence test's threshold
(``tracer/confidence.py``).  Everything is a function of the pixel's
position, so POV-Ray's image does not depend on its threads, and neither
does this one.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property, lru_cache

import numpy as np

from .confidence import sample_thresholds
from .jitter import jitter2d, pseudo_random
from . import mersenne
from .grey import GREY

SUB_PIXEL_GRID = 16         # the n x n sub-pixel cells a sample is placed in
ROUND = 4                   # samples per round once a grid's rings are used up

# POV-Ray's standard aperture grids in [-1/2, 1/2]^2 (data, transcribed from its source), the
# sizes of their rings (samples per round), and the jitter each hexagonal grid's points get
GRID_4 = ((-0.25, 0.25), (0.25, 0.25), (-0.25, -0.25), (0.25, -0.25))
HEX_7 = ((-0.288675, 0.0), (0.0, 0.0), (0.288675, 0.0), (-0.144338, 0.25), (-0.144338, -0.25),
         (0.144338, 0.25), (0.144338, -0.25))
HEX_19 = ((-0.192450, 0.333333), (-0.192450, -0.333333), (0.192450, 0.333333), (0.192450, -0.333333),
          (0.384900, 0.0), (-0.384900, 0.0), (0.0, 0.0),
          (0.0, 0.333333), (0.0, -0.333333), (-0.288675, 0.166667), (-0.288675, -0.166667),
          (0.288675, 0.166667), (0.288675, -0.166667),
          (-0.096225, 0.166667), (-0.096225, -0.166667), (0.096225, 0.166667), (0.096225, -0.166667),
          (-0.192450, 0.0), (0.192450, 0.0))
HEX_37 = ((0.0, 0.0), (-0.216506, 0.375), (0.216506, -0.375), (-0.216506, -0.375), (0.216506, 0.375),
          (-0.433013, 0.0), (0.433013, 0.0),
          (-0.144338, 0.25), (0.144338, -0.25), (-0.144338, -0.25), (0.144338, 0.25), (-0.288675, 0.0),
          (0.288675, 0.0),
          (-0.072169, 0.125), (0.072169, -0.125), (-0.072169, -0.125), (0.072169, 0.125), (-0.144338, 0.0),
          (0.144338, 0.0),
          (-0.360844, 0.125), (-0.360844, -0.125), (0.360844, 0.125), (0.360844, -0.125),
          (-0.288675, 0.25), (-0.288675, -0.25), (0.288675, 0.25), (0.288675, -0.25),
          (-0.072169, 0.375), (-0.072169, -0.375), (0.072169, 0.375), (0.072169, -0.375),
          (-0.216506, 0.125), (-0.216506, -0.125), (0.216506, 0.125), (0.216506, -0.125),
          (0.0, 0.25), (0.0, -0.25))
RINGS = {7: (7,), 19: (7, 6, 6), 37: (7, 6, 6, 4, 4, 4, 4, 2)}
HEX_JITTER = {7: 0.144338, 19: 0.096225, 37: 0.0721688}
HEX_GRIDS = {37: HEX_37, 19: HEX_19, 7: HEX_7}


@dataclass(frozen=True)
class FocalBlur:
    """A camera's focal blur: ``samples`` at most per pixel, at least ``min_samples`` before the
    confidence test may stop; ``focal_distance`` from the eye, along the view."""
    aperture: float
    samples: int
    focal_distance: float
    min_samples: int = 0
    confidence: float = 0.9
    variance: float = 1e-4
    bokeh: object = None            # a pigment over [0, 1]^2: the aperture's shape and weights (bokeh { })

    def __post_init__(self):
        if self.samples < 1:
            raise ValueError("Illegal number of focal blur samples.")

    @cached_property
    def grid(self):
        """(aperture points (samples, 2), their jitter's reach, the rounds' sizes)."""
        if self.bokeh is None:
            return sample_grid(self.samples)
        return bokeh_grid(self.samples, self.bokeh), 0.5 / math.sqrt(self.samples), ()


def _halton(base: int, index: int) -> float:
    """The radical inverse of ``index + 1`` in ``base`` (POV-Ray's Halton sequence starts at 1)."""
    i, h, q = index + 1, 0.0, 1.0 / base
    while i > 0:
        h += (i % base) * q
        i //= base
        q /= base
    return h


def _on_disc(index: int, radius: float = 0.5):
    """Point ``index`` of POV-Ray's Halton sequence on a disc (bases 2 and 3: radius squared, angle)."""
    r = math.sqrt(_halton(2, index) * radius * radius)
    theta = _halton(3, index) * 2.0 * math.pi
    return r * math.cos(theta), r * math.sin(theta)


@lru_cache(maxsize=None)
def sample_grid(samples: int):
    """(aperture points (samples, 2) in [-1/2, 1/2]^2, their jitter's reach, the rounds' sizes)."""
    base, rings = GRID_4, ()
    for size, grid in HEX_GRIDS.items():
        if samples >= size:
            base, rings = grid, RINGS[size]
            break
    reach = HEX_JITTER.get(samples, 0.5 / math.sqrt(samples))
    points = list(base[:samples])
    if samples > len(base):
        # the rest: disc points in cells of a coarse grid not yet taken, while draws are left
        cells = 2 * math.ceil(math.sqrt(samples / math.pi)) + 1
        taken = np.zeros((cells, cells), np.int64)
        for x, y in base:
            taken[int((y + 0.5) * cells), int((x + 0.5) * cells)] += 1
        remain, drawn = samples * 10, 0

        def cell(v):
            return (min(int((v[1] + 0.5) * cells), cells - 1), min(int((v[0] + 0.5) * cells), cells - 1))

        for i in range(len(base), samples):
            v = _on_disc(drawn)
            drawn += 1
            remain -= 1
            while (taken[cell(v)] or v[0] * v[0] + v[1] * v[1] > 0.25) and remain > samples - i:
                v = _on_disc(drawn)
                drawn += 1
                remain -= 1
            points.append(v)
            taken[cell(v)] += 1
    return np.array(points, np.float64), reach, rings


def bokeh_grid(samples: int, pigment) -> np.ndarray:
    """The aperture points (samples, 2) of a ``bokeh`` pigment, as POV-Ray draws them: points of the
    Halton sequence (bases 2, 3) over the square, each kept when a random number is at most the
    pigment's grey there (at the point + 1/2) plus the tries so far over samples^2."""
    most_tries = float(samples) ** 2
    rand = mersenne.uniform_doubles()
    points, tries, batch = [], 0, 0
    grey = np.zeros(0)
    while len(points) < samples:
        if tries >= len(grey):      # the pigment's greys at the next candidates, in one batch
            batch = max(64, 2 * batch)
            first = len(grey)
            cand = np.array([(_halton(2, k), _halton(3, k)) for k in range(first, first + batch)]) - 0.5
            candidates = cand if first == 0 else np.concatenate([candidates, cand])
            q = np.column_stack([candidates[first:] + 0.5, np.zeros(batch)])
            grey = np.concatenate([grey, np.asarray(pigment.colors(q))[:, :3] @ GREY])
        weight = grey[tries] + tries / most_tries
        v = candidates[tries]
        tries += 1
        if next(rand) <= weight:
            points.append(v)
    return np.array(points)


def sub_pixel_offsets(x, y, number: int):
    """POV-Ray's sub-pixel offsets (dx, dy) of sample ``number`` of pixels at (x, y) (pixel units)."""
    seed = (np.trunc(np.asarray(x) * 313.0 + 11.0).astype(np.int64)
            + np.trunc(np.asarray(y) * 311.0 + 17.0).astype(np.int64))
    cell = lambda k: (2 * (pseudo_random(seed + k) % SUB_PIXEL_GRID) + 1) / (2.0 * SUB_PIXEL_GRID) - 0.5
    dx, dy = cell(number), cell(number + 1)
    jx, jy = jitter2d(dx, dy)
    return dx + (jx - 0.5) / SUB_PIXEL_GRID, dy + (jy - 0.5) / SUB_PIXEL_GRID


def deflected(blur: FocalBlur, camera, sx, sy, number: int, d_image):
    """Origins and unit directions (N, 3) of sample ``number`` through image points (sx, sy) (pixel
    units) whose pinhole rays are ``d_image`` (N, 3): the eye moved over the aperture, the ray
    turned to meet the pinhole ray at the focal distance.  ``d_image`` is direction + u right + v up,
    the ray to the image plane (POV-Ray's length matters: the focal distance is along it)."""
    grid, reach, _ = blur.grid
    # POV-Ray jitters the aperture point by the sample's image point, shifted to its centre
    jx, jy = jitter2d(np.asarray(sx) + 0.5, np.asarray(sy) - 0.5)
    radius = blur.aperture * 0.5
    across = radius * (grid[number, 0] + jx * reach * 2.0)
    up = radius * (grid[number, 1] + jy * reach * 2.0)
    x_perp = np.cross(camera.up, camera.direction)
    x_perp = x_perp / np.linalg.norm(x_perp)
    y_perp = np.cross(camera.direction, x_perp)
    y_perp = y_perp / np.linalg.norm(y_perp)
    shift = across[:, None] * x_perp - up[:, None] * y_perp
    origin = camera.location + shift
    d = d_image * (blur.focal_distance / np.linalg.norm(camera.direction)) - shift
    return origin, d / np.linalg.norm(d, axis=1)[:, None]


def pixel_colors(blur: FocalBlur, px, py, trace_samples) -> np.ndarray:
    """Colour and transmittance (N, 4) of pixels at (px, py) (pixel units) by POV-Ray's rounds of
    samples.  ``trace_samples(sx, sy, number, rows)`` gives the colours (K, 4) and whether each ray
    was made (K,) of sample ``number`` through image points (sx, sy) of pixels ``rows``."""
    px, py = np.asarray(px, float), np.asarray(py, float)
    n = len(px)
    _, _, rings = blur.grid
    threshold = sample_thresholds(blur.samples, blur.confidence, blur.variance)
    total = np.zeros((n, 4))        # the colours of the rays made, summed
    s1 = np.zeros((n, 4))           # every sample's colour (a ray not made counts as transparent black)
    s2 = np.zeros((n, 4))           # ... squared
    used = np.full(n, float(blur.samples))      # the samples each pixel took when it stopped
    live = np.arange(n)             # pixels still sampling (all take the same rounds, so share counts)
    taken, level = 0, 0
    while live.size and taken < blur.samples:
        count = ROUND
        if level < len(rings):
            count = rings[level]
            level += 1
        for number in range(taken, min(taken + count, blur.samples)):
            dx, dy = sub_pixel_offsets(px[live], py[live], number)
            color, made = trace_samples(px[live] + dx, py[live] + dy, number, live)
            color = np.where(made[:, None], color, 0.0)
            total[live] += color
            color[~made, 3] = 1.0
            s1[live] += color
            s2[live] += color * color
        taken = min(taken + count, blur.samples)
        if taken >= blur.min_samples:
            var = (s2[live] / taken - (s1[live] / taken) ** 2) / taken
            done = (var < threshold[taken - 1]).all(axis=1)
            used[live[done]] = taken
            live = live[~done]
    return total / used[:, None]
