"""The animation values a scene reads: ``clock``, ``clock_on``, ``frame_number`` and the rest.

POV-Ray hands a parse the clock as a single-precision float (``clock``,
``clock_on`` 1 when one was given), and declares the other six as
identifiers whose value went through a C++ stream: six significant digits
(``clock_delta`` of ten frames is 0.111111, not 1/9).  A still image has
them all 0 (``clock`` the ``+K`` value when one is given).  The frame
arithmetic that produces them is :mod:`compare.animation`'s.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# The eight names, as the scene spells them.
CLOCK_NAMES = ("clock", "clock_on", "clock_delta", "frame_number", "initial_frame",
               "final_frame", "initial_clock", "final_clock")


def single(value: float) -> float:
    """``value`` rounded to single precision, as POV-Ray's options hold a float."""
    return float(np.float32(value))


def streamed(value: float) -> float:
    """``value`` as POV-Ray's declared identifiers receive it: single precision, then
    printed with six significant digits and read back."""
    return float("%g" % single(value))


@dataclass(frozen=True)
class SceneClock:
    """The values of the eight animation names in one parse (a still image: all 0)."""

    clock: float = 0.0
    clock_on: float = 0.0
    clock_delta: float = 0.0
    frame_number: float = 0.0
    initial_frame: float = 0.0
    final_frame: float = 0.0
    initial_clock: float = 0.0
    final_clock: float = 0.0

    def value(self, name: str) -> float:
        """The value of one of :data:`CLOCK_NAMES`."""
        return float(getattr(self, name))


STILL = SceneClock()
