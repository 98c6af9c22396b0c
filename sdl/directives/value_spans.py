"""Replaying a #declare's value from where it is written, without reading it token by token.

A #declare or #local inside a loop or a macro body is read again on every pass, and
``Collector.collect_value`` decides token by token where its value ends.  For the common
value, a plain expression ending at ';' (``#declare I = I + 1;``, ``#local P = <X, Y*2, 0>;``),
that decision depends only on the raw tokens, so it is made once per source position
(``ValueSpan``) and each later pass slices the raw tokens and puts the identifiers' values
in.  A value the span cannot stand for (a directive, a block, a string, a function, a colour
component keyword, a name after a complete operand) is never given a span; an identifier
whose value is not a float, vector, colour or string (a macro call, an array element, a
spline call, an undeclared name) sends that pass to ``collect_value``, before anything
has been read.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..keywords import block_starts
from .collect import OPERAND_END, TAKES_VALUE
from .symbols import MISSING, value_token_type

# raw tokens a span never holds: the stream would do more with them than hand them on
_NOT_IN_SPAN = frozenset({"HASH", "LBRACE", "RBRACE", "FUNCTION", "BAD_CHARACTER", "STRING"}) | TAKES_VALUE

# the most raw tokens a span holds (a longer value is read token by token)
MAX_SPAN = 256

# the value types an identifier in a span may have: the stream hands these on as typed tokens
_PLAIN_TYPES = frozenset({"FLOAT_ID", "VECTOR_ID", "COLOR_ID", "STRING_ID"})

# the token type of each class of value, None where a span cannot hold it
_PLAIN_TYPE_OF_CLASS: dict = {float: "FLOAT_ID"}


def _plain_type(value):
    cls = type(value)
    try:
        return _PLAIN_TYPE_OF_CLASS[cls]
    except KeyError:
        pass
    try:
        name = None if value is MISSING else value_token_type(value)
    except TypeError:
        name = None
    name = name if name in _PLAIN_TYPES else None
    _PLAIN_TYPE_OF_CLASS[cls] = name
    return name


@dataclass(frozen=True)
class ValueSpan:
    """Raw tokens ``tokens[start:end]`` are a whole value, ``tokens[end]`` its ';'."""
    tokens: list
    start: int
    end: int
    identifiers: tuple      # offsets in the span of the identifiers to look up
    depth: int              # the deepest its parentheses nest
    deepest: object         # the '(' opening that depth (where Max_Nesting is reported)


def find_span(tokens, start, end):
    """The ValueSpan of the value written at ``tokens[start]``, or None where there is none."""
    starts = block_starts()
    identifiers, depth, deepest, deepest_tok = [], 0, 0, None
    previous = None
    for i in range(start, min(end, start + MAX_SPAN)):
        tok = tokens[i]
        kind = tok.type
        if kind == "SEMICOLON" and depth == 0:
            if i == start:
                return None
            return ValueSpan(tokens, start, i, tuple(identifiers), deepest, deepest_tok)
        if kind in _NOT_IN_SPAN or kind in starts:
            return None
        if kind == "IDENTIFIER":
            if str(tok) == "defined" or (previous is not None and (
                    previous in OPERAND_END or previous == "IDENTIFIER")):
                return None
            identifiers.append(i - start)
        elif kind == "LPAR":
            depth += 1
            if depth > deepest:
                deepest, deepest_tok = depth, tok
        elif kind == "RPAR":
            depth -= 1
            if depth < 0:
                return None
        previous = kind
    return None


class ValueSpans:
    """The stream's cache of value spans, by source position, and their replay."""

    def replay_value(self):
        """The evaluated tokens of the value at the read position (its ';' consumed), or None
        where this value must be read token by token."""
        if self.pushback or self.fn_params is not None or not self.frames:
            return None
        frame = self.frames[-1]
        tokens, pos = frame.tokens, frame.pos
        if pos >= frame.end:
            return None
        try:
            spans = self._value_spans
        except AttributeError:
            spans = self._value_spans = {}
        key = (id(tokens), pos)
        span = spans.get(key, False)
        if span is False or (span is not None and span.tokens is not tokens):
            span = spans[key] = find_span(tokens, pos, frame.end)
        if span is None or span.depth > self.limits.nesting:
            return None
        out = tokens[pos:span.end]
        found = []
        for k in span.identifiers:
            binding, value = self._find(str(out[k]))
            kind = _plain_type(value)
            if kind is None:
                return None
            found.append((k, kind, binding, value))
        for k, kind, binding, value in found:
            tok = out[k].retyped(kind, value)
            tok.binding = binding
            out[k] = tok
        frame.pos = span.end + 1
        self.last = tokens[span.end]
        return out
