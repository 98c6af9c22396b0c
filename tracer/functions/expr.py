"""The function language as a tree: what ``function { ... }`` compiles from.

The tree is small on purpose: numbers, variables (x, y, z and declared
parameters), operators, calls of built-ins and of other declared functions.
``tracer.functions.compile`` turns it into one vectorized numpy function.
"""
from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Num:
    value: float


@dataclass(frozen=True)
class Var:
    name: str


@dataclass(frozen=True)
class Op:
    """An operator: + - * / ^ neg not < <= == != > >= & | and the ternary '?'."""
    op: str
    args: tuple


@dataclass(frozen=True)
class Call:
    """A built-in (sin, select, ...) or an internal function (f_sphere, ...)."""
    name: str
    args: tuple


@dataclass(eq=False)
class Function:
    """A declared function: parameter names and a body."""
    params: tuple = ("x", "y", "z")
    body: object = Num(0.0)
    name: str = "function"
    origin: str = ""
    _compiled: object = field(default=None, repr=False)

    def __call__(self, *args):
        from .compile import compile_function
        if self._compiled is None:
            self._compiled = compile_function(self)
        return self._compiled(*args)


@dataclass(frozen=True)
class Apply:
    """A call of a declared function with argument expressions."""
    function: Function
    args: tuple
