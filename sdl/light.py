"""A light_source as a value: it can be declared and placed with ``object { L ... }``."""
from __future__ import annotations

from tracer import PointLight, Transform


class Light:
    """A ``light_source { ... }`` and where it was written (``FILE:LINE:COL``)."""
    kind = "light_source"

    def __init__(self, light: PointLight, origin: str):
        self.light, self.origin = light, origin

    def transformed(self, t: Transform) -> "Light":
        return Light(self.light.transformed(t), self.origin)
