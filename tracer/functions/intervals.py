"""Interval arithmetic on function trees: a guaranteed range of f over a box.

``function_range(F, lo, hi)`` returns arrays (low, high) such that F(p) lies
in [low, high] for every p in each box [lo, hi].  The bound may be loose but
is never wrong, so a root search that drops only pieces whose range excludes
zero cannot miss a sign change.
"""
from __future__ import annotations

import math

import numpy as np

from .expr import Apply, Call, Num, Op, Var
from . import internal

INF = np.inf


def _const(v, shape):
    a = np.full(shape, float(v))
    return a, a


def _mul(a, b):
    p = np.stack([a[0] * b[0], a[0] * b[1], a[1] * b[0], a[1] * b[1]])
    p = np.where(np.isnan(p), 0.0, p)        # 0 * inf
    return p.min(axis=0), p.max(axis=0)


def _recip(b):
    zero_in = (b[0] <= 0) & (b[1] >= 0)
    with np.errstate(divide="ignore"):
        lo, hi = 1.0 / b[1], 1.0 / b[0]
    return np.where(zero_in, -INF, lo), np.where(zero_in, INF, hi)


def _monotone(fn, a, increasing=True, domain=(-INF, INF)):
    lo = np.clip(a[0], *domain)
    hi = np.clip(a[1], *domain)
    with np.errstate(all="ignore"):
        flo, fhi = fn(lo), fn(hi)
    return (flo, fhi) if increasing else (fhi, flo)


def _pow_int(a, n):
    lo, hi = a[0] ** n, a[1] ** n
    if n % 2:
        return lo, hi
    zero_in = (a[0] <= 0) & (a[1] >= 0)
    return np.where(zero_in, 0.0, np.minimum(lo, hi)), np.maximum(lo, hi)


def _pow(a, b):
    if np.all(b[0] == b[1]) and np.all(b[0] == np.round(b[0])) and np.ptp(b[0]) == 0:
        n = int(b[0].flat[0]) if b[0].size else 0
        if n >= 0:
            return _pow_int(a, n)
        return _recip(_pow_int(a, -n))
    # b^e = exp(e ln b), defined for b > 0
    ln = _monotone(np.log, a, domain=(0.0, INF))
    return _monotone(np.exp, _mul(ln, b))


def _abs(a):
    zero_in = (a[0] <= 0) & (a[1] >= 0)
    m = np.maximum(np.abs(a[0]), np.abs(a[1]))
    return np.where(zero_in, 0.0, np.minimum(np.abs(a[0]), np.abs(a[1]))), m


def _sin(a):
    lo, hi = a
    s0, s1 = np.sin(lo), np.sin(hi)
    out_lo, out_hi = np.minimum(s0, s1), np.maximum(s0, s1)
    # does the interval contain a peak (pi/2 + 2k pi) or a trough (-pi/2 + 2k pi)?
    peak = np.floor((hi - math.pi / 2) / (2 * math.pi)) >= np.ceil((lo - math.pi / 2) / (2 * math.pi))
    trough = np.floor((hi + math.pi / 2) / (2 * math.pi)) >= np.ceil((lo + math.pi / 2) / (2 * math.pi))
    wide = (hi - lo) >= 2 * math.pi
    out_hi = np.where(peak | wide, 1.0, out_hi)
    out_lo = np.where(trough | wide, -1.0, out_lo)
    bad = ~np.isfinite(lo) | ~np.isfinite(hi)
    return np.where(bad, -1.0, out_lo), np.where(bad, 1.0, out_hi)


def _bool(true_sure, false_sure):
    lo = np.where(true_sure, 1.0, 0.0)
    hi = np.where(false_sure, 0.0, 1.0)
    return lo, hi


def _hull(*ivs):
    return np.minimum.reduce([i[0] for i in ivs]), np.maximum.reduce([i[1] for i in ivs])


MONOTONE = {
    "sqrt": (np.sqrt, True, (0.0, INF)), "exp": (np.exp, True, (-INF, INF)),
    "ln": (np.log, True, (0.0, INF)), "log": (np.log10, True, (0.0, INF)),
    "atan": (np.arctan, True, (-INF, INF)), "asin": (np.arcsin, True, (-1.0, 1.0)),
    "acos": (np.arccos, False, (-1.0, 1.0)), "sinh": (np.sinh, True, (-INF, INF)),
    "tanh": (np.tanh, True, (-INF, INF)), "asinh": (np.arcsinh, True, (-INF, INF)),
    "floor": (np.floor, True, (-INF, INF)), "ceil": (np.ceil, True, (-INF, INF)),
    "int": (np.trunc, True, (-INF, INF)), "radians": (np.radians, True, (-INF, INF)),
    "degrees": (np.degrees, True, (-INF, INF)),
}

