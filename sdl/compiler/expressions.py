"""Expressions: numbers, constants, vectors, colours, strings, calls, operators.

Values are those of ``sdl.values`` (floats, Vector, Color, str), with
POV-Ray's promotion rules.  ``ternary`` is lazy: only the chosen branch is
evaluated, so ``(N = 0 ? 0 : 1 / N)`` works.
"""
from __future__ import annotations

import numpy as np
from lark import Token, Tree

from tracer import Node

from .. import values
from ..checks import warn_at
from ..clock import CLOCK_NAMES
from ..functions import call_numeric
from ..values import Color, Vector, to_color, to_float
from . import scene_queries


_CONSTANTS = {
    "x": Vector((1, 0, 0)), "y": Vector((0, 1, 0)), "z": Vector((0, 0, 1)),
    "t": Vector((0, 0, 0, 1)), "u": Vector((1, 0)), "v": Vector((0, 1)),
    "pi": float(np.pi), "true": 1.0, "yes": 1.0, "on": 1.0, "false": 0.0, "no": 0.0, "off": 0.0,
}


class ExpressionRules:
    """The rules of the expression grammar, and of the values #declare reads."""

    def number(self, c):
        return c[0].data

    def ident(self, c):
        return c[0].data

    def constant(self, c):
        name = str(c[0])
        if name == "image_width":
            return float(self.width)
        if name == "image_height":
            return float(self.height)
        if name == "version":
            return float(self.version())
        if name == "now":
            return values.days_since_2000()
        if name in CLOCK_NAMES:
            return self.clock.value(name)       # this frame's (sdl.clock)
        return _CONSTANTS[name]

    def vector(self, c):
        return Vector(self.convert(i, v, to_float, "a float vector component") for i, v in enumerate(c))

    def neg(self, c):
        return values.negate(c[0])

    def not_op(self, c):
        return values.logical_not(c[0])

    def ternary(self, trees):
        cond = self.transform(trees[0])
        self._tree = Tree("ternary", trees)
        if not isinstance(cond, float):
            self.fail(0, "a conditional (?:) must evaluate to a float")
        return self.transform(trees[1] if values.truth(cond) else trees[2])
    ternary.lazy = True

    def dot(self, c):
        return values.dot(c[0], c[1])

    def dot_name(self, c):
        return str(c[0])

    func_name = string_func = dot_name

    def call(self, c):
        try:
            return values.call(c[0], c[1] or [])
        except values.ClampedArgument as e:      # acos(2): POV-Ray warns and goes on
            warn_at(self.token(0), e.warning)
            return e.result

    def call_args(self, c):
        return list(c)

    def function_call(self, c):
        result = call_numeric(c[0].data, c[1] or [], c[0])
        return values.finite_result(result) if type(result) is float else result

    # trace() and inside(): questions to a declared object (scene_queries)
    def _query_object(self, c, what):
        target = c[0].data if isinstance(c[0], Token) else c[0]
        if not isinstance(target, Node):
            self.fail(0, f"{what}() needs an object identifier but found {values.type_name(target)}")
        return target

    def trace_call(self, c):
        node = self._query_object(c, "trace")
        point, normal = scene_queries.trace(node, self.vec3(c, 1, "trace()'s start"),
                                            self.vec3(c, 2, "trace()'s direction"))
        if c[3] is not None:
            self._assign_identifier(c[3], Vector(normal))
        return Vector(point)

    def trace_normal(self, c):
        if c[0].type != "VECTOR_ID" or getattr(c[0], "binding", None) is None:
            self.fail(0, f"trace()'s fourth argument must be a declared vector identifier, "
                         f"not {values.type_name(c[0].data)} '{c[0]}'")
        return c[0]

    @staticmethod
    def _assign_identifier(token, value):
        """Give the identifier ``token`` names a new value where it lives (its symbol table or
        the caller's identifier a macro parameter refers to)."""
        binding = token.binding
        if isinstance(binding, dict):
            binding[str(token)] = value
        else:
            binding.set(value)

    def inside_call(self, c):
        node = self._query_object(c, "inside")
        return 1.0 if scene_queries.inside(node, self.vec3(c, 1, "inside()'s point")) else 0.0

    # colours: parts set channels of a colour that starts black
    def color_of(self, c):
        color = list(self.convert(0, c[0], to_color))
        return self._set_channels(color, c[1:])

    def colour_modified(self, c):
        """``Red*0.5 + Blue filter 0.5`` where a colour is read: the whole expression's colour, then
        the modifiers set their channels (POV-Ray's Parse_Colour reads them after the expression)."""
        return self._set_channels(list(self.convert(0, c[0], to_color)), c[1:])

    def color_parts(self, c):
        return self._set_channels([0.0] * 5, c)

    @staticmethod
    def _set_channels(color, parts):
        for channels in parts:
            for index, value in channels.items():
                color[index] = value
        return Color(color)

    def _channels(self, value, indices, srgb=False):
        comps = (value,) * len(indices) if isinstance(value, float) else values.promote(value, len(indices))
        if not isinstance(value, (float, Vector, Color)):
            self.fail(0, f"expected a colour vector but found {values.type_name(value)}")
        if len(comps) > len(indices):
            # POV-Ray copies every term the expression has (a colour's five, a longer vector's),
            # then moves an rgbt's fourth into transmit: ``rgb 0.2 + Red`` has filter and transmit 0.2
            out = {i: float(v) for i, v in enumerate(comps[:5])}
            if 4 in indices and 3 not in indices:
                out[4], out[3] = out.get(3, 0.0), 0.0
        else:
            out = {i: float(v) for i, v in zip(indices, comps)}
        if srgb:
            # POV-Ray decodes sRGB into the working gamma's values, which it knows only once
            # assumed_gamma is given
            assumed = self.gamma_mode()[1] if self.gamma_mode is not None else 1.0
            if assumed is None:
                self.fail(0, "Cannot parse sRGB colors before assumed_gamma has been set.")
            for i in indices[:3]:
                out[i] = values.srgb_to_working(out[i], assumed)
        return out

    def rgb(self, c): return self._channels(c[0], (0, 1, 2))

    def rgbf(self, c): return self._channels(c[0], (0, 1, 2, 3))

    def rgbt(self, c): return self._channels(c[0], (0, 1, 2, 4))

    def rgbft(self, c): return self._channels(c[0], (0, 1, 2, 3, 4))

    def srgb(self, c): return self._channels(c[0], (0, 1, 2), True)

    def srgbf(self, c): return self._channels(c[0], (0, 1, 2, 3), True)

    def srgbt(self, c): return self._channels(c[0], (0, 1, 2, 4), True)

    def srgbft(self, c): return self._channels(c[0], (0, 1, 2, 3, 4), True)

    def _one_channel(index):
        def channel(self, c):
            return {index: self.convert(0, c[0], values.to_float, "a float colour component")}
        return channel

    red, green, blue = _one_channel(0), _one_channel(1), _one_channel(2)

    filter, transmit = _one_channel(3), _one_channel(4)

    # strings
    def string_literal(self, c):
        return c[0].data

    def string_id(self, c):
        return c[0].data

    def string_call(self, c):
        return values.string_call(c[0], c[1] or [], max_length=self.limits.string_length)

    def id_value(self, c):
        return c[0].data

    def arguments(self, c):
        return [] if c == [None] else list(c)

    def value_list(self, c):
        return list(c)

    def macro_params(self, c):
        return [] if c == [None] else [str(t) for t in c]


