"""text { ttf "font.ttf" "string" thickness, offset } (or ``internal N``): the compiler's rule.

The string becomes a union of glyphs (``tracer.shapes.text.Glyph``), each placed by
a translation as ``tracer.fonts.Font.layout`` spaces them; the union is then turned
by <0.001, 0.001, 0.001> degrees, as POV-Ray turns every text object (so that no
face lies exactly along an axis), before the object's own modifiers.

The font file is looked for like an include (the scene's folder, +L, POV-Ray's
include folder; ``.ttf``, ``.TTF`` appended first where the name does not end so); ``internal 1``/``2``/``3``
are POV-Ray's built-in timrom, cyrvetic and crystal (any other number its povlogo),
read from the same files in its include folder.  A font is read once per scene, and its glyphs kept as POV-Ray keeps them.
The string's characters are POV-Ray's, read by ``global_settings { charset }`` where the
literal was read (``sdl.charset``); the charset also picks which of the font's tables they index.
"""
from __future__ import annotations

import numpy as np

from tracer import Transform
from tracer.csg import Union
from tracer.fonts import INTERNAL_DEFAULT, INTERNAL_FONTS, Font, FontError
from tracer.shapes.text import DEPTH_TOLERANCE, Glyph

from ..file_names import FONT_EXTENSIONS

ANTI_CRACK_ROTATION = (0.001, 0.001, 0.001)     # degrees, POV-Ray's


class TextRules:

    def text_ttf(self, c):
        if not isinstance(c[0], str):
            self.fail(0, "expected the font's file name (a string) after ttf")
        return ("ttf", c[0])

    def text_internal(self, c):
        return ("internal", self.num(c, 0, "the number of an internal font"))

    def _font(self, spec, i) -> Font:
        kind, value = spec
        name = value if kind == "ttf" else INTERNAL_FONTS.get(int(value), INTERNAL_DEFAULT)
        # as POV-Ray, with .ttf and .TTF appended first unless the name ends so
        path = self.data_file(i, name, "font file", FONT_EXTENSIONS)
        fonts = self.__dict__.setdefault("_fonts", {})
        if path not in fonts:
            try:
                fonts[path] = Font(path, self.string_charset.name)
            except FontError as e:
                self.fail(i, str(e))
        return fonts[path]

    def text(self, c):
        keyword, spec, string = c[0], c[1], c[2]
        if not isinstance(string, str):
            self.fail(2, "expected the text's string")
        thickness = self.num(c, 3, "the text's thickness")
        offset = self.vec3(c, 4, "the text's offset vector")
        font = self._font(spec, 1)
        glyphs, headers = [], []
        for outline, (x, y) in font.layout([ord(ch) for ch in string], offset):
            if len(outline.segments):
                glyphs.append(Glyph(outline, thickness, origin=self.origin(keyword))
                              .transformed(Transform.translate((x, y, 0.0))))
            # POV-Ray's box of each glyph (a space's too) is its header's, widened by its points, not its outline's
            headers.append(_header_box(outline.box, font.units_per_em, (x, y), thickness))
        union = Union(glyphs, origin=self.origin(keyword))
        union.text_of_spaces = bool(headers) and not glyphs     # its box still its spaces' headers'
        if headers:
            union.widen_bounds(np.min([lo for lo, _ in headers], axis=0), np.max([hi for _, hi in headers], axis=0))
        node = union.transformed(Transform.rotate(ANTI_CRACK_ROTATION))
        return self.apply_mods(node, c[5:], 5)


def _header_box(box, units_per_em, at, thickness):
    """A glyph's box as POV-Ray keeps it: its header's x-y box (font units) placed at ``at``, its depth's."""
    z0, z1 = sorted((0.0, thickness))
    return (np.array([box[0] / units_per_em + at[0], box[1] / units_per_em + at[1], z0 - DEPTH_TOLERANCE]),
            np.array([box[2] / units_per_em + at[0], box[3] / units_per_em + at[1], z1 + DEPTH_TOLERANCE]))
