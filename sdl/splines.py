"""POV-Ray's splines: ``spline { [linear_spline|quadratic_spline|cubic_spline|natural_spline]
T, <vector> ... }`` and their values, ``S(t)`` and ``S(t, kind)``.

A spline is its keys (parameters) in increasing order, each with five
numbers, and how many of them it gives (``terms``: at least 2, the most any
entry had).  Evaluation follows POV-Ray 3.7 (backend/math/splines.cpp):

* outside the keys, the first or the last key's value (no extrapolation);
  with one key, its value everywhere;
* linear: between neighbouring keys;
* quadratic: the parabola through the segment's two keys and the one
  before (the first segment uses the next one instead), linear with two keys;
* cubic (Catmull-Rom): Hermite segments with tangents from the neighbours;
  before the second key it is the second key's value, from the last but one
  key on that key's value, and with only two keys their mean everywhere;
* natural: a natural cubic spline (second derivatives zero at the ends).

Entries are read as POV-Ray reads them: a float entry sets the first two
numbers, a vector as many as it has, the rest keep what the entry read before
it held (POV-Ray reuses one buffer); a key given twice replaces the earlier
value, except the highest key, whose repeats are ignored.
"""
from __future__ import annotations

import bisect

from .values import Color, Vector

METHODS = ("linear", "quadratic", "cubic", "natural")
MAX_TERMS = 5


class Spline:
    """A spline's keys, values and method; ``value(t)`` is POV-Ray's interpolation."""
    kind = "spline"                     # what ``values.type_name`` calls it

    def __init__(self, method: str = "linear"):
        self.method = method             # one of METHODS
        self.keys: list[float] = []
        self.values: list[list[float]] = []
        self.terms = 2
        self._natural = None            # second derivatives per key and number, when computed

    def copy(self) -> "Spline":
        out = Spline(self.method)
        out.keys, out.values, out.terms = list(self.keys), [list(v) for v in self.values], self.terms
        return out

    def insert(self, key: float, numbers) -> None:
        """Add an entry (five numbers) at ``key``, as POV-Ray inserts one."""
        self._natural = None
        if self.keys and key >= self.keys[-1]:
            if key == self.keys[-1]:
                return                  # POV-Ray writes a repeat of the highest key past the end
            at = len(self.keys)
        else:
            at = bisect.bisect_left(self.keys, key)
        if at < len(self.keys) and self.keys[at] == key:
            self.values[at] = list(numbers)
            return
        self.keys.insert(at, key)
        self.values.insert(at, list(numbers))

    def value(self, t: float, method: str | None = None) -> list[float]:
        """The spline's ``terms`` numbers at ``t`` (interpolated by ``method``, by default its own)."""
        kind = method or self.method
        keys, vals, last = self.keys, self.values, len(self.keys) - 1
        if last == 0:
            return vals[0][:self.terms]
        # the key that ends t's segment: 0 at or before the first key, len(keys) at or after the last
        if t <= keys[0]:
            i = 0
        elif t >= keys[last]:
            i = last + 1
        else:
            i = bisect.bisect_left(keys, t)
        out = []
        for k in range(self.terms):
            if kind == "cubic":
                out.append(self._cubic(i, k, t, last))
            elif i == 0:
                out.append(vals[0][k])
            elif i > last:
                out.append(vals[last][k])
            elif kind == "linear" or (kind == "quadratic" and last == 1):
                out.append(_linear(keys, vals, i - 1, k, t))
            elif kind == "quadratic":
                out.append(_quadratic(keys, vals, max(i - 1, 1), k, t))
            else:
                out.append(self._natural_value(i - 1, k, t))
        return out

    def _cubic(self, i, k, t, last):
        vals = self.values
        if last == 1:
            return (vals[0][k] + vals[1][k]) / 2.0
        if i < 2:
            return vals[1][k]
        if i >= last:
            return vals[last - 1][k]
        return _catmull_rom(self.keys, vals, i - 1, k, t)

    def _natural_value(self, i, k, t):
        if self._natural is None:
            self._natural = _natural_second_derivatives(self.keys, self.values)
        keys, vals, m = self.keys, self.values, self._natural
        h = keys[i + 1] - keys[i]
        d = t - keys[i]
        curve = m[i][k] / 2.0 + d * (m[i + 1][k] - m[i][k]) / (6.0 * h)
        slope = -(h / 6.0) * (m[i + 1][k] + 2.0 * m[i][k]) + (vals[i + 1][k] - vals[i][k]) / h + d * curve
        return vals[i][k] + d * slope