def _binary_rule(op, combine=values.binary):
    def rule(self, c):
        return combine(op, c[0], c[1])
    rule.__name__ = op
    if combine is values.binary:
        rule.float_operator = values.BINARY[op]     # two floats: finite_result(float(f(a, b)))
    return rule


for _op in values.BINARY:
    setattr(ExpressionRules, _op, _binary_rule(_op))


def _divides_by_zero(divisor) -> bool:
    return values.is_numeric(divisor) and 0.0 in values.components(divisor)


def _div(self, c):
    """``a / b``: POV-Ray's "Divide by zero." where a component of b is exactly 0 (it is +inf)."""
    if _divides_by_zero(c[1]):
        warn_at(self.token(1), "Divide by zero.")
    return values.binary("div", c[0], c[1])


def _div_in_program(self, c):
    """``_div`` for an expression program (sdl/expression_programs.py), which knows no token:
    a division by zero fails it, so that the ordinary evaluation warns at the divisor."""
    if _divides_by_zero(c[1]):
        raise ValueError("Divide by zero.")
    return values.binary("div", c[0], c[1])


_div.in_program = _div_in_program
# a call POV-Ray warns about (acos(2)) fails a program likewise (ClampedArgument is a ValueError)
ExpressionRules.call.in_program = lambda self, c: values.call(c[0], c[1] or [])
ExpressionRules.div = _div
for _op in values.STRING_COMPARISONS:
    setattr(ExpressionRules, _op, _binary_rule(_op, values.compare_strings))
