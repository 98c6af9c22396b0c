"""POV-Ray's confidence test for adaptive sampling (media methods 1 and 2, focal blur).

After n samples, sampling stops when the variance of the mean of every channel
is below threshold[n - 1]: ``variance`` scaled by the chi-square quantiles at
``confidence`` for n degrees of freedom over the one for max_samples - 1
(POV-Ray's chdtri, the inverse of the complemented chi-square distribution).
"""
from __future__ import annotations

import numpy as np

_EPSILON = 1e-10


def sample_thresholds(max_samples: int, confidence: float, variance: float) -> np.ndarray:
    """The variance (max_samples,) each sample count must get below."""
    if max_samples <= 1:
        return np.zeros(max(int(max_samples), 1))
    # imported here, not at the top: scipy.special costs every povc process 0.3 s to start,
    # and only adaptive sampling needs it
    from scipy.special import chdtri
    t = chdtri(float(max_samples - 1), confidence)
    t = variance / t if t > 0.0 else variance * _EPSILON
    return t * chdtri(np.arange(1, max_samples + 1, dtype=float), confidence)
