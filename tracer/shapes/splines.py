"""The 2-d splines of prism and lathe: each segment a cubic in w, 0 <= w <= 1.

A segment is four 2-vectors A, B, C, D, the point at w being
A w^3 + B w^2 + C w + D (evaluated by Horner's rule, :func:`at`).  What the
control points make of it depends on the spline type, as in POV-Ray:

* ``linear_spline``: the line from point i to point i+1;
* ``quadratic_spline``: from point i+1 to i+2, the slope at i+1 taken from
  points i and i+2 (so the first point only steers);
* ``cubic_spline``: a Catmull-Rom segment from point i+1 to i+2, steered by
  points i and i+3;
* ``bezier_spline``: the Bernstein cubic of four points, from the first to the
  last (prism runs it backwards, :func:`bezier` of the reversed points).

Each segment also has its bounding rectangle: the hull of its control points
for Bezier segments, else its ends and the points where x or y has an
extremum (roots of the derivative, found by POV-Ray's solver).
"""
from __future__ import annotations

import numpy as np

from .. import polysolve
from ..compiled.jit import kernel

LINEAR, QUADRATIC, CUBIC, BEZIER = range(4)
SPLINES = {"linear_spline": LINEAR, "quadratic_spline": QUADRATIC, "cubic_spline": CUBIC,
           "bezier_spline": BEZIER}
WINDOW = {LINEAR: 2, QUADRATIC: 3, CUBIC: 4, BEZIER: 4}     # the control points one segment reads
W_STEPS = 1 << 30           # a crossing's w, to 1e-9, packed with its segment into one integer (its part)


@kernel(inline=True)
def pack(j, w):
    """One integer for segment j at w (0 <= w <= 1): a crossing's part, so the normal can use w."""
    return j * (W_STEPS + 1) + np.int64(w * W_STEPS + 0.5)


@kernel(inline=True)
def unpack(q):
    """(segment, w) of a packed crossing."""
    j = q // (W_STEPS + 1)
    return j, (q - j * (W_STEPS + 1)) / W_STEPS


@kernel(inline=True)
def at(a, b, c, d, w):
    """A w^3 + B w^2 + C w + D for one coordinate, in POV-Ray's order of operations."""
    return w * (w * (w * a + b) + c) + d


@kernel(inline=True)
def slope(a, b, c, w):
    """The derivative 3 A w^2 + 2 B w + C for one coordinate, in POV-Ray's order of operations."""
    return w * (3.0 * a * w + 2.0 * b) + c


def linear(p0, p1):
    return (0.0, 0.0), (0.0, 0.0), tuple(-1.0 * p0[k] + 1.0 * p1[k] for k in range(2)), tuple(1.0 * p0[k] for k in range(2))


def quadratic(p0, p1, p2):
    return ((0.0, 0.0), tuple(0.5 * p0[k] - 1.0 * p1[k] + 0.5 * p2[k] for k in range(2)),
            tuple(-0.5 * p0[k] + 0.5 * p2[k] for k in range(2)), tuple(1.0 * p1[k] for k in range(2)))


def cubic(p0, p1, p2, p3):
    return (tuple(-0.5 * p0[k] + 1.5 * p1[k] - 1.5 * p2[k] + 0.5 * p3[k] for k in range(2)),
            tuple(p0[k] - 2.5 * p1[k] + 2.0 * p2[k] - 0.5 * p3[k] for k in range(2)),
            tuple(-0.5 * p0[k] + 0.5 * p2[k] for k in range(2)), tuple(p1[k] for k in range(2)))


def bezier(p0, p1, p2, p3):
    return (tuple(p3[k] - 3.0 * p2[k] + 3.0 * p1[k] - p0[k] for k in range(2)),
            tuple(3.0 * p2[k] - 6.0 * p1[k] + 3.0 * p0[k] for k in range(2)),
            tuple(3.0 * p1[k] - 3.0 * p0[k] for k in range(2)), tuple(p0[k] for k in range(2)))


def rectangle(kind, window, coefficients):
    """(xmin, xmax, ymin, ymax) of a segment (its control points ``window``)."""
    if kind == BEZIER:
        xs, ys = [p[0] for p in window], [p[1] for p in window]
        return min(xs), max(xs), min(ys), max(ys)
    ends = window[:2] if kind == LINEAR else window[1:3]
    a, b, c, d = coefficients
    bounds = []
    for k in range(2):
        values = [ends[0][k], ends[1][k]]
        if kind != LINEAR:
            roots = np.empty(2)
            n = polysolve.solve(np.array([3.0 * a[k], 2.0 * b[k], c[k]]), 2, False, 0.0, roots)
            values += [at(a[k], b[k], c[k], d[k], w) for w in roots[:n] if 0.0 <= w <= 1.0]
        bounds += [min(values), max(values)]
    return tuple(bounds)


def segment(kind, window):
    """(A, B, C, D) and the rectangle of the segment read from control points ``window``."""
    make = {LINEAR: linear, QUADRATIC: quadratic, CUBIC: cubic, BEZIER: bezier}[kind]
    coefficients = make(*window)
    return coefficients, rectangle(kind, window, coefficients)
