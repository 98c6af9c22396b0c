"""Light types, one per module, and the modifiers every light takes.

The registry: every module of this package is imported; each class in it that is a
:class:`~tracer.lights.base.LightType` with kernels of its own (``toward``, ``attenuation``) is a
light type, and :data:`LIGHT_TYPES` lists them in the order of their modules' names, a type's
``kind`` (its code in the light table) being its place there.  The modules with a ``fill`` (the
modifiers: ``parallel``, ``fading``, ``area``) fill their fields of every light's row.  The
kernels' dispatch on kind (``toward_light``, ``tracer/compiled/kernels/lights.py``), the light
table's rows (:func:`light_specs`), the scene model's kinds and defaults and the SDL keywords
(``sdl/compiler/lights.py``) are derived from this list, so adding a light type is adding its
module (and its keyword to ``sdl/grammar.lark``).
"""
import importlib
import pkgutil

import numpy as np

from . import fading
from .base import LIGHT, LIGHT_FIELDS, LightType

_modules = [importlib.import_module(f"{__name__}.{m.name}")
            for m in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name) if m.name != "base"]
LIGHT_TYPES = tuple(value for module in _modules for value in vars(module).values()
                    if isinstance(value, type) and issubclass(value, LightType) and value.__module__ == module.__name__
                    and value.kernels is not None)
for _kind, _cls in enumerate(LIGHT_TYPES):
    _cls.kind = _kind
MODIFIERS = tuple(m for m in _modules if callable(getattr(m, "fill", None)))
BY_NAME = {cls.name: cls for cls in LIGHT_TYPES}                  # PointLight.kind -> its type
BY_KEYWORD = {cls.keyword: cls for cls in LIGHT_TYPES if cls.keyword}   # SDL keyword -> its type
DEFAULT = next(cls for cls in LIGHT_TYPES if cls.keyword is None)     # a light_source's type unless told


def light_specs(lights) -> np.ndarray:
    """Each light's row of the light table (``LIGHT``), as the kernels read it: its kind, whether it
    attenuates, its direction, each modifier's fields and its type's own."""
    spec = np.zeros((len(lights), LIGHT_FIELDS))
    for k, light in enumerate(lights):
        cls = BY_NAME[light.kind]
        values = {LIGHT.KIND: cls.kind, LIGHT.DIRECTION: light.direction}
        for modifier in MODIFIERS:
            values.update(modifier.fill(light))
        values.update(cls.own(light))
        values[LIGHT.ATTENUATES] = float(cls.attenuates or light.parallel or fading.fades(light))
        for column, value in values.items():
            value = np.atleast_1d(np.asarray(value, np.float64))
            spec[k, column:column + len(value)] = value
    return spec


__all__ = ["LIGHT", "LIGHT_FIELDS", "LIGHT_TYPES", "MODIFIERS", "BY_NAME", "BY_KEYWORD", "DEFAULT", "LightType",
           "light_specs"]
