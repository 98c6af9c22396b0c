"""Oracle: POV-Ray's antialiasing method 1 scanned pixel position by pixel position.

``tracer.antialias.supersample`` runs the same decisions by wavefronts; this is the
straightforward scan (1024 positions of a 32x32 block, each for all blocks at once) it
must agree with, pixel for pixel.
"""
from __future__ import annotations

import numpy as np

from tracer.antialias import BLOCK, Antialias, bordered_centre, colour_distance, supersampled


def supersample(ps, image: np.ndarray, aa: Antialias, *, first_row: int = 0, above=None,
                image_height: int | None = None, first_column: int = 0,
                image_width: int | None = None, area_top: int = 0, trace=None) -> int:
    """The scan as the first povc did it: every block's pixels in raster order, one position
    of all blocks at a time, supersamples traced as each position asks for them."""
    height, width = image.shape[:2]
    full_height = height if image_height is None else image_height
    full_width = width if image_width is None else image_width
    centre, wg = bordered_centre(ps, image, trace, first_row, above, full_width, full_height,
                                 first_column, area_top)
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
                                  image.reshape(-1, 4)[missing], aa, trace)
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
