"""The function language's rules: ``fn_body`` parse trees to tracer function trees.

The directive stream reads a whole ``function { ... }`` (``sdl.directives``)
and ``sdl.functions`` makes the function; these rules build its body.  A
call of a pigment function must name a member of its colour
(``F(x, y, z).red``), a call of a float function must not: POV-Ray's rules.
"""
from __future__ import annotations

import numpy as np

from tracer.functions import Apply, Call, Num, Op, Var
from tracer.functions import compile as fn_compile
from tracer.functions.pigment import MEMBERS, PatternCall, PatternFunction, PigmentCall, PigmentFunction

from .. import values
from ..errors import UnsupportedFunction
from ..functions import InternalRef, arity_message
from ..vector_functions import VECTOR_FUNCTIONS


# the members of a pigment function's colour, for messages
MEMBER_LIST = "." + ", .".join(MEMBERS)
# the members of a declared vector or colour in a function body (as outside functions)
VECTOR_MEMBERS = ("x", "y", "z", "t", "u", "v", "red", "green", "blue", "filter", "transmit", "gray", "grey")

# name -> the tracer's op
_BINARY = {"fn_or": "|", "fn_and": "&", "fn_eq": "==", "fn_ne": "!=", "fn_lt": "<", "fn_le": "<=",
           "fn_gt": ">", "fn_ge": ">=", "fn_add": "+", "fn_sub": "-", "fn_mul": "*", "fn_div": "/"}


class FunctionRules:
    """Compiler rules for the fn_body grammar: parse trees to tracer function trees."""

    def fn_body(self, c):
        return c[0]

    def fn_internal(self, c):
        token = c[0]
        if token.type == "FUNCTION":
            self.fail(0, "a function cannot contain another function")
        return InternalRef(int(token.data), token)

    def fn_number(self, c):
        return Num(float(c[0].data))

    def fn_var(self, c):
        return Var(c[0].data)

    def fn_pi(self, c):
        return Num(float(np.pi))

    def fn_clock(self, c):
        return Num(self.clock.value("clock"))

    def fn_frontend_constant(self, c):
        """``image_width`` and the animation numbers: identifiers in POV-Ray, constants of this render."""
        return Num(self.constant(c))

    def fn_neg(self, c):
        return Op("neg", (c[0],))

    def fn_member(self, c):
        """``V.x`` of a declared vector or colour: its number, captured now."""
        name = str(c[1])
        if name not in VECTOR_MEMBERS:
            self.fail(1, f"'.{name}' is not a member of a vector or colour: use .{', .'.join(VECTOR_MEMBERS)}")
        return Num(self.convert(0, c[0].data, lambda v: values.dot(v, name)))

    def fn_args(self, c):
        return tuple(c)

    def fn_call(self, c):
        name, args = str(c[0]), c[1]
        spec = fn_compile.BUILTINS.get(name)
        if spec is None:
            self.fail(0, f"'{name}' cannot be used in a function")
        if len(args) not in spec[0]:
            counts = spec[0]
            want = f"{counts[0]} to {counts[-1]}" if len(counts) > 1 else str(counts[0])
            self.fail(0, f"{name}() takes {want} argument{'s' if counts[-1] != 1 else ''} "
                      f"but was given {len(args)}")
        return Call(name, args)

    def fn_apply(self, c):
        token, args = c[0], c[1]
        fn = token.data
        if isinstance(fn, UnsupportedFunction):
            self.fail(0, fn.message())
        if isinstance(fn, PigmentFunction):
            self.fail(0, f"pigment function '{fn.name}' gives a colour: name the number wanted, "
                      f"as in {fn.name}(x, y, z).red ({MEMBER_LIST})")
        if isinstance(fn, VECTOR_FUNCTIONS):
            self.fail(0, f"function '{fn.name}' gives a vector: name the number wanted, "
                      f"as in {fn.name}({', '.join(fn.params)}).x")
        if len(args) != len(fn.params):
            self.fail(0, arity_message(fn.name, len(fn.params), len(args)))
        if isinstance(fn, PatternFunction):
            return PatternCall(fn, args)
        return Apply(fn, args)

    def fn_apply_member(self, c):
        """``F(args).member``: one number of a pigment function's colour."""
        token, args, member = c[0], c[1], str(c[2])
        fn = token.data
        if isinstance(fn, UnsupportedFunction):
            self.fail(0, fn.message())
        if not isinstance(fn, (PigmentFunction, *VECTOR_FUNCTIONS)):
            self.fail(2, f"function '{fn.name}' gives a float: it has no member '.{member}'")
        if member not in MEMBERS:
            self.fail(2, f"'.{member}' is not a member of a colour: use {MEMBER_LIST}")
        if len(args) != len(fn.params):
            self.fail(0, arity_message(fn.name, len(fn.params), len(args)))
        return PigmentCall(fn, args, member)


def _fn_binary(op):
    def rule(self, c):
        return Op(op, (c[0], c[1]))
    return rule


for _name, _op in _BINARY.items():
    setattr(FunctionRules, _name, _fn_binary(_op))
