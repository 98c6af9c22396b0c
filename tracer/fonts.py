"""TrueType fonts as POV-Ray 3.7 reads them for ``text { }``: outlines, spacing, kerning.

fontTools reads the font's tables (``head``, ``maxp``, ``hhea``/``hmtx``, ``cmap``,
``loca``, ``kern``); the glyph outlines are decoded here from the raw ``glyf``
bytes, the way POV-Ray decodes them, because its reading has quirks that change
what a scene shows and that a careful reader (fontTools refuses POV-Ray's own
timrom.ttf, whose ``loca`` overruns its ``glyf``) would not reproduce:

* a glyph is read at its ``loca`` offset whatever its length, so an empty glyph
  (other than the space character's) shows the outline of the glyph stored next;
* a glyph's box (its header) is widened by its points; a composite glyph's box is
  widened by points in em units compared with font units, and truncated;
* composite glyphs: only x/y offsets (no point matching), byte offsets read unsigned,
  the 2x2 matrix applied as x' = xx x + xy y, y' = yx x + yy y;
* the first point of a contour counts as on the curve, whatever its flag.

An outline is a list of segments in em units, lines and quadratic Bezier arcs, walked
as POV-Ray walks a contour (two control points in a row have their midpoint between
them, on the curve).  ``Font.layout`` places the glyphs of a string as POV-Ray does:
the first glyph's left edge at x = 0, each next one after the previous advance width
plus the kerning pair, the ``offset`` vector added after each glyph (its z is never
used), glyphs kept by character and by index as POV-Ray caches them per font.
"""
from __future__ import annotations

import logging
import struct

import numpy as np

LINE, ARC = 0, 1              # a segment's kind
SEGMENT = 7                   # numbers per segment: kind, x0, y0, x1, y1, x2, y2 (em units)

# composite glyph flags (the TrueType spec's names)
ARG_1_AND_2_ARE_WORDS, ARGS_ARE_XY_VALUES = 0x0001, 0x0002
WE_HAVE_A_SCALE, MORE_COMPONENTS = 0x0008, 0x0020
WE_HAVE_AN_X_AND_Y_SCALE, WE_HAVE_A_TWO_BY_TWO, USE_MY_METRICS = 0x0040, 0x0080, 0x0200
# simple glyph point flags
ON_CURVE, X_SHORT, Y_SHORT, REPEAT, X_SAME_OR_POSITIVE, Y_SAME_OR_POSITIVE = 0x01, 0x02, 0x04, 0x08, 0x10, 0x20
# kern subtable coverage bits
KERN_HORIZONTAL, KERN_MINIMUM, KERN_CROSS_STREAM, KERN_OVERRIDE = 0x01, 0x02, 0x04, 0x08

# the platforms whose character maps are searched, in order, for each string encoding
PLATFORMS = {"ascii": (1, 3, 0, 3), "utf8": (0, 3, 1, 3), "sys": (0, 3, 1, 3)}

# internal N: POV-Ray's built-in fonts, the same files as the ones it installs
INTERNAL_FONTS = {1: "timrom.ttf", 2: "cyrvetic.ttf", 3: "crystal.ttf"}
INTERNAL_DEFAULT = "povlogo.ttf"


class FontError(ValueError):
    """A font file povc cannot read (the message says why)."""


def _short(v: float) -> int:
    """A double stored into a C short: truncated toward zero."""
    return int(v)


class Outline:
    """One glyph as POV-Ray builds it: its index, the glyph whose metrics space it, its box
    (font units, POV-Ray's header) and its segments (``(n, SEGMENT)`` array, em units)."""

    def __init__(self, index, metrics, box, contours):
        self.index, self.metrics, self.box = index, metrics, box
        self.contours = contours            # [(x (n,), y (n,), on_curve (n,))] in em units
        self.segments = _segments(contours)


def _segments(contours) -> np.ndarray:
    """The contours walked as POV-Ray walks them, one row per line or arc."""
    rows = []
    for x, y, on in contours:
        n = len(x)
        # the contour closed by its first point again
        xs, ys, ons = list(x) + [x[0]], list(y) + [y[0]], list(on) + [on[0]]
        x0, y0 = xs[0], ys[0]
        for j in range(1, n + 1):
            x1, y1 = xs[j], ys[j]
            if ons[j]:
                rows.append((LINE, x0, y0, x1, y1, x1, y1))
                x0, y0 = x1, y1
                continue
            if j == n:
                x2, y2 = xs[0], ys[0]
            else:
                x2, y2 = xs[j + 1], ys[j + 1]
                if not ons[j + 1]:
                    x2, y2 = 0.5 * (x1 + x2), 0.5 * (y1 + y2)
            rows.append((ARC, x0, y0, x1, y1, x2, y2))
            x0, y0 = x2, y2
    return np.array(rows, dtype=np.float64).reshape(-1, SEGMENT)


