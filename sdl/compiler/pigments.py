"""pigment { ... }: colours, checker, pattern pigments, colour and pigment maps.

A pigment block compiles to a ``PigmentEdit`` (``sdl.materials``): what it
changes is applied to the pigment it modifies, or to the default one.
"""
from __future__ import annotations

from lark import Token

from tracer import Solid
from tracer.patterns import AveragePigment, PigmentMap
from tracer.patterns.image_map import (ImageMap, image_pixels, image_placement, is_indexed_image, palette_indices,
                                       palette_size, png_gamma, stores_premultiplied)

from ..checks import single_precision
from ..colour_starts import check_colour_map_entry
from ..errors import SceneError
from ..file_names import DEFAULT_OUTPUT_FILE_TYPE, IMAGE_EXTENSIONS, image_type
from ..functions import float_function
from ..materials import (PatternMod, PigmentEdit, block_pigments, checker, color_map, function_pigment, pattern_pigment,
                         pigment_pattern_pigment, solid, tiling)
from ..values import to_vector


class PigmentRules:
    """The rules of pigments and of their pattern modifiers."""

    def pigment(self, c):
        body, transforms = c[0], c[1:]
        for i, t in enumerate(transforms, start=1):
            if isinstance(t, PatternMod):          # reported here, where the modifier is
                self.convert(i, body, t.check)
        return PigmentEdit(body, [t for t in transforms if t is not None])

    def pat_quick_color(self, c):
        """quick_color: the colour POV-Ray shows below quality 6 (``compare/quality.py``)."""
        return PatternMod("quick_color", c[0])

    def pigment_map(self, c):
        if not c:
            raise SceneError.at(None, "a pigment_map needs at least one entry")
        if any(value is None for value, _ in c):
            # only an average's entries may leave their weight out (1); PatternMod refuses the others
            return PatternMod("unweighted_pigment_map", PigmentMap([(1.0 if v is None else v, p) for v, p in c]))
        return PatternMod("color_map", PigmentMap(c))

    def pigment_map_entry(self, c):
        value = self.num(c, 0, "a float pigment_map value")
        pigment = PigmentEdit(c[1], list(c[2:])).apply(Solid((0, 0, 0)))
        return value, pigment

    def pigment_map_unweighted_entry(self, c):
        return None, PigmentEdit(c[0], list(c[1:])).apply(Solid((0, 0, 0)))

    def pigment_ref(self, c):
        return c[0].data

    def pigment_color(self, c):
        return self.convert(0, c[0], solid)

    def pigment_color_modified(self, c):
        """``Orange * 0.8 filter 0.6``: a colour expression, then channels set (POV-Ray's Parse_Colour
        reads its modifiers after any expression that starts with a colour)."""
        return self.convert(0, self.colour_modified(c), solid)

    # image_map { [type] "file" items }
    gamma_mode = None       # set by the loader: () -> (POV-Ray 3.7 gamma handling, assumed_gamma or None)
    output_file_type = DEFAULT_OUTPUT_FILE_TYPE     # set by the loader: the render's +F letter

    def image_file(self, c):
        """An image's path, found as POV-Ray finds it: its type's extensions appended where the name
        has none of them (``sdl/file_names.py``)."""
        name = c[-1]
        if not isinstance(name, str):
            self.fail(len(c) - 1, "expected the image's file name")
        kind = self.convert(len(c) - 1, name, image_type, str(c[0]) if len(c) > 1 else None,
                            self.output_file_type)
        return self.data_file(len(c) - 1, name, "image", IMAGE_EXTENSIONS[kind])

    def image_options_in_place(self, c, block):
        """Refuse a ``gamma`` or ``premultiplied`` that does not come straight after the file name,
        as POV-Ray, which reads the two with the file, does; ``use_alpha`` is an image_pattern's alone."""
        leading = True
        for i, (key, value) in enumerate(c[1:], 1):
            misplaced = (key in ("gamma", "premultiplied") and not leading) or (
                key == "unsupported" and value == "use_alpha" and block in ("image_map", "bump_map"))
            if misplaced:
                self.fail(i, f"No matching }} in '{block}', {'use_alpha' if key == 'unsupported' else key} "
                             f"found instead")
            leading = leading and key in ("gamma", "premultiplied")

    def pigment_image_map(self, c):
        path, items = c[0], {}
        palette_steps = []          # (channel, index or None for all, value): what POV-Ray writes into the palette, in order
        self.image_options_in_place(c, "image_map")
        for i, item in enumerate(c[1:], 1):
            key, value = item
            if key == "unsupported" and value == "use_index":
                continue            # POV-Ray 3.7 parses it, but an image_map shows the colours anyway
            if key == "unsupported" and value == "alpha":
                self.fail(i, "Expected 'filter or transmit', color keyword 'alpha' found instead")   # (POV-Ray's)
            if key == "unsupported":
                self.fail(i, f"'{value}' in an image_map is not supported yet")
            if key == "index":
                palette_steps.append((i,) + value)
                continue
            if key in ("filter_all", "transmit_all"):
                palette_steps.append((i, 3 if key == "filter_all" else 4, None, value))
            items[key] = value
        corrected, assumed = self.gamma_mode() if self.gamma_mode is not None else (True, None)
        decode = items.get("gamma")
        if decode is None and (corrected or assumed is not None):
            # POV-Ray 3.7 decodes a file by what it says of itself, sRGB when it says nothing
            # (JPEG, GIF, ... are sRGB; a 3.6 scene decodes only files that say)
            own = png_gamma(path)
            decode = own if own is not None else ("srgb" if corrected and not path.lower().endswith(
                (".exr", ".hdr")) else None)
        encode = assumed if (assumed is not None and decode is not None) else 1.0
        indices = None
        one_entry = [(i, channel) for i, channel, index, _ in palette_steps if index is not None]
        if one_entry:
            indices = palette_indices(path)
            if indices is None and is_indexed_image(path):
                self.fail(one_entry[0][0], "filter or transmit of one palette entry of a palette image other than "
                                           "a PNG is not supported yet")
            if indices is None:
                self.fail(one_entry[0][0], f"Keyword '{'filter' if one_entry[0][1] == 3 else 'transmit'}' cannot "
                                           f"be used with non color-mapped image.")
        try:
            if indices is None:
                pixels = image_pixels(path, decode, encode, items.get("filter_all", 0.0), items.get("transmit_all", 0.0))
            else:
                pixels = self._palette_filtered(image_pixels(path, decode, encode), indices, palette_steps, c)
            premultiplied = items.get("premultiplied", stores_premultiplied(path))
            return ImageMap(pixels, map_type=items.get("map_type", 0), interpolate=items.get("interpolate", 0),
                            once=items.get("once", False), premultiplied=premultiplied, **image_placement(items))
        except (ValueError, OSError) as e:
            self.fail(0, str(e))

    def _palette_filtered(self, pixels, indices, steps, c):
        """``pixels`` of a palette image with each ``filter``/``transmit`` (all or of one entry) written into
        its palette in order, as POV-Ray does: entry k's value reaches every pixel of index k."""
        size = palette_size(c[0])
        for i, channel, index, value in steps:
            if index is None:
                pixels[..., channel] = value
                continue
            entry = int(index + 0.01)
            if not 0 <= entry < size:
                self.fail(i, f"{'FILTER' if channel == 3 else 'TRANSMIT'} color register value out of range.")
            pixels[indices == entry, channel] = value
        return pixels

    def im_map_type(self, c):
        return "map_type", int(self.num(c, 0, "a float map_type"))

    def im_interpolate(self, c):
        return "interpolate", int(self.num(c, 0, "a float interpolate"))

    def im_once(self, c):
        return "once", True

    def im_gamma(self, c):
        g = self.num(c, 0, "a float gamma")
        if g <= 0:
            self.fail(0, "gamma value must be positive")
        return "gamma", g

    def im_filter_all(self, c):
        return "filter_all", self.num(c, 0, "a float filter")

    def im_premultiplied(self, c):
        """``premultiplied B``: whether the file's colours are taken as premultiplied by alpha."""
        return "premultiplied", int(self.num(c, 0, "a float premultiplied")) != 0

    def im_transmit_all(self, c):
        return "transmit_all", self.num(c, 0, "a float transmit")

    def im_filter_index(self, c):
        """``filter N, F``: palette entry N's filter (POV-Ray rounds N + 0.01 down)."""
        return "index", (3, self.num(c, 0, "a float palette index"), self.num(c, 1, "a float filter"))

    def im_transmit_index(self, c):
        return "index", (4, self.num(c, 0, "a float palette index"), self.num(c, 1, "a float transmit"))

    def im_repeat(self, c):
        """``repeat <u, v>``: the image's copies across the unit square (POV-Ray's image width times u)."""
        uv = self.convert(0, c[0], to_vector, 2, "a repeat <u, v>")
        if uv[0] <= 0.0 or uv[1] <= 0.0:
            self.fail(0, "Zero or Negative Image Repeat Vector.")
        return "repeat", (float(uv[0]), float(uv[1]))

    def im_offset(self, c):
        """``offset <u, v>``: the image shifted by u of its widths and v of its heights."""
        uv = self.convert(0, c[0], to_vector, 2, "an offset <u, v>")
        return "offset", (float(uv[0]), float(uv[1]))

    def im_use_color(self, c):
        return "use_color", True

    def im_unsupported(self, c):
        return "unsupported", str(c[0])

    def im_unsupported_word(self, c):
        return str(c[0])

    def pigment_function_pattern(self, c):
        """function { EXPR } as a pattern: a float function of the point."""
        fn = self.convert(0, c[0].data, float_function)
        if len(fn.params) != 3:
            self.fail(0, f"a function pattern needs a function of (x, y, z), but '{fn.name}' takes "
                      f"{len(fn.params)} parameter{'s' if len(fn.params) != 1 else ''}")
        return function_pigment(fn)

    def pigment_pattern_block(self, c):
        """pigment_pattern { pigment }: the pigment's grey as the value (its pigment starts black)."""
        return pigment_pattern_pigment(PigmentEdit(c[0], list(c[1:])).apply(Solid((0, 0, 0))))

    def pigment_average(self, c):
        return AveragePigment()

    def pigment_checker(self, c):
        return self.convert(0, list(c), checker)

    def pigment_blocks(self, c):
        return self.convert(0, list(c[1:]), lambda edits: block_pigments(str(c[0]), edits))

    # pattern pigments and their modifiers
    def pattern_name(self, c):
        return str(c[0])

    def pigment_pattern(self, c):
        return pattern_pigment(c[0])

    def vector_pattern_name(self, c):
        return str(c[0])

    def tiling_pattern_name(self, c):
        return str(c[0])

    def pigment_tiling(self, c):
        return self.convert(0, list(c[1:]), lambda colors: tiling(c[0], colors))

    def arms_pattern_name(self, c):
        return str(c[0])

    def pigment_arms_pattern(self, c):
        arms = int(self.num(c, 1, f"a float number of {c[0]} arms"))    # POV-Ray keeps a short
        return PatternMod("arms", arms).apply(pattern_pigment(c[0]))

    def pigment_vector_pattern(self, c):
        return self.convert(1, c[1], lambda v: pattern_pigment(c[0], v))

    def color_map(self, c):
        if len(c) == 1 and isinstance(c[0], Token):
            return c[0].data
        return color_map(c)

    def color_map_entry(self, c):
        """``[value colour]`` or the old ``[value1 value2 color C1 color C2]``, refused where POV-Ray
        refuses the colour by its first token (``sdl/colour_starts.py``)."""
        refused = check_colour_map_entry(self._tree.children[1:], c[1:])
        if refused is not None:
            self.fail(1 + refused[0], refused[1])
        return list(c)

    def _pattern_float(name, convert=float, check=None):
        def rule(self, c):
            v = self.num(c, 0, f"a float {name}")
            if check is not None:
                v = check(v)
            return PatternMod(name, convert(v))
        return rule

    pat_octaves = _pattern_float("octaves", int, lambda v: min(max(int(v), 1), 10))

    pat_omega, pat_lambda = _pattern_float("omega"), _pattern_float("lambda")

    pat_frequency = _pattern_float("frequency", check=single_precision("frequency"))
    pat_phase = _pattern_float("phase")

    def pat_noise_generator(self, c):
        n = self.num(c, 0, "a float noise_generator")
        if int(n) not in (1, 2, 3):
            self.fail(0, "noise_generator must be 1, 2 or 3")
        return PatternMod("noise_generator", int(n))

    def wave_type(self, c):
        return str(c[0])

    def pat_agate_turb(self, c):
        return PatternMod("agate_turb", self.num(c, 0, "a float agate_turb"))

    # crackle's own modifiers
    def pat_form(self, c):
        return PatternMod("form", tuple(float(v) for v in self.vec3(c, 0, "a vector form")))

    def pat_metric(self, c):
        # POV-Ray reads a vector (for old scenes) and keeps its x
        return PatternMod("metric", float(self.vec3(c, 0, "a float metric")[0]))

    def pat_offset(self, c):
        return PatternMod("offset", self.num(c, 0, "a float offset"))

    def pat_solid(self, c):
        return PatternMod("solid", True)

    # quilted's
    pat_control0, pat_control1 = _pattern_float("control0"), _pattern_float("control1")

    # brick's
    def pat_brick_size(self, c):
        return PatternMod("brick_size", tuple(float(v) for v in self.vec3(c, 0, "a vector brick_size")))

    def pat_mortar(self, c):
        return PatternMod("mortar", self.num(c, 0, "a float mortar") - 2e-10)   # as POV-Ray stores it

    def pat_wave(self, c):
        return PatternMod("wave", c[0][:-len("_wave")])

    def pat_poly_wave(self, c):
        return PatternMod("wave", ("poly", 1.0 if c[0] is None else self.num(c, 0, "a float exponent")))

    def pat_turbulence(self, c):
        return PatternMod("turbulence", self.vec3(c, 0, "a float or vector turbulence"))
