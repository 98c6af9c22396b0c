"""rainbow { ... }: POV-Ray's rainbow statement, its items and its checks (parstxtr.cpp Parse_Rainbow)."""
from __future__ import annotations

import math

import numpy as np

from tracer.patterns.maps import ColorMap
from tracer.rainbow import DEFAULT_ARC, Rainbow
from tracer.tolerances import MAX_DISTANCE

from ..values import to_float

EPSILON = 1e-10                 # POV-Ray's, for its zero and co-linear vector tests
HALF_DEGREE = math.pi / 360.0   # arc_angle and falloff_angle are given whole, kept as half angles


class RainbowRules:
    """The rainbow rule and its items."""

    def rainbow(self, c):
        """rainbow { [R] items }: POV-Ray's defaults (or a copy of the declared R), the items in order,
        then its checks and its orthogonalised up, right and antisolar vectors.

        A copy keeps R's numbers as POV-Ray keeps them after parsing: its angle already the inner
        edge in radians and its width in radians, which the end of the statement converts again, as
        POV-Ray's Parse_Rainbow does (``rainbow { R }`` alone is a thin ring near the antisolar
        point; give angle and width again to place it as R)."""
        angle, width, distance, jitter = 0.0, 0.0, MAX_DISTANCE, 0.0
        antisolar, up = np.zeros(3), np.array([0.0, 1.0, 0.0])
        arc, falloff, arc_given, falloff_given = DEFAULT_ARC, DEFAULT_ARC, False, False
        color_map = None
        if c[1] is not None:
            r = c[1].data
            angle, width, distance, jitter = r.angle, r.width, r.distance, r.jitter
            antisolar, up, arc, falloff, color_map = r.antisolar, r.up, r.arc_angle, r.falloff_angle, r.color_map
        for i, item in enumerate(c[2:], 2):
            if isinstance(item, ColorMap):
                color_map = item
                continue
            name, value = item
            if name in ("direction", "up"):
                vector = self.vec3([value], 0, f"a vector {name}")
                antisolar, up = (vector, up) if name == "direction" else (antisolar, vector)
                continue
            value = self.convert(i, value, to_float, f"a float {name}")
            if name in ("arc_angle", "falloff_angle"):
                if not 0.0 <= value <= 360.0:
                    which = "arc" if name == "arc_angle" else "falloff"
                    self.fail(i, f"Illegal {which} angle in rainbow (Use value from 0 to 360 degrees).")
                if name == "arc_angle":
                    arc, arc_given = value * HALF_DEGREE, True
                else:
                    falloff, falloff_given = value * HALF_DEGREE, True
            elif name == "angle":
                angle = value
            elif name == "width":
                width = value
            elif name == "distance":
                distance = value
            else:
                jitter = value
        if arc_given and not falloff_given:
            falloff = arc
        fail = lambda message: self.fail(0, message)        # at the rainbow keyword
        if arc < falloff:
            fail("Arc angle is smaller than falloff angle in rainbow.")
        if abs(antisolar @ antisolar) < EPSILON:
            fail("Rainbow's direction vector is zero.")
        if abs(up @ up) < EPSILON:
            fail("Rainbow's up vector is zero.")
        antisolar, up = antisolar / np.linalg.norm(antisolar), up / np.linalg.norm(up)
        if abs(1.0 - abs(up @ antisolar)) < EPSILON:
            fail("Rainbow's up and direction vector are co-linear.")
        right = np.cross(up, antisolar)
        up = np.cross(antisolar, right)
        up, right = up / np.linalg.norm(up), right / np.linalg.norm(right)
        return Rainbow(color_map, math.radians(angle - 0.5 * width), math.radians(width), distance, antisolar, up,
                       right, arc, falloff, jitter)

    def _item(name):
        def rule(self, c):
            return (name, c[0])
        return rule

    rainbow_angle, rainbow_width, rainbow_distance = _item("angle"), _item("width"), _item("distance")
    rainbow_direction, rainbow_up, rainbow_jitter = _item("direction"), _item("up"), _item("jitter")
    rainbow_arc_angle, rainbow_falloff_angle = _item("arc_angle"), _item("falloff_angle")
    del _item
