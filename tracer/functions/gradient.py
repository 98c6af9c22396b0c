"""The exact gradient of a function, by differentiating its tree symbolically.

Calls of declared functions are inlined first (their parameters replaced by
the argument expressions), so the chain rule needs no special case.  An
internal function without a known derivative is differentiated by central
differences on that call alone.
"""
from __future__ import annotations

import math

from .compile import Function, fold
from .expr import Apply, Call, Num, Op, Var

ZERO, ONE = Num(0.0), Num(1.0)


def inline(node, env=None):
    """Replace variables by ``env`` and calls of declared functions by their bodies."""
    env = env or {}
    if isinstance(node, Var):
        return env.get(node.name, node)
    if isinstance(node, Num):
        return node
    if isinstance(node, Apply):
        args = [inline(a, env) for a in node.args]
        return inline(node.function.body, dict(zip(node.function.params, args)))
    args = tuple(inline(a, env) for a in node.args)
    return Op(node.op, args) if isinstance(node, Op) else Call(node.name, args)


def _add(a, b): return Op("+", (a, b))
def _sub(a, b): return Op("-", (a, b))
def _mul(a, b): return Op("*", (a, b))
def _div(a, b): return Op("/", (a, b))
def _call(name, *args): return Call(name, tuple(args))


def derivative(node, var: str):
    """d node / d var, as a new tree (not yet simplified)."""
    if isinstance(node, Num):
        return ZERO
    if isinstance(node, Var):
        return ONE if node.name == var else ZERO
    if isinstance(node, Op):
        a = node.args
        da = [derivative(x, var) for x in a]
        op = node.op
        if op == "+":
            return _add(da[0], da[1])
        if op == "-":
            return _sub(da[0], da[1])
        if op == "neg":
            return Op("neg", (da[0],))
        if op == "*":
            return _add(_mul(da[0], a[1]), _mul(a[0], da[1]))
        if op == "/":
            return _div(_sub(_mul(da[0], a[1]), _mul(a[0], da[1])), _mul(a[1], a[1]))
        if op == "^":
            return _pow_derivative(a[0], a[1], da[0], da[1])
        if op == "?":
            return Op("?", (a[0], da[1], da[2]))
        return ZERO   # comparisons and logic are piecewise constant
    if isinstance(node, Call):
        return _call_derivative(node, var)
    raise TypeError(f"cannot differentiate {node!r}")


def _pow_derivative(base, expo, dbase, dexpo):
    # d(b^e) = e b^(e-1) db + b^e ln(b) de
    term = _mul(_mul(expo, Op("^", (base, _sub(expo, ONE)))), dbase)
    if isinstance(expo, Num):
        return term
    return _add(term, _mul(_mul(Op("^", (base, expo)), _call("ln", base)), dexpo))


def _call_derivative(node, var):
    name, a = node.name, node.args
    if name in ("min", "max"):
        acc, dacc = a[0], derivative(a[0], var)
        for other in a[1:]:
            d_other = derivative(other, var)
            cmp = Op("<" if name == "min" else ">", (acc, other))
            dacc = Op("?", (cmp, dacc, d_other))
            acc = Call(name, (acc, other))
        return dacc
    if name == "select":
        da = [derivative(x, var) for x in a[1:]]
        return Call("select", (a[0], *da))
    if name == "pow":
        return _pow_derivative(a[0], a[1], derivative(a[0], var), derivative(a[1], var))
    if name == "atan2":
        y, x = a
        dy, dx = derivative(y, var), derivative(x, var)
        return _div(_sub(_mul(x, dy), _mul(y, dx)), _add(_mul(x, x), _mul(y, y)))
    if name in ("floor", "ceil", "int"):
        return ZERO
    if name == "mod":
        q = Call("int", (_div(a[0], a[1]),))
        return _sub(derivative(a[0], var), _mul(q, derivative(a[1], var)))
    if len(a) == 1 and name in _UNARY:
        return _mul(_UNARY[name](a[0]), derivative(a[0], var))
    return _numeric_derivative(node, var)


_UNARY = {
    "abs": lambda u: _call("select", u, Num(-1.0), ONE),
    "sqrt": lambda u: _div(Num(0.5), _call("sqrt", u)),
    "exp": lambda u: _call("exp", u),
    "ln": lambda u: _div(ONE, u),
    "log": lambda u: _div(Num(1 / math.log(10)), u),
    "sin": lambda u: _call("cos", u),
    "cos": lambda u: Op("neg", (_call("sin", u),)),
    "tan": lambda u: _div(ONE, _mul(_call("cos", u), _call("cos", u))),
    "asin": lambda u: _div(ONE, _call("sqrt", _sub(ONE, _mul(u, u)))),
    "acos": lambda u: Op("neg", (_div(ONE, _call("sqrt", _sub(ONE, _mul(u, u)))),)),
    "atan": lambda u: _div(ONE, _add(ONE, _mul(u, u))),
    "sinh": lambda u: _call("cosh", u),
    "cosh": lambda u: _call("sinh", u),
    "tanh": lambda u: _sub(ONE, _mul(_call("tanh", u), _call("tanh", u))),
    "sqr": lambda u: _mul(Num(2.0), u),
    "radians": lambda u: Num(math.pi / 180),
    "degrees": lambda u: Num(180 / math.pi),
}

EPS = 1e-6


def _numeric_derivative(node, var):
    """Central differences on one call: (f(args with var+eps) - f(args with var-eps)) / 2eps."""
    shifted = lambda delta: inline(node, {var: Op("+", (Var(var), Num(delta)))})
    return _div(_sub(shifted(EPS), shifted(-EPS)), Num(2 * EPS))


_cache = {}


def gradient_function(function: Function):
    """Three compiled functions of (x, y, z): the partial derivatives of ``function``."""
    key = id(function)
    if key not in _cache:
        body = inline(function.body)
        parts = []
        for var in function.params[:3]:
            d = fold(derivative(body, var))
            parts.append(Function(function.params[:3], d, name=f"d{function.name}/d{var}"))
        _cache[key] = (function, parts)
    return _cache[key][1]
