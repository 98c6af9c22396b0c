"""Vector functions: ``function { spline { ... } }`` and ``function { transform { ... } }``.

POV-Ray gives such a function several results: a spline function takes one
parameter and gives the spline's numbers there (2 to 5 of them), a transform
function takes a point (x, y, z) and gives it transformed.  Called in an
ordinary expression (``F(0.5)``, ``F(1, 2, 3)``) it is a vector; in a
function body it needs a member that picks one number (``F(x).y``), like a
pigment function, and so it is evaluated by numpy only (the kernels' stack
machine refuses the call, as it does a pigment's).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tracer import Transform

from .splines import Spline


@dataclass(eq=False)
class SplineFunction:
    """A declared spline function: its parameter (a float) to the spline's numbers there."""
    spline: Spline
    name: str = "function"
    origin: str = ""
    params: tuple = ("x",)

    def vector(self, t: float) -> list[float]:
        return self.spline.value(float(t))

    def colors(self, t) -> np.ndarray:
        """The spline's five numbers (unused ones zero) at each of an array of parameters."""
        t = np.asarray(t, np.float64)
        flat = t.ravel()
        out = np.zeros((flat.size, 5))
        cache: dict = {}
        for n, value in enumerate(flat.tolist()):
            numbers = cache.get(value)
            if numbers is None:
                numbers = cache[value] = self.spline.value(value)
            out[n, :len(numbers)] = numbers
        return out.reshape(t.shape + (5,))

    def member(self, weights, t) -> np.ndarray:
        """One member (weights over its five numbers) at the parameters."""
        return self.colors(t) @ np.asarray(weights, np.float64)


@dataclass(eq=False)
class TransformFunction:
    """A declared transform function: a point to the point transformed."""
    transform: Transform
    name: str = "function"
    origin: str = ""
    params: tuple = ("x", "y", "z")

    def vector(self, x, y, z) -> list[float]:
        """The point moved, each coordinate summed x, y, z, then the move, as POV-Ray's MTransPoint
        sums it (a printed result agrees to the last digit)."""
        m = self.transform.matrix.tolist()
        x, y, z = float(x), float(y), float(z)
        return [x * row[0] + y * row[1] + z * row[2] + row[3] for row in m[:3]]

    def colors(self, x, y, z) -> np.ndarray:
        x, y, z = np.broadcast_arrays(np.asarray(x, np.float64), np.asarray(y, np.float64),
                                      np.asarray(z, np.float64))
        points = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
        moved = np.asarray(self.transform.point(points), np.float64).reshape(-1, 3)
        out = np.zeros((moved.shape[0], 5))
        out[:, :3] = moved
        return out.reshape(x.shape + (5,))

    def member(self, weights, x, y, z) -> np.ndarray:
        return self.colors(x, y, z) @ np.asarray(weights, np.float64)


VECTOR_FUNCTIONS = (SplineFunction, TransformFunction)
