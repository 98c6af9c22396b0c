"""What surrounds the objects: background, sky_sphere { ... } and fog { ... }."""
from __future__ import annotations

import numpy as np

from tracer import Solid, Transform
from tracer.fog import Fog
from tracer.scene import SkySphere

from .. import values
from ..checks import positive
from ..finite_model import finite_float
from ..values import Color, to_color, to_float


class EnvironmentRules:
    """The background, sky_sphere and fog rules."""

    def sky_sphere(self, c):
        base = c[0].data if c[0] is not None else None
        sky = SkySphere() if base is None else SkySphere(list(base.pigments), base.transform, base.emission)
        for i, item in enumerate(c[1:]):
            if isinstance(item, Transform):
                sky.transform = sky.transform.then(item)
            elif isinstance(item, tuple) and item[0] == "emission":
                sky.emission = item[1]
            else:
                sky.pigments.append(item.apply(Solid((0, 0, 0))))
        return sky

    def fog(self, c):
        """fog { [F] items }: its items in order, on a copy of F (or on POV-Ray's defaults)."""
        fog = Fog() if c[0] is None else c[0].data.copy()
        for i, item in enumerate(c[1:], 1):
            if isinstance(item, Transform):
                # only the up vector turns (POV-Ray warns that translating it does nothing)
                fog.up = item.vector(fog.up)
                continue
            name, v = item
            if name == "value":
                if isinstance(v, Color):
                    fog.color = np.asarray(v, dtype=float)
                elif isinstance(v, float):
                    fog.distance = v        # POV-Ray: "Should use distance keyword."
                else:
                    self.fail(i, f"expected a colour or a float distance in fog but found {values.type_name(v)}")
            elif name == "color":
                fog.color = np.asarray(self.convert(i, v, to_color), dtype=float)
            elif name == "up":
                fog.up = self.vec3([v], 0, "a vector up")
            elif name == "turbulence":
                fog.turbulence = self.vec3([v], 0, "a float or vector turbulence")
            elif name in ("octaves", "omega", "lam"):
                if fog.turbulence is None:
                    fog.turbulence = np.zeros(3)          # as in POV-Ray: these make a turbulence
                value = self.convert(i, v, finite_float, f"a float {name}")
                setattr(fog, name, min(max(int(value), 1), 10) if name == "octaves" else value)
            elif name == "type":
                fog.type = int(self.convert(i, v, finite_float, "a float fog_type"))
                if fog.type not in (1, 2):
                    self.fail(i, "unknown fog_type (1: constant fog, 2: ground fog)")
            else:
                setattr(fog, name, self.convert(i, v, to_float, f"a float {name}"))
        length = float(np.sqrt(fog.up @ fog.up))
        fog.up = fog.up / length if length > 0 else fog.up
        # POV-Ray divides by these, drawing undefined colours when they are 0 or less
        if fog.distance < 0.0:
            self.fail(0, f"the fog's distance must not be negative, got {fog.distance:g} "
                         "(POV-Ray draws undefined colours)")
        if fog.type == 2:
            positive(fog.alt, "a ground fog's fog_alt", " (POV-Ray draws undefined colours)")
        return fog

    def fog_value(self, c):
        return ("value", c[0])

    def fog_distance(self, c):
        return ("distance", c[0])

    def fog_type(self, c):
        return ("type", c[0])

    def fog_offset(self, c):
        return ("offset", c[0])

    def fog_alt(self, c):
        return ("alt", c[0])

    def fog_turb_depth(self, c):
        return ("turb_depth", c[0])

    def fog_up(self, c):
        return ("up", c[0])

    def fog_turbulence(self, c):
        return ("turbulence", c[0])

    def fog_octaves(self, c):
        return ("octaves", c[0])

    def fog_omega(self, c):
        return ("omega", c[0])

    def fog_lambda(self, c):
        return ("lam", c[0])

    def sky_emission(self, c):
        return ("emission", np.asarray(self.convert(0, c[0], to_color), dtype=float)[:3])

    def background(self, c):
        return ("background", self.convert(0, c[0], to_color))
