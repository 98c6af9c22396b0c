"""POV-Ray's adaptive antialiasing, method 1 (``+A0.3 +R3``, jitter on by default).

The image is split into 32x32 blocks, each handled on its own, in raster
order.  Every pixel's centre sample is compared with its left and top
neighbours' current colours (the row above and the column left of a block
are traced as plain centre samples and never refined from this block).  The
distance is the sum over red, green, blue of |g(a) - g(b)| with
g(v) = max(v, 0)^(1/2.5), plus the difference in transmittance.  When it
reaches the threshold, the neighbour (unless already refined) and the pixel
are supersampled: R x R jittered samples, averaged with the centre sample.

The decisions depend on each other only through "was this pixel refined
yet", so the raster scan runs once per pixel position of a block, for all
blocks at once; supersamples are traced in batches, those the scan will
need first and any others as it finds them.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .integrator import trace_pixels
from .jitter import jitter2d

BLOCK = 32
ANTIALIAS_GAMMA = 2.5


@dataclass(frozen=True)
class Antialias:
    threshold: float = 0.3
    depth: int = 3            # +R: samples per side of a refined pixel (method 2: splits + 1)
    jitter: float = 1.0       # 0 turns jitter off (-J)
    method: int = 1           # +AM: 1 this module's, 2 tracer.adaptive_aa's
    gamma: float = ANTIALIAS_GAMMA   # +AG: colours are compared as v^(1/gamma); 0: as light


def sample_offsets(depth: int):
    """Sub-pixel offsets of the R x R grid, accumulated as POV-Ray steps through it."""
    step = 1.0 / depth
    extent = 0.5 - step / 2
    values = []
    v = -extent
    while v <= extent + 1e-10:
        values.append(v)
        v += step
    return values


def supersampled(ps, width, height, px, py, centre, aa: Antialias, trace=trace_pixels):
    """Refined colours (N, 4) of pixels (px, py) whose centre samples are ``centre``, the samples
    traced by ``trace`` (as ``integrator.trace_pixels``)."""
    offsets = np.array(sample_offsets(aa.depth))
    js = aa.jitter / aa.depth
    # a pixel's samples side by side (neighbouring rays meet the same objects): (N, k), the
    # grid's rows outer and its columns inner, as POV-Ray steps through it
    along, across = np.meshgrid(offsets, offsets, indexing="ij")
    sx = px[:, None] + across.ravel()[None, :]
    sy = py[:, None] + along.ravel()[None, :]
    if aa.jitter:
        jx, jy = jitter2d(sx, sy)
        sx, sy = sx + jx * js, sy + jy * js
    n, k = sx.shape
    ps.samples += k * n
    samples = trace(ps, width, height, sx.ravel(), sy.ravel())
    # summed offset by offset, in the grid's order
    total = centre + np.ascontiguousarray(samples.reshape(n, k, 4).transpose(1, 0, 2)).sum(axis=0)
    return total / (k + 1)


def compared(colours, working_gamma=1.0, aa_gamma=ANTIALIAS_GAMMA):
    """Colours (..., 4) as antialiasing compares them: the scene's working gamma undone, red,
    green and blue encoded with ``aa_gamma`` (none when 0), the transmittance as it is."""
    exponent = 1.0 / aa_gamma if aa_gamma > 0 else 1.0
    out = np.array(colours, dtype=float)
    out[..., :3] = np.power(np.maximum(out[..., :3], 0.0) ** working_gamma, exponent)
    return out


def compared_distance(a, b):
    """POV-Ray's antialiasing distance of two :func:`compared` colours: the sum of the
    differences of red, green, blue and transmittance (added in that order, channel by channel:
    five times as fast as numpy's sum over an axis of four, and the same numbers)."""
    distance = np.abs(a[..., 0] - b[..., 0])
    for channel in (1, 2, 3):
        distance += np.abs(a[..., channel] - b[..., channel])
    return distance


def colour_distance(a, b, working_gamma=1.0, aa_gamma=ANTIALIAS_GAMMA):
    """The antialiasing distance of colours (..., 4)."""
    return compared_distance(compared(a, working_gamma, aa_gamma), compared(b, working_gamma, aa_gamma))


def bordered_centre(ps, image, trace, first_row, above, full_width, full_height, first_column, area_top):
    """A band's centre samples with the row above and the column left of it (traced like any
    block's borders) at [0] and [:, 0], and the gamma colours are compared under."""
    height, width = image.shape[:2]
    if (first_row - area_top) % BLOCK:
        raise ValueError(f"a band must start on a block row (a multiple of {BLOCK}), not {first_row}")
    # colours are compared as light: a scene's assumed_gamma is undone first
    wg = ps.settings.assumed_gamma if ps.settings.gamma_correction else 1.0
    rows = np.arange(first_row, first_row + height, dtype=float)     # image rows of the band
    columns = np.arange(first_column, first_column + width, dtype=float)
    top = above if above is not None else trace(
        ps, full_width, full_height, columns, np.full(width, first_row - 1.0))
    left = trace(ps, full_width, full_height, np.full(height, first_column - 1.0), rows)
    centre = np.zeros((height + 1, width + 1, 4))
    centre[1:, 1:] = image
    centre[0, 1:] = top
    centre[1:, 0] = left
    return centre, wg


def supersample(ps, image: np.ndarray, aa: Antialias, *, first_row: int = 0, above=None,
                image_height: int | None = None, first_column: int = 0,
                image_width: int | None = None, area_top: int = 0, trace=None) -> int:
    """Refine ``image`` (H, W, 4: colour and transmittance) in place; returns pixels refined.

    ``image`` may be a band of a taller image (``image_height`` rows): its
    rows start at image row ``first_row``, a multiple of :data:`BLOCK`, and
    ``above`` holds the centre samples (W, 4) of the row above it.  Blocks
    decide alone, so a band refines its pixels as the whole image would.
    A partial render's area (``+SC +SR``) is ``image``, its first column
    ``first_column`` of an image ``image_width`` wide; its blocks start at
    its first row ``area_top`` and column, as POV-Ray's do.  ``trace`` traces
    image points as ``integrator.trace_pixels`` does (which it is by default:
    the scheduler's may share a batch among threads).

    A block's raster scan is run by wavefronts: a pixel at block row j, column i
    decides from its left neighbour, its top neighbour and whether the top one
    was refined, which the top neighbour's right neighbour may have done, all
    of them on earlier fronts of 2j + i.  So the 94 fronts of a 32x32 block,
    each for every block at once, make the decisions of the scan in its order;
    the supersamples a front asks for are traced before the next front.
    """
    trace = trace or trace_pixels
    height, width = image.shape[:2]
    full_height = height if image_height is None else image_height
    full_width = width if image_width is None else image_width
    centre, wg = bordered_centre(ps, image, trace, first_row, above, full_width, full_height,
                                 first_column, area_top)
    seen = compared(centre, wg, aa.gamma)         # centre samples as compared; [y + 1, x + 1]: pixel (y, x)
    value = np.zeros((height, width, 4))          # refined colours, where traced
    shown = np.zeros((height, width, 4))          # the same, as compared
    traced = np.zeros((height, width), bool)

    def refine(wanted):
        """Trace the refined colours of pixels ``wanted`` (flat indices) not traced yet."""
        missing = np.unique(wanted[~traced.ravel()[wanted]])
        if len(missing):
            py, px = np.divmod(missing, width)
            values = supersampled(ps, full_width, full_height, (px + first_column).astype(float),
                                  (py + first_row).astype(float), image[py, px], aa, trace)
            value[py, px] = values
            shown[py, px] = compared(values, wg, aa.gamma)
            traced[py, px] = True

    # first batch: every pixel that differs from a neighbour by centre samples alone, and those neighbours
    d_left = compared_distance(seen[1:, 1:], seen[1:, :-1]) >= aa.threshold
    d_top = compared_distance(seen[1:, 1:], seen[:-1, 1:]) >= aa.threshold
    guess = d_left | d_top
    guess[:, :-1] |= d_left[:, 1:]
    guess[:-1, :] |= d_top[1:, :]
    refine(np.flatnonzero(guess))

    # the scan's decisions: a pixel differs from its left or top neighbour (as they stood then)
    differs_left = np.zeros(height * width, bool)        # by flat pixel index
    differs_top = np.zeros(height * width, bool)
    pixels = np.arange(height * width)
    yy, xx = np.divmod(pixels, width)
    j, i = yy % BLOCK, xx % BLOCK
    front = (2 * j + i).astype(np.int16)                  # small keys: a radix sort
    order = np.argsort(front, kind="stable")
    bounds = np.searchsorted(front[order], np.arange(3 * BLOCK - 1))
    flat_seen, flat_shown = seen.reshape(-1, 4), shown.reshape(-1, 4)
    first_left, first_top = d_left.ravel(), d_top.ravel()
    at_seen = pixels + yy + width + 2                   # (y + 1) * (width + 1) + x + 1
    for t in range(3 * BLOCK - 2):
        p = order[bounds[t]:bounds[t + 1]]
        if not len(p):
            continue
        ip = i[p]
        # the left neighbour: refined by its own decision (not at a block's left edge)
        inner = ip > 0
        left = p - inner
        left_refined = inner & (differs_left[left] | differs_top[left])
        # the top neighbour: by its own decision, or by its right neighbour's (in the block)
        inner_top = j[p] > 0
        above = p - inner_top * width
        right = inner_top & (ip < BLOCK - 1) & (xx[p] + 1 < width)
        top_refined = inner_top & (differs_left[above] | differs_top[above]) | \
            right & differs_left[above + right]
        # next to centre samples a pixel decides as the first batch did; next to refined ones, again
        dl, dt = first_left[p], first_top[p]
        for decided, refined, neighbour in ((dl, left_refined, left), (dt, top_refined, above)):
            if refined.any():
                decided[refined] = compared_distance(flat_shown[neighbour[refined]],
                                                     flat_seen[at_seen[p[refined]]]) >= aa.threshold
        differs_left[p], differs_top[p] = dl, dt
        refine(np.concatenate([p[dl | dt], p[dl & inner] - 1, p[dt & inner_top] - width]))
    # a pixel is refined by its own decision or by its right or lower neighbour's, in its block
    differs_left, differs_top = differs_left.reshape(height, width), differs_top.reshape(height, width)
    own = differs_left | differs_top
    own[:, :-1] |= differs_left[:, 1:] & (i[:width] < BLOCK - 1)[None, :-1]
    own[:-1, :] |= differs_top[1:, :] & (j.reshape(height, width)[:-1] < BLOCK - 1)
    image[own] = value[own]
    return int(traced.sum())
