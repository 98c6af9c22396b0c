"""Shapes, one per module, behind one batched interface (``base.Shape``).

The registry: every module of this package is imported, and each class in it
that is a :class:`~tracer.shapes.base.Primitive` with a ``keyword`` is a
primitive of the tracer.  :data:`PRIMITIVES` lists the primitives that bring
their own kernels, in the order of their modules' names; a primitive's
``row_kind`` (its row code in the compiled kernels) is its kernels' place in that
list.  The kernels' dispatch on kind (``tracer/compiled/kernels/primitives.py``)
and the flattening (``tracer/flat.py``) are derived from it, so adding a
primitive is adding its module.
"""
import importlib
import pkgutil

from .base import Primitive, Shape

_found = {}
for _info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
    _module = importlib.import_module(f"{__name__}.{_info.name}")
    for _name, _value in vars(_module).items():
        if isinstance(_value, type) and issubclass(_value, Shape) and _value.__module__ == _module.__name__:
            _found[_name] = _value

globals().update(_found)
SHAPES = tuple(_found.values())
# the primitives with kernels of their own (not those that borrow a parent's: a cylinder is a cone)
PRIMITIVES = tuple(c for c in SHAPES if issubclass(c, Primitive) and c.keyword and c.kernels is not None
                   and (c.__base__.kernels is not c.kernels))
for _kind, _cls in enumerate(PRIMITIVES):
    _cls.row_kind = _kind
for _cls in SHAPES:
    if issubclass(_cls, Primitive) and _cls.row_kind < 0 and _cls.kernels is not None:
        _cls.row_kind = next(p.row_kind for p in PRIMITIVES if p.kernels is _cls.kernels)
KEYWORDS = {c.keyword: c for c in SHAPES if issubclass(c, Primitive) and c.keyword}

__all__ = ["PRIMITIVES", "KEYWORDS", "SHAPES", *_found]
