"""A light_source as a value: it can be declared and placed with ``object { L ... }``."""
from __future__ import annotations

from tracer import PointLight, Transform
from tracer.instance import Instance
from tracer.node import Node


class Light:
    """A ``light_source { ... }`` and where it was written (``FILE:LINE:COL``).

    ``looks_like`` is the object that shows where the light is (placed with it, casting no
    shadow), or None."""
    kind = "light_source"

    def __init__(self, light: PointLight, origin: str, looks_like: Node | None = None):
        self.light, self.origin, self.looks_like = light, origin, looks_like

    def transformed(self, t: Transform) -> "Light":
        looks_like = None
        if self.looks_like is not None:
            # a copy moves with the light: a declared light may be placed twice
            looks_like = Instance(self.looks_like, origin=self.looks_like.origin)
            looks_like.no_shadow = True
            looks_like.transformed(t)
        return Light(self.light.transformed(t), self.origin, looks_like)


class LightUnion:
    """A union of light sources only (``union { light_source { … } light_source { … } rotate … }``):
    no object, only lights that move together; POV-Ray ignores its textures."""
    kind = "light_source"

    def __init__(self, lights: list[Light], origin: str):
        self.lights, self.origin = list(lights), origin

    def transformed(self, t: Transform) -> "LightUnion":
        return LightUnion([light.transformed(t) for light in self.lights], self.origin)
