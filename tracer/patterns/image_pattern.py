"""image_pattern: a picture's brightness (or its alpha) as a pattern's value.

The picture is placed as an image_map places it (``image_map.py``: map
types, ``once``, ``interpolate``); the value is the grey of its colour
(POV-Ray's weights 0.297, 0.589, 0.114), or with ``use_alpha`` its
transparency (1 - alpha; the red channel for a picture without alpha),
clipped to [0, 1] (a palette PNG by its colours too, as POV-Ray 3.7 reads
it).  Outside a ``once`` picture the value is 0.  As in
POV-Ray, the pattern has no frequency unless one is given and the file's
values are taken as stored (no gamma decoding).
"""
from __future__ import annotations

import numpy as np

from ..grey import GREY
from .registry import pattern


@pattern("image_pattern", params={"image": None, "use_alpha": False, "has_alpha": False}, frequency=0.0)
def _image_pattern(p, pig, gen):
    if pig.image is None:
        raise ValueError("an image_pattern needs its image")
    u, v, inside = pig.image.image_coordinates(np.asarray(p, dtype=np.float64))
    out = np.zeros(len(p))
    if inside.any():
        colour = pig.image.sample(u[inside], v[inside])
        if pig.use_alpha:
            out[inside] = colour[:, 4] if pig.has_alpha else colour[:, 0]
        else:
            out[inside] = colour[:, :3] @ GREY
    return np.clip(out, 0.0, 1.0)
