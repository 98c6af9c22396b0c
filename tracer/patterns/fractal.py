"""Escape-time fractal patterns in the x-y plane: mandel, julia and magnet.

Each point (x, y) is the complex number x + iy.  ``mandel`` iterates
z <- z^e + c from z = c (the point); ``julia`` iterates the same from z = the
point with a fixed c (``julia <cr, ci>, n``); ``magnet 1|2 mandel|julia``
iterates the two "magnet" maps, from z = 0 with c the point (mandel) or from
the point with a fixed c (julia).  A point escapes when |z|^2 passes 4 (the
magnets: 10000, or when z comes within 0.01 of 1).

The value is the **exterior** colouring of a point that escapes at step k
(0-based) and the **interior** colouring of one that does not within the
``iterations`` (POV-Ray's exterior_type and interior_type, each with a
factor f; defaults: exterior 1 (k / iterations), interior 0 (f = 1)):

exterior: 0 f; 1 k / iterations; 2 a f; 3 b f; 4 a^2 f; 5 b^2 f; 6 |z| f;
7 (k mod int(f)) / f; 8 (k mod int(1 + f)) / f;
interior: 0 f; 1 sqrt(smallest |z|^2 seen) f; 2 a f; 3 b f; 4 a^2 f;
5 b^2 f; 6 a^2 + b^2 f (only b^2 scaled: POV-Ray's formula as it is),

with z = a + ib the last value.  The arithmetic follows POV-Ray's operation
by operation (escape times at the set's edge depend on the last bit).
"""
from __future__ import annotations

from math import comb

import numpy as np

from .maps import ColorMap
from .registry import pattern

MAX_EXPONENT = 33           # mandel and julia take exponents 2 .. 33 (others fall back to 2, as in POV-Ray)
EXTERIOR_TYPES = range(0, 9)
INTERIOR_TYPES = range(0, 7)
DEFAULT_EXTERIOR = (1, 1.0)
DEFAULT_INTERIOR = (0, 1.0)

# mandel's default colour map (POV-Ray's, for exponent 2 only: the others and julia and magnet are grey)
MANDEL_MAP = ((0.001, (0, 0, 0)), (0.001, (0, 1, 1)), (0.012, (1, 1, 0)), (0.015, (1, 0, 1)), (0.1, (0, 1, 1)))
MANDEL_COLOR_MAP = ColorMap(MANDEL_MAP)     # one object: an exponent other than 2 replaces it by grey


def signed_binomials(exponent: int) -> np.ndarray:
    """C(exponent, k) times the sign of the real or imaginary part of i^k, k = 0 .. exponent:
    (a + ib)^e = sum_k coeff[k] a^(e-k) b^k, the even k in the real part and the odd in the imaginary."""
    return np.array([(-1 if k & 2 else 1) * comb(exponent, k) for k in range(exponent + 1)], dtype=np.float64)


# -- one step of each map: (a, b) = z, (cr, ci) = c -> the next z --------------------------------

def _power2(a, b, cr, ci):
    a2, b2 = a * a, b * b
    return a2 - b2 + cr, 2.0 * a * b + ci


def _power3(a, b, cr, ci):
    a2, b2 = a * a, b * b
    return a2 * a - 3.0 * a * b2 + cr, 3.0 * a2 * b - b2 * b + ci


def _power4(a, b, cr, ci):
    a2, b2 = a * a, b * b
    return a2 * a2 - 6.0 * a2 * b2 + b2 * b2 + cr, 4.0 * (a2 * a * b - a * b2 * b) + ci


def _power_step(exponent):
    """The step z^e + c for e > 4, by the binomial expansion (as POV-Ray's mandelx and juliax)."""
    coeff = signed_binomials(exponent)

    def step(a, b, cr, ci):
        real = np.power(a, float(exponent))
        for k in range(2, exponent + 1, 2):
            real = real + coeff[k] * np.power(a, float(exponent - k)) * np.power(b, float(k))
        imag = np.zeros_like(a)
        for k in range(1, exponent + 1, 2):
            imag = imag + coeff[k] * np.power(a, float(exponent - k)) * np.power(b, float(k))
        return real + cr, imag + ci
    return step


def power_step(exponent: int):
    """The step of z <- z^exponent + c."""
    return {2: _power2, 3: _power3, 4: _power4}.get(exponent) or _power_step(exponent)


def _squared_quotient(n_re, n_im, d_re, d_im):
    """(n / d)^2 for complex n and d, in POV-Ray's order of operations."""
    d = d_re * d_re + d_im * d_im
    a = (n_re * d_re + n_im * d_im) / d
    b = (n_im * d_re - n_re * d_im) / d
    b2 = b * b
    return a * a - b2, 2.0 * a * b


def magnet1_step(a, b, cr, ci):
    """z <- ((z^2 + c - 1) / (2z + c - 2))^2."""
    a2, b2 = a * a, b * b
    return _squared_quotient(a2 - b2 + cr - 1.0, 2.0 * a * b + ci, 2.0 * a + cr - 2.0, 2.0 * b + ci)


