"""Built-ins the stream evaluates as it reads: ``seed()``, ``rand()`` (POV-Ray 3.7's
sequence), ``min_extent()`` and ``max_extent()`` (of an image map pigment too).
"""
from __future__ import annotations

from tracer import Node, Pigment
from tracer.parser_boxes import parser_box
from tracer.patterns.image_map import ImageMap

from ..errors import SceneError
from ..values import Vector, c_int
from ..values import type_name as values_type_name


# names the stream reads itself even where declared (``defined``)
_STREAM_WORDS = frozenset({"defined"})


class Intrinsics:
    """Random streams and object extents."""

    def _float_argument(self, tok, what) -> tuple:
        quick = self._plain_float_argument()
        if quick is not None:
            return quick
        tokens = self._collect_parens(tok, what)
        value = self.evaluate(tokens, "expression")
        if not isinstance(value, float):
            raise SceneError.at(tokens[1] if len(tokens) > 2 else tok,
                                f"{what}() needs a float but found {values_type_name(value)}")
        return value, tokens

    def _plain_float_argument(self):
        """(value, raw tokens) where the raw tokens ahead are ``(N)`` or ``(Name)`` with Name a
        declared float (``rand(Seed)`` in a loop), read without the stream's evaluation (which
        would give the same value); None for anything else."""
        if self.pushback or self.fn_params is not None:
            return None
        frame = self.frames[-1]
        pos, tokens = frame.pos, frame.tokens
        if pos + 3 > frame.end or tokens[pos].type != "LPAR" or tokens[pos + 2].type != "RPAR":
            return None
        inner = tokens[pos + 1]
        if inner.type == "NUMBER":
            value = inner.data
        elif inner.type == "IDENTIFIER" and str(inner) not in _STREAM_WORDS:
            value = self._find(str(inner))[1]
            if type(value) is not float:
                return None
        else:
            return None
        frame.pos = pos + 3
        self.last = tokens[pos + 2]
        return value, tokens[pos:pos + 3]

    def _seed(self, tok):
        """``seed(n)``: a new random stream; its value is the stream's number."""
        value, _ = self._float_argument(tok, "seed")
        self.random_streams.append(c_int(value) & 0xFFFFFFFF)      # POV-Ray's (int) of it
        return self._number(tok, len(self.random_streams) - 1)

    def _rand(self, tok):
        """``rand(S)``: the stream's next number in [0, 1], the same sequence as POV-Ray 3.7's."""
        value, tokens = self._float_argument(tok, "rand")
        index = c_int(value)                # POV-Ray's (int): rand(0.5) draws from stream 0
        if not 0 <= index < len(self.random_streams):
            raise SceneError.at(tokens[1], "rand() needs a random stream made by seed()")
        return self._number(tok, self.draw(index))

    def draw(self, index) -> float:
        """The next number of random stream ``index`` (one that seed() made), in [0, 1]."""
        state = (self.random_streams[index] * 1812433253 + 12345) & 0xFFFFFFFF
        self.random_streams[index] = state
        return state / 4294967295.0

    def _extent(self, tok, what, pick):
        """``min_extent(O)``/``max_extent(O)``: a corner of the declared object's box as POV-Ray's
        parser keeps it (tracer/parser_boxes.py): nothing between the parentheses is <0, 0, 0>; an
        object written there (not an identifier) is POV-Ray's parse error; ``max_extent`` of an
        image map pigment is its size."""
        tokens = self._collect_parens(tok, what)
        if len(tokens) == 2:
            return tok.retyped("VECTOR_ID", Vector([0.0, 0.0, 0.0]))
        first = tokens[1]
        if not first.type.endswith("_ID"):
            raise SceneError.at(first, f"Expected ')', {first} found instead ({what}() takes a declared object)")
        value = self.evaluate(tokens[1:-1], "value")
        if pick == 1 and isinstance(value, Pigment):
            if not isinstance(value, ImageMap):
                raise SceneError.at(first, "The parameter to max_extent must be an image map pigment identifier")
            width, height = value.size
            return tok.retyped("VECTOR_ID", Vector([float(width), float(height), 0.0]))
        if not isinstance(value, Node):
            raise SceneError.at(first, f"{what}() needs an object but found {values_type_name(value)}")
        box = parser_box(value)
        corner = box.maximum() if pick else box.minimum()
        return tok.retyped("VECTOR_ID", Vector([float(c) for c in corner]))

    def _min_extent(self, tok):
        return self._extent(tok, "min_extent", 0)

    def _max_extent(self, tok):
        return self._extent(tok, "max_extent", 1)
