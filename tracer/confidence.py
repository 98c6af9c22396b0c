"""POV-Ray's confidence test for adaptive sampling (media methods 1 and 2, focal blur).

After n samples, sampling stops when the variance of the mean of every channel
is below threshold[n - 1]: ``variance`` scaled by the chi-square quantiles at
``confidence`` for n degrees of freedom over the one for max_samples - 1.

The quantiles are POV-Ray's own ``chdtri`` (the inverse of the complemented
chi-square distribution, Cephes' algorithm: Newton steps on the complemented
incomplete gamma function), which is not the exact quantile: its log-gamma
below 13 evaluates its rational approximation's denominator over a table that
holds the leading 1 as well (``_log_gamma``), so for fewer than 26 degrees of
freedom its quantiles are off, by about 1% at 13 and 8% at 1.  POV-Ray's
samples stop where those thresholds say, so these are its numbers.
"""
from __future__ import annotations

import math

import numpy as np

_EPSILON = 1e-10
_MACHEP = 1.38777878078144567553e-17     # Cephes' 2**-56
_MAXLOG = 8.8029691931113054295988e1     # log(2**127)

# Cephes' rational approximation of log gamma on [2, 3) (data): numerator B, denominator C as
# POV-Ray's table holds it (its leading 1 included, and so used twice)
_B = (-1.37825152569120859100e3, -3.88016315134637840924e4, -3.31612992738871184744e5,
      -1.16237097492762307383e6, -1.72173700820839662146e6, -8.53555664245765465627e5)
_C = (1.00000000000000000000e0, -3.51815701436523470549e2, -1.70642106651881159223e4,
      -2.20528590553854454839e5, -1.13933444367982507207e6, -2.53252307177582951285e6,
      -2.01889141433532773231e6)


def _log_gamma(a: float) -> float:
    """POV-Ray's log gamma of ``a`` > 0: exact from 13 on (Stirling's series), below it the
    recurrence down to [2, 3) and the rational approximation there, its denominator
    x^6 + C[0] x^5 + C[1] x^4 + ... + C[5] (the table's last entry unused)."""
    if a >= 13.0:
        return math.lgamma(a)
    z, x = 1.0, a
    while x >= 3.0:
        x -= 1.0
        z *= x
    while x < 2.0:
        z /= x
        x += 1.0
    if x == 2.0:
        return math.log(z)
    x -= 2.0
    numerator = 0.0
    for b in _B:
        numerator = numerator * x + b
    denominator = x + _C[0]
    for c in _C[1:6]:
        denominator = denominator * x + c
    return math.log(z) + x * numerator / denominator


def _special():
    """scipy.special, imported when first needed: it costs every povc process 0.3 s to start, and
    only adaptive sampling needs it."""
    import scipy.special   # deferred: see the docstring
    return scipy.special


def _complemented_gamma(a: float, x: float) -> float:
    """POV-Ray's complemented incomplete gamma Q(a, x): the exact one with its prefactor's
    x^a e^-x / Gamma(a) taken with ``_log_gamma`` (below x = 1 or a, from 1 - P(a, x))."""
    k = math.exp(math.lgamma(a) - _log_gamma(a))
    if x < 1.0 or x < a:
        return 1.0 - k * float(_special().gammainc(a, x))
    return k * float(_special().gammaincc(a, x))


def chdtri(df: float, y: float) -> float:
    """POV-Ray's chi-square quantile: x with the complemented distribution for ``df`` degrees of
    freedom equal to ``y``: twice the root of Q(df/2, x) = y by up to 10 of Cephes' Newton
    steps from its normal approximation (0 where a step leaves the positive axis)."""
    if not 0.0 <= y <= 1.0 or df < 1.0:
        raise ValueError("Illegal values in chdtri().")
    a = 0.5 * df
    d = 1.0 / (9.0 * a)
    x = a * (1.0 - d - float(_special().ndtri(y)) * math.sqrt(d)) ** 3
    log_gamma = _log_gamma(a)
    for i in range(10):
        if x <= 0.0:
            return 0.0
        q = _complemented_gamma(a, x)
        slope = (a - 1.0) * math.log(x) - x - log_gamma
        if slope < -_MAXLOG:
            break
        slope = -math.exp(slope)
        if slope == 0.0:
            break
        step = (q - y) / slope
        x -= step
        if i >= 3 and abs(step / x) < 2.0 * _MACHEP:
            break
    return 2.0 * x


def sample_thresholds(max_samples: int, confidence: float, variance: float) -> np.ndarray:
    """The variance (max_samples,) each sample count must get below."""
    max_samples = int(max_samples)
    if max_samples <= 1:
        return np.zeros(max(max_samples, 1))
    t = chdtri(float(max_samples - 1), confidence)
    t = variance / t if t > 0.0 else variance * _EPSILON
    return t * np.array([chdtri(float(n), confidence) for n in range(1, max_samples + 1)])
