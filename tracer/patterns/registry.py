"""The registry of patterns: a pattern is one function, registered by name with :func:`pattern`.

A pattern function takes points ``p`` (N, 3) in pattern space, the
:class:`~tracer.patterns.pigments.PatternPigment` being evaluated (for its
settings: ``vector``, turbulence, octaves, omega, lambda and the pattern's own
``params``) and the noise generator (1, 2 or 3), and returns the pattern's
values (N,), most of them in [0, 1] (marble's and wood's are not); the
pigment then applies frequency and phase modulo 1 and the wave, and looks the
result up in its map.  Everything that lists pattern names (the pigment's
checks and defaults, the SDL compiler, the grammar test) reads
:data:`PATTERNS`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from .maps import GRAY_MAP

# How a pattern takes the pigment's turbulence:
WARP = "warp"   # the point is warped first (POV-Ray's turbulence for most patterns)
OWN = "own"     # the function uses the turbulence itself, unwarped point (marble, wood: classic turbulence)
TURBULENCE_KINDS = (WARP, OWN)


@dataclass(frozen=True, eq=False)
class Pattern:
    """One registered pattern and what a pigment of it starts with."""
    name: str
    value: Callable        # value(p (N, 3), pigment, generator) -> (N,)
    default_map: tuple     # colour-map entries ((value, colour), ...) when the pigment has none
    turbulence: str        # WARP or OWN
    wave: str              # the default wave type ("ramp", "triangle", ...: tracer/patterns/waves.py)
    vector: bool           # the SDL gives it a vector (gradient <x, y, z>), kept as pigment.vector
    params: dict = field(default_factory=dict)   # its own modifiers and their defaults (agate_turb)
    frequency: float = 1.0  # the default frequency: 0 (none) for the tilings and quilted, as in POV-Ray
    surface: bool = False   # value(p, pigment, generator, surface) takes the hit (slope, aoi: surface.py)


# name -> Pattern, in the order of registration (modules by name, then order in the module)
PATTERNS: dict[str, Pattern] = {}


def pattern(name: str, *, default_map=GRAY_MAP, turbulence: str = WARP, wave: str = "ramp",
            vector: bool = False, params: dict | None = None, frequency: float = 1.0, surface: bool = False):
    """Register the decorated function as the POV-Ray pattern ``name`` (stack it for aliases)."""
    if turbulence not in TURBULENCE_KINDS:
        raise ValueError(f"pattern {name!r}: turbulence is one of {TURBULENCE_KINDS}, not {turbulence!r}")

    def register(fn):
        if name in PATTERNS:
            raise ValueError(f"pattern {name!r} is registered twice "
                             f"({PATTERNS[name].value.__module__} and {fn.__module__})")
        PATTERNS[name] = Pattern(name, fn, tuple(default_map), turbulence, wave, vector, dict(params or {}),
                                 float(frequency), bool(surface))
        return fn
    return register


def lookup(name: str) -> Pattern:
    """The registered pattern ``name``; a ValueError that lists the known ones otherwise."""
    try:
        return PATTERNS[name]
    except KeyError:
        raise ValueError(f"unknown pattern {name!r} (povc has {', '.join(PATTERNS)})") from None