def magnet2_step(a, b, cr, ci):
    """z <- ((z^3 + 3(c-1)z + (c-1)(c-2)) / (3z^2 + 3(c-2)z + (c-1)(c-2) + 1))^2."""
    a2, b2 = a * a, b * b
    c1r, c2r = cr - 1.0, cr - 2.0
    c12r = c1r * c2r - ci * ci
    c12i = (c1r + c2r) * ci
    n_re = a2 * a - 3.0 * a * b2 + 3.0 * (a * c1r - b * ci) + c12r
    n_im = 3.0 * a2 * b - b2 * b + 3.0 * (a * ci + b * c1r) + c12i
    d_re = 3.0 * (a2 - b2) + 3.0 * (a * c2r - b * ci) + c12r + 1.0
    d_im = 6.0 * a * b + 3.0 * (a * ci + b * c2r) + c12i
    return _squared_quotient(n_re, n_im, d_re, d_im)


def _escapes_disc(a, b):
    return a * a + b * b > 4.0


def _escapes_magnet(a, b):
    """Far out, or settled at the fixed point 1."""
    b2 = b * b
    return (a * a + b2 > 10000.0) | ((a - 1.0) * (a - 1.0) + b2 < 1 / 10000.0)


# -- colouring -------------------------------------------------------------------------------------

def exterior_value(kind: int, factor: float, step: int, iterations: int, a, b):
    """The value of points escaping at ``step`` with last z = a + ib (POV-Ray's exterior_type)."""
    if kind == 0:
        return np.full(len(a), factor)
    if kind == 1:
        return np.full(len(a), step / iterations)
    if kind == 7:
        return np.full(len(a), (step % int(factor)) / factor)
    if kind == 8:
        return np.full(len(a), (step % int(1 + factor)) / factor)
    return {2: lambda: a * factor, 3: lambda: b * factor, 4: lambda: a * a * factor, 5: lambda: b * b * factor,
            6: lambda: np.sqrt(a * a + b * b) * factor}[kind]()


def interior_value(kind: int, factor: float, a, b, smallest):
    """The value of points that never escape, their last z = a + ib, ``smallest`` the least |z|^2 seen."""
    return {0: lambda: np.full(len(a), factor), 1: lambda: np.sqrt(smallest) * factor, 2: lambda: a * factor,
            3: lambda: b * factor, 4: lambda: a * a * factor, 5: lambda: b * b * factor,
            6: lambda: a * a + b * b * factor}[kind]()


def escape_values(z, c, step, escapes, iterations, exterior, interior, smallest):
    """Iterate ``step`` from z = (a, b) with constants c = (cr, ci), each (N,) arrays, and colour each point.

    ``smallest`` (N,) is the least |z|^2 so far (its start); points that
    escape leave the working set at once, so the cost is the total count of
    steps taken.
    """
    a, b = (np.array(v, dtype=np.float64) for v in z)
    cr, ci = (np.array(v, dtype=np.float64) for v in c)
    smallest = np.array(smallest, dtype=np.float64)
    out = np.empty(len(a))
    rows = np.arange(len(a))                # the point each working entry belongs to
    for k in range(iterations):
        if not len(rows):
            break
        a, b = step(a, b, cr, ci)
        smallest = np.minimum(smallest, a * a + b * b)
        gone = escapes(a, b)
        if gone.any():
            out[rows[gone]] = exterior_value(*exterior, k, iterations, a[gone], b[gone])
            keep = ~gone
            rows, a, b, cr, ci, smallest = rows[keep], a[keep], b[keep], cr[keep], ci[keep], smallest[keep]
    if len(rows):
        out[rows] = interior_value(*interior, a, b, smallest)
    return out


def _settings(pig):
    return int(pig.iterations), tuple(pig.exterior), tuple(pig.interior)


FRACTAL_PARAMS = {"iterations": 0, "exterior": DEFAULT_EXTERIOR, "interior": DEFAULT_INTERIOR}


@pattern("mandel", default_map=MANDEL_MAP, params={**FRACTAL_PARAMS, "exponent": 2})
def _mandel(p, pig, gen):
    """The Mandelbrot set: c the point, z from c."""
    iterations, exterior, interior = _settings(pig)
    x, y = p[:, 0], p[:, 1]
    return escape_values((x, y), (x, y), power_step(int(pig.exponent)), _escapes_disc, iterations,
                         exterior, interior, x * x + y * y)


@pattern("julia", params={**FRACTAL_PARAMS, "exponent": 2, "julia_parameter": (0.0, 0.0)})
def _julia(p, pig, gen):
    """The Julia set of c = julia_parameter: z from the point."""
    iterations, exterior, interior = _settings(pig)
    x, y = p[:, 0], p[:, 1]
    c = (np.full(len(p), float(pig.julia_parameter[0])), np.full(len(p), float(pig.julia_parameter[1])))
    return escape_values((x, y), c, power_step(int(pig.exponent)), _escapes_disc, iterations,
                         exterior, interior, x * x + y * y)


@pattern("magnet", params={**FRACTAL_PARAMS, "magnet_type": 1, "julia_parameter": None})
def _magnet(p, pig, gen):
    """magnet 1 or 2: as a Mandelbrot set (julia_parameter None: z from 0, c the point) or a Julia set."""
    iterations, exterior, interior = _settings(pig)
    step = magnet1_step if int(pig.magnet_type) == 1 else magnet2_step
    x, y = p[:, 0], p[:, 1]
    n = len(p)
    if pig.julia_parameter is None:
        return escape_values((np.zeros(n), np.zeros(n)), (x, y), step, _escapes_magnet, iterations,
                             exterior, interior, np.full(n, 10000.0))
    c = (np.full(n, float(pig.julia_parameter[0])), np.full(n, float(pig.julia_parameter[1])))
    return escape_values((x, y), c, step, _escapes_magnet, iterations, exterior, interior, x * x + y * y)