# Ranges of internal functions known without looking at their arguments.
BOUNDED_INTERNALS = {"f_noise3d": (0.0, 1.0), "f_noise_generator": (0.0, 1.0), "f_snoise3d": (-1.0, 1.0)}


def _eval(node, env, shape):
    if isinstance(node, Num):
        return _const(node.value, shape)
    if isinstance(node, Var):
        return env[node.name]
    if isinstance(node, Apply):
        args = [_eval(a, env, shape) for a in node.args]
        return _eval(node.function.body, dict(zip(node.function.params, args)), shape)
    if isinstance(node, Op):
        op = node.op
        if op == "?":
            c, a, b = (_eval(x, env, shape) for x in node.args)
            sure_true = (c[0] > 0) | (c[1] < 0)
            sure_false = (c[0] == 0) & (c[1] == 0)
            h = _hull(a, b)
            return (np.where(sure_true, a[0], np.where(sure_false, b[0], h[0])),
                    np.where(sure_true, a[1], np.where(sure_false, b[1], h[1])))
        args = [_eval(x, env, shape) for x in node.args]
        if op == "neg":
            return -args[0][1], -args[0][0]
        if op == "not":
            a = args[0]
            return _bool((a[0] == 0) & (a[1] == 0), (a[0] > 0) | (a[1] < 0))
        a, b = args
        if op == "+":
            return a[0] + b[0], a[1] + b[1]
        if op == "-":
            return a[0] - b[1], a[1] - b[0]
        if op == "*":
            return _mul(a, b)
        if op == "/":
            return _mul(a, _recip(b))
        if op == "^":
            return _pow(a, b)
        if op in ("<", "<=", ">", ">="):
            if op in (">", ">="):
                a, b = b, a
                op = "<" if op == ">" else "<="
            if op == "<":
                return _bool(a[1] < b[0], a[0] >= b[1])
            return _bool(a[1] <= b[0], a[0] > b[1])
        if op in ("==", "!="):
            same = (a[0] == a[1]) & (b[0] == b[1]) & (a[0] == b[0])
            apart = (a[1] < b[0]) | (b[1] < a[0])
            return _bool(same, apart) if op == "==" else _bool(apart, same)
        if op in ("&", "|"):
            ta, fa = (a[0] > 0) | (a[1] < 0), (a[0] == 0) & (a[1] == 0)
            tb, fb = (b[0] > 0) | (b[1] < 0), (b[0] == 0) & (b[1] == 0)
            return _bool(ta & tb, fa | fb) if op == "&" else _bool(ta | tb, fa & fb)
        raise ValueError(op)
    if isinstance(node, Call):
        name = node.name
        args = [_eval(x, env, shape) for x in node.args]
        if name in MONOTONE:
            fn, inc, dom = MONOTONE[name]
            return _monotone(fn, args[0], inc, dom)
        if name == "abs":
            return _abs(args[0])
        if name == "sqr":
            return _pow_int(args[0], 2)
        if name == "pow":
            return _pow(args[0], args[1])
        if name == "sin":
            return _sin(args[0])
        if name == "cos":
            return _sin((args[0][0] + math.pi / 2, args[0][1] + math.pi / 2))
        if name in ("min", "max"):
            f = np.minimum if name == "min" else np.maximum
            lo, hi = args[0]
            for a in args[1:]:
                lo, hi = f(lo, a[0]), f(hi, a[1])
            return lo, hi
        if name == "select":
            c = args[0]
            branches = args[1:]
            if len(branches) == 2:
                neg, pos = branches
                return (np.where(c[1] < 0, neg[0], np.where(c[0] >= 0, pos[0], np.minimum(neg[0], pos[0]))),
                        np.where(c[1] < 0, neg[1], np.where(c[0] >= 0, pos[1], np.maximum(neg[1], pos[1]))))
            return _hull(*branches)
        if name in BOUNDED_INTERNALS:
            return _const(BOUNDED_INTERNALS[name][0], shape)[0], _const(BOUNDED_INTERNALS[name][1], shape)[0]
        entry = internal.lookup(name)
        if entry is not None and entry.tree is not None:
            params, body = entry.tree
            return _eval(body, dict(zip(params, args)), shape)
        return _const(-INF, shape)[0], _const(INF, shape)[0]
    raise TypeError(node)


def function_range(function, lo, hi):
    """Bounds (low, high) of ``function`` over boxes [lo, hi] (arrays (N, 3))."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    shape = lo.shape[:1]
    env = {p: (lo[:, i], hi[:, i]) for i, p in enumerate(function.params[:3])}
    with np.errstate(all="ignore"):
        out_lo, out_hi = _eval(function.body, env, shape)
    out_lo = np.where(np.isnan(out_lo), -INF, out_lo)
    out_hi = np.where(np.isnan(out_hi), INF, out_hi)
    return out_lo, out_hi
