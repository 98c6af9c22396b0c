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
    h, sign, length, stack, sp = iso.search_start(o, d, t1, t2, sign)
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
