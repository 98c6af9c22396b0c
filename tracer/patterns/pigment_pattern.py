"""The pigment_pattern pattern: ``pigment_pattern { PIGMENT }``, a pigment's brightness as a value.

The value is the grey of the inner pigment's colour at the point (POV-Ray's
weights 0.297, 0.589, 0.114 of red, green, blue); filter and transmit are
dropped, as POV-Ray drops them.
"""
from __future__ import annotations

import numpy as np

from ..grey import GREY
from .registry import pattern

@pattern("pigment_pattern", params={"pigment": None}, surface=True)
def _pigment_pattern(p, pigment, gen, surface):
    if pigment.pigment is None:
        raise ValueError("a pigment_pattern needs its pigment")
    return pigment.pigment.colors(p, surface)[:, :3] @ GREY
