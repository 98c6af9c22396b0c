"""Real roots of many polynomials at once (math that knows nothing of scenes)."""
from __future__ import annotations

import numpy as np


def quartic_real_roots(c3, c2, c1, c0, polish: int = 3):
    """Real roots of s^4 + c3 s^3 + c2 s^2 + c1 s + c0 for arrays of coefficients.

    Roots come from the eigenvalues of the companion matrices (one batched
    call), are kept when their imaginary part is negligible, and are then
    polished by Newton steps on the polynomial itself.  Returns (N, 4) sorted,
    +inf where a root is complex.
    """
    n = len(c0)
    comp = np.zeros((n, 4, 4))
    comp[:, 1, 0] = comp[:, 2, 1] = comp[:, 3, 2] = 1.0
    comp[:, 0, 0], comp[:, 0, 1], comp[:, 0, 2], comp[:, 0, 3] = -c3, -c2, -c1, -c0
    ok = np.isfinite(comp).all(axis=(1, 2))
    comp[~ok] = 0.0
    z = np.linalg.eigvals(comp)
    scale = 1.0 + np.abs(z.real)
    real = np.abs(z.imag) <= 1e-7 * scale
    s = np.where(real & ok[:, None], z.real, np.inf)
    c3, c2, c1, c0 = (c[:, None] for c in (c3, c2, c1, c0))
    fin = np.isfinite(s)
    for _ in range(polish):
        x = np.where(fin, s, 0.0)
        f = (((x + c3) * x + c2) * x + c1) * x + c0
        df = ((4 * x + 3 * c3) * x + 2 * c2) * x + c1
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(df != 0, f / df, 0.0)
        # never let a step jump further than the root's own neighbourhood
        step = np.clip(step, -0.1 * scale, 0.1 * scale)
        s = np.where(fin, x - step, np.inf)
    return np.sort(s, axis=1)
