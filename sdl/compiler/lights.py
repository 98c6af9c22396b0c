"""light_source { ... } to a ``Light`` value (``sdl.light``) holding a ``tracer.PointLight``."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tracer import IDENTITY, AreaLight, PointLight, Transform
from tracer.node import Node
from tracer.lights import BY_KEYWORD, DEFAULT

from .. import values
from ..light import Light, LightUnion
from ..values import c_int, to_color, to_float
from .objects import _warn
from .photons import LightPhotons, light_flags


AREA_SWITCHES = ("adaptive", "jitter", "circular", "orient")


@dataclass
class LooksLike:
    """``looks_like { OBJECT modifiers }`` of a light, as read."""
    target: object
    mods: list


@dataclass
class ProjectedThrough:
    """``projected_through { OBJECT modifiers }`` of a light, as read."""
    target: object
    mods: list


class LightRules:
    """The light_source rules (POV-Ray's rules for which kind allows what)."""

    def light_source(self, c):
        location = self.vec3(c, 1, "a vector location")
        color = self.convert(2, c[2], to_color)
        light = PointLight(location, np.asarray(color[:3]))
        value = Light(light, self.origin(c[0]))
        switches = {}           # adaptive, jitter, circular, orient: checked when the light is read
        for i, mod in enumerate(c[3:], 3):
            if isinstance(mod, tuple) and mod[0] in AREA_SWITCHES:
                switches[mod[0]] = True if mod[1] is None else self.convert(i, mod[1], to_float, "a float adaptive level")
            elif isinstance(mod, Transform):
                value = value.transformed(mod)
            elif isinstance(mod, LightPhotons):
                value.light.photons = light_flags(mod)
            elif isinstance(mod, ProjectedThrough):
                if value.light.projected_through is not None:
                    self.fail(i, "Only one projected through allowed per light_source.")
                if not isinstance(mod.target, Node):
                    self.fail(i, "projected_through needs an object")
                value.light.projected_through = self._projector(mod, i)
            elif isinstance(mod, LooksLike):
                if value.looks_like is not None:
                    self.fail(i, "only one looks_like is allowed per light_source")
                if not isinstance(mod.target, Node):
                    self.fail(i, "looks_like needs an object")
                value.looks_like = self._looks_like(value.light, mod)
            elif mod == "shadowless":
                # as in POV-Ray, shadowless is a kind of light: it undoes spotlight and cylinder
                value.light.shadowless = True
                value.light.kind = DEFAULT.name
            else:
                self._light_mod(value.light, mod, i)
        self._check_area(value.light, switches, c[0])
        return value

    def light_source_copy(self, c):
        """``light_source { L mods }``: POV-Ray copies the declared object and applies object modifiers."""
        target = c[1].data
        if not isinstance(target, (Light, LightUnion)):
            self.fail(1, f"light_source {{ {c[1]} }} needs a declared light_source, "
                         f"not {values.type_name(target)}")
        return self.apply_mods(target.transformed(IDENTITY), c[2:], 2)

    def light_looks_like(self, c):
        return LooksLike(c[0], c[1:])

    def light_projected_through(self, c):
        return ProjectedThrough(c[0], c[1:])

    def _projector(self, mod, i):
        """The object a light passes through only: a copy with its modifiers, its texture and
        interior dropped with POV-Ray's warnings (it is never drawn)."""
        node = self.apply_mods(mod.target.clone(), mod.mods, 1)
        if getattr(node.texture, "interior", None) is not None:
            _warn(self.token(i), "Projected through objects can not have interior, interior removed.")
        if node.texture is not None:
            _warn(self.token(i), "Projected through objects can not have texture, texture removed.")
            node.texture = None
        return node

    def _looks_like(self, light, mod):
        """The object, at the light's location when looks_like is read, then its own modifiers;
        it casts no shadow (POV-Ray's order)."""
        node = mod.target
        node.transformed(Transform.translate(light.location))
        node = self.apply_mods(node, mod.mods, 1)
        node.no_shadow = True
        return node

    def _check_area(self, light, switches, token):
        """POV-Ray's rules for an area light's switches, with its warnings."""
        area = light.area
        if area is None:
            for name in switches:
                _warn(token, f"{name} only affects area_light")
            return
        area.jitter, area.circular, area.orient = (switches.get(k, False) for k in ("jitter", "circular", "orient"))
        area.adaptive = int(switches.get("adaptive", area.adaptive))
        if area.orient:
            if not area.circular:
                _warn(token, "Orient can only be used with circular area lights. This area light is now circular.")
                area.circular = True
            if abs(np.linalg.norm(area.axis1) - np.linalg.norm(area.axis2)) > 1e-10:
                _warn(token, "When using orient, the two axes of the area light must be of equal length. "
                             "Only the length of the first axis will be used.")
            if area.size1 != area.size2:
                _warn(token, "When using orient, the two sample sizes for the area light should be equal.")
        if area.circular and (area.size1 <= 1 or area.size2 <= 1):
            _warn(token, "Circular area lights must have more than one sample along each axis.")
            area.circular = False

    def _light_mod(self, light, mod, i):
        """One light_source modifier, in order (POV-Ray's rules for which kind allows what)."""
        name, v = mod
        if name in BY_KEYWORD:            # a light type's keyword (tracer/lights)
            kind = BY_KEYWORD[name]
            light.kind = kind.name
            light.shadowless = False
            light.radius, light.falloff = kind.defaults
            light.tightness = 0.0
            light.parallel = light.parallel or kind.parallel
        elif name == "parallel":
            light.parallel = True
        elif name in ("point_at", "radius", "falloff", "tightness"):
            if light.kind == DEFAULT.name and not (name == "point_at" and light.parallel):
                self.fail(i, f"'{name}' needs a spotlight or cylinder light"
                          + (" (or a parallel one)" if name == "point_at" else ""))
            if name == "point_at":
                light.point_at = self.vec3([v], 0, "a vector point_at")
            else:
                setattr(light, name, self.convert(i, v, to_float, f"a float {name}"))
        elif name == "area_light":
            axis1, axis2 = (self.vec3([a], 0, "a vector axis") for a in v[:2])
            # (int) as POV-Ray: a NaN or inf count is INT_MIN, refused below
            sizes = [c_int(self.convert(i, n, to_float, "the number of lights along an axis")) for n in v[2:]]
            if min(sizes) <= 0:
                self.fail(i, "Area size must be greater than zero.")
            light.area = AreaLight(axis1, axis2, *sizes)
        elif name == "area_illumination":
            light.area_illumination = True if v is None else self.convert(i, v, to_float, "a float area_illumination") > 0.0
            if light.area is None:
                _warn(self.token(i), "Area_illumination only affects area_light")
        elif name in ("media_interaction", "media_attenuation"):
            on = True if v is None else self.convert(i, v, to_float, f"a float {name}") > 0.0
            setattr(light, name, on)
        else:
            setattr(light, name, self.convert(i, v, to_float, f"a float {name}"))

    def light_media_interaction(self, c):
        return ("media_interaction", c[0])

    def light_media_attenuation(self, c):
        return ("media_attenuation", c[0])

    def light_area(self, c):
        return ("area_light", c)

    def light_adaptive(self, c):
        return ("adaptive", c[0])

    def light_jitter(self, c):
        return ("jitter", None)

    def light_circular(self, c):
        return ("circular", None)

    def light_orient(self, c):
        return ("orient", None)

    def light_area_illumination(self, c):
        return ("area_illumination", c[0])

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
