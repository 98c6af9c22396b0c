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
are traced together for the whole image, each grid point once.
"""
from __future__ import annotations

import numpy as np

from .antialias import Antialias, colour_distance
from .integrator import trace_pixels
from .jitter import jitter2d


class _SampleGrid:
    """Colours of traced points, keyed by their position on the finest grid (``cells`` per pixel)."""

    def __init__(self, cells: int, columns: int):
        self.cells = cells
        self.stride = np.int64(columns * cells + 2 * cells + 1)   # keys never collide
        self.keys = np.zeros(0, np.int64)        # sorted
        self.colours = np.zeros((0, 4))

    def key(self, gx, gy):
        """The key of grid points (gx, gy); gx may be -cells (the corner left of column 0)."""
        return (gy + self.cells) * self.stride + (gx + self.cells)

    def add(self, keys, colours) -> None:
        keys = np.concatenate([self.keys, keys])
        colours = np.concatenate([self.colours, colours])
        order = np.argsort(keys, kind="stable")
        self.keys, self.colours = keys[order], colours[order]

    def missing(self, keys):
        """The distinct keys among ``keys`` not traced yet."""
        keys = np.unique(keys)
        return keys[~np.isin(keys, self.keys, assume_unique=True)]

    def __getitem__(self, keys):
        return self.colours[np.searchsorted(self.keys, keys)]


def adaptive_supersample(ps, width: int, height: int, rows, cols, aa: Antialias):
    """Colour and transmittance (len(rows), len(cols), 4) of the pixels of image rows ``rows``
    and columns ``cols`` (consecutive), by method 2; also returns how many pixels were split."""
    rows, cols = np.asarray(rows, np.int64), np.asarray(cols, np.int64)
    cells = 1 << aa.depth                    # finest grid steps per pixel side
    jitter_scale = aa.jitter / (cells + 1)
    wg = ps.settings.assumed_gamma if ps.settings.gamma_correction else 1.0
    grid = _SampleGrid(cells, width)

    def trace_points(gx, gy, jittered: bool) -> None:
        """Trace grid points (gx, gy) not traced yet (image point gx / cells - 1/2, same for y)."""
        keys = grid.missing(grid.key(gx, gy))
        if not len(keys):
            return
        gy_, gx_ = np.divmod(keys, grid.stride)
        x = (gx_ - cells) / cells - 0.5
        y = (gy_ - cells) / cells - 0.5
        sx, sy = x, y
        if jittered and jitter_scale > 0:
            jx, jy = jitter2d(x, y)
            sx, sy = x + jx * jitter_scale, y + jy * jitter_scale
        grid.add(keys, trace_pixels(ps, width, height, sx, sy))

    # the corners of every pixel, unjittered: one batch
    corner_y, corner_x = np.meshgrid(np.arange(rows[0], rows[-1] + 2), np.arange(cols[0], cols[-1] + 2),
                                     indexing="ij")
    trace_points(corner_x.ravel() * cells, corner_y.ravel() * cells, jittered=False)

    py, px = np.meshgrid(rows, cols, indexing="ij")
    pixel = np.arange(py.size)                       # each square's pixel (flat index)
    x0, y0 = px.ravel() * cells, py.ravel() * cells  # each square's upper-left grid point
    step = np.full(py.size, cells)                   # each square's side in grid steps
    result = np.zeros((py.size, 4))
    weight = 1.0                                     # a square's share of its pixel
    split_pixels = np.zeros(py.size, bool)
    for level in range(aa.depth - 1, -1, -1):
        corners = [grid[grid.key(x0 + dx, y0 + dy)] for dx, dy in
                   ((0, 0), (0, step), (step, 0), (step, step))]
        differs = np.zeros(len(x0), bool)
        if level > 0:
            for a in range(4):
                for b in range(a + 1, 4):
                    differs |= colour_distance(corners[a], corners[b], wg, aa.gamma) >= aa.threshold
        keep = ~differs
        np.add.at(result, pixel[keep], weight * sum(corners)[keep] / 4.0)
        if not differs.any():
            break
        pixel, x0, y0, step = pixel[differs], x0[differs], y0[differs], step[differs] // 2
        split_pixels[pixel] = True
        # edge midpoints and centre, jittered: left, top, right, bottom, centre
        mx = np.concatenate([x0, x0 + step, x0 + 2 * step, x0 + step, x0 + step])
        my = np.concatenate([y0 + step, y0, y0 + step, y0 + 2 * step, y0 + step])
        trace_points(mx, my, jittered=True)
        # the four halves' squares
        pixel = np.tile(pixel, 4)
        x0 = np.concatenate([x0, x0, x0 + step, x0 + step])
        y0 = np.concatenate([y0, y0 + step, y0, y0 + step])
        step = np.tile(step, 4)
        weight /= 4.0
    return result.reshape(len(rows), len(cols), 4), int(split_pixels.sum())
