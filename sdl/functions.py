"""POV-Ray's function language: ``function { ... }`` to a tracer Function.

The directive evaluator (``TokenStream.read_function``) reads a whole
``function [(params)] { body }`` while it streams tokens: the parameter
names come back as FN_PARAM tokens (``x``, ``y``, ``z`` and ``u``, ``v`` as
aliases of x and y when no list is given), declared floats as FLOAT_ID, so
that outside values are captured by value when the function is declared.
The body is parsed from the grammar's ``fn_body`` rule and the compiler's
``FunctionRules`` (sdl/compiler/functions.py) build the tracer's function tree from it.  The function is
compiled at once so that its errors are reported where it is declared.

``internal(N)`` (how functions.inc declares f_sphere & co.) calls the
tracer's internal function number N with the declared function's
parameters (a number POV-Ray has no function for is its error, where declared).  A pigment function
(``tracer.functions.pigment``) gives a colour: where a float of the point is
needed (an isosurface, a height field, the function pattern) it is refused;
a pattern function there is wrapped in a Function that calls it.
"""
from __future__ import annotations

import functools
import os
import re

import numpy as np

from tracer.functions import Call, Function, FunctionError, Var
from tracer.functions import compile as fn_compile
from tracer.functions import internal as fn_internal
from tracer.functions.pigment import PatternCall, PatternFunction, PigmentFunction

from . import values
from .errors import SceneError, UnsupportedFunction
from .paths import POVRAY_INCLUDE_DIRS
from .vector_functions import VECTOR_FUNCTIONS

DEFAULT_PARAMS = ("x", "y", "z")
# With the default parameters u and v are x and y, as in POV-Ray.
DEFAULT_ALIASES = {"x": "x", "y": "y", "z": "z", "u": "x", "v": "y"}


class InternalRef:
    """The body ``internal(N)``: which function it is depends on the parameters."""

    def __init__(self, number: int, token):
        self.number, self.token = number, token


@functools.lru_cache(maxsize=None)
def functions_inc_names() -> dict:
    """internal number -> the name functions.inc declares it as (empty if not installed)."""
    for folder in POVRAY_INCLUDE_DIRS:
        path = os.path.join(folder, "functions.inc")
        if os.path.isfile(path):
            with open(path, encoding="utf-8", errors="replace") as f:
                text = f.read()
            found = re.findall(r"#declare\s+(\w+)\s*=\s*function\s*\{\s*internal\s*\(\s*(\d+)\s*\)", text)
            return {int(n): name for name, n in found}
    return {}


def declared_by_functions_inc(name: str) -> bool:
    """Whether ``name`` is one of the functions ``#include "functions.inc"`` declares."""
    if name in fn_internal.UNDECLARED:
        return False
    return name in fn_internal.REGISTRY or name in functions_inc_names().values()


def internal_function(ref: InternalRef, params, explicit: bool, origin: str):
    """The Function of ``function [(params)] { internal(N) }``."""
    entry = fn_internal.BY_NUMBER.get(ref.number)
    if entry is None:           # povc has every one of POV-Ray 3.7's (0 to 78): its error for the others
        raise SceneError.at(ref.token, f"Function 'internal({ref.number})' does not exist.")
    if explicit:
        if len(params) != entry.arity:
            raise SceneError.at(ref.token, f"internal({ref.number}) ({entry.name}) takes {entry.arity} "
                                f"parameters but the function declares {len(params)}")
        names = tuple(params)
    elif entry.tree is not None:
        names = tuple(entry.tree[0])
    else:
        names = DEFAULT_PARAMS + tuple(f"P{i}" for i in range(entry.arity - 3))
    body = Call(entry.name, tuple(Var(n) for n in names))
    return Function(names, body, entry.name, origin)


def make_function(params, body, token, origin: str, name="function"):
    """A compiled Function; compile errors are reported at ``token`` (the 'function' keyword)."""
    fn = Function(tuple(params), body, name, origin)
    try:
        fn._compiled = fn_compile.compile_function(fn)
    except FunctionError as e:
        raise SceneError.at(token, str(e)) from None
    return fn


def float_function(fn):
    """``fn`` where a float function of the point is needed (an isosurface, a height field, the
    function pattern): a Function (a pattern function becomes one calling it); a ValueError
    says why a pigment function or one povc lacks cannot be."""
    if isinstance(fn, UnsupportedFunction):
        raise ValueError(fn.message())
    if isinstance(fn, PigmentFunction):
        raise ValueError(f"pigment function '{fn.name}' gives a colour, not a float: use one number of it, "
                         f"as in function {{ {fn.name}(x, y, z).gray }}")
    if isinstance(fn, VECTOR_FUNCTIONS):
        raise ValueError(f"function '{fn.name}' gives a vector, not a float: use one number of it, "
                         f"as in function {{ {fn.name}({', '.join(fn.params)}).x }}")
    if isinstance(fn, PatternFunction):
        return make_function(fn.params, PatternCall(fn, tuple(Var(p) for p in fn.params)), None, fn.origin,
                             name=fn.name)
    return fn


def call_numeric(fn, args, token):
    """``F(1, 2, 3)`` in an ordinary expression: the function's value at those floats (a pigment
    function's: its colour, as POV-Ray gives five numbers)."""
    if isinstance(fn, UnsupportedFunction):
        raise SceneError.at(token, fn.message())
    if len(args) != len(fn.params):
        raise SceneError.at(token, arity_message(fn.name, len(fn.params), len(args)))
    for a in args:
        if not isinstance(a, float):
            raise SceneError.at(token, f"function '{fn.name}' takes float arguments but was given "
                                f"{values.type_name(a)}")
    if isinstance(fn, PigmentFunction):
        return values.Color(fn.colors(*args))
    if isinstance(fn, VECTOR_FUNCTIONS):
        return values.Vector(fn.vector(*args))
    try:
        value = fn(*(np.float64(a) for a in args))
    except FunctionError as e:
        raise SceneError.at(token, str(e)) from None
    return float(np.asarray(value))


def arity_message(name, want, got):
    return (f"function '{name}' takes {want} argument{'s' if want != 1 else ''} "
            f"but was given {got}")
