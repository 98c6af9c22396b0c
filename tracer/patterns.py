"""Pigments: colour as a function of the point, in the pigment's own space.

Colours have five channels as in POV-Ray (red, green, blue, filter,
transmit); shading uses the first three.
"""
from __future__ import annotations

import copy

import numpy as np

from .transform import IDENTITY, Transform


def rgbft(c) -> np.ndarray:
    c = np.asarray(c, dtype=np.float64).ravel()
    out = np.zeros(5)
    if c.size == 1:
        out[:3] = c[0]
    else:
        out[: min(5, c.size)] = c[:5]
    return out


class Pigment:
    def __init__(self, transform: Transform = IDENTITY):
        self.transform = transform     # pigment space -> texture space

    def copy(self):
        return copy.copy(self)

    def transformed(self, t: Transform):
        out = self.copy()
        out.transform = self.transform.then(t)
        return out

    def colors(self, p) -> np.ndarray:
        """(N, 5) colours at points (N, 3) given in texture space."""
        if self.transform is not IDENTITY:
            p = self.transform.inverse_point(p)
        return self.pattern_colors(p)

    def pattern_colors(self, p) -> np.ndarray:
        raise NotImplementedError

    @property
    def is_constant(self) -> bool:
        return False

    def colours(self):
        """Every colour the pigment can produce (for deciding what a scene needs)."""
        return []

    @property
    def may_be_transparent(self) -> bool:
        return any(c[3] != 0 or c[4] != 0 for c in self.colours())


class Solid(Pigment):
    def __init__(self, color=(0, 0, 0), **kw):
        super().__init__(**kw)
        self.color = rgbft(color)

    def pattern_colors(self, p):
        return np.broadcast_to(self.color, (len(p), 5))

    @property
    def is_constant(self) -> bool:
        return True

    def colours(self):
        return [self.color]


class Checker(Pigment):
    """Unit cubes alternating between two colours; the cube at the origin's +x+y+z side is the first."""

    def __init__(self, color1=(0, 0, 1), color2=(0, 1, 0), **kw):
        super().__init__(**kw)
        self.color1, self.color2 = rgbft(color1), rgbft(color2)

    def colours(self):
        return [self.color1, self.color2]

    def pattern_colors(self, p):
        # POV-Ray nudges the point a little so faces lying on integers are stable
        cell = np.floor(p + 1e-10).astype(np.int64).sum(axis=1) & 1
        return np.where((cell == 0)[:, None], self.color1, self.color2)
