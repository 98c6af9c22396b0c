"""light_source { ... } to a ``Light`` value (``sdl.light``) holding a ``tracer.PointLight``."""
from __future__ import annotations

import numpy as np

from tracer import PointLight, Transform
from tracer.scene import LIGHT_DEFAULTS

from ..light import Light
from ..values import to_color, to_float


class LightRules:
    """The light_source rules (POV-Ray's rules for which kind allows what)."""

    def light_source(self, c):
        location = self.vec3(c, 1, "a vector location")
        color = self.convert(2, c[2], to_color)
        light = PointLight(location, np.asarray(color[:3]))
        value = Light(light, self.origin(c[0]))
        for i, mod in enumerate(c[3:], 3):
            if isinstance(mod, Transform):
                value = value.transformed(mod)
            elif mod == "shadowless":
                # as in POV-Ray, shadowless is a kind of light: it undoes spotlight and cylinder
                value.light.shadowless = True
                value.light.kind = "point"
            else:
                self._light_mod(value.light, mod, i)
        return value

    def _light_mod(self, light, mod, i):
        """One light_source modifier, in order (POV-Ray's rules for which kind allows what)."""
        name, v = mod
        if name in ("spotlight", "cylinder"):
            light.kind = "spot" if name == "spotlight" else "cylinder"
            light.shadowless = False
            light.radius, light.falloff = LIGHT_DEFAULTS[light.kind]
            light.tightness = 0.0
            light.parallel = light.parallel or name == "cylinder"
        elif name == "parallel":
            light.parallel = True
        elif name in ("point_at", "radius", "falloff", "tightness"):
            if light.kind == "point" and not (name == "point_at" and light.parallel):
                self.fail(i, f"'{name}' needs a spotlight or cylinder light"
                          + (" (or a parallel one)" if name == "point_at" else ""))
            if name == "point_at":
                light.point_at = self.vec3([v], 0, "a vector point_at")
            else:
                setattr(light, name, self.convert(i, v, to_float, f"a float {name}"))
        else:
            setattr(light, name, self.convert(i, v, to_float, f"a float {name}"))

    def light_spotlight(self, c):
        return ("spotlight", None)

    def light_cylinder(self, c):
        return ("cylinder", None)

    def light_parallel(self, c):
        return ("parallel", None)

    def light_point_at(self, c):
        return ("point_at", c[0])

    def light_radius(self, c):
        return ("radius", c[0])

    def light_falloff(self, c):
        return ("falloff", c[1])             # after the FALLOFF token

    def light_tightness(self, c):
        return ("tightness", c[0])

    def light_fade_distance(self, c):
        return ("fade_distance", c[0])

    def light_fade_power(self, c):
        return ("fade_power", c[0])
