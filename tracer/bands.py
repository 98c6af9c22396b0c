"""A still in bands of image rows, each traced on its own, put together bit for bit.

A band is rows ``first_row`` to ``last_row`` (exclusive) of the image.  It
starts on a multiple of :data:`BAND_ROWS` (128 rows: a whole number of
tiles of either size, and of antialiasing blocks), so its tiles are the
very tiles the whole render traces, and each of its antialiasing blocks
sees what it sees in the whole image: its own centre samples and, above
it, the centre samples of the row before the band.  Pixels traced alone do
not depend on their neighbours, so the assembled bands equal
:func:`tracer.scheduler.render_image` exactly -- except where media sample
at random: their random numbers are drawn per batch of rays, so a scene
with media is traced as one band (:func:`splittable`).
"""
from __future__ import annotations

import time

import numpy as np

from .adaptive_aa import adaptive_supersample
from .alpha import display_rgba
from .antialias import BLOCK, supersample
from .image import display_linear
from .integrator import render_tile
from .memory import keep_freed_memory
from .prepared_scene import PreparedScene
from .scene import Scene
from .scheduler import CROWDED_TILE_SIZE, TILE_SIZE, scene_tile_size, tiles

BAND_ROWS = int(np.lcm.reduce([TILE_SIZE, CROWDED_TILE_SIZE, BLOCK]))


def splittable(scene: Scene) -> bool:
    """Whether the scene's bands come out as the whole render would (no media)."""
    return not PreparedScene(scene).any_media


def band_rows(height: int, rows: int = BAND_ROWS) -> list[tuple[int, int]]:
    """The bands of an image ``height`` rows high: ``(first_row, last_row)``, ``rows`` each."""
    if rows % BAND_ROWS:
        raise ValueError(f"bands are a multiple of {BAND_ROWS} rows, not {rows}")
    return [(y, min(height, y + rows)) for y in range(0, height, rows)]


def render_band(scene: Scene, width: int, height: int, first_row: int, last_row: int, *,
                antialias=None):
    """Rows ``first_row:last_row`` of the render: (colour and transmittance (rows, W, 4) in the
    scene's working space, stats); :func:`assemble` makes an image of them."""
    if first_row % BAND_ROWS or not 0 <= first_row < last_row <= height:
        raise ValueError(f"rows {first_row}:{last_row} are no band of an image {height} rows high")
    start = time.perf_counter()
    keep_freed_memory()
    ps = PreparedScene(scene)
    if ps.any_media and (first_row, last_row) != (0, height):
        raise ValueError("a scene with media is traced whole: its random samples depend on the batch")
    band = np.zeros((last_row - first_row, width, 4))
    stats = {"rays": 0, "supersampled_pixels": 0}
    if antialias is not None and antialias.method == 2:     # no pixel depends on another's
        band[:], stats["supersampled_pixels"] = adaptive_supersample(
            ps, width, height, np.arange(first_row, last_row), np.arange(width), antialias)
        antialias = None
    else:
        for rows, cols in tiles(width, last_row - first_row, scene_tile_size(scene)):
            band[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1] = render_tile(
                ps, width, height, (rows + first_row, cols))
    if antialias is not None:
        above = None
        if first_row > 0:
            above = render_tile(ps, width, height, (np.array([first_row - 1]), np.arange(width)))[0]
        stats["supersampled_pixels"] = supersample(ps, band, antialias, first_row=first_row,
                                                   above=above, image_height=height)
    ps.report_slopes()
    stats.update(rays=ps.rays, seconds=time.perf_counter() - start)
    return band, stats


def assemble(scene: Scene, bands) -> np.ndarray:
    """The linear image (H, W, 3) of a scene's bands, given in order from the top ((H, W, 4) with
    +UA's alpha, ``tracer/alpha.py``)."""
    if scene.settings.output_alpha:
        return display_rgba(np.concatenate(bands, axis=0), scene.settings)
    working = np.concatenate([b[..., :3] for b in bands], axis=0)
    return np.ascontiguousarray(display_linear(working, scene.settings))
