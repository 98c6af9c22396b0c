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


def supersampled(ps, width, height, px, py, centre, aa: Antialias):
    """Refined colours (N, 4) of pixels (px, py) whose centre samples are ``centre``."""
    offsets = sample_offsets(aa.depth)
    js = aa.jitter / aa.depth
    xs, ys = [], []
    for yy in offsets:
        for xx in offsets:
            sx, sy = px + xx, py + yy
            if aa.jitter:
                jx, jy = jitter2d(sx, sy)
                sx, sy = sx + jx * js, sy + jy * js
            xs.append(sx)
            ys.append(sy)
    k = len(xs)
    ps.samples += k * len(px)
    samples = trace_pixels(ps, width, height, np.concatenate(xs), np.concatenate(ys))
    total = centre + samples.reshape(k, len(px), 4).sum(axis=0)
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
    differences of red, green, blue and transmittance."""
    return np.abs(a - b).sum(axis=-1)


def colour_distance(a, b, working_gamma=1.0, aa_gamma=ANTIALIAS_GAMMA):
    """The antialiasing distance of colours (..., 4)."""
    return compared_distance(compared(a, working_gamma, aa_gamma), compared(b, working_gamma, aa_gamma))


def supersample(ps, image: np.ndarray, aa: Antialias, *, first_row: int = 0, above=None,
                image_height: int | None = None, first_column: int = 0,
                image_width: int | None = None, area_top: int = 0) -> int:
    """Refine ``image`` (H, W, 4: colour and transmittance) in place; returns pixels refined.

    ``image`` may be a band of a taller image (``image_height`` rows): its
    rows start at image row ``first_row``, a multiple of :data:`BLOCK`, and
    ``above`` holds the centre samples (W, 4) of the row above it.  Blocks
    decide alone, so a band refines its pixels as the whole image would.
    A partial render's area (``+SC +SR``) is ``image``, its first column
    ``first_column`` of an image ``image_width`` wide; its blocks start at
    its first row ``area_top`` and column, as POV-Ray's do.
    """
    height, width = image.shape[:2]
    full_height = height if image_height is None else image_height
    full_width = width if image_width is None else image_width
    if (first_row - area_top) % BLOCK:
        raise ValueError(f"a band must start on a block row (a multiple of {BLOCK}), not {first_row}")
    # colours are compared as light: a scene's assumed_gamma is undone first
    wg = ps.settings.assumed_gamma if ps.settings.gamma_correction else 1.0
    rows = np.arange(first_row, first_row + height, dtype=float)     # image rows of the band
    # the row above and the column left of the image are traced like any block's borders
    columns = np.arange(first_column, first_column + width, dtype=float)
    top = above if above is not None else trace_pixels(
        ps, full_width, full_height, columns, np.full(width, first_row - 1.0))
    left = trace_pixels(ps, full_width, full_height, np.full(height, first_column - 1.0), rows)
    centre = np.zeros((height + 1, width + 1, 4))
    centre[1:, 1:] = image
    centre[0, 1:] = top
    centre[1:, 0] = left
    by, bx = np.meshgrid(np.arange(0, height, BLOCK), np.arange(0, width, BLOCK), indexing="ij")
    by, bx = by.ravel(), bx.ravel()
    nb = len(by)
    # each block's working copy: colours with its border row and column, and "refined" flags
    cur = np.zeros((nb, BLOCK + 1, BLOCK + 1, 4))
    done = np.ones((nb, BLOCK + 1, BLOCK + 1), bool)
    jj, ii = np.meshgrid(np.arange(BLOCK + 1), np.arange(BLOCK + 1), indexing="ij")
    gy = np.clip(by[:, None, None] + jj[None] - 1, -1, height - 1)   # image row of each slot
    gx = np.clip(bx[:, None, None] + ii[None] - 1, -1, width - 1)
    cur[:] = centre[gy + 1, gx + 1]
    inside = (by[:, None, None] + jj[None] - 1 < height) & (bx[:, None, None] + ii[None] - 1 < width)
    done[:, 1:, 1:] = False
    refined = {}                      # flat pixel index -> refined colour

    def refine(pixels):
        """Make sure refined colours exist for flat pixel indices ``pixels``."""
        missing = np.array([p for p in np.unique(pixels) if p not in refined], dtype=np.int64)
        if len(missing):
            py, px = np.divmod(missing, width)
            values = supersampled(ps, full_width, full_height, (px + first_column).astype(float),
                                  (py + first_row).astype(float),
                                  image.reshape(-1, 4)[missing], aa)
            refined.update(zip(missing.tolist(), values))

    # first batch: every pixel that differs from a neighbour by centre samples alone, and those neighbours
    d_left = colour_distance(centre[1:, 1:], centre[1:, :-1], wg, aa.gamma) >= aa.threshold
    d_top = colour_distance(centre[1:, 1:], centre[:-1, 1:], wg, aa.gamma) >= aa.threshold
    flagged = d_left | d_top
    guess = np.zeros((height, width), bool)
    guess |= flagged
    guess[:, :-1] |= d_left[:, 1:]
    guess[:-1, :] |= d_top[1:, :]
    refine(np.flatnonzero(guess))

    rows = np.arange(nb)
    for j in range(1, BLOCK + 1):
        for i in range(1, BLOCK + 1):
            live = inside[:, j, i]
            if not live.any():
                continue
            b = rows[live]
            here = cur[b, j, i]
            differs_left = colour_distance(cur[b, j, i - 1], here, wg, aa.gamma) >= aa.threshold
            differs_top = colour_distance(cur[b, j - 1, i], here, wg, aa.gamma) >= aa.threshold
            targets = []
            for dj, di, differs in ((0, -1, differs_left), (-1, 0, differs_top)):
                sel = b[differs & ~done[b, j + dj, i + di]]
                targets.append((sel, j + dj, i + di))
            targets.append((b[differs_left | differs_top], j, i))
            flat = [(gy[sel, jj_, ii_] * width + gx[sel, jj_, ii_]) for sel, jj_, ii_ in targets]
            if any(len(f) for f in flat):
                refine(np.concatenate(flat))
            for (sel, jj_, ii_), f in zip(targets, flat):
                if len(sel):
                    cur[sel, jj_, ii_] = np.array([refined[p] for p in f.tolist()])
                    done[sel, jj_, ii_] = True
    # each pixel takes its own block's final colour
    own = inside.copy()
    own[:, 0, :] = False
    own[:, :, 0] = False
    image[gy[own], gx[own]] = cur[own]
    return len(refined)