def _linear(keys, vals, i, k, t):
    """Between keys i and i + 1."""
    t0, t1, v0, v1 = keys[i], keys[i + 1], vals[i][k], vals[i + 1][k]
    return (t - t0) * (v1 - v0) / (t1 - t0) + v0


def _quadratic(keys, vals, i, k, t):
    """The parabola a t^2 + b t + c through keys i - 1, i and i + 1."""
    p1, p2, p3 = keys[i - 1], keys[i], keys[i + 1]
    v1, v2, v3 = vals[i - 1][k], vals[i][k], vals[i + 1][k]
    n = (p2 - p1) * (p3 - p1) * (p3 - p2)
    a = (-p2 * v1 + p3 * v1 + p1 * v2 - p3 * v2 - p1 * v3 + p2 * v3) / n
    b = (p2 * p2 * v1 - p3 * p3 * v1 - p1 * p1 * v2 + p3 * p3 * v2 + p1 * p1 * v3 - p2 * p2 * v3) / n
    c = (-p2 * p2 * p3 * v1 + p2 * p3 * p3 * v1 + p1 * p1 * p3 * v2 - p1 * p3 * p3 * v2
         - p1 * p1 * p2 * v3 + p1 * p2 * p2 * v3) / n
    return (a * t + b) * t + c


def _catmull_rom(keys, vals, i, k, t):
    """The Hermite segment from key i to i + 1, tangents the means of the neighbouring slopes."""
    dt = keys[i + 1] - keys[i]
    u = (t - keys[i]) / dt
    slope = (vals[i + 1][k] - vals[i][k]) / dt
    tangent0 = ((vals[i][k] - vals[i - 1][k]) / (keys[i] - keys[i - 1]) + slope) / 2.0 * dt
    tangent1 = ((vals[i + 2][k] - vals[i + 1][k]) / (keys[i + 2] - keys[i + 1]) + slope) / 2.0 * dt
    u2, u3 = u * u, u * u * u
    return (vals[i][k] * (2 * u3 - 3 * u2 + 1) + vals[i + 1][k] * (3 * u2 - 2 * u3)
            + tangent0 * (u3 - 2 * u2 + u) + tangent1 * (u3 - u2))


def _natural_second_derivatives(keys, vals) -> list[list[float]]:
    """Per key, the second derivative of each of the five numbers (zero at both ends)."""
    n = len(keys)
    out = [[0.0] * MAX_TERMS for _ in range(n)]
    if n < 3:
        return out
    h = [keys[i + 1] - keys[i] for i in range(n - 1)]
    for k in range(MAX_TERMS):
        slopes = [(vals[i + 1][k] - vals[i][k]) / h[i] for i in range(n - 1)]
        diag, rhs = [0.0] * n, [0.0] * n
        diag[1], rhs[1] = 2 * (h[0] + h[1]), 6 * (slopes[1] - slopes[0])
        for i in range(2, n - 1):        # forward elimination of the tridiagonal system
            diag[i] = 2 * (h[i] + h[i - 1]) - h[i - 1] * h[i - 1] / diag[i - 1]
            rhs[i] = 6 * (slopes[i] - slopes[i - 1]) - h[i - 1] * rhs[i - 1] / diag[i - 1]
        for i in range(n - 2, 0, -1):    # back substitution
            out[i][k] = (rhs[i] - h[i] * out[i + 1][k]) / diag[i]
    return out


def entry_numbers(value, previous: list[float]) -> tuple[list[float], int]:
    """An entry's five numbers and its term count: a float sets two numbers, a vector its own;
    the rest are ``previous``'s (POV-Ray's reused buffer).  ValueError for anything else."""
    numbers = list(previous)
    if isinstance(value, float):
        numbers[0] = numbers[1] = value
        return numbers, 1
    if isinstance(value, (Vector, Color)):
        comps = [float(c) for c in value]
        if len(comps) > MAX_TERMS:
            raise ValueError("Too many components in vector!")
        numbers[:len(comps)] = comps
        return numbers, len(comps)
    raise ValueError("expected a float or vector spline entry")


def as_value(numbers: list[float]) -> Vector:
    """A spline's result as an SDL value: a vector of its terms."""
    return Vector(numbers)
