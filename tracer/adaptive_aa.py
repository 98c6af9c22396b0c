"""POV-Ray's antialiasing method 2 (``+AM2``): adaptive recursive supersampling.

Every pixel is the square between its four corners, the points half a
pixel up and left of the pixel and of its right, lower and diagonal
neighbours; the corners are traced without jitter.  A square whose corners
differ (any of its six corner pairs at the antialias threshold or more,
colours compared as in method 1) and that may still be split (``+R``
depth: ``depth - 1`` splits at most) gets its edge midpoints and centre
traced, jittered by ``jitter / (2^depth + 1)`` of a pixel, and is split in
four; the pixel is the mean of its squares' means, a square that is not
split being the mean of its corners.

No pixel depends on another's result, and a point's colour depends only on
the point (the jitter is a hash of it), so the samples of one split level
are traced together for the whole image, each point once (neighbouring
squares share edge midpoints; a level's points are never an earlier one's).
"""
from __future__ import annotations

import numpy as np

from .antialias import Antialias, compared, compared_distance
from .integrator import trace_pixels
from .jitter import jitter2d

# The most squares split at once (their samples are one batch): bounds the memory of +R9.
MAX_SQUARES = 1 << 16


def adaptive_supersample(ps, width: int, height: int, rows, cols, aa: Antialias, *, trace=None):
    """Colour and transmittance (len(rows), len(cols), 4) of the pixels of image rows ``rows``
    and columns ``cols`` (consecutive), by method 2; also returns how many pixels were split.
    ``trace`` traces image points as ``integrator.trace_pixels`` does (which it is by default:
    the scheduler's may share a batch among threads)."""
    rows, cols = np.asarray(rows, np.int64), np.asarray(cols, np.int64)
    cells = 1 << aa.depth                    # finest grid steps per pixel side
    jitter_scale = aa.jitter / (cells + 1)
    wg = ps.settings.assumed_gamma if ps.settings.gamma_correction else 1.0

    def trace_points(gx, gy, jittered: bool):
        """Colours (N, 4) at grid points (gx, gy), image point (gx / cells - 1/2, same for y),
        each distinct point traced once."""
        keys = gy * (width * cells + cells + 1) + gx
        order = np.argsort(keys, kind="stable")
        first = np.ones(len(keys), bool)
        first[1:] = keys[order][1:] != keys[order][:-1]
        distinct = order[first]
        x, y = gx[distinct] / cells - 0.5, gy[distinct] / cells - 0.5
        if jittered and jitter_scale > 0:
            jx, jy = jitter2d(x, y)
            x, y = x + jx * jitter_scale, y + jy * jitter_scale
        colours = (trace or trace_pixels)(ps, width, height, x, y)
        which = np.empty(len(keys), np.int64)
        which[order] = np.cumsum(first) - 1
        return colours[which]

    # the corners of every pixel, unjittered: one batch
    grid_y, grid_x = np.meshgrid(np.arange(rows[0], rows[-1] + 2), np.arange(cols[0], cols[-1] + 2),
                                 indexing="ij")
    grid = trace_points(grid_x.ravel() * cells, grid_y.ravel() * cells, False).reshape(
        len(rows) + 1, len(cols) + 1, 4)
    py, px = np.meshgrid(rows, cols, indexing="ij")
    result = np.zeros((py.size, 4))
    split_pixels = np.zeros(py.size, bool)

    def settle(pixel, x0, y0, step, corners, level, weight):
        """Add squares' shares (``weight`` of a pixel each) to their pixels' colours, splitting
        those that differ while ``level`` > 0; a long list is settled a part at a time."""
        if len(pixel) > MAX_SQUARES:
            for part in np.array_split(np.arange(len(pixel)), -(-len(pixel) // MAX_SQUARES)):
                settle(pixel[part], x0[part], y0[part], step, [c[part] for c in corners], level,
                       weight)
            return
        differs = np.zeros(len(x0), bool)
        if level > 0:
            seen = [compared(c, wg, aa.gamma) for c in corners]
            for a in range(4):
                for b in range(a + 1, 4):
                    differs |= compared_distance(seen[a], seen[b]) >= aa.threshold
        keep = ~differs
        np.add.at(result, pixel[keep], weight * sum(corners)[keep] / 4.0)
        if not differs.any():
            return
        pixel, x0, y0 = pixel[differs], x0[differs], y0[differs]
        c00, c01, c10, c11 = (c[differs] for c in corners)
        split_pixels[pixel] = True
        half, n = step // 2, len(x0)
        # edge midpoints and centre, jittered (never a point of an earlier level)
        mid = trace_points(np.concatenate([x0, x0 + half, x0 + step, x0 + half, x0 + half]),
                           np.concatenate([y0 + half, y0, y0 + half, y0 + step, y0 + half]), True)
        left, top, right, bottom, centre = (mid[k * n:(k + 1) * n] for k in range(5))
        # the four halves' squares: upper left, lower left, upper right, lower right
        settle(np.tile(pixel, 4), np.concatenate([x0, x0, x0 + half, x0 + half]),
               np.concatenate([y0, y0 + half, y0, y0 + half]), half,
               [np.concatenate(c) for c in zip((c00, left, top, centre), (left, c01, centre, bottom),
                                               (top, centre, c10, right), (centre, bottom, right, c11))],
               level - 1, weight / 4.0)

    # each square: its pixel (flat index), upper-left grid point, side in grid steps and corner
    # colours, upper left, lower left, upper right, lower right (POV-Ray's x0y0, x0y2, x2y0, x2y2)
    settle(np.arange(py.size), px.ravel() * cells, py.ravel() * cells, cells,
           [grid[:-1, :-1].reshape(-1, 4), grid[1:, :-1].reshape(-1, 4),
            grid[:-1, 1:].reshape(-1, 4), grid[1:, 1:].reshape(-1, 4)], aa.depth - 1, 1.0)
    return result.reshape(len(rows), len(cols), 4), int(split_pixels.sum())
