"""Test oracle: an isosurface's root search with its bookkeeping in numpy, every ray's stack at once.

This was tracer/shapes/isosurface.py's numpy search (for ``robust`` and without the kernels)
before the kernels' ``iso_advance`` kept the bookkeeping of every search; tests/test_isosurface.py
checks the shape's search against it: the same roots, to the bit, and the same steepest slope.
"""
import numpy as np


def find_root(iso, o, d, t1, t2, sign):
    """(found, t, steepest slope) of POV-Ray's recursive halving on each ray's span [t1, t2]."""
    n = len(o)
    acc, mg = iso.accuracy, iso.max_gradient
    length = np.linalg.norm(d, axis=1)
    h = lambda t, rows, s: s * (iso.f(o[rows] + t[:, None] * d[rows]) - iso.threshold)
    rows = np.arange(n)
    f1 = h(t1, rows, sign)
    if iso.open:
        flip = f1 < 0
        sign = np.where(flip, -sign, sign)
        f1 = np.where(flip, -f1, f1)
    f2 = h(t2, rows, sign)
    span = t2 - t1
    depth = int(np.ceil(np.log2(max(float(span.max()), acc) / acc))) + 3
    stack = np.zeros((n, depth + 1, 5))             # per ray: (ta, fa, tb, fb, L); top at sp - 1
    stack[:, 0] = np.stack([t1, f1, t2, f2, span], axis=1)
    sp = np.ones(n, np.int64)
    found = np.zeros(n, bool)
    result = np.full(n, np.inf)
    gradient = 0.0
    active = sp > 0
    while True:
        rows = np.nonzero(active)[0]
        if len(rows) == 0:
            break
        sp[rows] -= 1
        ta, fa, tb, fb, L = stack[rows, sp[rows]].T
        with np.errstate(divide="ignore", invalid="ignore"):
            slope = np.abs(fb - fa) / (length[rows] * L)
        if slope.size:
            gradient = max(gradient, float(np.nanmax(np.where(np.isfinite(slope), slope, 0.0))))
        leaf = L < acc
        hit = leaf & (fb < 0)
        found[rows[hit]] = True
        result[rows[hit]] = tb[hit]
        if iso.robust:
            split = ~leaf & iso._may_cross(o[rows], d[rows], ta, tb, sign[rows])
        else:
            split = ~leaf & (fa + fb - mg * length[rows] * L < 0)
        s = rows[split]
        if len(s):
            half = L[split] / 2
            tm = ta[split] + half
            fm = h(tm, s, sign[s])
            top = sp[s]
            stack[s, top] = np.stack([tm, fm, tb[split], fb[split], half], axis=1)
            stack[s, top + 1] = np.stack([ta[split], fa[split], tm, fm, half], axis=1)
            sp[s] += 2
        active = (sp > 0) & ~found
    return found, result, gradient
