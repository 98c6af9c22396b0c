"""Real roots of many polynomials at once (math that knows nothing of scenes)."""
from __future__ import annotations

import numpy as np


def _largest_cubic_root(a, b, c):
    """The largest real root of m^3 + a m^2 + b m + c (arrays), by Cardano or Viete."""
    p = b - a * a / 3.0
    q = 2.0 * a ** 3 / 27.0 - a * b / 3.0 + c
    disc = (q / 2.0) ** 2 + (p / 3.0) ** 3
    one = disc > 0
    sq = np.sqrt(np.where(one, disc, 0.0))
    w_one = np.cbrt(-q / 2.0 + sq) + np.cbrt(-q / 2.0 - sq)
    rad = np.sqrt(np.maximum(-p / 3.0, 0.0))
    with np.errstate(invalid="ignore", divide="ignore"):
        cos_arg = np.where(rad > 0, (-q / 2.0) / np.where(rad > 0, rad ** 3, 1.0), 0.0)
    w_three = 2.0 * rad * np.cos(np.arccos(np.clip(cos_arg, -1.0, 1.0)) / 3.0)
    m = np.where(one, w_one, w_three) - a / 3.0
    for _ in range(2):   # polish: the resolvent's root sets the accuracy of everything after
        f = ((m + a) * m + b) * m + c
        df = (3.0 * m + 2.0 * a) * m + b
        m = np.where(df != 0, m - f / np.where(df != 0, df, 1.0), m)
    return m


def quartic_real_roots(c3, c2, c1, c0, polish: int = 2):
    """Real roots of s^4 + c3 s^3 + c2 s^2 + c1 s + c0 for arrays of coefficients.

    Ferrari's method: depress the quartic, split it into two quadratics with
    the largest root of the resolvent cubic, then polish every root with
    Newton steps on the original polynomial.  Returns (N, 4) sorted, +inf
    where a root is complex.
    """
    with np.errstate(all="ignore"):
        a = c3
        p = c2 - 3.0 * a * a / 8.0
        q = c1 - a * c2 / 2.0 + a ** 3 / 8.0
        r = c0 - a * c1 / 4.0 + a * a * c2 / 16.0 - 3.0 * a ** 4 / 256.0
        m = np.maximum(_largest_cubic_root(p, p * p / 4.0 - r, -q * q / 8.0), 0.0)
        s2m = np.sqrt(2.0 * m)
        small = s2m <= 1e-12 * (1.0 + np.abs(p))
        # general case: u^2 -+ sqrt(2m) u + (p/2 + m +- q / (2 sqrt(2m))) = 0
        half = np.where(small, 0.0, q / (2.0 * np.where(small, 1.0, s2m)))
        roots = []
        for sign in (1.0, -1.0):
            bq = sign * s2m
            cq = p / 2.0 + m - sign * half
            disc = bq * bq - 4.0 * cq
            sq = np.sqrt(np.where(disc >= 0, disc, np.nan))
            roots += [(-bq - sq) / 2.0, (-bq + sq) / 2.0]
        # biquadratic case (q ~ 0): u^2 = (-p +- sqrt(p^2 - 4r)) / 2
        dq = p * p - 4.0 * r
        sdq = np.sqrt(np.where(dq >= 0, dq, np.nan))
        bi = []
        for u2 in ((-p - sdq) / 2.0, (-p + sdq) / 2.0):
            su = np.sqrt(np.where(u2 >= 0, u2, np.nan))
            bi += [-su, su]
        u = np.stack(roots, axis=1)
        u = np.where(small[:, None], np.stack(bi, axis=1), u)
        s = u - a[:, None] / 4.0
        s = np.where(np.isfinite(s), s, np.inf)
        fin = np.isfinite(s)
        k3, k2, k1, k0 = (v[:, None] for v in (c3, c2, c1, c0))
        for _ in range(polish):
            x = np.where(fin, s, 0.0)
            f = (((x + k3) * x + k2) * x + k1) * x + k0
            df = ((4.0 * x + 3.0 * k3) * x + 2.0 * k2) * x + k1
            step = np.where(df != 0, f / np.where(df != 0, df, 1.0), 0.0)
            step = np.clip(step, -0.1 * (1.0 + np.abs(x)), 0.1 * (1.0 + np.abs(x)))
            s = np.where(fin, x - step, np.inf)
    return np.sort(s, axis=1)
