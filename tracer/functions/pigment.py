"""Pigment functions: ``function { pigment { ... } }``, a function whose value is a colour.

POV-Ray gives such a function five results (red, green, blue, filter,
transmit): the pigment evaluated at the point, as the pigment's own
colour (its transforms applied, no shading).  A call of it is usable only
with a member that picks one number from the colour, ``F(x, y, z).red``;
every member is a fixed weighting of the five channels (:data:`MEMBERS`),
so one call node (``PigmentCall``) with the member's weights covers all.

Only numpy evaluates pigments: a function that calls one cannot go to the
kernels' stack machine (``program.py`` refuses any node it does not know).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .expr import Apply, Call, Op

# POV-Ray's grey: the weights of red, green and blue in a colour's brightness
GRAY = (0.297, 0.589, 0.114, 0.0, 0.0)
# MegaPOV's height-field value: red as the high byte, green as the low one, scaled below 1
HF = tuple(w * 0.996093 for w in (1.0, 1.0 / 255.0, 0.0, 0.0, 0.0))

# member name -> its weights over (red, green, blue, filter, transmit), as POV-Ray's VM reads them;
# x y z t are the colour's first four numbers, u v the first two
MEMBERS = {
    "x": (1.0, 0.0, 0.0, 0.0, 0.0), "u": (1.0, 0.0, 0.0, 0.0, 0.0), "red": (1.0, 0.0, 0.0, 0.0, 0.0),
    "y": (0.0, 1.0, 0.0, 0.0, 0.0), "v": (0.0, 1.0, 0.0, 0.0, 0.0), "green": (0.0, 1.0, 0.0, 0.0, 0.0),
    "z": (0.0, 0.0, 1.0, 0.0, 0.0), "blue": (0.0, 0.0, 1.0, 0.0, 0.0),
    "t": (0.0, 0.0, 0.0, 1.0, 0.0), "filter": (0.0, 0.0, 0.0, 1.0, 0.0),
    "transmit": (0.0, 0.0, 0.0, 0.0, 1.0),
    "gray": GRAY, "grey": GRAY, "hf": HF,
}


@dataclass(eq=False)
class PigmentFunction:
    """A declared pigment function: called with a point (x, y, z), it gives the pigment's colour there."""
    pigment: object
    name: str = "function"
    origin: str = ""
    params: tuple = ("x", "y", "z")

    def colors(self, x, y, z) -> np.ndarray:
        """The colours (..., 5) at points given as broadcastable coordinate arrays."""
        x, y, z = np.broadcast_arrays(np.asarray(x, np.float64), np.asarray(y, np.float64),
                                      np.asarray(z, np.float64))
        points = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
        return np.asarray(self.pigment.colors(points), np.float64).reshape(x.shape + (5,))

    def member(self, weights, x, y, z) -> np.ndarray:
        """One member (its channel weights) of the colours at the points."""
        return self.colors(x, y, z) @ np.asarray(weights, np.float64)


@dataclass(frozen=True)
class PigmentCall:
    """``F(a, b, c).member``: a pigment function's colour at the arguments, one member of it."""
    function: PigmentFunction
    args: tuple
    member: str

    @property
    def weights(self) -> tuple:
        return MEMBERS[self.member]


def calls_pigment(node, seen=()) -> bool:
    """Whether a function tree (or a declared function it calls) evaluates a pigment."""
    if isinstance(node, PigmentCall):
        return True
    if isinstance(node, Apply):
        fn = node.function
        if fn not in seen and calls_pigment(fn.body, seen + (fn,)):
            return True
    if isinstance(node, (Apply, Call, Op)):
        return any(calls_pigment(a, seen) for a in node.args)
    return False
