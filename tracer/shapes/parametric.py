"""parametric { function { x(u, v) } function { y(u, v) } function { z(u, v) } <u1, v1>, <u2, v2> ... }.

The surface P(u, v) over the rectangle [u1, u2] x [v1, v2], inside a container
(a box, by default <-1, -1, -1> to <1, 1, 1>, or a sphere), searched as
POV-Ray 3.7 searches it (fpmetric.cpp): the rectangle is halved across its
longer side while the bounds of the three functions over a piece (by
max_gradient) make slabs the ray crosses together, down to the accuracy.
The search, its normal and the precompute tables are kernel code
(``tracer/compiled/kernels/parametric.py``) reading the shape's numbers as
one record (``layout.PARAMETRIC_RECORD``, built by ``tracer/parametric_table.py``:
the shapes cannot import the function compiler), kept in its row's overflow
rows of ``par`` by the flat table and in a table of its own for the numpy
path.  Functions of (x, y, z) take u as x and v as y (POV-Ray's
aliases), z as 0.

A parametric surface has no inside, and inverting it changes nothing
(POV-Ray's ``Inside`` is always false): a ray crosses it once, at the one
crossing POV-Ray reports (the nearest beyond the container's entry), so in
CSG it counts as entered and left at once.
"""
from __future__ import annotations

import numpy as np

from .. import compiled, noise
from .base import Shape

DEFAULT_ACCURACY = 0.001
DEFAULT_MAX_GRADIENT = 1.0


class Parametric(Shape):
    most_crossings = 2          # its one crossing, entered and left at once
    def __init__(self, functions, uv_low, uv_high, *, table, container="box", corner1=(-1, -1, -1),
                 corner2=(1, 1, 1), center=(0, 0, 0), radius=1.0, accuracy=DEFAULT_ACCURACY,
                 max_gradient=DEFAULT_MAX_GRADIENT, precompute=None, **kw):
        super().__init__(**kw)
        self.functions = tuple(functions)          # tracer.functions.Function of (x, y, z) each
        (u1, v1), (u2, v2) = uv_low, uv_high
        self.u_range = (min(u1, u2), max(u1, u2))   # POV-Ray swaps reversed bounds
        self.v_range = (min(v1, v2), max(v1, v2))
        self.container = container
        c1, c2 = np.asarray(corner1, float), np.asarray(corner2, float)
        self.lo, self.hi = np.minimum(c1, c2), np.maximum(c1, c2)
        self.center, self.radius = np.asarray(center, float), float(radius)
        self.accuracy = float(accuracy)
        self.max_gradient = float(max_gradient)
        self.precompute = precompute               # (depth, axes such as "xz") or None
        # shape -> (par rows, code, constants) for the kernels (tracer.parametric_table.kernel_table)
        self._table = table
        self._overflow = None

    def local_bounds(self):
        if self.container == "sphere":
            return self.center - self.radius, self.center + self.radius
        return self.lo, self.hi

    def table(self):
        """(par: a row pointing at the record's overflow rows, then them; the functions' code one
        program after another; their constants), for the scene's noise generator."""
        return self._table(self)

    def overflow_rows(self):
        """The record as overflow rows of the flat table's ``par`` (the same array each time, so that
        placements of one declared surface share it; the flat table points it at its code)."""
        par = self.table()[0]
        if self._overflow is None or self._overflow.base is not par:
            self._overflow = par[1:]
        return self._overflow

    # -- the numpy path ---------------------------------------------------------------------
    def crossings(self, o, d):
        par, code, constants = self.table()
        values, hashes = noise.tables()
        n = len(o)
        t, path = np.empty(n), np.empty(n, np.int64)
        compiled.get().parametric_hits(par, code, constants, values, hashes, np.ascontiguousarray(o, np.float64),
                                       np.ascontiguousarray(d, np.float64), t, path)
        # entered and left at once (no inside)
        return np.stack([t, t], axis=1), np.zeros(n, bool), np.stack([path, path], axis=1)

    def local_normal(self, p, part):
        par, code, constants = self.table()
        values, hashes = noise.tables()
        out = np.empty((len(p), 3))
        compiled.get().parametric_normals(par, code, constants, values, hashes,
                                          np.ascontiguousarray(part, np.int64), out)
        length = np.linalg.norm(out, axis=1)
        out[length == 0] = (1.0, 0.0, 0.0)
        return out / np.where(length > 0, length, 1.0)[:, None]
