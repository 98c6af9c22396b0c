"""Radiosity's pretrace: the image traced on coarse grids of pixels, finer each pass, to fill the cache.

POV-Ray 3.7 starts at a spacing of ``pretrace_start`` x the image's larger side and halves it down
to ``pretrace_end`` (at least one pixel), each grid point jittered by up to half the spacing (at most
a pixel; the grid stepped by repeated addition, as POV-Ray steps it), with the error bound lowered
by ``low_error_factor``; only the samples are kept. The grid
is walked block by block (32 x 32 pixels, row by row), and the jitter is POV-Ray's: a fixed table of
2047 values (the first of Mersenne Twister's default stream mapped to -1..1), read on from an index
that depends on the pass and the block.
"""
from __future__ import annotations

import functools
import math

import numpy as np

from ..integrator import closest_hit, trace, trace_pixels

MAX_STEPS = 252                  # POV-Ray's pass numbers run out there
BATCH = 16384                    # grid points traced at once
BLOCK = 32                       # POV-Ray's render blocks, in pixels
JITTER_TABLE = 2047              # the values of POV-Ray's jitter table
MT_SEED = 5489                   # Mersenne Twister's default seed (boost's mt19937)


@functools.lru_cache(maxsize=None)
def jitter_table() -> np.ndarray:
    """POV-Ray's table of jitter values: boost's uniform_real(-1, 1) over the first mt19937 draws."""
    raw = np.random.RandomState(MT_SEED)._bit_generator.random_raw(JITTER_TABLE).astype(np.float64)
    return raw / 4294967296.0 * 2.0 - 1.0


def grid_points(width: int, height: int, spacing: float, step: int):
    """The jittered points (x, y) of one pretrace pass (``step`` from 0), in POV-Ray's order."""
    table = jitter_table()
    jitter, offset = min(1.0, spacing / 2.0), (spacing - 1.0) / 2.0
    xs, ys = [], []
    columns = (width + BLOCK - 1) // BLOCK
    for top in range(0, height, BLOCK):
        for left in range(0, width, BLOCK):
            serial = (top // BLOCK) * columns + left // BLOCK
            right, bottom = min(width, left + BLOCK), min(height, top + BLOCK)
            gx = _walk(math.ceil((left - 0.5) / spacing) * spacing, left, right, spacing)
            gy = _walk(math.ceil((top - 0.5) / spacing) * spacing, top, bottom, spacing)
            if not len(gx) or not len(gy):
                continue
            x, y = np.meshgrid(gx, gy)
            start = ((step + 1) * 17 + serial * 13) % JITTER_TABLE
            # two draws per point, the first for y (the compiler evaluates the call's arguments last first)
            index = (start + 1 + np.arange(2 * x.size)) % JITTER_TABLE
            xs.append(x.ravel() + offset + jitter * table[index[1::2]])
            ys.append(y.ravel() + offset + jitter * table[index[0::2]])
    if not xs:
        return np.zeros(0), np.zeros(0)
    return np.concatenate(xs), np.concatenate(ys)


def _walk(first: float, low: float, high: float, spacing: float) -> np.ndarray:
    """A row of grid coordinates from ``first`` below ``high``, from ``low`` on, stepped by repeated
    addition as POV-Ray steps them (so that rounding may let one more in at a block's edge)."""
    out, v = [], first
    while v < high:
        if v >= low:
            out.append(v)
        v += spacing
    return np.array(out)


def pass_spacings(width: int, height: int, start: float, end: float) -> list[float]:
    """The grid spacings in pixels of the pretrace's passes, as POV-Ray derives them."""
    side = float(max(width, height))
    first, last = side * start, max(1.0, side * end)
    steps = min(int(math.floor(math.log(first / last) / math.log(2.0) + (1.0 - 1e-10))) + 1, MAX_STEPS)
    return [max(first * 0.5 ** k, last) for k in range(steps)]


def pretrace(ps, width: int, height: int):
    """Fills ``ps.radiosity``'s caches before the image is traced."""
    rad = ps.radiosity
    s = rad.settings
    rad.trace, rad.closest_hit = trace, closest_hit
    rad.final = False
    try:
        for step, spacing in enumerate(pass_spacings(width, height, s.pretrace_start, s.pretrace_end)):
            px, py = grid_points(width, height, spacing, step)
            for k in range(0, len(px), BATCH):
                trace_pixels(ps, width, height, px[k:k + BATCH], py[k:k + BATCH])
    finally:
        rad.final = True
        # the image's tracing draws its sample directions afresh, as POV-Ray's render threads do
        rad.cursor = [0] * len(rad.cursor)