class _GlyphData:
    """A glyph's points read from ``glyf`` (em units), its header box and its metrics glyph."""

    def __init__(self, index):
        self.index = self.metrics = index
        self.contours_count = 0
        self.box = [0, 0, 0, 0]             # xMin, yMin, xMax, yMax as POV-Ray keeps them
        self.ends, self.on, self.x, self.y = [], [], [], []


class Font:
    """A TrueType font file, read once per scene (its glyphs are cached as POV-Ray caches them)."""

    def __init__(self, path: str, charset: str = "ascii"):
        from fontTools.ttLib import TTFont, TTLibError   # deferred: ~30 ms kept off scenes without text
        logging.getLogger("fontTools").setLevel(logging.ERROR)
        self.path = path
        try:
            font = TTFont(path, lazy=True)
            self.units_per_em = int(font["head"].unitsPerEm)
            self.glyph_count = int(font["maxp"].numGlyphs)
            order = font.getGlyphOrder()
            metrics = font["hmtx"].metrics
            self.advance = [int(metrics[order[g]][0]) for g in range(self.glyph_count)]
            self.left_bearing = [int(metrics[order[g]][1]) for g in range(self.glyph_count)]
            self.loca = [int(v) for v in font["loca"]]
            self.glyf = font.getTableData("glyf")
            self.cmap = self._character_map(font, PLATFORMS[charset])
            self.kerning = self._kerning(font) if "kern" in font else []
        except (TTLibError, KeyError, struct.error, OSError) as e:
            raise FontError(f"cannot read TrueType font '{path}': {e}") from None
        self.by_char: dict[int, Outline] = {}
        self.by_index: dict[int, Outline] = {}

    # -- tables ------------------------------------------------------------------
    @staticmethod
    def _character_map(font, platforms):
        """The first subtable of format 0, 4 or 6 of the first platform listed that has one
        (POV-Ray matches the platform alone), as (format, code -> glyph index)."""
        for platform in platforms:
            for table in font["cmap"].tables:
                if table.platformID == platform and table.format in (0, 4, 6):
                    return table.format, {code: font.getGlyphID(name) for code, name in table.cmap.items()}
        return 0, {}

    @staticmethod
    def _kerning(font):
        """The kern subtables: [(coverage, [(left, right, value) in file order])]; only format 0
        subtables have pairs."""
        tables = []
        for table in font["kern"].kernTables:
            pairs = []
            if getattr(table, "format", None) == 0:
                pairs = [(font.getGlyphID(a), font.getGlyphID(b), int(v)) for (a, b), v in table.kernTable.items()]
            tables.append((int(table.coverage), pairs))
        return tables

    def glyph_index(self, code: int) -> int:
        fmt, mapping = self.cmap
        index = mapping.get(code, 0)
        if index == 0 and fmt == 4 and code < 0x100:      # symbol fonts keep their glyphs at U+F0xx
            index = mapping.get(code + 0xF000, 0)
        return index

    def kern(self, left: int, right: int):
        """POV-Ray's kerning (font units) between glyph ``left`` and the glyph spacing ``right``."""
        kx = ky = 0
        min_x = min_y = -self.units_per_em
        coverage = self.kerning[0][0] if self.kerning else 0       # the first subtable's, for all
        for _, pairs in self.kerning:
            if not coverage & KERN_HORIZONTAL:
                continue
            for a, b, value in pairs:
                if a == left and b == right:
                    if coverage & KERN_MINIMUM:
                        if coverage & KERN_CROSS_STREAM:
                            min_y = value
                        else:
                            min_x = value
                    elif coverage & KERN_CROSS_STREAM:
                        ky = 0 if value == -0x8000 else (value if coverage & KERN_OVERRIDE else ky + value)
                    else:
                        kx = value if coverage & KERN_OVERRIDE else kx + value
                    break
                if a > left:        # the pairs are sorted by their left glyph
                    break
        return max(kx, min_x), max(ky, min_y)

    # -- glyphs --------------------------------------------------------------------
    def glyph(self, code: int) -> Outline:
        """The outline of character ``code`` (cached by character, then by glyph index)."""
        if code in self.by_char:
            return self.by_char[code]
        index = self.glyph_index(code)
        outline = self.by_index.get(index)
        if outline is None:
            data = self._read(index, code)
            contours, start = [], 0
            for end in data.ends:
                contours.append((np.array(data.x[start:end + 1]), np.array(data.y[start:end + 1]),
                                 np.array(data.on[start:end + 1], dtype=bool)))
                start = end + 1
            outline = Outline(index, data.metrics, tuple(data.box), contours)
            self.by_index[index] = outline
        self.by_char.setdefault(code, outline)
        return outline

    def _read(self, index: int, code: int) -> _GlyphData:
        g = _GlyphData(index)
        if code == ord(" ") or index >= len(self.loca):
            return g
        at = self.loca[index]
        if at + 10 > len(self.glyf):
            return g
        contours, *box = struct.unpack_from(">hhhhh", self.glyf, at)
        g.box = box
        try:
            if contours > 0:
                self._simple(g, contours, at + 10)
            elif contours < 0:
                self._composite(g, at + 10, code)
        except struct.error:
            raise FontError(f"cannot read glyph {index} of TrueType font '{self.path}'") from None
        return g

    def _simple(self, g: _GlyphData, contours: int, at: int):
        data, em = self.glyf, float(self.units_per_em)
        g.contours_count = contours
        g.ends = list(struct.unpack_from(f">{contours}H", data, at))
        at += 2 * contours
        (instructions,) = struct.unpack_from(">H", data, at)
        at += 2 + instructions
        n = g.ends[-1] + 1
        flags = []
        while len(flags) < n:
            flag = data[at]
            at += 1
            flags.append(flag)
            if flag & REPEAT:
                flags.extend([flag] * data[at])
                at += 1
        flags = flags[:n]
        for axis, short, same in ((0, X_SHORT, X_SAME_OR_POSITIVE), (1, Y_SHORT, Y_SAME_OR_POSITIVE)):
            coord, out = 0, []
            for flag in flags:
                if flag & short:
                    coord += data[at] if flag & same else -data[at]
                    at += 1
                elif not flag & same:
                    coord += struct.unpack_from(">h", data, at)[0]
                    at += 2
                g.box[2 + axis] = max(g.box[2 + axis], coord)
                g.box[axis] = min(g.box[axis], coord)
                out.append(coord / em)
            if axis == 0:
                g.x = out
            else:
                g.y = out
        g.on = [bool(f & ON_CURVE) for f in flags]

    def _composite(self, g: _GlyphData, at: int, code: int):
        data, em = self.glyf, float(self.units_per_em)
        while True:
            flags, component = struct.unpack_from(">HH", data, at)
            at += 4
            if flags & ARG_1_AND_2_ARE_WORDS:
                dx, dy = struct.unpack_from(">hh", data, at)
                at += 4
            else:
                dx, dy = data[at], data[at + 1]         # unsigned, as POV-Ray reads them
                at += 2
            xx, xy, yx, yy = 1.0, 0.0, 0.0, 1.0
            if flags & WE_HAVE_A_SCALE:
                xx = yy = struct.unpack_from(">h", data, at)[0] / 0x4000
                at += 2
            elif flags & WE_HAVE_AN_X_AND_Y_SCALE:
                xx, yy = (v / 0x4000 for v in struct.unpack_from(">hh", data, at))
                at += 4
            elif flags & WE_HAVE_A_TWO_BY_TWO:
                xx, xy, yx, yy = (v / 0x4000 for v in struct.unpack_from(">hhhh", data, at))
                at += 8
            if flags & ARGS_ARE_XY_VALUES:
                if flags & USE_MY_METRICS:
                    g.metrics = component
                part = self._read(component, code)
                if part.contours_count:
                    self._append(g, part, xx, xy, yx, yy, dx / em, dy / em)
            if not flags & MORE_COMPONENTS:
                return

    @staticmethod
    def _append(g: _GlyphData, part: _GlyphData, xx, xy, yx, yy, dx, dy):
        n = len(g.x)
        g.ends += [e + n for e in part.ends]
        g.on += part.on
        g.contours_count += part.contours_count
        for x, y in zip(part.x, part.y):
            x2, y2 = xx * x + xy * y + dx, yx * x + yy * y + dy
            g.x.append(x2)
            g.y.append(y2)
            # POV-Ray compares these em-unit values with the box's font units
            if x2 < g.box[0]:
                g.box[0] = _short(x2)
            if x2 > g.box[2]:
                g.box[2] = _short(x2)
            if y2 < g.box[1]:
                g.box[1] = _short(y2)
            if y2 > g.box[3]:
                g.box[3] = _short(y2)

    # -- strings -------------------------------------------------------------------
    def layout(self, codes, offset):
        """[(Outline, (x, y) of its origin)] for the characters ``codes`` of a string, spaced by
        the advance widths, the kerning and ``offset`` (added after each glyph)."""
        unit = 1.0 / self.units_per_em
        total = [0.0, 0.0, 0.0]
        placed, last = [], 0
        for k, code in enumerate(codes):
            g = self.glyph(code)
            advance, bearing = self.advance[g.metrics], self.left_bearing[g.metrics]
            if k == 0:
                at = (-g.box[0] * unit, 0.0)
                total[0] = (advance - bearing) * unit
            else:
                kx, ky = self.kern(last, g.metrics)
                at = (total[0] + (bearing - g.box[0] + kx) * unit, total[1] + ky * unit)
                total[0] += (advance + kx) * unit
            for axis in range(3):
                total[axis] += offset[axis]
            placed.append((g, at))
            last = g.index
        return placed
