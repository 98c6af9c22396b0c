"""How far povc is from POV-Ray where POV-Ray itself is not reproducible (jitter drawn from each
render thread's running random sequence), measured as issue 18 asks: POV-Ray against itself
(+WT1 against +WT2), then povc against both, on mean FLIP and on the share of pixels beyond 8/255.
"""
from __future__ import annotations

import numpy as np

from compare.metrics import flip_error
from compare.options import RenderOptions
from compare.povc import render_uint8
from compare.povray import render_reference


def beyond_8(a, b) -> float:
    """The share of pixels where some channel differs by more than 8/255."""
    return float((np.abs(a.astype(int) - b.astype(int)).max(axis=2) > 8).mean())


def spreads(scene, width, height) -> dict:
    """{"povray": (FLIP, beyond 8) of +WT1 against +WT2, "povc": the worse of povc against each}."""
    one, two = (render_reference(scene, RenderOptions(width=width, height=height, extra=(f"+WT{n}",))).image
                for n in (1, 2))
    ours = render_uint8(scene, RenderOptions(width=width, height=height))[0]
    pixel = 1.0 / (width * height)          # a spread of no pixel at all is read as one pixel's
    return {"povray": (max(flip_error(one, two), 1e-4), max(beyond_8(one, two), pixel)),
            "povc": (max(flip_error(one, ours), flip_error(two, ours)), max(beyond_8(one, ours), beyond_8(two, ours)))}
