"""Directive expressions run straight from their cached parse shape, without a parse tree.

A loop or macro evaluates the same expressions (``I < 9``, ``R * Ratio``, a
macro call's arguments) again and again with other values.  Their token-type
sequence repeats, so ``sdl.lexer`` already keeps the shape of their parse; here
that shape is turned once into nested Python closures that call the
compiler's own rule methods on the new tokens, so that each later evaluation
builds no tree and walks no transformer.

Only shapes made entirely of pure expression rules (arithmetic, comparisons,
vectors, built-in calls, identifiers) become programs: they change nothing
but their result, so when one raises, the expression is simply evaluated
again the ordinary way, which reports the error at its token exactly as before.
"""
from __future__ import annotations

from operator import attrgetter

from .lexer import cached_shape, parse_tokens
from .values import Vector, finite_result, truth

# Rules whose compiler methods read only their children (no state, no tree, no side effect)
# on success: the ones loops and macros evaluate most.
PURE_RULES = frozenset({
    "number", "ident", "constant", "add", "sub", "mul", "div", "neg", "not_op",
    "lt", "le", "gt", "ge", "eq", "ne", "and_op", "or_op",
    "vector", "dot", "dot_name", "call", "func_name", "call_args", "arguments",
})

# Rules with one effect besides their value that running them again repeats exactly (a program
# that fails is evaluated again the ordinary way): trace() gives the normal it finds to the
# identifier its fourth argument names, inside() only asks
REPEATABLE_RULES = frozenset({"trace_call", "trace_normal", "inside_call"})

_TOKEN_VALUE_RULES = frozenset({"number", "ident"})     # their method returns the token's value

_TYPE = attrgetter("type")


def _token_at(i):
    return lambda tokens: tokens[i]


def _nothing(tokens):
    return None


def _compile(shape, method_of):
    """A closure computing ``shape``'s value from a token list, or None where a rule is not pure."""
    rule, children = shape
    if rule == "ternary":
        return _ternary(children, method_of)
    if rule not in PURE_RULES and rule not in REPEATABLE_RULES:
        return None
    if rule in _TOKEN_VALUE_RULES and len(children) == 1 and type(children[0]) is int:
        i = children[0]
        return lambda tokens: tokens[i].data
    parts = []
    for child in children:
        if child is None:
            parts.append(_nothing)
        elif type(child) is int:
            parts.append(_token_at(child))
        else:
            part = _compile(child, method_of)
            if part is None:
                return None
            parts.append(part)
    method = method_of(rule)
    if rule == "vector":
        return _vector(method, parts)
    operator = getattr(method, "float_operator", None)
    if operator is not None and len(parts) == 2:
        return _binary(operator, method, *parts)
    if len(parts) == 1:
        (a,) = parts
        return lambda tokens: method([a(tokens)])
    if len(parts) == 2:
        a, b = parts
        return lambda tokens: method([a(tokens), b(tokens)])
    return lambda tokens: method([part(tokens) for part in parts])


def _binary(operator, method, a, b):
    """A binary operator's program: two floats combined here as the rule would combine them (its
    ``float_operator``, sdl.compiler.expressions), anything else by the rule's method."""
    def binary(tokens):
        x, y = a(tokens), b(tokens)
        if type(x) is float and type(y) is float:
            return finite_result(float(operator(x, y)))
        return method([x, y])
    return binary


def _vector(method, parts):
    """``<a, b, c>``'s program: floats make the Vector here, anything else goes to the rule."""
    def vector(tokens):
        items = [part(tokens) for part in parts]
        for item in items:
            if type(item) is not float:
                return method(items)
        return Vector(items)
    return vector


def _ternary(children, method_of):
    """``c ? a : b`` as the compiler's lazy rule evaluates it: only the chosen branch runs (a
    condition that is not a float fails the program, for the ordinary evaluation to report)."""
    parts = [None if type(c) is not tuple else _compile(c, method_of) for c in children]
    if len(parts) != 3 or None in parts:
        return None
    condition, chosen, other = parts

    def ternary(tokens):
        cond = condition(tokens)
        if type(cond) is not float:
            raise ValueError("a conditional (?:) must evaluate to a float")
        return chosen(tokens) if truth(cond) else other(tokens)
    return ternary


class ExpressionPrograms:
    """The programs of one compiler, by start symbol and token-type sequence."""

    def __init__(self, compiler):
        self.compiler = compiler
        self._programs: dict = {}

    def run(self, tokens, start):
        """The value of ``tokens`` parsed from ``start`` and transformed, as the compiler gives it."""
        key = (start, tuple(map(_TYPE, tokens)))
        program = self._programs.get(key, False)
        if program is False:                 # first time: parse (which caches the shape), then compile
            tree = parse_tokens(tokens, start)
            shape = cached_shape(key)
            self._programs[key] = None if shape is None else _compile(shape, self._method)
            return self.compiler.transform(tree)
        if program is not None:
            try:
                return program(tokens)
            except Exception:               # evaluated again below, for the error at its token
                pass
        return self.compiler.transform(parse_tokens(tokens, start))

    def _method(self, rule):
        """The rule's method; its ``in_program`` variant where it has one (a rule that warns at
        its token fails instead, for the ordinary evaluation to warn)."""
        method = getattr(self.compiler, rule)
        variant = getattr(method, "in_program", None)
        return variant.__get__(self.compiler) if variant is not None else method
