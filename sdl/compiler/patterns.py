"""The compiler's rules for the patterns with a syntax of their own (grammar: ``special_pattern``)
and for their modifiers: the fractals mandel, julia and magnet (``exponent``, ``exterior``,
``interior``).

Each makes a ``PatternPigment`` of the registered pattern with its settings;
the pigment's block then applies its modifiers (``sdl/materials.py``).
"""
from __future__ import annotations

from dataclasses import dataclass

from tracer.patterns import GRAY_MAP, ColorMap, PatternPigment
from tracer.patterns.fractal import EXTERIOR_TYPES, INTERIOR_TYPES, MANDEL_COLOR_MAP, MAX_EXPONENT

from ..materials import PatternMod
from ..values import to_vector
from .objects import _warn


@dataclass
class ExponentMod(PatternMod):
    """``exponent n``: as in POV-Ray, a mandel of exponent other than 2 loses mandel's default
    colour map (it is another pattern there, whose default is grey)."""

    def apply(self, pigment):
        out = super().apply(pigment)
        if isinstance(out, PatternPigment) and out.color_map is MANDEL_COLOR_MAP and self.value != 2:
            out.color_map = ColorMap(GRAY_MAP)
        return out


class PatternRules:
    """The rules of the fractal patterns and of the special patterns' modifiers."""

    def _iterations(self, c, i):
        n = int(self.num(c, i, "a float number of iterations"))
        if n < 1:
            self.fail(i, f"a fractal pattern needs at least 1 iteration, not {n}")
        return n

    def _julia_parameter(self, c, i):
        return tuple(float(v) for v in self.convert(i, c[i], to_vector, 2, "a 2D vector julia parameter"))

    def pigment_mandel(self, c):
        """mandel ITERATIONS."""
        out = PatternPigment("mandel", MANDEL_COLOR_MAP)
        out.iterations = self._iterations(c, 0)
        return out

    def pigment_julia(self, c):
        """julia <cr, ci>, ITERATIONS."""
        out = PatternPigment("julia")
        out.julia_parameter = self._julia_parameter(c, 0)
        out.iterations = self._iterations(c, 1)
        return out

    def _magnet(self, c, julia):
        kind = int(self.num(c, 0, "a float magnet type"))
        if kind not in (1, 2):
            self.fail(0, f"Invalid magnet-{'julia' if julia else 'mandel'} pattern type found. "
                      "Valid types are 1 and 2.")
        out = PatternPigment("magnet")
        out.magnet_type = kind
        if julia:
            out.julia_parameter = self._julia_parameter(c, 1)
        out.iterations = self._iterations(c, 2 if julia else 1)
        return out

    def pigment_magnet_mandel(self, c):
        """magnet 1|2 mandel ITERATIONS."""
        return self._magnet(c, False)

    def pigment_magnet_julia(self, c):
        """magnet 1|2 julia <cr, ci>, ITERATIONS."""
        return self._magnet(c, True)

    def pat_exponent(self, c):
        """exponent n of mandel and julia: 2 .. 33; others are 2 with POV-Ray's warning."""
        n = int(self.num(c, 1, "a float exponent"))
        if not 2 <= n <= MAX_EXPONENT:
            _warn(self.token(0), f"Invalid fractal pattern exponent {n}. Supported exponents are 2 to "
                  f"{MAX_EXPONENT}. Using default exponent 2.")
            n = 2
        return ExponentMod("exponent", n)

    def _colouring(self, c, name, types):
        kind = int(self.num(c, 0, f"a float {name} type"))
        if kind not in types:
            self.fail(0, f"Invalid fractal pattern {name} type {kind}. Valid types are {types[0]} to {types[-1]}.")
        factor = self.num(c, 1, f"a float {name} factor")
        # types 7 and 8 count steps modulo the factor (7: int(f), 8: int(1 + f)) and divide by it
        if name == "exterior" and ((kind == 7 and factor < 1) or (kind == 8 and factor <= 0)):
            self.fail(1, f"exterior type {kind} needs a factor {'of at least 1' if kind == 7 else 'above 0'}")
        return PatternMod(name, (kind, factor))

    def pat_exterior(self, c):
        """exterior TYPE, FACTOR of mandel, julia and magnet (0 .. 8)."""
        return self._colouring(c, "exterior", EXTERIOR_TYPES)

    def pat_interior(self, c):
        """interior TYPE, FACTOR of mandel, julia and magnet (0 .. 6)."""
        return self._colouring(c, "interior", INTERIOR_TYPES)
