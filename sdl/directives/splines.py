"""Splines as the stream reads them: ``spline { [S] [method] T, V ... }`` as one SPLINE_ID
token, and a call ``S(t)`` or ``S(t, method)`` as the VECTOR_ID of its value
(the values are ``sdl.splines``).

As in POV-Ray a spline block may hold directives (``#for`` loops adding
entries); the commas between entries may be left out.
"""
from __future__ import annotations

from ..errors import SceneError
from ..splines import Spline, as_value, entry_numbers
from ..values import type_name

# the method keywords, as a spline block and a call name them
METHOD_WORDS = {"linear_spline": "linear", "quadratic_spline": "quadratic",
                "cubic_spline": "cubic", "natural_spline": "natural"}


class Splines:
    """Spline literals and spline calls."""

    def _spline_tokens(self, opener, open_type, close_type) -> list:
        """Tokens after ``opener`` up to its closer (not included), read through the stream;
        a method keyword becomes a SPLINE_METHOD token (its data the method's name)."""
        out, depth = [], 1
        while True:
            peek = self._peek()
            if peek is not None and str(peek) in METHOD_WORDS and peek.type in (
                    "IDENTIFIER", str(peek).upper()):
                tok = self.pushback.pop() if self.pushback else self._raw()
                out.append(tok.retyped("SPLINE_METHOD", METHOD_WORDS[str(tok)]))
                continue
            tok = self.next()
            if tok is None:
                raise SceneError.at(opener, f"'{opener}' of the spline is never closed")
            if tok.type == open_type:
                depth += 1
            elif tok.type == close_type:
                depth -= 1
                if depth == 0:
                    return out
            out.append(tok)

    def _spline(self, tok):
        """``spline { ... }`` as one SPLINE_ID token carrying a new Spline."""
        opener = self.next()
        if opener is None or opener.type != "LBRACE":
            raise SceneError.at(opener or tok, "expected '{' after 'spline'")
        return tok.retyped("SPLINE_ID", self.read_spline_block(opener))

    def read_spline_block(self, opener) -> Spline:
        """The spline of a block whose '{' has been read, through its '}'."""
        tokens = self._spline_tokens(opener, "LBRACE", "RBRACE")
        spline, at = None, 0
        if tokens and tokens[0].type == "SPLINE_ID":
            spline, at = tokens[0].data.copy(), 1
        method = spline.method if spline is not None else "linear"
        while at < len(tokens) and tokens[at].type == "SPLINE_METHOD":
            method, at = tokens[at].data, at + 1
        if spline is None:
            spline = Spline(method)
        spline.method = method
        entries = tokens[at:]
        stray = next((t for t in entries if t.type == "SPLINE_METHOD"), None)
        if stray is not None:
            raise SceneError.at(stray, f"'{stray}' must come before the spline's entries")
        values = self.evaluate(entries, "value_list") if entries else []
        if len(values) % 2:
            raise SceneError.at(entries[-1], "a spline entry is a float and a vector (T, <x, y, z>): "
                                "this one has no vector (a key with a sign after a vector, <1, 2> -1, "
                                "is read as a subtraction: put a comma between entries)")
        numbers = [0.0] * 5
        for n in range(0, len(values), 2):
            key = values[n]
            if not isinstance(key, float):
                raise SceneError.at(entries[0], "a spline entry starts with a float (its parameter) "
                                    f"but entry {n // 2 + 1} starts with {type_name(key)}")
            try:
                numbers, terms = entry_numbers(values[n + 1], numbers)
            except ValueError as e:
                raise SceneError.at(entries[0], f"spline entry {n // 2 + 1}: {e}") from None
            spline.terms = max(spline.terms, terms)
            spline.insert(key, numbers)
        if not spline.keys:
            raise SceneError.at(opener, "Spline must have at least one entry.")
        return spline

    def _spline_call(self, tok, spline: Spline):
        """``S(t [, method])``: the spline's value as a VECTOR_ID token."""
        opener = self.next()
        tokens = self._spline_tokens(opener, "LPAR", "RPAR")
        method = None
        if len(tokens) >= 2 and tokens[-1].type == "SPLINE_METHOD" and tokens[-2].type == "COMMA":
            method, tokens = tokens[-1].data, tokens[:-2]
        bad = next((t for t in tokens if t.type == "SPLINE_METHOD"), None)
        if bad is None:
            bad = _after_top_level_comma(tokens)
        if bad is not None:
            raise SceneError.at(bad, "linear_spline, quadratic_spline, natural_spline, "
                                "or cubic_spline expected.")
        if not tokens:
            raise SceneError.at(opener, f"spline '{tok}' is called with its parameter: {tok}(T)")
        t = self.evaluate(tokens, "expression")
        if not isinstance(t, float):
            raise SceneError.at(tokens[0], f"spline '{tok}' takes a float parameter but was given {type_name(t)}")
        return tok.retyped("VECTOR_ID", as_value(spline.value(t, method)))


def _after_top_level_comma(tokens):
    """The token after the first comma outside brackets (the last token when nothing follows it)."""
    depth = 0
    for n, t in enumerate(tokens):
        depth += {"LPAR": 1, "LSQB": 1, "LBRACE": 1, "RPAR": -1, "RSQB": -1, "RBRACE": -1}.get(t.type, 0)
        if depth == 0 and t.type == "COMMA":
            return tokens[n + 1] if n + 1 < len(tokens) else t
    return None
