"""Subsurface light transport's SDL (``tracer/subsurface``): ``global_settings { mm_per_unit N
subsurface { samples A, B  radiosity B } }`` and ``finish { subsurface { translucency C
anisotropy C } }``, read as POV-Ray 3.7's parser reads them (counts truncated to whole numbers,
colours from any colour expression, a float promoted to grey)."""
from __future__ import annotations

import numpy as np

from tracer.subsurface import SubsurfaceSettings

from ..values import to_color


class SubsurfaceRules:
    """The rules of the subsurface blocks."""

    def mm_per_unit(self, c):
        return "mm_per_unit", self.num(c, 0, "a float mm_per_unit")

    def subsurface_global(self, c):
        settings = SubsurfaceSettings()
        for items in c:
            for name, value in items:
                setattr(settings, name, value)
        return "subsurface", settings

    def subsurface_samples(self, c):
        diffuse = int(self.num(c, 0, "a float number of diffuse samples"))
        single = int(self.num(c, 1, "a float number of single-scattering samples"))
        for i, count in enumerate((diffuse, single)):
            if count < 1:
                self.fail(i, "subsurface samples must be at least 1")
        return [("samples_diffuse", diffuse), ("samples_single", single)]

    def subsurface_radiosity(self, c):
        return [("radiosity", int(self.num(c, 0, "a float (on or off)")) != 0)]

    def finish_subsurface(self, c):
        items = [("subsurface_translucency", np.zeros(3))]      # (POV-Ray's default: none given is black)
        for item in c:
            items.extend(item)
        return items

    def subsurface_translucency(self, c):
        return [("subsurface_translucency", self._rgb(c))]

    def subsurface_anisotropy(self, c):
        return [("subsurface_anisotropy", self._rgb(c))]

    def _rgb(self, c):
        v = c[0]
        return np.full(3, float(v)) if isinstance(v, float) else np.asarray(self.convert(0, v, to_color)[:3], dtype=float)
