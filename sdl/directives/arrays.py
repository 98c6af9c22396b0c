"""Arrays as the stream reads them: ``array[N]...[M] { ... }``, ``A[i]...``,
``dimensions(A)``, ``dimension_size(A, k)`` (the values are ``sdl.arrays``).
"""
from __future__ import annotations

import math

from ..arrays import MAX_DIMENSIONS, ElementRef, PovArray
from ..errors import SceneError
from ..values import c_int, stored
from .rvalues import as_colour_values, refuse_colour_keywords_in_elements, split_values
from .symbols import value_token_type


class Arrays:
    """Array literals, subscripts and the array built-ins."""

    def _subscripts(self, tok, dims, what) -> list:
        """``[i][j]...``: one float per dimension, each read through the stream."""
        out = []
        for k, size in enumerate(dims, 1):
            opener = self.next()
            if opener is None or opener.type != "LSQB":
                raise SceneError.at(opener or tok, f"expected '[' ({what} has {len(dims)} "
                                    f"dimension{'s' if len(dims) != 1 else ''}) but found "
                                    f"{'end of file' if opener is None else repr(str(opener))}")
            tokens = self._collect_balanced(opener, "LSQB", "RSQB")
            if len(tokens) == 2:
                raise SceneError.at(opener, "expected an expression between '[' and ']'")
            value = self.evaluate(tokens[1:-1], "expression")
            out.append((value, tokens[1], size, k))
        return out

    def _element_index(self, tok, array: PovArray) -> int:
        indices = []
        for value, at, size, k in self._subscripts(tok, array.dims, f"array '{tok}'"):
            try:
                indices.append(PovArray.subscript(value, size, k))
            except ValueError as e:
                raise SceneError.at(at, f"array '{tok}': {e}") from None
        return array.flat_index(indices)

    def _element_token(self, tok, array: PovArray):
        """``A[i]...``: the element's value as a typed token bound to the element."""
        index = self._element_index(tok, array)
        value = array.items[index]
        if value is None:
            raise SceneError.at(tok, f"attempt to access uninitialized array element "
                                f"{tok}{array.subscripts_text(index)}")
        out = tok.retyped(value_token_type(value), value)
        out.binding = ElementRef(array, index)
        return out

    def _array(self, tok):
        """``array[N]...[M] [{ initialisers }]`` as one ARRAY_ID token."""
        dims = []
        while True:
            peek = self._peek()
            if peek is None or peek.type != "LSQB":
                break
            if len(dims) == MAX_DIMENSIONS:
                raise SceneError.at(peek, f"an array has at most {MAX_DIMENSIONS} dimensions")
            ((value, at, _, _),) = self._subscripts(tok, (0,), "'array'")
            if not isinstance(value, float) or not 1 <= value < float("inf"):
                raise SceneError.at(at, "an array dimension's size must be a float of at least 1")
            dims.append(int(value))
        if not dims:
            raise SceneError.at(tok, "expected '[' and a size after 'array'")
        self.check_elements(tok, math.prod(dims), "an array")
        array = PovArray(dims)
        peek = self._peek()
        if peek is not None and peek.type == "LBRACE":
            items = self._initialisers(self.next(), dims)
            for i, item in enumerate(items):
                try:
                    array.set(i, stored(item[0]))
                except ValueError as e:
                    raise SceneError.at(item[1], str(e)) from None
        return tok.retyped("ARRAY_ID", array)

    def _initialisers(self, opener, dims) -> list:
        """The (value, token) pairs of ``{ ... }`` for an array of sizes ``dims``, in order."""
        if len(dims) > 1:
            out = []
            while True:
                t = self.next()
                if t is None:
                    raise SceneError.at(opener, "'{' of the array initialiser is never closed")
                if t.type == "RBRACE":
                    break
                if t.type != "LBRACE":
                    raise SceneError.at(t, f"expected '{{' (an initialiser of {dims[1]} elements "
                                        f"for the next dimension) but found '{t}'")
                out += self._initialisers(t, dims[1:])
                sep = self.next()
                if sep is not None and sep.type == "RBRACE":
                    break
                if sep is None or sep.type != "COMMA":
                    raise SceneError.at(sep or t, "expected ',' or '}' in the array initialiser")
            found = len(out) // math.prod(dims[1:])
        else:
            tokens = self._collect_balanced(opener, "LBRACE", "RBRACE")[1:-1]
            missing = next((t for t in tokens if t.type == "UNSUPPORTED"), None)
            if missing is not None:
                raise missing.data      # an element povc cannot build: the array is refused with it
            if not tokens:
                out, found = [], 0
            else:
                refuse_colour_keywords_in_elements(tokens, self.version)
                values = self.evaluate(as_colour_values(tokens, self.version), "value_list")
                # where each element starts, for messages
                starts = [element[0] for element in split_values(tokens) if element]
                out = [(v, starts[i] if i < len(starts) else opener) for i, v in enumerate(values)]
                found = len(out)
        if found != dims[0]:
            raise SceneError.at(opener, f"the array initialiser has {found} element"
                                f"{'s' if found != 1 else ''} but the dimension has size {dims[0]}")
        return out

    def _array_argument(self, tok, what):
        """``(A ...)`` of dimensions()/dimension_size(): the array and the tokens after it."""
        tokens = self._collect_parens(tok, what)
        if len(tokens) < 3 or tokens[1].type != "ARRAY_ID":
            at = tokens[1] if len(tokens) > 2 else tokens[0]
            raise SceneError.at(at, f"{what}() needs an array identifier")
        if str(tokens[1]) == "array":           # an array written in place: POV-Ray wants a declared one
            raise SceneError.at(tokens[1], "Expected 'array identifier', array found")
        return tokens[1].data, tokens[2:-1]

    def _dimensions(self, tok):
        array, rest = self._array_argument(tok, "dimensions")
        if rest:
            raise SceneError.at(rest[0], "dimensions() takes one array")
        return self._number(tok, len(array.dims))

    def _dimension_size(self, tok):
        array, rest = self._array_argument(tok, "dimension_size")
        if not rest or rest[0].type != "COMMA" or len(rest) < 2:
            raise SceneError.at(rest[0] if rest else tok, "dimension_size() takes (array, dimension)")
        k = self.evaluate(rest[1:], "expression")
        if not isinstance(k, float):
            raise SceneError.at(rest[1], "dimension_size()'s dimension must be a float")
        k = c_int(k)                            # (int) as POV-Ray: NaN and inf are no dimension (0)
        return self._number(tok, array.dims[k - 1] if 1 <= k <= len(array.dims) else 0)
