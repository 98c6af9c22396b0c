"""POV-Ray's five-channel colours (red, green, blue, filter, transmit); shading uses the first three."""
from __future__ import annotations

import numpy as np


def rgbft(c) -> np.ndarray:
    """A colour as 5 floats: a single value is a grey, missing filter and transmit are 0."""
    c = np.asarray(c, dtype=np.float64).ravel()
    out = np.zeros(5)
    if c.size == 1:
        out[:3] = c[0]
    else:
        out[: min(5, c.size)] = c[:5]
    return out
