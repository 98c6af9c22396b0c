"""The boundary where SDL values become the tracer's model: nothing non-finite crosses it.

POV-Ray's expressions carry inf and NaN (``1/0``, ``exp(1000)``, ``val("nan")``) and POV-Ray
renders whatever they make; povc's tracer is given finite numbers only.  Two checks:

- ``finite_float`` / ``finite_vector`` behind ``Compiler.num`` / ``vec3``: a model field's
  value refused where it stands (a constructor might otherwise replace a NaN it cannot use);
- ``FiniteModel``: every statement's model result (an object, light, camera, fog,
  global_settings ...) and the ``#default`` texture scanned before the scene takes them:
  every float, tuple, list, dict, numpy array and attribute reachable from it, whatever rule
  read the value.  A non-finite number is refused at the statement's place, naming the value
  and the model field it reached.

The scan runs only once the parse has made an inf or NaN value (``sdl.values.NON_FINITE``
counts them: arithmetic, built-ins, function calls, vectors and colours, and, while the loader
parses under ``FiniteModel.watching``, every numpy overflow, invalid operation or division by zero,
so that the model's own arithmetic making inf from finite numbers, ``scale 1e200 scale 1e200``'s
matrix, a cylinder's length, trips it too), so a scene of finite numbers pays nothing; what an
earlier scan saw (a declared texture shared by thousands of spheres) is not scanned again.
"""
from __future__ import annotations

import math

import numpy as np

from .errors import SceneError
from .values import NON_FINITE, to_float, to_vector

# types that hold no number the tracer reads
_ATOMS = (int, bool, str, bytes, type(None), complex, type, range)
_ATOM_TYPES = frozenset(_ATOMS)


# each class's __slots__ names, found once
_SLOTS: dict[type, tuple] = {}


def _slot_names(cls) -> tuple:
    return tuple(name for c in cls.__mro__ for name in getattr(c, "__slots__", ())
                 if isinstance(name, str) and name not in ("__dict__", "__weakref__"))


def _children(obj):
    """The values ``obj`` holds: its attributes (``__dict__`` and ``__slots__``)."""
    d = getattr(obj, "__dict__", None)
    if d is not None:
        yield from d.items()
    for cls in type(obj).__mro__:
        for name in getattr(cls, "__slots__", ()):
            if isinstance(name, str) and name not in ("__dict__", "__weakref__") and hasattr(obj, name):
                yield name, getattr(obj, name)


