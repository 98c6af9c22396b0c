"""The compiler's rules for the patterns with a syntax of their own (grammar: ``special_pattern``)
and for their modifiers: the fractals mandel, julia and magnet (``exponent``, ``exterior``,
``interior``), image_pattern, density_file (``interpolate``), the object pattern, slope, aoi
and tiling.

Each makes a ``PatternPigment`` of the registered pattern with its settings;
the pigment's block then applies its modifiers (``sdl/materials.py``).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from lark import Token

from tracer.image import read_colour_alpha
from tracer.node import Node
from tracer.patterns import GRAY_MAP, ColorMap, PatternPigment, PigmentMap, lookup
from tracer.patterns.density_file import INTERPOLATIONS as DENSITY_INTERPOLATIONS
from tracer.patterns.density_file import read_df3
from tracer.patterns.fractal import EXTERIOR_TYPES, INTERIOR_TYPES, MANDEL_COLOR_MAP, MAX_EXPONENT
from tracer.patterns.image_map import ImageMap, image_placement
from tracer.patterns.pavement import SIDES as PAVEMENT_SIDES
from tracer.patterns.pavement import PATTERNS as PAVEMENT_PATTERNS
from tracer.patterns.tiling import tiling_number

from ..file_names import DENSITY_FILE_EXTENSIONS
from ..materials import PatternMod
from ..values import to_color, to_vector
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


@dataclass
class CornerMod(PatternMod):
    """``exterior`` / ``interior``: a type and factor for the fractals, one number for pavement."""

    def check(self, pigment):
        super().check(pigment)
        pavement = getattr(pigment, "pattern", None) == "pavement"
        if pavement and isinstance(self.value, tuple):
            raise ValueError(f"pavement's {self.name} is one number (0, 1 or 2), not a type and factor")
        if not pavement and not isinstance(self.value, tuple):
            raise ValueError(f"the fractal patterns' {self.name} is a type and a factor ({self.name} TYPE, FACTOR)")


@dataclass
class PavementMod(PatternMod):
    """number_of_sides, number_of_tiles, pattern: checked as POV-Ray checks them."""

    def check(self, pigment):
        super().check(pigment)
        if self.name == "number_of_sides" and self.value not in PAVEMENT_SIDES:
            raise ValueError("number_of_sides of pavement must be 3, 4 or 6.")
        if self.name == "number_of_tiles" and not 1 <= self.value <= 6:
            raise ValueError("number_of_tiles of pavement must be between 1 and 6.")

    def apply(self, pigment):
        out = super().apply(pigment)
        # the pattern's range depends on the number of tiles, whichever comes first
        if isinstance(out, PatternPigment) and out.pattern == "pavement":
            most = PAVEMENT_PATTERNS.get(int(out.number_of_sides), PAVEMENT_PATTERNS[4])
            if int(out.number_of_tiles) > len(most):
                raise ValueError(f"number_of_tiles of pavement must be between 1 and {len(most)}.")
            if not 1 <= int(out.pavement_pattern) <= most[int(out.number_of_tiles) - 1] and (
                    self.name == "pavement_pattern" or out.pavement_pattern != 1):
                raise ValueError("pattern value for pavement is out of range. max per tile:"
                                 f"({','.join(map(str, most))})")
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
        if c[1] is None:
            # pavement's: one number (its exterior or interior corner form, modulo 3 as POV-Ray keeps it)
            return CornerMod(name, int(self.num(c, 0, f"a float {name}")) % 256 % 3)
        kind = int(self.num(c, 0, f"a float {name} type"))
        if kind not in types:
            self.fail(0, f"Invalid fractal pattern {name} type {kind}. Valid types are {types[0]} to {types[-1]}.")
        factor = self.num(c, 1, f"a float {name} factor")
        # types 7 and 8 count steps modulo the factor (7: int(f), 8: int(1 + f)) and divide by it
        if name == "exterior" and ((kind == 7 and factor < 1) or (kind == 8 and factor <= 0)):
            self.fail(1, f"exterior type {kind} needs a factor {'of at least 1' if kind == 7 else 'above 0'}")
        return CornerMod(name, (kind, factor))

    def pat_exterior(self, c):
        """exterior TYPE, FACTOR of mandel, julia and magnet (0 .. 8)."""
        return self._colouring(c, "exterior", EXTERIOR_TYPES)

    def pat_interior(self, c):
        """interior TYPE, FACTOR of mandel, julia and magnet (0 .. 6)."""
        return self._colouring(c, "interior", INTERIOR_TYPES)

    # -- image_pattern, density_file, object -----------------------------------------------------------

    def pigment_image_pattern(self, c):
        """image_pattern { [type] "file" items }: the picture's grey (or alpha) as the value."""
        path, items = c[0], {}
        self.image_options_in_place(c, "image_pattern")
        for i, item in enumerate(c[1:], 1):
            key, value = item
            if key == "unsupported" and value in ("use_alpha", "use_index") or key == "use_color":
                # the last of use_alpha, use_index, use_color decides; POV-Ray takes the grey for the
                # other two (its use_index never reaches the palette index here)
                key, value = "use_alpha", value == "use_alpha"
            elif key == "unsupported":
                self.fail(i, f"No matching }} in 'image_pattern', {value} found instead")     # (POV-Ray's)
            elif key in ("index", "filter_all", "transmit_all"):
                word = "filter" if key in ("index", "filter_all") else "transmit"
                self.fail(i, f"No matching }} in 'image_pattern', {word} found instead")     # (POV-Ray's)
            items[key] = value
        # (a palette image's colours, as any image's: POV-Ray's image_pattern never takes the index)
        try:
            colour, alpha = read_colour_alpha(path, unassociated=True)     # POV-Ray's values, as stored
            if items.get("gamma") is not None:
                # decoded by the gamma given, to linear values (not to the scene's working gamma)
                colour = colour ** items["gamma"]
            pixels = np.zeros(colour.shape[:2] + (5,))
            pixels[..., :3] = colour
            if alpha is not None:
                pixels[..., 4] = 1.0 - alpha
            image = ImageMap(pixels, map_type=items.get("map_type", 0), interpolate=items.get("interpolate", 0),
                             once=items.get("once", False), **image_placement(items))
        except (ValueError, OSError) as e:
            self.fail(0, str(e))
        out = PatternPigment("image_pattern")
        out.image, out.use_alpha = image, bool(items.get("use_alpha", False))
        out.has_alpha = alpha is not None          # use_alpha reads red without it
        return out

    def pigment_density_file(self, c):
        """density_file df3 "file": the grid's values in the unit cube."""
        path = self.data_file(0, c[0], "density file", DENSITY_FILE_EXTENSIONS)
        out = PatternPigment("density_file")
        try:
            out.density = read_df3(path)
        except (ValueError, OSError) as e:
            self.fail(0, f"Cannot read media density file: {e}")
        return out

    def pat_interpolate(self, c):
        """interpolate n of density_file: 0 (the cell), 1 (trilinear) or 2 (tricubic)."""
        n = int(self.num(c, 0, "a float interpolate"))
        if n not in DENSITY_INTERPOLATIONS:
            self.fail(0, f"density_file interpolate {n} is not supported yet: only 0, 1 and 2")
        return PatternMod("interpolate", n)

    def _pattern_object(self, c):
        target = c[1]
        if isinstance(target, Token):
            target = self._instance(target.data, target)
        if not isinstance(target, Node):
            self.fail(1, "object or object identifier expected")
        return target

    def pigment_object_pattern(self, c):
        """object { OBJ [colour0 [, colour1]] }: colour1 inside the object, colour0 outside."""
        target = self._pattern_object(c)
        colours = [v for v in c[2:] if v is not None]
        defaults = [colour for _, colour in lookup("object").default_map]
        given = [self.convert(i, v, to_color) for i, v in enumerate(colours, 2)]
        out = PatternPigment("object", [(float(k), colour) for k, colour in enumerate(given + defaults[len(given):])])
        out.object = target
        return out

    def pigment_object_pigments(self, c):
        """object { OBJ pigment { P0 } [, pigment { P1 }] }: P1 inside the object, P0 outside; each
        made on the default texture's pigment, which a missing P1 is (POV-Ray's)."""
        target = self._pattern_object(c)
        base = self.default_texture.pigment
        pigments = [edit.apply(base) for edit in c[2:] if edit is not None] + [base.copy()]
        out = PatternPigment("object", PigmentMap(list(enumerate(pigments[:2]))))
        out.object = target
        return out

    # -- slope and aoi ---------------------------------------------------------------------------------

    def _slope_range(self, c, i, what):
        """(lo, hi - lo) of an optional range at children i, i + 1; POV-Ray's warning for lo == hi != 0."""
        lo = 0.0 if c[i] is None else self.num(c, i, f"a float low {what}")
        hi = 0.0 if c[i + 1] is None else self.num(c, i + 1, f"a float high {what}")
        if hi != 0.0 and hi == lo:
            _warn(self.token(i), f"Zero {what} range, ignoring.")
            return 0.0, 0.0
        return lo, hi - lo

    def _slope(self, c, point_at=False, altitude=None):
        out = PatternPigment("slope")
        direction = self.vec3(c, 0, "a slope vector")
        out.point_at = point_at
        out.slope_mod = self._slope_range(c, 1, "slope") if len(c) > 1 else (0.0, 0.0)
        if point_at:
            out.slope_vector, out.slope_len, out.altitude_len = tuple(float(v) for v in direction), 1.0, 0.0
            return out
        vector, (height, altitude_mod) = direction, altitude or (np.zeros(3), (0.0, 0.0))
        slope_len, altitude_len = float(np.linalg.norm(vector)), float(np.linalg.norm(height))
        if slope_len + altitude_len == 0.0:
            self.fail(0, "Zero length for both slope and gradient.")
        out.slope_vector = tuple(vector / slope_len) if slope_len else (0.0, 0.0, 0.0)
        out.altitude_vector = tuple(height / altitude_len) if altitude_len else (0.0, 0.0, 0.0)
        out.slope_len = slope_len / (slope_len + altitude_len)
        out.altitude_len = 1.0 - out.slope_len
        out.altitude_mod = altitude_mod
        return out

    def pigment_slope(self, c):
        """slope <direction>."""
        return self._slope([c[0]])

    def pigment_slope_block(self, c):
        """slope { <direction> [, lo, hi] [altitude <direction> [, lo, hi]] }."""
        return self._slope(c[:3], altitude=c[3])

    def pigment_slope_point_at(self, c):
        """slope { point_at <point> [, lo, hi] }: towards a point."""
        return self._slope(c[:3], point_at=True)

    def slope_altitude(self, c):
        return self.vec3(c, 0, "an altitude vector"), self._slope_range(c, 1, "gradient")

    def pigment_aoi(self, c):
        """aoi: the angle of incidence."""
        return PatternPigment("aoi")

    def pigment_tiling_number(self, c):
        """tiling N: one of POV-Ray's 27 tilings (tracer/patterns/tiling.py)."""
        n = tiling_number(self.num(c, 0, "a float tiling number"))
        out = PatternPigment("tiling")
        out.tiling_type = n
        return out

    def pigment_pavement(self, c):
        """pavement: polyominoes with joints (its modifiers below)."""
        return PatternPigment("pavement")

    def _pavement_number(name, what):
        def rule(self, c):
            return PavementMod(name, int(self.num(c, 0, f"a float {what}")) % 256)    # POV-Ray keeps a byte
        return rule

    pat_number_of_sides = _pavement_number("number_of_sides", "number_of_sides")
    pat_number_of_tiles = _pavement_number("number_of_tiles", "number_of_tiles")
    pat_pavement_pattern = _pavement_number("pavement_pattern", "pavement pattern")
