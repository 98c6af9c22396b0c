"""Replaying an expression from where it is written, without reading it token by token.

A loop or a macro body is read again on every pass: each #declare's value, each #if and
#while condition, each rand() argument goes through the stream token by token
(``Collector.collect_value``, ``Collector._collect_parens``).  For the common expression
that reading depends only on the raw tokens, so where it ends is found once per source
position (``ValueSpan``) and each later pass slices the raw tokens and puts in what the
stream would have put there: the identifiers' values as typed tokens, and each
``rand(S)`` as the number it draws.  Two kinds of span:

* a #declare or #local's value, a plain expression ending at ';' (``#declare I = I + 1;``);
  the ';' is consumed, not returned;
* a parenthesised expression, ``(`` through its matching ``)`` (``#while (I < N)``,
  ``#if (vlength(N))``), returned whole, as ``_collect_parens`` returns it.

A value the span cannot stand for (a directive, a block, a string, a function, a colour
component keyword, a name after a complete operand) is never given a span.  An identifier
whose value the stream reads further (a macro, an array, a spline, a file, an undeclared
name, a refused declaration) or a rand() the stream would refuse sends that pass to the
token-by-token reading, before anything has been read or drawn.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..keywords import block_starts
from ..values import c_int
from .collect import OPERAND_END, TAKES_VALUE
from .symbols import MISSING, value_token_type

# raw tokens a span never holds: the stream would do more with them than hand them on
_NOT_IN_SPAN = frozenset({"HASH", "LBRACE", "RBRACE", "FUNCTION", "BAD_CHARACTER", "STRING"}) | TAKES_VALUE

# the most raw tokens a span holds (a longer value is read token by token)
MAX_SPAN = 256

# the token types of values the stream reads further than handing them on as typed tokens
# (an array's subscript, a spline's call)
_READ_FURTHER = frozenset({"ARRAY_ID", "SPLINE_ID"})

# the token type of each class of value, None where a span cannot hold it
_SPAN_TYPE_OF_CLASS: dict = {float: "FLOAT_ID"}

# the built-in the stream evaluates itself that a span may hold: rand(N) or rand(Name)
_DRAW = "rand"


def _span_type(value):
    """The typed token's type the stream makes of an identifier with this value, None where the
    stream does more with it (macros, arrays, splines, files, refusals, undeclared names)."""
    cls = type(value)
    try:
        return _SPAN_TYPE_OF_CLASS[cls]
    except KeyError:
        pass
    try:
        name = None if value is MISSING else value_token_type(value)
    except TypeError:
        name = None
    name = None if name in _READ_FURTHER else name
    _SPAN_TYPE_OF_CLASS[cls] = name
    return name


@dataclass(frozen=True)
class ValueSpan:
    """Raw tokens ``tokens[start:end]`` are a whole expression; the read goes on at ``after``."""
    tokens: list
    start: int
    end: int
    after: int
    identifiers: tuple      # (offset in the span, name) of each identifier to look up
    draws: tuple            # offsets in the span of each rand(...) (four raw tokens)
    depth: int              # the deepest its parentheses nest
    deepest: object         # the '(' opening that depth (where Max_Nesting is reported)


def _is_draw(tokens, i, end) -> bool:
    """Whether ``tokens[i:i + 4]`` is ``rand(N)`` or ``rand(Name)``."""
    return (i + 3 < end and tokens[i + 1].type == "LPAR" and tokens[i + 3].type == "RPAR"
            and tokens[i + 2].type in ("NUMBER", "IDENTIFIER") and str(tokens[i + 2]) != "defined")


def find_span(tokens, start, end, parenthesised=False):
    """The ValueSpan of the expression written at ``tokens[start]``, or None where there is none.

    ``parenthesised``: the expression is ``tokens[start]``, a '(', through its matching ')';
    else it ends before a ';' at its own level."""
    starts = block_starts()
    identifiers, draws, depth, deepest, deepest_tok = [], [], 0, 0, None
    previous = None
    if parenthesised and (start >= end or tokens[start].type != "LPAR"):
        return None
    i, last = start, min(end, start + MAX_SPAN)
    while i < last:
        tok = tokens[i]
        kind = tok.type
        if kind == "SEMICOLON" and depth == 0 and not parenthesised:
            if i == start:
                return None
            return ValueSpan(tokens, start, i, i + 1, tuple(identifiers), tuple(draws), deepest, deepest_tok)
        if kind in _NOT_IN_SPAN or kind in starts:
            return None
        if kind == "IDENTIFIER":
            if str(tok) == "defined" or (previous is not None and (
                    previous in OPERAND_END or previous == "IDENTIFIER")):
                return None
            if str(tok) == _DRAW and _is_draw(tokens, i, last):
                draws.append(i - start)
                i, previous = i + 4, "RPAR"
                continue
            identifiers.append((i - start, str(tok)))
        elif kind == "LPAR":
            depth += 1
            if depth > deepest:
                deepest, deepest_tok = depth, tok
        elif kind == "RPAR":
            depth -= 1
            if depth < 0:
                return None
            if depth == 0 and parenthesised:
                return ValueSpan(tokens, start, i + 1, i + 1, tuple(identifiers), tuple(draws),
                                 deepest, deepest_tok)
        previous = kind
        i += 1
    return None


class ValueSpans:
    """The stream's cache of value spans, by source position, and their replay."""

    def replay_value(self):
        """The evaluated tokens of the #declare value at the read position (its ';' consumed),
        or None where this value must be read token by token."""
        return self._replay(False)

    def replay_parens(self):
        """The evaluated tokens of the parenthesised expression at the read position, '(' to ')',
        or None where it must be read token by token."""
        return self._replay(True)

    def _replay(self, parenthesised):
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
        key = (id(tokens), pos, parenthesised)
        span = spans.get(key, False)
        if span is False or (span is not None and span.tokens is not tokens):
            span = spans[key] = find_span(tokens, pos, frame.end, parenthesised)
        # the nesting a parenthesised span opens counts from its own '(' (as _collect_balanced's)
        if span is None or span.depth > self.limits.nesting:
            return None
        out = tokens[pos:span.end]
        found = []
        find, type_of_class = self._find, _SPAN_TYPE_OF_CLASS
        for k, name in span.identifiers:
            binding, value = find(name)
            kind = type_of_class.get(type(value)) or _span_type(value)
            if kind is None:
                return None
            found.append((k, kind, binding, value))
        streams = []
        for k in span.draws:
            streams.append(self._replayed_stream(out[k], out[k + 2]))
            if streams[-1] is None:
                return None
        # nothing has been read or drawn until here: now the pass is this span's
        for k, kind, binding, value in found:
            tok = out[k].retyped(kind, value)
            tok.binding = binding
            out[k] = tok
        drawn = [self._number(out[k], self.draw(index)) for k, index in zip(span.draws, streams)]
        for k, number in zip(reversed(span.draws), reversed(drawn)):
            out[k:k + 4] = [number]
        frame.pos = span.after
        self.last = tokens[span.after - 1]
        return out

    def _replayed_stream(self, word, argument):
        """The random stream ``rand(argument)`` draws from, or None where the stream must read it
        (a declared ``rand``, an argument that is not a float, no such stream)."""
        if self._find(str(word))[1] is not MISSING:
            return None
        value = argument.data if argument.type == "NUMBER" else self._find(str(argument))[1]
        if type(value) is not float:
            return None
        index = c_int(value)
        return index if 0 <= index < len(self.random_streams) else None
