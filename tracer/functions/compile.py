"""A declared function, and how its tree is compiled into one vectorized numpy function.

A ``Function`` compiles itself on its first call.  The tree is folded (constant sub-expressions are evaluated once), then
printed as the source of a Python function whose body is a single numpy
expression over whole arrays of points, and that source is compiled with
``exec``.  Declared functions that call each other are compiled once each
and called by name.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .expr import Apply, Call, Num, Op, Var
from .pigment import PatternCall, PigmentCall
from . import internal


class FunctionError(ValueError):
    """A function that cannot be compiled (unknown name, wrong arity, recursion)."""


@dataclass(eq=False)
class Function:
    """A declared function: parameter names and a body; calling it compiles it once."""
    params: tuple = ("x", "y", "z")
    body: object = Num(0.0)
    name: str = "function"
    origin: str = ""
    _compiled: object = field(default=None, repr=False)

    def __call__(self, *args):
        if self._compiled is None:
            self._compiled = compile_function(self)
        return self._compiled(*args)


# name -> (allowed argument counts, numpy source template)
BUILTINS = {
    "abs": ((1,), "np.abs({0})"),
    "sqrt": ((1,), "np.sqrt({0})"),
    "pow": ((2,), "np.power({0}, {1})"),
    "exp": ((1,), "np.exp({0})"),
    "log": ((1,), "np.log10({0})"),
    "ln": ((1,), "np.log({0})"),
    "sin": ((1,), "np.sin({0})"),
    "cos": ((1,), "np.cos({0})"),
    "tan": ((1,), "np.tan({0})"),
    "asin": ((1,), "np.arcsin({0})"),
    "acos": ((1,), "np.arccos({0})"),
    "atan": ((1,), "np.arctan({0})"),
    "atan2": ((2,), "np.arctan2({0}, {1})"),
    "sinh": ((1,), "np.sinh({0})"),
    "cosh": ((1,), "np.cosh({0})"),
    "tanh": ((1,), "np.tanh({0})"),
    "asinh": ((1,), "np.arcsinh({0})"),
    "acosh": ((1,), "np.arccosh({0})"),
    "atanh": ((1,), "np.arctanh({0})"),
    "floor": ((1,), "np.floor({0})"),
    "ceil": ((1,), "np.ceil({0})"),
    "int": ((1,), "np.trunc({0})"),
    "mod": ((2,), "np.fmod({0}, {1})"),
    "min": (tuple(range(2, 33)), None),
    "max": (tuple(range(2, 33)), None),
    "select": ((3, 4), None),
    "radians": ((1,), "np.radians({0})"),
    "degrees": ((1,), "np.degrees({0})"),
    "sqr": ((1,), "np.square({0})"),
}

# "/" is numpy's (IEEE: 1/0 is inf, 0/0 NaN, as POV-Ray's function VM computes in C), also on floats
BINARY = {"+": "({0} + {1})", "-": "({0} - {1})", "*": "({0} * {1})", "/": "np.divide({0}, {1})",
          "^": "np.power({0}, {1})",
          "<": "_f({0} < {1})", "<=": "_f({0} <= {1})", "==": "_f({0} == {1})",
          "!=": "_f({0} != {1})", ">": "_f({0} > {1})", ">=": "_f({0} >= {1})",
          "&": "_f(({0} != 0) & ({1} != 0))", "|": "_f(({0} != 0) | ({1} != 0))"}
UNARY = {"neg": "(-{0})", "not": "_f({0} == 0)"}


def _f(b):
    return np.asarray(b, dtype=np.float64)


def _select(a, b, c, d=None):
    if d is None:
        return np.where(a < 0, b, c)
    return np.where(a < 0, b, np.where(a == 0, c, d))


def _eval_const(node):
    """Evaluate a tree with no variables (numbers only)."""
    fn = _source_to_callable("(" + ")", _emit(node, {}, []), ())
    return float(np.asarray(fn()))


def fold(node, optimised=True):
    """Constant folding: any sub-tree without variables becomes a Num, computed as C computes it
    (POV-Ray's function optimiser folds such sub-trees: ``function { 1/0 }`` is inf).

    As POV-Ray's compiler, a division whose divisor is the constant 0 is the parse error "Division
    by zero." (``function(x) { x/0 }``).  POV-Ray optimises only a call's first argument, so in the
    others (``optimised`` False) a literal ``1/0`` is that error, while ``1/(1-1)`` is computed when
    the function runs (inf); folding them anyway changes no value."""
    if isinstance(node, (Num, Var)):
        return node
    if not optimised and _divides_by_constant_zero(node):
        raise FunctionError(DIVISION_BY_ZERO)
    if isinstance(node, Op):
        args = tuple(fold(a, optimised) for a in node.args)
        node = Op(node.op, args)
    elif isinstance(node, Call):
        node = Call(node.name, _fold_arguments(node.args, optimised))
        if node.name not in BUILTINS:
            return node
    elif isinstance(node, Apply):
        return Apply(node.function, _fold_arguments(node.args, optimised))
    elif isinstance(node, PigmentCall):     # a pigment is evaluated where it is used, never folded
        return PigmentCall(node.function, _fold_arguments(node.args, optimised), node.member)
    elif isinstance(node, PatternCall):     # so is a pattern
        return PatternCall(node.function, _fold_arguments(node.args, optimised))
    if all(isinstance(a, Num) for a in node.args):
        with np.errstate(all="ignore"):
            try:
                return Num(_eval_const(node))
            except (OverflowError, ValueError) as e:
                raise FunctionError(f"the function's constant part cannot be evaluated ({e})") from None
    if optimised and _divides_by_constant_zero(node):
        raise FunctionError(DIVISION_BY_ZERO)
    return node


DIVISION_BY_ZERO = "Division by zero. (a function divides by the constant 0, which POV-Ray's function compiler refuses)"


def _divides_by_constant_zero(node) -> bool:
    return isinstance(node, Op) and node.op == "/" and isinstance(node.args[1], Num) and node.args[1].value == 0.0


def _fold_arguments(args, optimised) -> tuple:
    """A call's arguments folded: the first as the call is, the others as POV-Ray's unoptimised ones."""
    return tuple(fold(a, optimised and k == 0) for k, a in enumerate(args))


def _emit(node, env, deps) -> str:
    """Python source for ``node``; ``env`` maps variable names to source names."""
    if isinstance(node, Num):
        v = node.value
        if math.isnan(v):                   # with its sign: C's 0/0 is -nan, printed so
            return "float('-nan')" if math.copysign(1.0, v) < 0 else "float('nan')"
        return repr(float(v)) if math.isfinite(v) else f"float('{v}')"
    if isinstance(node, Var):
        if node.name not in env:
            raise FunctionError(f"unknown variable '{node.name}' in function")
        return env[node.name]
    args = [_emit(a, env, deps) for a in node.args]
    if isinstance(node, Op):
        if node.op == "?":
            return f"np.where({args[0]} != 0, {args[1]}, {args[2]})"
        table = UNARY if len(args) == 1 else BINARY
        if node.op not in table:
            raise FunctionError(f"unknown operator '{node.op}'")
        return table[node.op].format(*args)
    if isinstance(node, Call):
        if node.name in BUILTINS:
            arities, template = BUILTINS[node.name]
            if len(args) not in arities:
                raise FunctionError(f"{node.name}() takes {arities[0]} argument(s), got {len(args)}")
            if node.name in ("min", "max"):
                out = args[0]
                for a in args[1:]:
                    out = f"np.{'minimum' if node.name == 'min' else 'maximum'}({out}, {a})"
                return out
            if node.name == "select":
                return f"_select({', '.join(args)})"
            return template.format(*args)
        fn = internal.lookup(node.name)
        if fn is None:
            raise FunctionError(f"unknown function '{node.name}'")
        if len(args) != fn.arity:
            raise FunctionError(f"{node.name}() takes {fn.arity} arguments, got {len(args)}")
        deps.append((fn.python_name, fn.implementation or formula_function(fn)))
        return f"{fn.python_name}({', '.join(args)})"
    if isinstance(node, Apply):
        if len(args) != len(node.function.params):
            raise FunctionError(f"{node.function.name}() takes {len(node.function.params)} "
                                f"arguments, got {len(args)}")
        name = f"_fn{id(node.function):x}"
        deps.append((name, node.function))
        return f"{name}({', '.join(args)})"
    if isinstance(node, (PigmentCall, PatternCall)):
        if len(args) != len(node.function.params):
            raise FunctionError(f"{node.function.name}() takes {len(node.function.params)} "
                                f"arguments, got {len(args)}")
        name = f"_pigment{id(node.function):x}"
        deps.append((name, node.function))
        if isinstance(node, PatternCall):
            return f"{name}({', '.join(args)})"
        return f"{name}.member({node.weights!r}, {', '.join(args)})"
    raise FunctionError(f"cannot compile {node!r}")


def _source_to_callable(params_src, body_src, deps):
    namespace = {"np": np, "_f": _f, "_select": _select}
    for name, obj in deps:
        namespace[name] = obj
    src = f"def _compiled{params_src}:\n    return {body_src}\n"
    exec(compile(src, "<function>", "exec"), namespace)
    fn = namespace["_compiled"]
    fn.source = src
    return fn


_FORMULA_FUNCTIONS: dict = {}


def formula_function(entry) -> Function:
    """The declared Function of an internal function defined by its formula alone (made once)."""
    if entry.name not in _FORMULA_FUNCTIONS:
        params, body = entry.tree
        _FORMULA_FUNCTIONS[entry.name] = Function(params, body, entry.name)
    return _FORMULA_FUNCTIONS[entry.name]


def compile_function(function: Function, _stack=()):
    """A numpy callable f(*params) -> array for a declared function (params broadcast)."""
    if function in _stack:
        raise FunctionError(f"function '{function.name}' calls itself (recursion is not allowed)")
    body = fold(function.body)
    env = {p: f"_{i}" for i, p in enumerate(function.params)}
    deps = []
    src = _emit(body, env, deps)
    resolved = []
    for name, obj in deps:
        if isinstance(obj, Function):
            if obj._compiled is None:
                obj._compiled = compile_function(obj, _stack + (function,))
            resolved.append((name, obj._compiled))
        else:
            resolved.append((name, obj))
    params = "(" + ", ".join(env.values()) + ")"
    inner = _source_to_callable(params, src, resolved)

    def evaluate(*args):
        # numpy's numbers, not Python's: a constant argument divided by 0 gives inf as in POV-Ray
        args = tuple(np.float64(a) if isinstance(a, (int, float)) else a for a in args)
        with np.errstate(all="ignore"):
            out = inner(*args)
        shape = np.broadcast(*args).shape if args else ()
        return np.broadcast_to(np.asarray(out, dtype=np.float64), shape)

    evaluate.source = inner.source
    return evaluate
