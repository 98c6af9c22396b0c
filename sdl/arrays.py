"""POV-Ray arrays, and the references macro parameters bind to.

``#declare A = array[2][3] { {1, 2, 3}, {4, 5, 6} }`` makes a ``PovArray``:
its sizes and its elements in row-major order, ``None`` for one never
assigned.  As in POV-Ray 3.7 an array's elements are all of one kind (the
kind of the first element assigned), ``#declare B = A`` copies the array,
and reading an element never assigned is an error.

A macro parameter given a bare identifier (``M(A)``, ``M(A[2])``) is bound
by reference: the macro's symbol table holds a ``NameRef`` or
``ElementRef`` instead of a value, reads go through it, and ``#declare P``
or ``#local P`` inside the macro assign the caller's identifier.
"""
from __future__ import annotations

import math

from tracer.node import Node
from tracer.normals import Normal
from tracer.patterns.pigments import Pigment

from .values import Color, Vector, c_int, type_name

MAX_DIMENSIONS = 5


# POV-Ray's identifier type of a numeric value by its number of components: a 5-component
# vector is a colour, as ``rgbft`` ones are
_NUMERIC_KINDS = {2: "uv vector", 3: "vector", 4: "4d-vector", 5: "colour"}


def element_kind(value) -> str:
    """What an array holds: floats, uv vectors, vectors, 4d-vectors, colours or one kind of
    identifier, as POV-Ray types them (its array keeps one identifier type: any pigment, any
    normal, any texture, any object, light sources among them)."""
    if isinstance(value, float):
        return "float"
    if isinstance(value, Color):
        return "colour"
    if isinstance(value, Vector):
        return _NUMERIC_KINDS.get(len(value), "vector")
    if isinstance(value, Pigment):
        return "a pigment"
    if isinstance(value, Normal):
        return "a normal"
    if isinstance(value, Node) or getattr(value, "kind", None) == "light_source":
        return "an object"
    return type_name(value)


class PovArray:
    """An array of 1 to 5 dimensions."""
    kind = "array"

    def __init__(self, dims, items=None, element=None):
        self.dims = tuple(dims)
        self.items = list(items) if items is not None else [None] * math.prod(self.dims)
        self.element = element          # the kind of its elements, once one is assigned

    def copy(self) -> "PovArray":
        return PovArray(self.dims, self.items, self.element)

    def __repr__(self):
        return f"array{''.join(f'[{d}]' for d in self.dims)}"

    def flat_index(self, indices) -> int:
        """The element's place in ``items``; ValueError for a bad subscript."""
        flat = 0
        for index, size in zip(indices, self.dims):
            flat = flat * size + index
        return flat

    @staticmethod
    def subscript(value, size, dimension) -> int:
        """One subscript (a float, truncated) checked against its dimension's size."""
        if not isinstance(value, float):
            raise ValueError(f"an array subscript must be a float, not {type_name(value)}")
        if value < 0 or math.isnan(value):      # POV-Ray's (int) of NaN is negative: its "Negative subscript"
            raise ValueError(f"negative array subscript {value:g}")
        index = c_int(value)
        if index < 0:                           # +inf: (int) gives INT_MIN, negative too
            raise ValueError(f"negative array subscript {value:g} (POV-Ray's (int) of it is {index})")
        if index >= size:
            raise ValueError(f"array subscript {index} is out of range: dimension {dimension} "
                             f"has size {size} (subscripts 0 to {size - 1})")
        return index

    def subscripts_text(self, flat) -> str:
        """``[i][j]`` of the element at ``flat``."""
        out = []
        for size in reversed(self.dims):
            flat, i = divmod(flat, size)
            out.append(f"[{i}]")
        return "".join(reversed(out))

    def get(self, flat):
        return self.items[flat]

    def set(self, flat, value):
        kind = element_kind(value)
        if self.element is None:
            self.element = kind
        elif kind != self.element:
            raise ValueError(f"this array holds {_plural(self.element)}: "
                             f"cannot assign {_article(kind)} to one of its elements")
        if isinstance(value, PovArray):
            raise ValueError("an array element cannot be an array")
        self.items[flat] = value


def _article(kind: str) -> str:
    """An element kind with its article (the numeric kinds have none)."""
    return f"a {kind}" if kind in ("float", *_NUMERIC_KINDS.values()) else kind


def _plural(kind: str) -> str:
    if kind in ("float", *_NUMERIC_KINDS.values()):
        return kind + "s"
    word = kind.split(" ", 1)[1] if " " in kind else kind
    return word + "s"


class Ref:
    """Where a by-reference macro parameter points."""


class NameRef(Ref):
    """An identifier in one symbol table."""
    __slots__ = ("scope", "name")

    def __init__(self, scope: dict, name: str):
        self.scope, self.name = scope, name

    def get(self, missing=None):
        value = self.scope.get(self.name, missing)
        return value.get(missing) if isinstance(value, Ref) else value

    def set(self, value):
        old = self.scope.get(self.name)
        if isinstance(old, Ref):
            old.set(value)
        else:
            self.scope[self.name] = value


class ElementRef(Ref):
    """One element of an array."""
    __slots__ = ("array", "index")

    def __init__(self, array: PovArray, index: int):
        self.array, self.index = array, index

    def get(self, missing=None):
        value = self.array.items[self.index]
        return missing if value is None else value

    def set(self, value):
        self.array.set(self.index, value)
