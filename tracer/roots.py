"""Real roots of polynomials, one at a time (math that knows nothing of scenes; kernel code).

The quartic is solved by Ferrari's method through the largest root of its
resolvent cubic (Cardano or Viete), each root polished by two Newton steps.
"""
import math

import numpy as np

from .compiled.jit import kernel


@kernel(inline=True)
def largest_cubic_root(a, b, c):
    """The largest real root of m^3 + a m^2 + b m + c, by Cardano or Viete, polished."""
    p = b - a * a / 3.0
    q = 2.0 * a ** 3 / 27.0 - a * b / 3.0 + c
    disc = (q / 2.0) ** 2 + (p / 3.0) ** 3
    if disc > 0:
        sq = math.sqrt(disc)
        w = np.cbrt(-q / 2.0 + sq) + np.cbrt(-q / 2.0 - sq)
    else:
        rad = math.sqrt(max(-p / 3.0, 0.0))
        cos_arg = (-q / 2.0) / rad ** 3 if rad > 0 else 0.0
        w = 2.0 * rad * math.cos(math.acos(min(max(cos_arg, -1.0), 1.0)) / 3.0)
    m = w - a / 3.0
    for _ in range(2):
        f = ((m + a) * m + b) * m + c
        df = (3.0 * m + 2.0 * a) * m + b
        if df != 0:
            m = m - f / df
    return m


@kernel(inline=True)
def quartic_roots(c3, c2, c1, c0, out):
    """Real roots of s^4 + c3 s^3 + c2 s^2 + c1 s + c0 into ``out`` (4), sorted, inf if complex."""
    a = c3
    p = c2 - 3.0 * a * a / 8.0
    q = c1 - a * c2 / 2.0 + a ** 3 / 8.0
    r = c0 - a * c1 / 4.0 + a * a * c2 / 16.0 - 3.0 * a ** 4 / 256.0
    m = max(largest_cubic_root(p, p * p / 4.0 - r, -q * q / 8.0), 0.0)
    s2m = math.sqrt(2.0 * m)
    if s2m <= 1e-12 * (1.0 + abs(p)):
        # biquadratic: u^2 = (-p +- sqrt(p^2 - 4r)) / 2
        dq = p * p - 4.0 * r
        sdq = math.sqrt(dq) if dq >= 0 else math.nan
        k = 0
        for u2 in ((-p - sdq) / 2.0, (-p + sdq) / 2.0):
            su = math.sqrt(u2) if u2 >= 0 else math.nan
            out[k], out[k + 1] = -su, su
            k += 2
    else:
        half = q / (2.0 * s2m)
        k = 0
        for sign in (1.0, -1.0):
            bq = sign * s2m
            cq = p / 2.0 + m - sign * half
            disc = bq * bq - 4.0 * cq
            sq = math.sqrt(disc) if disc >= 0 else math.nan
            out[k], out[k + 1] = (-bq - sq) / 2.0, (-bq + sq) / 2.0
            k += 2
    for k in range(4):
        x = out[k] - a / 4.0
        if not math.isfinite(x):
            out[k] = math.inf
            continue
        for _ in range(2):
            f = (((x + c3) * x + c2) * x + c1) * x + c0
            df = ((4.0 * x + 3.0 * c3) * x + 2.0 * c2) * x + c1
            step = f / df if df != 0 else 0.0
            limit = 0.1 * (1.0 + abs(x))
            x = x - min(max(step, -limit), limit)
        out[k] = x
    for k in range(1, 4):           # sort the four in place
        x = out[k]
        j = k
        while j > 0 and out[j - 1] > x:
            out[j] = out[j - 1]
            j -= 1
        out[j] = x
