"""Pigments and POV-Ray's patterns, one registered function per pattern.

The registry: every module of this package is imported (in the order of
their names), and each function in them decorated with
``@pattern(name, ...)`` (``registry.py``) is a pattern of the tracer, listed
in :data:`PATTERNS`.  The patterns live by family: ``noisy.py`` (bozo,
spotted, bumps, dents, granite, wrinkles), ``geometric.py`` (gradient,
onion), ``turbulent.py`` (marble, wood, agate), ``fractal.py`` (mandel, julia,
magnet), ``image_pattern.py``, ``density_file.py``, ``object_pattern.py``, and
``slope.py`` (slope, aoi: they take the surface hit too, ``surface.py``).  The pigments that use them
are in ``pigments.py``, colour and pigment maps in ``maps.py``, wave types in
``waves.py``, the warps that move a pattern's point in ``warps.py``.
"""
import importlib
import pkgutil

from .colors import rgbft
from .maps import GRAY_MAP, ColorMap, PigmentMap, blend_entries
from .pigments import AveragePigment, Checker, PatternPigment, Pigment, Solid
from .registry import OWN, PATTERNS, WARP, Pattern, lookup, pattern
from .waves import WAVES, cycloidal, triangle_wave

for _info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
    importlib.import_module(f"{__name__}.{_info.name}")

__all__ = ["AveragePigment", "Checker", "ColorMap", "GRAY_MAP", "OWN", "PATTERNS", "Pattern", "PatternPigment", "Pigment",
           "PigmentMap", "Solid", "WARP", "WAVES", "blend_entries", "cycloidal", "lookup", "pattern", "rgbft",
           "triangle_wave"]
