"""The function language as a tree: what ``function { ... }`` compiles from.

The tree is small on purpose: numbers, variables (x, y, z and declared
parameters), operators, calls of built-ins and of other declared functions.
A declared function itself (``Function``, the tree's root with its parameter
names) lives with its compiler, ``tracer.functions.compile``, which turns it
into one vectorized numpy function on its first call.
"""
from __future__ import annotations

from dataclasses import dataclass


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


@dataclass(frozen=True)
class Apply:
    """A call of a declared function (a ``compile.Function``) with argument expressions."""
    function: object
    args: tuple
