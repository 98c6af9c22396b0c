"""warp { ... }: the warps of pigments and texture patterns (tracer/patterns/warps.py).

Each rule reads one warp type's options, in any order, with POV-Ray's
defaults and its corrections (a repeat along one axis only, a black hole's
repeat made large enough); the warp then joins its pattern's list of
transforms and warps (``sdl.materials.PigmentEdit``).
"""
from __future__ import annotations

import numpy as np

from tracer.patterns.warps import (BlackHoleWarp, CubicWarp, CylindricalWarp, PlanarWarp, RepeatWarp, SphericalWarp,
                                   ToroidalWarp, TurbulenceWarp)

from ..values import to_float, to_vector
from .objects import _warn


def _unit(v):
    length = float(np.sqrt(np.dot(v, v)))
    if length == 0.0:
        raise ValueError("a warp's orientation cannot be the zero vector")
    return v / length


class WarpRules:
    """The rules of ``warp { ... }``."""

    def warp(self, c):
        return c[0]

    def nrm_warp(self, c):
        return c[0]             # a normal takes it as a pigment does (sdl.materials.normal_modified)

    def warp_option(self, c):
        """One option of a warp: (keyword, value or None)."""
        return str(c[0]), (c[1] if len(c) > 1 else None)

    warp_repeat_item = warp_black_hole_item = warp_turbulence_item = warp_mapping_item = warp_option

    def _items(self, c, first):
        """The (keyword, value, child index) of a warp's options from child ``first`` on."""
        return [(keyword, value, i) for i, (keyword, value) in enumerate(c[first:], first)]

    def _item_value(self, i, value, keyword, vector=False):
        """An option's value: a float, or a vector (a float promoted to all three)."""
        if vector:
            return np.asarray(self.convert(i, value, to_vector, 3, f"a vector after '{keyword}'"), dtype=np.float64)
        return self.convert(i, value, to_float, f"a float after '{keyword}'")

    def warp_repeat(self, c):
        direction = self.vec3(c, 0, "a repeat vector")
        axes = np.nonzero(direction != 0.0)[0]
        if len(axes) == 0:
            self.fail(0, "No axis specified in repeat.")
        if len(axes) > 1:
            self.fail(0, "Can only repeat along 1 axis.")
        offset, flip = np.zeros(3), np.ones(3)
        for keyword, value, i in self._items(c, 1):
            v = self._item_value(i, value, keyword, vector=True)
            if keyword == "offset":
                offset = v
            else:
                flip = np.where(v != 0.0, -1.0, 1.0)
        axis = int(axes[0])
        return RepeatWarp(axis, float(direction[axis]), offset, flip)

    def warp_black_hole(self, c):
        hole = BlackHoleWarp(self.vec3(c, 0, "a black_hole centre"), self.num(c, 1, "a float black_hole radius"))
        for keyword, value, i in self._items(c, 2):
            if keyword == "inverse":
                hole.inverted = True
            elif keyword in ("repeat", "turbulence"):
                v = self._item_value(i, value, keyword, vector=True)
                if keyword == "repeat":
                    hole.repeat, hole.repeats = v.copy(), True
                else:
                    hole.uncertainty, hole.uncertain = v.copy(), True
                for message in hole.check_repeat():
                    _warn(self.token(i), message)
            else:
                v = self._item_value(i, value, keyword)
                if keyword == "strength":
                    hole.strength = v
                elif keyword == "falloff":
                    hole.falloff = v
                else:
                    hole.type = int(v)
        return hole

    def warp_turbulence(self, c):
        amount = self.vec3(c, 0, "a turbulence vector")
        options = {"octaves": 6, "omega": 0.5, "lambda": 2.0}
        for keyword, value, i in self._items(c, 1):
            options[keyword] = self._item_value(i, value, keyword)
        return TurbulenceWarp(amount, int(options["octaves"]), options["omega"], options["lambda"])

    def _mapping(self, c, kind, toroidal=False, first=0):
        options = {"orientation": (0.0, 0.0, 1.0), "dist_exp": 0.0}
        if toroidal:
            options["major_radius"] = 1.0
        for keyword, value, i in self._items(c, first):
            if keyword not in options:
                self.fail(i, f"'{keyword}' is not an option of a {kind} warp (only of a toroidal one)")
            if keyword == "orientation":
                options[keyword] = self.convert(i, self._item_value(i, value, keyword, vector=True), _unit)
            else:
                options[keyword] = self._item_value(i, value, keyword)
        return options

    def warp_cylindrical(self, c):
        return CylindricalWarp(**self._mapping(c, "cylindrical"))

    def warp_spherical(self, c):
        return SphericalWarp(**self._mapping(c, "spherical", first=1))     # after its SPHERICAL token

    def warp_toroidal(self, c):
        return ToroidalWarp(**self._mapping(c, "toroidal", toroidal=True))

    def warp_planar(self, c):
        if c[0] is None:
            return PlanarWarp()
        normal = self.convert(0, self.vec3(c, 0, "a planar warp's normal"), _unit)
        return PlanarWarp(normal, self.num(c, 1, "a float planar warp distance"))

    def warp_cubic(self, c):
        return CubicWarp()
