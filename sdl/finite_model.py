"""The boundary where SDL values become the tracer's model: nothing non-finite crosses it.

POV-Ray's expressions carry inf and NaN (``1/0``, ``exp(1000)``, ``val("nan")``) and POV-Ray
renders whatever they make; povc's tracer is given finite numbers only.  Every statement's
model result (an object, light, camera, fog, global_settings ...) and the ``#default``
texture are scanned here before the scene takes them: every float, tuple, list, dict, numpy
array and attribute reachable from it.  A non-finite number is refused at the statement's
place, naming the value and the model field it reached.

The scan is one pass over what a statement built; what an earlier statement's scan already
saw (a declared texture shared by thousands of spheres) is not scanned again.
"""
from __future__ import annotations

import math

import numpy as np

from .errors import SceneError

# types that hold no number the tracer reads
_ATOMS = (int, bool, str, bytes, type(None), complex, type, range)
_ATOM_TYPES = frozenset(_ATOMS)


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

    def finite(self, root) -> bool:
        """Whether every number reachable from ``root`` is finite (the fast pass)."""
        seen = self._seen
        stack = [root]
        floats = []
        pending = []
        visited = set()
        while stack:
            obj = stack.pop()
            t = type(obj)
            if t is float:
                floats.append(obj)
                continue
            if t in _ATOM_TYPES:
                continue
            i = id(obj)
            if i in seen or i in visited:
                continue
            visited.add(i)
            pending.append(obj)
            if isinstance(obj, tuple) or t is list:
                if all(type(v) is float for v in obj):
                    floats.extend(obj)
                else:
                    stack.extend(obj)
            elif t is dict:
                stack.extend(obj.values())
            elif t is np.ndarray:
                if obj.dtype.kind in "fc":
                    if obj.size and not np.isfinite(obj).all():
                        return False
                elif obj.dtype == object:
                    stack.extend(obj.flat)
            elif isinstance(obj, np.generic):
                if obj.dtype.kind in "fc" and not np.isfinite(obj):
                    return False
            elif isinstance(obj, (set, frozenset)):
                stack.extend(obj)
            elif isinstance(obj, float):
                floats.append(float(obj))
            elif isinstance(obj, _ATOMS) or callable(obj) and not hasattr(obj, "__dict__"):
                continue
            else:
                stack.extend(v for _, v in _children(obj))
        # a sum of finite floats is finite unless it overflows: then each is looked at
        if floats:
            total = math.fsum(floats) if len(floats) < 8 else sum(floats)
            if not math.isfinite(total) and not all(map(math.isfinite, floats)):
                return False
        for obj in pending:
            seen[id(obj)] = obj
        return True

    def first_non_finite(self, root):
        """(value, field path) of a non-finite number under ``root``, or None (the slow pass
        that names it, run only when the fast one has found one)."""
        stack = [(root, "")]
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


def c_spelling(value: float) -> str:
    """A non-finite float as C's printf spells it (``inf``, ``-inf``, ``nan``, ``-nan``)."""
    if math.isnan(value):
        return "-nan" if math.copysign(1.0, value) < 0 else "nan"
    return "inf" if value > 0 else "-inf"
