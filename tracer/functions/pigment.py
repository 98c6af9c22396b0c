"""Pigment and pattern functions: ``function { pigment { ... } }``, whose value is a colour, and
``function { pattern { ... } }``, whose value is a pattern's.

POV-Ray gives such a function five results (red, green, blue, filter,
transmit): the pigment evaluated at the point, as the pigment's own
colour (its transforms applied, no shading).  A call of it is usable only
with a member that picks one number from the colour, ``F(x, y, z).red``;
every member is a fixed weighting of the five channels (:data:`MEMBERS`),
so one call node (``PigmentCall``) with the member's weights covers all.

A pattern function is a float function: the pattern's value at the point
(after its transforms, turbulence, frequency and wave: POV-Ray's f_pattern),
without any colour map; a call of it is a ``PatternCall``.

Only numpy evaluates pigments and patterns: a function that calls one cannot
go to the kernels' stack machine (``program.py`` refuses any node it does
not know).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..grey import GREY
from .expr import Apply, Call, Op

# POV-Ray's grey over (red, green, blue, filter, transmit)
GRAY = (*GREY.tolist(), 0.0, 0.0)
# MegaPOV's height-field value: red as the high byte, green as the low one, scaled below 1
HF = tuple(w * 0.996093 for w in (1.0, 1.0 / 255.0, 0.0, 0.0, 0.0))

# member name -> its weights over (red, green, blue, filter, transmit), as POV-Ray's VM reads them;
# x y z t are the colour's first four numbers, u v the first two
RED, GREEN, BLUE, FILTER, TRANSMIT = (tuple(row) for row in np.eye(5).tolist())
MEMBERS = {
    "x": RED, "y": GREEN, "z": BLUE, "t": FILTER, "u": RED, "v": GREEN,
    "red": RED, "green": GREEN, "blue": BLUE, "filter": FILTER, "transmit": TRANSMIT,
    "gray": GRAY, "grey": GRAY, "hf": HF,
}


def _points(x, y, z):
    """Broadcastable coordinate arrays as (points (N, 3), their common shape)."""
    x, y, z = np.broadcast_arrays(np.asarray(x, np.float64), np.asarray(y, np.float64),
                                  np.asarray(z, np.float64))
    return np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1), x.shape


@dataclass(eq=False)
class PigmentFunction:
    """A declared pigment function: called with a point (x, y, z), it gives the pigment's colour there."""
    pigment: object
    name: str = "function"
    origin: str = ""
    params: tuple = ("x", "y", "z")

    def colors(self, x, y, z) -> np.ndarray:
        """The colours (..., 5) at points given as broadcastable coordinate arrays."""
        points, shape = _points(x, y, z)
        return np.asarray(self.pigment.colors(points), np.float64).reshape(shape + (5,))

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


@dataclass(eq=False)
class PatternFunction:
    """A declared pattern function: called with a point (x, y, z), it gives the pattern's value there."""
    pattern: object              # a pigment with ``values_and_point`` (PatternPigment, Checker)
    name: str = "function"
    origin: str = ""
    params: tuple = ("x", "y", "z")

    def __call__(self, x, y, z) -> np.ndarray:
        points, shape = _points(x, y, z)
        return np.asarray(self.pattern.values_and_point(points)[0], np.float64).reshape(shape)


@dataclass(frozen=True)
class PatternCall:
    """``F(a, b, c)`` of a pattern function: the pattern's value at the arguments."""
    function: PatternFunction
    args: tuple


def calls_pigment(node, seen=()) -> bool:
    """Whether a function tree (or a declared function it calls) evaluates a pigment or a pattern."""
    if isinstance(node, (PigmentCall, PatternCall)):
        return True
    if isinstance(node, Apply):
        fn = node.function
        if fn not in seen and calls_pigment(fn.body, seen + (fn,)):
            return True
    if isinstance(node, (Apply, Call, Op)):
        return any(calls_pigment(a, seen) for a in node.args)
    return False
