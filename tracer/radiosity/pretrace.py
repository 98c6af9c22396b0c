"""Radiosity's pretrace: the image traced on coarse grids of pixels, finer each pass, to fill the cache.

POV-Ray 3.7 starts at a spacing of ``pretrace_start`` x the image's larger side and halves it down
to ``pretrace_end`` (at least one pixel), each grid point jittered by up to half the spacing (at most
a pixel), with the error bound lowered by ``low_error_factor``; only the samples are kept.
"""
from __future__ import annotations

import math

import numpy as np

from ..integrator import trace, trace_pixels

MAX_STEPS = 252                  # POV-Ray's pass numbers run out there
BATCH = 16384                    # grid points traced at once
SEED = 17                        # the jitter is fixed: renders repeat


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
    rad.trace = trace
    rng = np.random.default_rng(SEED)
    rad.final = False
    try:
        for spacing in pass_spacings(width, height, s.pretrace_start, s.pretrace_end):
            xs, ys = np.arange(0.0, width, spacing), np.arange(0.0, height, spacing)
            gx, gy = np.meshgrid(xs, ys)
            jitter, offset = min(1.0, spacing / 2.0), (spacing - 1.0) / 2.0
            px = gx.ravel() + offset + jitter * rng.uniform(-1.0, 1.0, gx.size)
            py = gy.ravel() + offset + jitter * rng.uniform(-1.0, 1.0, gy.size)
            for k in range(0, len(px), BATCH):
                trace_pixels(ps, width, height, px[k:k + BATCH], py[k:k + BATCH])
    finally:
        rad.final = True