class FiniteModel:
    """One parse's scan: remembers (and keeps alive) what it has already found finite."""

    def __init__(self):
        self._seen: dict[int, object] = {}
        self._made = NON_FINITE.made       # the value types' count of inf/NaN when the parse began

    @staticmethod
    def watching():
        """A context in which numpy's floating-point errors (overflow, invalid, divide by zero)
        count in NON_FINITE as the value types' inf and NaN do (numpy checks its flags after each
        operation anyway: a finite scene pays nothing).  Code that makes them on purpose says so in
        an ``np.errstate`` of its own, which overrides this one."""
        return np.errstate(over="call", invalid="call", divide="call", call=_count_numpy_error)

    def check_statement(self, root, token, what="this statement"):
        """``check``, skipped while the parse has made no inf or NaN value at all (the value
        types count each one, sdl.values.NON_FINITE): a scene of finite numbers pays nothing."""
        if NON_FINITE.made != self._made:
            self.check(root, token, what)

    def finite(self, root) -> bool:
        """Whether every number reachable from ``root`` is finite (the fast pass)."""
        seen = self._seen
        visited = {}
        stack = [root]
        pop, push = stack.pop, stack.append
        floats, arrays = [], []
        add_float, add_array = floats.append, arrays.append
        atoms, ndarray = _ATOM_TYPES, np.ndarray
        while stack:
            obj = pop()
            i = id(obj)
            if i in seen or i in visited:
                continue
            visited[i] = obj
            t = type(obj)
            if t is ndarray:
                if obj.dtype.kind in "fc":
                    add_array(obj.ravel())
                    continue
                items = obj.flat if obj.dtype == object else ()
            elif t is dict:
                items = obj.values()
            elif isinstance(obj, (tuple, list, set, frozenset)):
                items = obj
            elif isinstance(obj, np.generic):
                add_array(np.ravel(obj))
                continue
            elif isinstance(obj, (float, *_ATOMS)):
                if isinstance(obj, float):
                    add_float(float(obj))
                continue
            else:
                d = getattr(obj, "__dict__", None)
                items = () if d is None else d.values()
                slots = _SLOTS.get(t)
                if slots is None:
                    slots = _SLOTS[t] = _slot_names(t)
                if slots:
                    items = [*items, *(getattr(obj, n) for n in slots if hasattr(obj, n))]
            for v in items:
                tv = type(v)
                if tv is float:
                    add_float(v)
                elif tv not in atoms:
                    push(v)
        # a sum of finite floats is finite unless it overflows: then each is looked at
        if floats and not math.isfinite(sum(floats)) and not all(map(math.isfinite, floats)):
            return False
        if arrays:
            values = arrays[0] if len(arrays) == 1 else np.concatenate(arrays)
            if values.dtype.kind in "fc" and not np.isfinite(values).all():
                return False
        seen.update(visited)
        return True

    def first_non_finite(self, root):
        """(value, field path) of a non-finite number under ``root``, or None (the slow pass
        that names it, run only when the fast one has found one)."""
        # a statement's tuple result is named by its first item ("background", "global_settings")
        named = isinstance(root, tuple) and root and isinstance(root[0], str)
        stack = [(v, f"{root[0]}[{k}]") for k, v in enumerate(root) if k] if named else [(root, "")]
        visited = set()
        while stack:
            obj, path = stack.pop()
            t = type(obj)
            if isinstance(obj, (float, np.floating)) and not isinstance(obj, bool):
                if not math.isfinite(obj):
                    return float(obj), path
                continue
            if t in _ATOM_TYPES or id(obj) in visited or id(obj) in self._seen:
                continue
            visited.add(id(obj))
            if isinstance(obj, (tuple, list)):
                stack.extend((v, f"{path}[{k}]") for k, v in enumerate(obj))
            elif t is dict:
                stack.extend((v, f"{path}[{k!r}]") for k, v in obj.items())
            elif t is np.ndarray:
                if obj.dtype.kind in "fc":
                    bad = np.argwhere(~np.isfinite(obj))
                    if len(bad):
                        index = tuple(int(b) for b in bad[0])
                        return float(obj[index].real), f"{path}[{', '.join(map(str, index))}]"
                elif obj.dtype == object:
                    stack.extend((v, f"{path}[{k}]") for k, v in enumerate(obj.flat))
            elif isinstance(obj, (set, frozenset)):
                stack.extend((v, path) for v in obj)
            elif isinstance(obj, _ATOMS) or callable(obj) and not hasattr(obj, "__dict__"):
                continue
            else:
                name = type(obj).__name__
                stack.extend((v, f"{path}.{k}" if path else f"{name}.{k}") for k, v in _children(obj))
        return None

    def check(self, root, token, what="this statement"):
        """Refuse (SceneError at ``token``) a model value holding a non-finite number."""
        if self.finite(root):
            return
        found = self.first_non_finite(root)
        value, field = found if found is not None else (float("nan"), "?")
        raise SceneError.at(token, f"{what} gives the scene a non-finite number ({c_spelling(value)} in "
                                   f"{field or type(root).__name__}); POV-Ray renders it as it is, "
                                   "povc refuses it (the tracer takes finite numbers only)")


def _count_numpy_error(kind: str, flag: int) -> None:
    NON_FINITE.made += 1


def c_spelling(value: float) -> str:
    """A non-finite float as C's printf spells it (``inf``, ``-inf``, ``nan``, ``-nan``)."""
    if math.isnan(value):
        return "-nan" if math.copysign(1.0, value) < 0 else "nan"
    return "inf" if value > 0 else "-inf"


def finite_float(value, what="a float") -> float:
    """A float a model field takes (``Compiler.num``): inf and NaN refused (ValueError) where
    the value stands, since a model's constructor may replace what it cannot use."""
    x = to_float(value, what)
    if not math.isfinite(x):
        raise ValueError(f"{what} must be finite, got {c_spelling(x)} (POV-Ray takes it; povc "
                         "refuses non-finite numbers in the scene)")
    return x


def finite_vector(value, what="a vector") -> tuple:
    """A 3-vector a model field takes (``Compiler.vec3``), refused when not finite."""
    v = to_vector(value, 3, what)
    if not all(map(math.isfinite, v)):
        raise ValueError(f"{what} must be finite, got <{', '.join(map(c_spelling_or_g, v))}> (POV-Ray "
                         "takes it; povc refuses non-finite numbers in the scene)")
    return v


def c_spelling_or_g(value: float) -> str:
    return f"{value:g}" if math.isfinite(value) else c_spelling(value)
